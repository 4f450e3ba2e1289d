// palpebra/io/livelink_cross_check.hpp: a Live Link Face capture's eye rotations
// checked against its own eyeLook* curves.
//
// The device records both in the same frames, and their signs fix the
// rotations' convention (livelink_csv.hpp gives the evidence): in Live Link
// Face's own convention ("device") pitch + is down and yaw + turns both eyes
// toward the subject's right (-X), so over a clip
//   LeftEyePitch  correlates + with EyeLookDownLeft,  - with EyeLookUpLeft
//   RightEyePitch correlates + with EyeLookDownRight, - with EyeLookUpRight
//   LeftEyeYaw    correlates + with EyeLookInLeft,    - with EyeLookOutLeft
//   RightEyeYaw   correlates - with EyeLookInRight,   + with EyeLookOutRight
// ("in" is toward the nose; Left is the face's own left, palpebra's Side::left).
// "flipped" is the opposite of both (palpebra's own head frame: pitch + up, yaw
// + toward the subject's left), which is what palpebra wrote before issue #15.
//
// A pair is decisive when its curve's standard deviation over the clip exceeds
// 0.02 and its correlation (Pearson's r) is beyond ±0.6. `automatic` decides
// pitch and yaw each from its own decisive pairs: all of them against the
// device convention -> flipped; otherwise (none decisive, all agreeing, or the
// curves disagreeing among themselves) -> device. A decisive pair that
// contradicts the convention applied, or (under automatic) the device
// convention, gives a warning naming the columns and the correlation.
//
// The rough scale is checked too: eyeLook* weight 1 is taken to be 30° of
// rotation (livelink_csv.hpp). For each decisive pair agreeing with the applied
// convention, the rotation at which the curve reaches 1 is fitted (least
// squares through the origin over the frames where the curve is between 0.05
// and 0.95); one beyond a factor 1.5 of 30° (under 20° or over 45°) is warned
// about, and 30° is kept.
#pragma once

#include <array>
#include <limits>
#include <string>
#include <vector>

#include "palpebra/io/livelink_csv.hpp"

namespace palpebra::io {

// One rotation column against one eyeLook* curve of the same eye.
struct LiveLinkCurveCheck {
  const char* rotation = "";  // e.g. "LeftEyePitch"
  const char* curve = "";     // e.g. "EyeLookDownLeft"
  int device_sign = 1;        // the sign of their correlation in the device convention
  double curve_std = 0;       // the curve's standard deviation over the clip
  double correlation = std::numeric_limits<double>::quiet_NaN();     // NaN when either is constant
  double full_scale_deg = std::numeric_limits<double>::quiet_NaN();  // fitted; NaN when not fitted
  bool decisive() const;      // curve_std > 0.02 and |correlation| > 0.6
  bool pitch() const;         // a pitch pair (else yaw)
};

struct LiveLinkCrossCheck {
  std::array<LiveLinkCurveCheck, 8> pairs{};  // the eight pairs listed above, in that order
  bool flip_pitch = false, flip_yaw = false;  // the convention applied: true = flipped
  std::vector<std::string> warnings;          // without the file's name
};

// Checks a capture that has the four eye rotations and the eight eyeLook*
// curves, and decides the convention for `requested` (device and flipped are
// applied as asked, with warnings where decisive curves contradict them).
// Pairs whose columns the capture lacks stay at their defaults (not decisive).
LiveLinkCrossCheck cross_check_livelink(const LiveLinkCapture& capture,
                                        LiveLinkConvention requested = LiveLinkConvention::automatic);

}  // namespace palpebra::io
