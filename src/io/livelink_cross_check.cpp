// A Live Link Face capture's eye rotations checked against its own eyeLook*
// curves (io/livelink_cross_check.hpp).
#include "palpebra/io/livelink_cross_check.hpp"

#include <cmath>
#include <cstdio>

#include "palpebra/geometry/vec.hpp"

namespace palpebra::io {

namespace {

constexpr double kDecisiveStd = 0.02;          // a curve that moves
constexpr double kDecisiveCorrelation = 0.6;   // and follows its rotation
constexpr double kFullScaleDeg = 30.0;         // eyeLook* weight 1 (livelink_csv.hpp)
constexpr double kScaleFactor = 1.5;           // "far" from 30°: under 20° or over 45°
constexpr size_t kMinFitFrames = 5;

// The eight pairs and their correlation's sign in the device convention
// (pitch + down; yaw + toward the subject's right, which is "in" for the left
// eye and "out" for the right).
constexpr struct {
  const char* rotation;
  const char* curve;
  int device_sign;
} kPairs[8] = {
    {"LeftEyePitch", "EyeLookDownLeft", +1}, {"LeftEyePitch", "EyeLookUpLeft", -1},
    {"RightEyePitch", "EyeLookDownRight", +1}, {"RightEyePitch", "EyeLookUpRight", -1},
    {"LeftEyeYaw", "EyeLookInLeft", +1},     {"LeftEyeYaw", "EyeLookOutLeft", -1},
    {"RightEyeYaw", "EyeLookInRight", -1},   {"RightEyeYaw", "EyeLookOutRight", +1},
};

std::string fmt(const char* f, double x) {
  char buf[64];
  std::snprintf(buf, sizeof buf, f, x);
  return buf;
}

const char* convention_text(bool pitch, bool flipped) {
  if (pitch) return flipped ? "pitch + up" : "pitch + down";
  return flipped ? "yaw + toward the subject's left" : "yaw + toward the subject's right";
}

// "LeftEyePitch with EyeLookDownLeft r = -0.99 (expected +)", `sign` being the expected one.
std::string describe(const LiveLinkCurveCheck& c, int sign) {
  return std::string(c.rotation) + " with " + c.curve + " r = " + fmt("%+.2f", c.correlation) + " (expected " +
         (sign > 0 ? "+" : "-") + ")";
}

std::string join(const std::vector<std::string>& parts) {
  std::string s;
  for (size_t i = 0; i < parts.size(); ++i) s += (i ? ", " : "") + parts[i];
  return s;
}

// Pearson's r, the curve's standard deviation, and the full scale fitted for
// the rotation's sign `applied` (rotation × applied > 0 is toward the curve).
void measure(const LiveLinkCapture& cap, LiveLinkCurveCheck& c) {
  const size_t ri = size_t(livelink_column_index(c.rotation)), ci = size_t(livelink_column_index(c.curve));
  const double n = double(cap.frames.size());
  double mr = 0, mc = 0;
  for (const LiveLinkFrame& f : cap.frames) mr += f.values[ri], mc += f.values[ci];
  mr /= n, mc /= n;
  double srr = 0, scc = 0, src = 0;
  for (const LiveLinkFrame& f : cap.frames) {
    const double dr = f.values[ri] - mr, dc = f.values[ci] - mc;
    srr += dr * dr, scc += dc * dc, src += dr * dc;
  }
  c.curve_std = std::sqrt(scc / n);
  if (srr > 1e-18 && scc > 1e-18) c.correlation = src / std::sqrt(srr * scc);
}

// Degrees of rotation at which the curve reaches 1: least squares of
// curve = angle / scale through the origin, over the unsaturated frames.
double fit_full_scale(const LiveLinkCapture& cap, const LiveLinkCurveCheck& c, int applied_sign) {
  const size_t ri = size_t(livelink_column_index(c.rotation)), ci = size_t(livelink_column_index(c.curve));
  double sdd = 0, sdc = 0;
  size_t used = 0;
  for (const LiveLinkFrame& f : cap.frames) {
    const double d = applied_sign * rad_to_deg(f.values[ri]), w = f.values[ci];
    if (d > 0 && w > 0.05 && w < 0.95) sdd += d * d, sdc += d * w, ++used;
  }
  if (used < kMinFitFrames || !(sdc > 0)) return std::numeric_limits<double>::quiet_NaN();
  return sdd / sdc;
}

}  // namespace

bool LiveLinkCurveCheck::decisive() const {
  return curve_std > kDecisiveStd && std::abs(correlation) > kDecisiveCorrelation;  // false for NaN
}

bool LiveLinkCurveCheck::pitch() const { return std::string_view(rotation).find("Pitch") != std::string_view::npos; }

LiveLinkCrossCheck cross_check_livelink(const LiveLinkCapture& cap, LiveLinkConvention requested) {
  LiveLinkCrossCheck out;
  for (size_t i = 0; i < 8; ++i) {
    LiveLinkCurveCheck& c = out.pairs[i];
    c.rotation = kPairs[i].rotation;
    c.curve = kPairs[i].curve;
    c.device_sign = kPairs[i].device_sign;
    if (cap.frames.empty() || cap.absent[size_t(livelink_column_index(c.rotation))] ||
        cap.absent[size_t(livelink_column_index(c.curve))])
      continue;
    measure(cap, c);
  }
  for (const bool pitch : {true, false}) {
    std::vector<const LiveLinkCurveCheck*> agree, against;  // decisive pairs, against the device convention
    for (const LiveLinkCurveCheck& c : out.pairs)
      if (c.pitch() == pitch && c.decisive()) (c.correlation * c.device_sign > 0 ? agree : against).push_back(&c);
    const char* axis = pitch ? "eye pitch" : "eye yaw";
    bool flip = requested == LiveLinkConvention::flipped;
    std::vector<std::string> listed;
    if (requested == LiveLinkConvention::automatic) {
      flip = agree.empty() && !against.empty();
      for (const LiveLinkCurveCheck* c : against) listed.push_back(describe(*c, c->device_sign));
      if (flip)
        out.warnings.push_back(std::string(axis) + " disagrees with the eyeLook* curves in Live Link Face's convention (" +
                               convention_text(pitch, false) + "): " + join(listed) + "; following the curves, read as " +
                               convention_text(pitch, true) + " (--livelink-convention device|flipped overrides)");
      else if (!against.empty())
        out.warnings.push_back(std::string(axis) + ": the eyeLook* curves disagree among themselves: " + join(listed) +
                               " in Live Link Face's convention (" + convention_text(pitch, false) + "), while " +
                               std::to_string(agree.size()) + " agree; kept that convention");
    } else {
      const auto& contradicting = flip ? agree : against;
      for (const LiveLinkCurveCheck* c : contradicting) listed.push_back(describe(*c, flip ? -c->device_sign : c->device_sign));
      if (!listed.empty())
        out.warnings.push_back(std::string(axis) + " disagrees with the eyeLook* curves under --livelink-convention " +
                               (flip ? "flipped" : "device") + " (" + convention_text(pitch, flip) + "): " +
                               join(listed) + "; kept as asked");
    }
    (pitch ? out.flip_pitch : out.flip_yaw) = flip;
  }
  // The rough scale, on the pairs that agree with the convention applied.
  std::vector<std::string> far;
  for (LiveLinkCurveCheck& c : out.pairs) {
    const int applied = (c.pitch() ? out.flip_pitch : out.flip_yaw) ? -c.device_sign : c.device_sign;
    if (!c.decisive() || !(c.correlation * applied > 0)) continue;
    c.full_scale_deg = fit_full_scale(cap, c, applied);
    if (c.full_scale_deg < kFullScaleDeg / kScaleFactor || c.full_scale_deg > kFullScaleDeg * kScaleFactor)
      far.push_back(std::string(c.curve) + " at " + fmt("%.1f", c.full_scale_deg) + "° of " + c.rotation);
  }
  if (!far.empty())
    out.warnings.push_back("eyeLook* curves reach weight 1 far from the 30° of eye rotation the import and export "
                           "assume: " + join(far) + "; kept 30° (the rotations drive the gaze)");
  return out;
}

}  // namespace palpebra::io
