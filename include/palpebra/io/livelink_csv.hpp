// palpebra/io/livelink_csv.hpp: Live Link Face CSV (Epic's iPhone capture app).
//
// Header: Timecode,BlendShapeCount,EyeBlinkLeft,...(the 52 ARKit curves)...,
// HeadYaw,HeadPitch,HeadRoll,LeftEyeYaw,LeftEyePitch,LeftEyeRoll,RightEyeYaw,
// RightEyePitch,RightEyeRoll. Timecodes are HH:MM:SS:FF[.fff] (frames FF at the
// capture's frame rate, with an optional sub-frame fraction).
//
// Conventions of the rotations: Live Link Face's own (the "device"
// convention), read and written:
//   LeftEyePitch/RightEyePitch radians, + DOWN
//   LeftEyeYaw/RightEyeYaw     radians, + turning both eyes toward the
//                              subject's RIGHT (-X): the left eye looks in,
//                              the right eye looks out
// "Left" is the face's own left (ARKit's Left, ICT's _L, palpebra's Side::left,
// +X). palpebra's head frame is the other way on both (pitch + up, yaw + toward
// the head's left), so both angles change sign at the file boundary. Evidence
// (issue #15): the rotations against the device's own curves, recorded in the
// same frames, in two real captures from two iPhones (328 and 679 frames):
//   LeftEyePitch  with EyeLookDownLeft   +1.00, +1.00
//   RightEyePitch with EyeLookDownRight  +1.00, +1.00
//   LeftEyeYaw    with EyeLookInLeft     +0.98, +0.99
//   RightEyeYaw   with EyeLookInRight    -0.97, -0.99
//   LeftEyeYaw    with RightEyeYaw       +0.98, +0.99
//   LeftEyePitch  with EyeBlinkLeft      +0.84, +0.73  (the blink dip, below)
// Until issue #15 palpebra read and wrote pitch + up and yaw + toward the
// subject's left: captures played back upside down and mirrored.
//
// ARKit's eyeLook* curves: for each eye, in palpebra's angles, eyeLookUp =
// clamp(pitch / 30°), eyeLookDown = clamp(-pitch / 30°), and eyeLookIn /
// eyeLookOut split the yaw at 30° full scale, "in" being toward the nose (-X
// for the left eye, +X for the right) (eye_look_weights). The export writes
// them from the gaze, so its curves agree in sign with its rotations.
//
// Import (import_livelink_gaze):
//  - with the four eye rotations (not all zero), the gaze comes from them; when
//    the eight eyeLook* curves are there too, the rotations are cross-checked
//    against them (livelink_cross_check.hpp) and LiveLinkImportOptions::
//    convention (automatic by default: follow the curves where decisive, else
//    the device convention) decides how they are read, with warnings;
//  - without the rotation columns, or with rotations all zero, the gaze is
//    rebuilt from the eyeLook* curves by the inverse of eye_look_weights (30°
//    full scale);
//  - the blink dip: ARKit reports the eyes turning down while the lids close.
//    By default the gaze is held through each blink span (EyeBlink > 0.5
//    widened by 30 ms each side; blink_gaze_hold.hpp), so the lids do not close
//    twice; BlinkDip::keep keeps the tracked dip (exact round trips).
// A file needs EyeBlinkLeft, EyeBlinkRight, and the four eye rotations or the
// eight eyeLook* curves (or both). Columns are found by name, so files with
// extra or reordered columns read correctly.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "palpebra/error.hpp"
#include "palpebra/io/gaze_csv.hpp"

namespace palpebra::io {

// The 52 ARKit blendshape names in Live Link Face's order, then the 9 rotations.
extern const std::array<const char*, 61> kLiveLinkColumns;

struct LiveLinkFrame {
  std::string timecode;                 // as in the file, HH:MM:SS:FF[.fff]
  double t_s = 0;                       // seconds since the first frame
  std::array<float, 61> values{};       // kLiveLinkColumns order
};

struct LiveLinkCapture {
  double fps = 60;
  std::vector<LiveLinkFrame> frames;
  std::array<bool, 61> absent{};  // kLiveLinkColumns the file lacks (their values read 0)
};

// The kLiveLinkColumns index of a column name, or -1.
int livelink_column_index(std::string_view name);

// How a capture's eye rotations turn (see above and livelink_cross_check.hpp).
enum class LiveLinkConvention {
  device,     // Live Link Face's: pitch + down, yaw + toward the subject's right
  flipped,    // both the other way: pitch + up, yaw + toward the subject's left
  automatic,  // follow the eyeLook* curves where they are decisive, else device
};
// What ARKit's blink dip becomes on import.
enum class BlinkDip {
  hold,  // the gaze is held through each blink span (blink_gaze_hold.hpp)
  keep,  // the tracked gaze is kept as it is
};

struct LiveLinkImportOptions {
  LiveLinkConvention convention = LiveLinkConvention::automatic;
  BlinkDip blink_dip = BlinkDip::hold;
};

struct LiveLinkGaze {
  GazeRecording recording;            // the eyes, with blinks from EyeBlink*
  bool from_curves = false;           // no usable rotations: rebuilt from the eyeLook* curves
  bool pitch_flipped = false, yaw_flipped = false;  // rotations read opposite to the device convention
  size_t held_blinks = 0;             // blink spans the gaze was held through, both eyes counted
  std::vector<std::string> warnings;  // the cross-check's, without the file's name
};

// Reads a capture. `fps` is the timecode's frame rate (Live Link Face records at
// 60 by default); it converts the FF field to seconds.
Result<LiveLinkCapture> read_livelink_csv(const std::filesystem::path& path, double fps = 60,
                                          const CsvLimits& limits = {});
Result<LiveLinkCapture> parse_livelink_csv(const std::string& name, std::string text, double fps = 60,
                                           const CsvLimits& limits = {});

// The eyes of a capture (above), with what the import decided and its warnings.
LiveLinkGaze import_livelink_gaze(const LiveLinkCapture& capture, const LiveLinkImportOptions& options = {});
// Just the recording of import_livelink_gaze.
GazeRecording gaze_from_livelink(const LiveLinkCapture& capture, const LiveLinkImportOptions& options = {});

// ARKit eyeLook{Down,In,Out,Up} weights of one eye for its angles, in that order.
std::array<float, 4> eye_look_weights(Side side, const EyeAngles& angles);

// Writes a gaze recording (eye curves, eye rotations, blinks) as Live Link Face
// CSV, atomically, in the device convention (pitch + down, yaw + toward the
// subject's right), its eyeLook* curves from eye_look_weights. Times (relative to the first sample) become timecodes
// HH:MM:SS:FF.fff on a whole-number frame base `fps` (60, what Live Link Face
// and read_livelink_csv assume by default), FF.fff being the frame and its
// thousandths: any clip's times, 24, 29.97 or 30 fps alike, read back within
// 1/(2000·fps) s. A non-integer base is an error (FF counts whole frames).
// Zeros are written as "0", never "-0".
Result<void> write_livelink_csv(const std::filesystem::path& path, const GazeRecording& recording, double fps = 60);

}  // namespace palpebra::io
