// H.264 video through an ffmpeg child process, and PNG frame sequences.
#include "palpebra/render/video_writer.hpp"

#include <fcntl.h>
#include <signal.h>
#include <spawn.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <vector>

extern char** environ;

namespace palpebra::render {

std::filesystem::path find_program(const std::string& name) {
  if (name.find('/') != std::string::npos) return ::access(name.c_str(), X_OK) == 0 ? name : "";
  const char* path = std::getenv("PATH");
  std::stringstream ss(path ? path : "/usr/bin:/bin");
  std::string dir;
  while (std::getline(ss, dir, ':')) {
    const std::filesystem::path p = std::filesystem::path(dir.empty() ? "." : dir) / name;
    if (::access(p.c_str(), X_OK) == 0) return p;
  }
  return {};
}

Result<std::unique_ptr<VideoWriter>> VideoWriter::open(const std::filesystem::path& path, int width, int height,
                                                      const VideoOptions& o) {
  const std::filesystem::path ffmpeg = find_program(o.ffmpeg);
  if (ffmpeg.empty())
    return Error{path.string() + ": cannot write video: '" + o.ffmpeg +
                 "' was not found on PATH (install the Debian package ffmpeg, or write PNG frames instead)"};
  if (width < 2 || height < 2 || width % 2 || height % 2)
    return Error{path.string() + ": video size " + std::to_string(width) + "x" + std::to_string(height) +
                 " must be even in both directions (yuv420p)"};
  const std::string rate = std::to_string(o.fps) + "/" + std::to_string(o.fps_den);
  if (o.fps < 1 || o.fps_den < 1 || double(o.fps) > 240.0 * o.fps_den || o.fps < o.fps_den)
    return Error{path.string() + ": fps " + rate + " must be 1..240 frames per second"};
  auto w = std::unique_ptr<VideoWriter>(new VideoWriter());
  w->path_ = path;
  w->width_ = width;
  w->height_ = height;
  const std::filesystem::path dir = path.parent_path().empty() ? "." : path.parent_path();
  const std::string ext = path.extension().empty() ? ".mp4" : path.extension().string();
  // Names built by appending: GCC 12 warns a false -Wrestrict on "." + std::string&& (its PR 105651).
  const auto hidden = [&](const char* kind, const std::string& extension) {
    std::string name = ".";
    name += path.stem().string();
    name += kind;
    name += std::to_string(::getpid());
    name += extension;
    return dir / name;
  };
  w->temp_ = hidden(".partial-", ext);
  w->log_ = hidden(".ffmpeg-", ".log");
  // Writes to a pipe whose reader died must fail with EPIPE, not kill us.
  struct sigaction old {};
  sigaction(SIGPIPE, nullptr, &old);
  if (old.sa_handler == SIG_DFL) signal(SIGPIPE, SIG_IGN);

  int fds[2];
  if (::pipe(fds) != 0) return Error{path.string() + ": pipe() failed: " + std::strerror(errno)};
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  const std::string& fps = rate;
  const std::string crf = std::to_string(o.crf);
  std::vector<std::string> args = {ffmpeg.string(), "-hide_banner", "-loglevel", "error", "-y",
                                   "-f", "rawvideo", "-pix_fmt", "rgb24", "-s", size, "-r", fps, "-i", "-",
                                   "-c:v", "libx264", "-preset", o.preset, "-crf", crf, "-pix_fmt", "yuv420p",
                                   "-r", fps, w->temp_.string()};
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  posix_spawn_file_actions_t fa;
  posix_spawn_file_actions_init(&fa);
  posix_spawn_file_actions_adddup2(&fa, fds[0], 0);
  posix_spawn_file_actions_addclose(&fa, fds[1]);
  posix_spawn_file_actions_addopen(&fa, 1, "/dev/null", O_WRONLY, 0);
  posix_spawn_file_actions_addopen(&fa, 2, w->log_.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  pid_t pid = -1;
  const int rc = posix_spawn(&pid, ffmpeg.c_str(), &fa, nullptr, argv.data(), environ);
  posix_spawn_file_actions_destroy(&fa);
  ::close(fds[0]);
  if (rc != 0) {
    ::close(fds[1]);
    std::filesystem::remove(w->log_);
    return Error{path.string() + ": cannot start " + ffmpeg.string() + ": " + std::strerror(rc)};
  }
  w->pid_ = pid;
  w->pipe_fd_ = fds[1];
  return w;
}

Result<void> VideoWriter::write(const Image& frame) {
  if (pipe_fd_ < 0) return Error{path_.string() + ": video is closed"};
  if (frame.width != width_ || frame.height != height_ || frame.channels != 3)
    return Error{path_.string() + ": frame " + std::to_string(frames_) + " is " + std::to_string(frame.width) + "x" +
                 std::to_string(frame.height) + "x" + std::to_string(frame.channels) + ", expected " +
                 std::to_string(width_) + "x" + std::to_string(height_) + "x3"};
  const uint8_t* p = frame.pixels.data();
  size_t left = frame.pixels.size();
  while (left > 0) {
    const ssize_t n = ::write(pipe_fd_, p, left);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) {
      const std::string why = std::strerror(errno);
      abort();
      return Error{path_.string() + ": ffmpeg stopped reading frames (" + why + ")"};
    }
    p += n;
    left -= size_t(n);
  }
  ++frames_;
  return {};
}

Result<void> VideoWriter::close() {
  if (pid_ < 0) return Error{path_.string() + ": video was already closed or failed"};
  ::close(pipe_fd_);
  pipe_fd_ = -1;
  int status = 0;
  while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {}
  pid_ = -1;
  std::string log;
  {
    std::ifstream in(log_);
    std::stringstream ss;
    ss << in.rdbuf();
    log = ss.str();
  }
  std::error_code ec;
  std::filesystem::remove(log_, ec);
  if (!WIFEXITED(status) || WEXITSTATUS(status) != 0 || frames_ == 0) {
    std::filesystem::remove(temp_, ec);
    if (log.size() > 600) log = log.substr(log.size() - 600);
    return Error{path_.string() + ": ffmpeg failed (" +
                 (WIFEXITED(status) ? "exit status " + std::to_string(WEXITSTATUS(status)) : std::string("killed")) +
                 (frames_ == 0 ? ", no frames written" : "") + "): " + log};
  }
  std::filesystem::rename(temp_, path_, ec);
  if (ec) {
    std::filesystem::remove(temp_, ec);
    return Error{path_.string() + ": cannot rename the finished video into place: " + ec.message()};
  }
  return {};
}

void VideoWriter::abort() {
  if (pipe_fd_ >= 0) ::close(pipe_fd_);
  pipe_fd_ = -1;
  if (pid_ > 0) {
    ::kill(pid_, SIGTERM);
    int status = 0;
    while (::waitpid(pid_, &status, 0) < 0 && errno == EINTR) {}
  }
  pid_ = -1;
  std::error_code ec;
  std::filesystem::remove(temp_, ec);
  std::filesystem::remove(log_, ec);
}

VideoWriter::~VideoWriter() {
  if (pid_ > 0 || pipe_fd_ >= 0) abort();
}

Result<PngSequenceWriter> PngSequenceWriter::open(const std::filesystem::path& directory, std::string prefix) {
  std::error_code ec;
  std::filesystem::create_directories(directory, ec);
  if (ec || !std::filesystem::is_directory(directory))
    return Error{directory.string() + ": cannot create the frame directory" + (ec ? ": " + ec.message() : "")};
  PngSequenceWriter w;
  w.dir_ = directory;
  w.prefix_ = std::move(prefix);
  return w;
}

std::filesystem::path PngSequenceWriter::frame_path(int index) const {
  char name[32];
  std::snprintf(name, sizeof name, "%05d.png", index);
  return dir_ / (prefix_ + name);
}

Result<void> PngSequenceWriter::write(const Image& frame) {
  if (auto r = write_png(frame, frame_path(frames_)); !r) return r;
  ++frames_;
  return {};
}

}  // namespace palpebra::render

namespace palpebra::render {

FrameRate rational_frame_rate(double fps) {
  auto close = [&](double num, double den) { return std::abs(num / den - fps) <= 1e-4 * fps; };
  const double whole = std::round(fps);
  if (whole >= 1 && close(whole, 1)) return {int(whole), 1};
  const double ntsc = std::round(fps * 1.001);
  if (ntsc >= 1 && close(ntsc * 1000, 1001)) return {int(ntsc) * 1000, 1001};
  // Continued fraction convergents of fps, the last one with den <= 1000.
  long long h0 = 1, h1 = 0, k0 = 0, k1 = 1;  // h/k: current and previous convergents
  double x = fps;
  FrameRate best{int(std::max(1.0, whole)), 1};
  for (int i = 0; i < 40; ++i) {
    const double a = std::floor(x);
    const long long h = (long long)a * h0 + h1, k = (long long)a * k0 + k1;
    if (k > 1000 || h > 1000LL * 240) break;
    best = {int(h), int(k)};
    if (close(double(h), double(k))) break;
    h1 = h0; h0 = h; k1 = k0; k0 = k;
    if (x - a < 1e-12) break;
    x = 1 / (x - a);
  }
  return best;
}

}  // namespace palpebra::render
