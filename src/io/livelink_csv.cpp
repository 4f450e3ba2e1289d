// Live Link Face CSV reading and writing.
#include "palpebra/io/livelink_csv.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <limits>
#include <sstream>

#include "csv_table.hpp"
#include "palpebra/geometry/vec.hpp"
#include "palpebra/io/atomic_file.hpp"
#include "palpebra/io/blink_gaze_hold.hpp"
#include "palpebra/io/livelink_cross_check.hpp"

namespace palpebra::io {

const std::array<const char*, 61> kLiveLinkColumns = {
    "EyeBlinkLeft", "EyeLookDownLeft", "EyeLookInLeft", "EyeLookOutLeft", "EyeLookUpLeft", "EyeSquintLeft",
    "EyeWideLeft", "EyeBlinkRight", "EyeLookDownRight", "EyeLookInRight", "EyeLookOutRight", "EyeLookUpRight",
    "EyeSquintRight", "EyeWideRight", "JawForward", "JawRight", "JawLeft", "JawOpen", "MouthClose", "MouthFunnel",
    "MouthPucker", "MouthRight", "MouthLeft", "MouthSmileLeft", "MouthSmileRight", "MouthFrownLeft",
    "MouthFrownRight", "MouthDimpleLeft", "MouthDimpleRight", "MouthStretchLeft", "MouthStretchRight",
    "MouthRollLower", "MouthRollUpper", "MouthShrugLower", "MouthShrugUpper", "MouthPressLeft", "MouthPressRight",
    "MouthLowerDownLeft", "MouthLowerDownRight", "MouthUpperUpLeft", "MouthUpperUpRight", "BrowDownLeft",
    "BrowDownRight", "BrowInnerUp", "BrowOuterUpLeft", "BrowOuterUpRight", "CheekPuff", "CheekSquintLeft",
    "CheekSquintRight", "NoseSneerLeft", "NoseSneerRight", "TongueOut", "HeadYaw", "HeadPitch", "HeadRoll",
    "LeftEyeYaw", "LeftEyePitch", "LeftEyeRoll", "RightEyeYaw", "RightEyePitch", "RightEyeRoll"};

int livelink_column_index(std::string_view name) {
  for (size_t i = 0; i < kLiveLinkColumns.size(); ++i)
    if (std::string_view(kLiveLinkColumns[i]) == name) return int(i);
  return -1;
}

namespace {

constexpr double kLookFullScaleDeg = 30.0;  // eyeLook* weight 1 at 30° (documented in the header)

int column_index(std::string_view name) { return livelink_column_index(name); }

constexpr const char* kRotations[] = {"LeftEyeYaw", "LeftEyePitch", "RightEyeYaw", "RightEyePitch"};
constexpr const char* kCurves[] = {"EyeLookDownLeft",  "EyeLookInLeft",  "EyeLookOutLeft",  "EyeLookUpLeft",
                                   "EyeLookDownRight", "EyeLookInRight", "EyeLookOutRight", "EyeLookUpRight"};

bool has_all(const LiveLinkCapture& cap, const auto& names) {
  for (const char* n : names)
    if (cap.absent[size_t(column_index(n))]) return false;
  return true;
}
bool has_rotations(const LiveLinkCapture& cap) { return has_all(cap, kRotations); }
bool has_curves(const LiveLinkCapture& cap) { return has_all(cap, kCurves); }

// The first of `names` the capture lacks.
const char* first_absent(const LiveLinkCapture& cap, const auto& names) {
  for (const char* n : names)
    if (cap.absent[size_t(column_index(n))]) return n;
  return nullptr;
}

// HH:MM:SS:FF[.fff] -> seconds at fps.
Result<double> parse_timecode(std::string_view tc, double fps, const std::string& where) {
  double parts[4];
  size_t start = 0;
  for (int i = 0; i < 4; ++i) {
    size_t colon = tc.find(':', start);
    if ((i < 3) != (colon != std::string_view::npos))
      return Error{where + "timecode '" + std::string(tc) + "': expected HH:MM:SS:FF[.fff]"};
    std::string_view p = tc.substr(start, colon == std::string_view::npos ? std::string_view::npos : colon - start);
    auto [ptr, ec] = std::from_chars(p.data(), p.data() + p.size(), parts[i]);
    if (p.empty() || ec != std::errc() || ptr != p.data() + p.size() || !(parts[i] >= 0) ||
        (i < 3 && parts[i] != std::floor(parts[i])))
      return Error{where + "timecode '" + std::string(tc) + "': field " + std::to_string(i + 1) +
                   " is not a non-negative number (expected HH:MM:SS:FF[.fff])"};
    start = colon + 1;
  }
  if (parts[0] > 1e6)
    return Error{where + "timecode '" + std::string(tc) + "': " + std::to_string(parts[0]) +
                 " hours, expected a capture of at most 10^6 hours"};
  if (parts[1] >= 60 || parts[2] >= 60 || parts[3] >= fps + 1)
    return Error{where + "timecode '" + std::string(tc) + "': minutes/seconds must be < 60 and frames < fps"};
  return parts[0] * 3600 + parts[1] * 60 + parts[2] + parts[3] / fps;
}

// Seconds -> HH:MM:SS:FF.fff on an integer frame base: the time is rounded to
// a thousandth of a frame first, so the sub-frame field never rounds up to
// 1000 (a thousandth of a frame at 60 fps is 1/60000 s: round trips within
// 8.4e-6 s).
std::string make_timecode(double t_s, long long fps) {
  const long long milli_frames = std::max(0LL, std::llround(t_s * double(fps) * 1000.0));
  const long long whole = milli_frames / 1000, sub = milli_frames % 1000;
  const long long ff = whole % fps, secs = whole / fps;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%02lld:%02lld:%02lld:%02lld.%03lld", secs / 3600, (secs / 60) % 60, secs % 60, ff,
                sub);
  return buf;
}

Result<LiveLinkCapture> from_table(const csv::Table& t, double fps) {
  if (!(fps > 0 && std::isfinite(fps))) return Error{t.name + ": the frame rate must be a positive number"};
  const std::string head = t.name + ":" + std::to_string(t.header_line) + ": header: ";
  if (t.header.empty() || t.header[0] != "Timecode")
    return Error{head + "expected a Live Link Face header starting with 'Timecode,BlendShapeCount,EyeBlinkLeft'"};
  std::vector<int> map(t.header.size(), -1);  // file column -> kLiveLinkColumns index
  for (size_t c = 2; c < t.header.size(); ++c) map[c] = column_index(t.header[c]);
  LiveLinkCapture cap;
  cap.fps = fps;
  cap.absent.fill(true);
  for (int m : map)
    if (m >= 0) cap.absent[size_t(m)] = false;
  constexpr const char* kBlinks[] = {"EyeBlinkLeft", "EyeBlinkRight"};
  if (const char* m = first_absent(cap, kBlinks)) return Error{head + "missing column '" + m + "'"};
  if (!has_rotations(cap) && !has_curves(cap))
    return Error{head + "missing column '" + first_absent(cap, kRotations) + "' and '" + first_absent(cap, kCurves) +
                 "': expected the four eye rotations (LeftEyeYaw, LeftEyePitch, RightEyeYaw, RightEyePitch) or the "
                 "eight eyeLook* curves (EyeLook{Down,In,Out,Up}{Left,Right})"};
  if (t.rows.empty()) return Error{t.name + ": no frames after the header"};
  double t0 = 0;
  for (const csv::Row& r : t.rows) {
    const std::string at = t.name + ":" + std::to_string(r.line) + ": ";
    if (r.cells.size() != t.header.size())
      return Error{at + "expected " + std::to_string(t.header.size()) + " columns as in the header, got " +
                   std::to_string(r.cells.size())};
    LiveLinkFrame f;
    f.timecode = std::string(r.cells[0]);
    Result<double> ts = parse_timecode(r.cells[0], fps, csv::where(t, r, 0));
    if (!ts) return ts.error();
    if (cap.frames.empty()) t0 = *ts;
    f.t_s = *ts - t0;
    if (!cap.frames.empty() && !(f.t_s > cap.frames.back().t_s))
      return Error{csv::where(t, r, 0) + "timecode goes backwards or repeats: expected increasing timecodes"};
    for (size_t c = 1; c < t.header.size(); ++c) {
      Result<double> v = csv::number(t, r, c);
      if (!v) return v.error();
      if (map[c] < 0) continue;
      const std::string_view name = kLiveLinkColumns[size_t(map[c])];
      const bool eye_rotation = name.find("EyeYaw") != std::string_view::npos ||
                                name.find("EyePitch") != std::string_view::npos ||
                                name.find("EyeRoll") != std::string_view::npos;
      if (eye_rotation && !(std::abs(*v) <= kPi / 2))
        return Error{csv::where(t, r, c) + std::to_string(*v) + " rad: expected an eye rotation within ±pi/2 (±90°)"};
      if ((name.rfind("EyeLook", 0) == 0 || name.rfind("EyeBlink", 0) == 0) && !(*v >= -1e-3 && *v <= 1.001))
        return Error{csv::where(t, r, c) + std::to_string(*v) + ": expected a blendshape weight in [0, 1]"};
      if (!(std::abs(*v) <= std::numeric_limits<float>::max()))
        return Error{csv::where(t, r, c) + std::to_string(*v) + ": expected a number within float range"};
      f.values[size_t(map[c])] = float(*v);
    }
    cap.frames.push_back(std::move(f));
  }
  return cap;
}

float clamp01(double x) { return float(std::clamp(x, 0.0, 1.0)); }

}  // namespace

Result<LiveLinkCapture> parse_livelink_csv(const std::string& name, std::string text, double fps, const CsvLimits& limits) {
  Result<csv::Table> t = csv::parse(name, std::move(text), limits.max_rows, limits.max_bytes);
  if (!t) return t.error();
  return from_table(*t, fps);
}

Result<LiveLinkCapture> read_livelink_csv(const std::filesystem::path& path, double fps, const CsvLimits& limits) {
  Result<csv::Table> t = csv::read(path.string(), limits.max_rows, limits.max_bytes);
  if (!t) return t.error();
  return from_table(*t, fps);
}

std::array<float, 4> eye_look_weights(Side side, const EyeAngles& a) {
  // "In" is toward the nose: -X for the left eye, +X for the right eye.
  const double toward_nose = side == Side::left ? -a.yaw_deg : a.yaw_deg;
  return {clamp01(-a.pitch_deg / kLookFullScaleDeg), clamp01(toward_nose / kLookFullScaleDeg),
          clamp01(-toward_nose / kLookFullScaleDeg), clamp01(a.pitch_deg / kLookFullScaleDeg)};
}

LiveLinkGaze import_livelink_gaze(const LiveLinkCapture& cap, const LiveLinkImportOptions& options) {
  const int yaw_l = column_index("LeftEyeYaw"), pitch_l = column_index("LeftEyePitch");
  const int yaw_r = column_index("RightEyeYaw"), pitch_r = column_index("RightEyePitch");
  const int blink_l = column_index("EyeBlinkLeft"), blink_r = column_index("EyeBlinkRight");
  LiveLinkGaze out;
  bool rotations = false;
  if (has_rotations(cap))
    for (const LiveLinkFrame& f : cap.frames)
      for (int c : {yaw_l, pitch_l, yaw_r, pitch_r}) rotations |= f.values[size_t(c)] != 0;
  out.from_curves = !rotations;
  // Device -> palpebra: pitch + down becomes + up, yaw + toward the subject's
  // right becomes + toward the left; a flipped axis is palpebra's already.
  double pitch_sign = -1, yaw_sign = -1;
  if (rotations) {
    if (has_curves(cap)) {
      LiveLinkCrossCheck check = cross_check_livelink(cap, options.convention);
      out.pitch_flipped = check.flip_pitch;
      out.yaw_flipped = check.flip_yaw;
      out.warnings = std::move(check.warnings);
    } else {
      out.pitch_flipped = out.yaw_flipped = options.convention == LiveLinkConvention::flipped;
    }
    if (out.pitch_flipped) pitch_sign = 1;
    if (out.yaw_flipped) yaw_sign = 1;
  }
  GazeRecording& rec = out.recording;
  rec.has_blink = true;
  for (const LiveLinkFrame& f : cap.frames) {
    GazeSample s;
    s.t_s = f.t_s;
    if (rotations) {
      s.gaze.eye[0] = {yaw_sign * rad_to_deg(f.values[size_t(yaw_l)]), pitch_sign * rad_to_deg(f.values[size_t(pitch_l)])};
      s.gaze.eye[1] = {yaw_sign * rad_to_deg(f.values[size_t(yaw_r)]), pitch_sign * rad_to_deg(f.values[size_t(pitch_r)])};
    } else {
      // Inverse of eye_look_weights (30° full scale).
      for (int e = 0; e < 2; ++e) {
        const std::string suffix = e == 0 ? "Left" : "Right";
        auto w = [&](const char* base) { return double(f.values[size_t(column_index(base + suffix))]); };
        const double toward_nose = (w("EyeLookIn") - w("EyeLookOut")) * kLookFullScaleDeg;
        s.gaze.eye[e].yaw_deg = e == 0 ? -toward_nose : toward_nose;
        s.gaze.eye[e].pitch_deg = (w("EyeLookUp") - w("EyeLookDown")) * kLookFullScaleDeg;
      }
    }
    s.blink = {std::clamp<double>(f.values[size_t(blink_l)], 0, 1), std::clamp<double>(f.values[size_t(blink_r)], 0, 1)};
    rec.samples.push_back(s);
  }
  if (options.blink_dip == BlinkDip::hold) out.held_blinks = hold_gaze_through_blinks(rec);
  return out;
}

GazeRecording gaze_from_livelink(const LiveLinkCapture& cap, const LiveLinkImportOptions& options) {
  return import_livelink_gaze(cap, options).recording;
}

Result<void> write_livelink_csv(const std::filesystem::path& path, const GazeRecording& rec, double fps) {
  if (!(fps >= 1 && fps <= 1000 && fps == std::floor(fps)))
    return Error{path.string() + ": timecode frame rate " + std::to_string(fps) +
                 ": expected a whole number of frames per second in [1, 1000] (the FF field counts whole frames)"};
  const long long base = static_cast<long long>(fps);
  return write_file_atomically(path, [&](std::ostream& out) -> Result<void> {
    out << "Timecode,BlendShapeCount";
    for (const char* c : kLiveLinkColumns) out << ',' << c;
    out << '\n';
    const double t0 = rec.samples.empty() ? 0 : rec.samples.front().t_s;
    char buf[32];
    for (const GazeSample& s : rec.samples) {
      std::array<float, 61> v{};
      for (int e = 0; e < 2; ++e) {
        const Side side = e == 0 ? Side::left : Side::right;
        const auto look = eye_look_weights(side, s.gaze.eye[e]);
        const int base = e == 0 ? 0 : 7;  // EyeBlink, LookDown, LookIn, LookOut, LookUp
        v[size_t(base)] = float(s.blink[e]);
        for (int k = 0; k < 4; ++k) v[size_t(base + 1 + k)] = look[size_t(k)];
      }
      // The device convention: pitch + down, yaw + toward the subject's right,
      // both opposite to palpebra's head frame (livelink_csv.hpp).
      v[size_t(column_index("LeftEyeYaw"))] = float(-deg_to_rad(s.gaze.eye[0].yaw_deg));
      v[size_t(column_index("LeftEyePitch"))] = float(-deg_to_rad(s.gaze.eye[0].pitch_deg));
      v[size_t(column_index("RightEyeYaw"))] = float(-deg_to_rad(s.gaze.eye[1].yaw_deg));
      v[size_t(column_index("RightEyePitch"))] = float(-deg_to_rad(s.gaze.eye[1].pitch_deg));
      out << make_timecode(s.t_s - t0, base) << ",61";
      for (float x : v) {
        std::snprintf(buf, sizeof buf, "%.9g", x == 0 ? 0.0 : double(x));  // no "-0"
        out << ',' << buf;
      }
      out << '\n';
    }
    return {};
  });
}

}  // namespace palpebra::io
