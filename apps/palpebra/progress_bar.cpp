// A progress bar with ETA on stderr.
#include "progress_bar.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <unistd.h>

namespace palpebra::cli {

ProgressBar::ProgressBar(long total, std::string label, std::ostream* out)
    : total_(std::max(total, 1L)), label_(std::move(label)), out_(out ? out : &std::cerr),
      start_(std::chrono::steady_clock::now()), last_draw_(start_),
      // On a terminal the bar redraws in place; into a log it prints a line per 10 %.
      interactive_(out_ == &std::cerr && ::isatty(STDERR_FILENO)) {}

std::string ProgressBar::format(const std::string& label, long done, long total, double elapsed_s, int width) {
  total = std::max(total, 1L);
  done = std::clamp(done, 0L, total);
  const int filled = int(std::lround(double(width) * done / total));
  std::string bar = label + " [" + std::string(filled, '#') + std::string(width - filled, '.') + "] ";
  char buf[128];
  const double rate = elapsed_s > 0 ? done / elapsed_s : 0;
  if (done > 0 && done < total && rate > 0) {
    const long eta = std::lround((total - done) / rate);
    std::snprintf(buf, sizeof buf, "%ld/%ld  %.1f/s  ETA %ld:%02ld", done, total, rate, eta / 60, eta % 60);
  } else {
    const long el = std::lround(elapsed_s);
    std::snprintf(buf, sizeof buf, "%ld/%ld  %.1f/s  %ld:%02ld", done, total, rate, el / 60, el % 60);
  }
  return bar + buf;
}

void ProgressBar::update(long done) {
  done_ = done;
  const auto now = std::chrono::steady_clock::now();
  if (!interactive_) {
    const long decile = done * 10 / total_;
    if (decile == last_decile_ || done >= total_) return;
    last_decile_ = decile;
    const double el = std::chrono::duration<double>(now - start_).count();
    *out_ << format(label_, done, total_, el) << "\n" << std::flush;
    return;
  }
  if (drawn_ && now - last_draw_ < std::chrono::milliseconds(100) && done < total_) return;
  last_draw_ = now;
  drawn_ = true;
  const double el = std::chrono::duration<double>(now - start_).count();
  *out_ << '\r' << format(label_, done, total_, el) << "   " << std::flush;
}

void ProgressBar::finish() {
  const double el = std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  *out_ << (interactive_ ? "\r" : "") << format(label_, done_, total_, el) << (interactive_ ? "   \n" : "\n") << std::flush;
}

}  // namespace palpebra::cli
