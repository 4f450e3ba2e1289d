// Live Link Face rotation conventions (issue #15): a capture following the
// device's own convention (pitch + down, yaw + toward the subject's right)
// imports with the eyes the right way; its rotations are cross-checked against
// its eyeLook* curves, a flipped copy is caught and read correctly; a file
// without rotation columns takes its gaze from the curves; the export writes
// the device convention.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

#include "palpebra/geometry/vec.hpp"
#include "palpebra/io/livelink_cross_check.hpp"
#include "palpebra/io/livelink_csv.hpp"

using namespace palpebra;
using namespace palpebra::io;
namespace fs = std::filesystem;

namespace {
// Written by tests/data/livelink/make_device_capture.py from the table
// of correlations on real iPhone captures, not by our exporter.
const std::string kDeviceCapture = std::string(PALPEBRA_TEST_DATA_DIR) + "/livelink/device_convention.csv";

size_t col(const char* name) { return size_t(livelink_column_index(name)); }

LiveLinkCapture device_capture() {
  auto cap = read_livelink_csv(kDeviceCapture);
  EXPECT_TRUE(cap.ok()) << cap.error().message;
  return cap.ok() ? *cap : LiveLinkCapture{};
}

// The same capture with its four eye rotations negated: the convention
// palpebra wrote before issue #15.
LiveLinkCapture flipped(LiveLinkCapture cap) {
  for (LiveLinkFrame& f : cap.frames)
    for (const char* c : {"LeftEyeYaw", "LeftEyePitch", "RightEyeYaw", "RightEyePitch"}) f.values[col(c)] *= -1;
  return cap;
}

bool mentions(const std::vector<std::string>& warnings, const std::string& text) {
  for (const std::string& w : warnings)
    if (w.find(text) != std::string::npos) return true;
  return false;
}

std::string all(const std::vector<std::string>& warnings) {
  std::string s;
  for (const std::string& w : warnings) s += w + "\n";
  return s;
}

// A 2 s capture at 60 fps, both eyes looking down and up (pitch_down_deg(t)),
// with curves at `full_scale_deg` following the device convention.
LiveLinkCapture synthetic(double full_scale_deg, bool pitch_curves_against_device = false) {
  LiveLinkCapture cap;
  for (int i = 0; i < 120; ++i) {
    LiveLinkFrame f;
    f.t_s = i / 60.0;
    const double down = 20 * std::sin(i * 0.08), right = 15 * std::cos(i * 0.05);
    for (const char* side : {"Left", "Right"}) {
      const bool left = std::string(side) == "Left";
      const double toward_nose = left ? right : -right;
      auto w = [&](double a) { return float(std::clamp(a / full_scale_deg, 0.0, 1.0)); };
      const double pitch_curve = pitch_curves_against_device && left ? -down : down;
      f.values[col((std::string("EyeLookDown") + side).c_str())] = w(pitch_curve);
      f.values[col((std::string("EyeLookUp") + side).c_str())] = w(-pitch_curve);
      f.values[col((std::string("EyeLookIn") + side).c_str())] = w(toward_nose);
      f.values[col((std::string("EyeLookOut") + side).c_str())] = w(-toward_nose);
      f.values[col((std::string(side) + "EyePitch").c_str())] = float(deg_to_rad(down));
      f.values[col((std::string(side) + "EyeYaw").c_str())] = float(deg_to_rad(right));
    }
    cap.frames.push_back(f);
  }
  return cap;
}
}  // namespace

// The fixture reproduces the table: in the device convention each
// rotation correlates with its own eyeLook* curves with the expected sign
// (LeftEyePitch + with EyeLookDownLeft, LeftEyeYaw + with EyeLookInLeft,
// RightEyeYaw - with EyeLookInRight, ...), every pair decisive, and the import
// reads it with no warning and no flip.
TEST(LiveLinkConvention, DeviceConventionFixtureAgreesWithItsCurves) {
  const LiveLinkCapture cap = device_capture();
  ASSERT_EQ(cap.frames.size(), 150u);
  const LiveLinkCrossCheck check = cross_check_livelink(cap);
  for (const LiveLinkCurveCheck& c : check.pairs) {
    EXPECT_TRUE(c.decisive()) << c.rotation << " / " << c.curve << " r " << c.correlation << " std " << c.curve_std;
    EXPECT_GT(c.correlation * c.device_sign, 0.8) << c.rotation << " / " << c.curve;
    EXPECT_NEAR(c.full_scale_deg, 30, 3) << c.curve;  // the fixture's curves are at 30° full scale
  }
  EXPECT_FALSE(check.flip_pitch);
  EXPECT_FALSE(check.flip_yaw);
  EXPECT_TRUE(check.warnings.empty()) << all(check.warnings);
}

// Anatomy of the import: where the device's curves say the left eye looks down
// (EyeLookDownLeft > 0.3), palpebra's pitch (+ up) is below -5°; where they say
// it looks in (toward the nose, -X for the left eye), palpebra's yaw (+ toward
// +X) is below -5°, and the right eye looking in has yaw above +5°. Angles are
// the device's radians negated, exactly.
TEST(LiveLinkConvention, DeviceCaptureImportsWithTheEyesTheRightWay) {
  const LiveLinkCapture cap = device_capture();
  const LiveLinkGaze g = import_livelink_gaze(cap, {LiveLinkConvention::automatic, BlinkDip::keep});
  EXPECT_FALSE(g.from_curves);
  EXPECT_FALSE(g.pitch_flipped || g.yaw_flipped);
  ASSERT_EQ(g.recording.samples.size(), cap.frames.size());
  size_t down = 0, in_l = 0, in_r = 0;
  for (size_t i = 0; i < cap.frames.size(); ++i) {
    const auto& v = cap.frames[i].values;
    const Gaze& gz = g.recording.samples[i].gaze;
    if (v[col("EyeLookDownLeft")] > 0.3) {
      EXPECT_LT(gz[Side::left].pitch_deg, -5) << i;
      ++down;
    }
    if (v[col("EyeLookInLeft")] > 0.3) {
      EXPECT_LT(gz[Side::left].yaw_deg, -5) << i;
      ++in_l;
    }
    if (v[col("EyeLookInRight")] > 0.3) {
      EXPECT_GT(gz[Side::right].yaw_deg, 5) << i;
      ++in_r;
    }
    EXPECT_DOUBLE_EQ(gz[Side::left].pitch_deg, -rad_to_deg(v[col("LeftEyePitch")]));
    EXPECT_DOUBLE_EQ(gz[Side::right].yaw_deg, -rad_to_deg(v[col("RightEyeYaw")]));
  }
  EXPECT_GT(down, 20u);
  EXPECT_GT(in_l, 20u);
  EXPECT_GT(in_r, 20u);
}

// The cross-check on a flipped copy of the device capture: auto sees every
// decisive pair against the device convention, warns naming the columns and
// the correlation, flips both axes, and imports the same gaze as the original.
TEST(LiveLinkConvention, FlippedCopyIsCaughtAndAutoReadsItCorrectly) {
  const LiveLinkCapture cap = device_capture(), bad = flipped(cap);
  const LiveLinkImportOptions keep{LiveLinkConvention::automatic, BlinkDip::keep};
  const LiveLinkGaze good = import_livelink_gaze(cap, keep), back = import_livelink_gaze(bad, keep);
  EXPECT_TRUE(back.pitch_flipped);
  EXPECT_TRUE(back.yaw_flipped);
  ASSERT_EQ(back.warnings.size(), 2u) << all(back.warnings);
  EXPECT_TRUE(mentions(back.warnings, "eye pitch disagrees with the eyeLook* curves in Live Link Face's convention"));
  EXPECT_TRUE(mentions(back.warnings, "LeftEyePitch with EyeLookDownLeft r = -0.9")) << all(back.warnings);
  EXPECT_TRUE(mentions(back.warnings, "RightEyeYaw with EyeLookInRight r = +0.9")) << all(back.warnings);
  for (size_t i = 0; i < cap.frames.size(); ++i)
    for (int e = 0; e < 2; ++e) {
      EXPECT_DOUBLE_EQ(back.recording.samples[i].gaze.eye[size_t(e)].yaw_deg, good.recording.samples[i].gaze.eye[size_t(e)].yaw_deg);
      EXPECT_DOUBLE_EQ(back.recording.samples[i].gaze.eye[size_t(e)].pitch_deg,
                       good.recording.samples[i].gaze.eye[size_t(e)].pitch_deg);
    }
}

// --livelink-convention overrides: `device` on the flipped copy keeps the
// device reading (the eyes inverted) and warns; `flipped` reads it correctly
// without a warning, and on the true device capture warns.
TEST(LiveLinkConvention, ExplicitConventionIsAppliedAndWarnedAgainstTheCurves) {
  const LiveLinkCapture cap = device_capture(), bad = flipped(cap);
  const LiveLinkGaze dev = import_livelink_gaze(bad, {LiveLinkConvention::device, BlinkDip::keep});
  EXPECT_FALSE(dev.pitch_flipped || dev.yaw_flipped);
  EXPECT_TRUE(mentions(dev.warnings, "under --livelink-convention device (pitch + down)")) << all(dev.warnings);
  EXPECT_TRUE(mentions(dev.warnings, "kept as asked"));
  EXPECT_DOUBLE_EQ(dev.recording.samples[10].gaze[Side::left].pitch_deg, rad_to_deg(cap.frames[10].values[col("LeftEyePitch")]));
  const LiveLinkGaze flip = import_livelink_gaze(bad, {LiveLinkConvention::flipped, BlinkDip::keep});
  EXPECT_TRUE(flip.pitch_flipped && flip.yaw_flipped);
  EXPECT_TRUE(flip.warnings.empty()) << all(flip.warnings);
  EXPECT_DOUBLE_EQ(flip.recording.samples[10].gaze[Side::left].pitch_deg, -rad_to_deg(cap.frames[10].values[col("LeftEyePitch")]));
  const LiveLinkGaze wrong = import_livelink_gaze(cap, {LiveLinkConvention::flipped, BlinkDip::keep});
  EXPECT_TRUE(mentions(wrong.warnings, "eye yaw disagrees with the eyeLook* curves under --livelink-convention flipped"))
      << all(wrong.warnings);
}

// Decisive means a curve that moves (std > 0.02) and follows its rotation
// (|r| > 0.6): with the curves flat (all 0) nothing is decisive, auto keeps
// the device convention and says nothing.
TEST(LiveLinkConvention, FlatCurvesAreNotDecisive) {
  LiveLinkCapture cap = flipped(device_capture());
  for (LiveLinkFrame& f : cap.frames)
    for (const char* c : {"EyeLookDownLeft", "EyeLookInLeft", "EyeLookOutLeft", "EyeLookUpLeft", "EyeLookDownRight",
                          "EyeLookInRight", "EyeLookOutRight", "EyeLookUpRight"})
      f.values[col(c)] = 0.01f;
  const LiveLinkCrossCheck check = cross_check_livelink(cap);
  for (const LiveLinkCurveCheck& c : check.pairs) EXPECT_FALSE(c.decisive()) << c.curve;
  EXPECT_FALSE(check.flip_pitch || check.flip_yaw);
  EXPECT_TRUE(check.warnings.empty()) << all(check.warnings);
}

// When the decisive curves disagree among themselves (the left eye's pitch
// curves against the device convention, the right eye's with it), auto keeps
// the device convention and warns naming the contradicting columns.
TEST(LiveLinkConvention, CurvesDisagreeingAmongThemselvesKeepTheDeviceConvention) {
  const LiveLinkCrossCheck check = cross_check_livelink(synthetic(30, true));
  EXPECT_FALSE(check.flip_pitch);
  EXPECT_FALSE(check.flip_yaw);
  ASSERT_EQ(check.warnings.size(), 1u) << all(check.warnings);
  EXPECT_NE(check.warnings[0].find("eye pitch: the eyeLook* curves disagree among themselves: LeftEyePitch with "
                                   "EyeLookDownLeft r = -"),
            std::string::npos)
      << check.warnings[0];
  EXPECT_NE(check.warnings[0].find("while 2 agree; kept that convention"), std::string::npos) << check.warnings[0];
}

// The rough scale: curves reaching 1 at 15° of rotation (half the assumed 30°)
// are warned about, naming the curve and the fitted full scale; the sign is
// right, so there is no flip and the gaze still comes from the rotations.
TEST(LiveLinkConvention, CurvesAtAnotherFullScaleAreWarnedAboutAndThirtyDegreesKept) {
  const LiveLinkCapture cap = synthetic(15);
  const LiveLinkGaze g = import_livelink_gaze(cap, {LiveLinkConvention::automatic, BlinkDip::keep});
  EXPECT_FALSE(g.pitch_flipped || g.yaw_flipped);
  ASSERT_EQ(g.warnings.size(), 1u) << all(g.warnings);
  EXPECT_NE(g.warnings[0].find("EyeLookDownLeft at 15.0° of LeftEyePitch"), std::string::npos) << g.warnings[0];
  EXPECT_NE(g.warnings[0].find("kept 30°"), std::string::npos);
  EXPECT_DOUBLE_EQ(g.recording.samples[30].gaze[Side::left].pitch_deg, -rad_to_deg(cap.frames[30].values[col("LeftEyePitch")]));
  // At 30° full scale the same capture is quiet.
  EXPECT_TRUE(import_livelink_gaze(synthetic(30)).warnings.empty());
}

// A file without the four eye-rotation columns loads (it used to be refused
// with "missing column"), and its gaze comes from the eyeLook* curves at 30°
// full scale: the device capture with its rotation columns removed gives the
// same gaze as its rotations within the curves' ±0.01 jitter (0.3°, plus the
// float rounding of 6-decimal weights).
TEST(LiveLinkConvention, FileWithoutRotationColumnsTakesItsGazeFromTheCurves) {
  std::ifstream in(kDeviceCapture);
  std::stringstream text;
  for (std::string line; std::getline(in, line);) {
    std::stringstream cells(line);
    std::string out, cell;
    for (int c = 0; std::getline(cells, cell, ','); ++c)
      if (c < 2 + 55 || c >= 2 + 61) out += (out.empty() ? "" : ",") + cell;  // drops LeftEyeYaw..RightEyeRoll
    text << out << "\n";
  }
  auto cap = parse_livelink_csv("no_rotations.csv", text.str());
  ASSERT_TRUE(cap.ok()) << cap.error().message;
  EXPECT_TRUE(cap->absent[col("LeftEyeYaw")]);
  EXPECT_FALSE(cap->absent[col("HeadYaw")]);
  const LiveLinkGaze g = import_livelink_gaze(*cap, {LiveLinkConvention::automatic, BlinkDip::keep});
  EXPECT_TRUE(g.from_curves);
  const LiveLinkCapture full = device_capture();
  const GazeRecording truth = gaze_from_livelink(full, {LiveLinkConvention::device, BlinkDip::keep});
  ASSERT_EQ(g.recording.samples.size(), truth.samples.size());
  for (size_t i = 0; i < truth.samples.size(); ++i)
    for (int e = 0; e < 2; ++e) {
      EXPECT_NEAR(g.recording.samples[i].gaze.eye[size_t(e)].yaw_deg, truth.samples[i].gaze.eye[size_t(e)].yaw_deg, 0.61) << i;
      EXPECT_NEAR(g.recording.samples[i].gaze.eye[size_t(e)].pitch_deg, truth.samples[i].gaze.eye[size_t(e)].pitch_deg, 0.61) << i;
    }
}

// A file with neither the rotations nor the curves is refused, naming both
// missing columns and what was expected.
TEST(LiveLinkConvention, FileWithNeitherRotationsNorCurvesNamesWhatIsMissing) {
  auto r = parse_livelink_csv("c.csv", "Timecode,BlendShapeCount,EyeBlinkLeft,EyeBlinkRight,LeftEyeYaw\n00:00:00:01,61,0,0,0\n");
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("c.csv:1: header: missing column 'LeftEyePitch' and 'EyeLookDownLeft': expected the "
                                   "four eye rotations"),
            std::string::npos)
      << r.error().message;
}

// The export writes the device convention: a gaze 10° up and 12° toward the
// head's left (+X) is LeftEyePitch = -10° and LeftEyeYaw = -12° in radians,
// with EyeLookUpLeft = 1/3 and EyeLookOutLeft = 0.4 (the left eye turning away
// from the nose); over a moving clip every eyeLook* curve agrees in sign with
// its rotation as the device's do (the same cross-check, decisive, no
// warning), and reading back with BlinkDip::keep gives the gaze within 1e-5
// rad. (The file is our own exporter's output: it checks the export against
// the device's convention as the cross-check encodes it.)
TEST(LiveLinkConvention, ExportWritesTheDeviceConventionAndRoundTrips) {
  GazeRecording rec;
  rec.has_blink = true;
  for (int i = 0; i < 180; ++i) {
    GazeSample s;
    s.t_s = i / 60.0;
    s.gaze.eye[0] = {i == 0 ? 12 : 22 * std::sin(i * 0.05), i == 0 ? 10 : 18 * std::cos(i * 0.07)};
    s.gaze.eye[1] = {s.gaze.eye[0].yaw_deg - 2, s.gaze.eye[0].pitch_deg};
    s.blink = {0.6 + 0.4 * std::sin(i * 0.3), 0.6 + 0.4 * std::sin(i * 0.3 + 0.1)};  // blinks: keep must not hold them
    rec.samples.push_back(s);
  }
  const fs::path p = fs::temp_directory_path() / ("palpebra_livelink_convention_" + std::to_string(::getpid()) + ".csv");
  ASSERT_TRUE(write_livelink_csv(p, rec).ok());
  auto cap = read_livelink_csv(p);
  fs::remove(p);
  ASSERT_TRUE(cap.ok()) << cap.error().message;
  const auto& v = cap->frames[0].values;
  EXPECT_NEAR(v[col("LeftEyePitch")], -deg_to_rad(10), 1e-7);
  EXPECT_NEAR(v[col("LeftEyeYaw")], -deg_to_rad(12), 1e-7);
  EXPECT_NEAR(v[col("EyeLookUpLeft")], 1 / 3.0, 1e-6);
  EXPECT_NEAR(v[col("EyeLookOutLeft")], 0.4, 1e-6);
  EXPECT_EQ(v[col("EyeLookDownLeft")], 0.0f);
  const LiveLinkCrossCheck check = cross_check_livelink(*cap, LiveLinkConvention::automatic);
  for (const LiveLinkCurveCheck& c : check.pairs) {
    EXPECT_TRUE(c.decisive()) << c.curve;
    EXPECT_GT(c.correlation * c.device_sign, 0.6) << c.rotation << " / " << c.curve;
  }
  EXPECT_TRUE(check.warnings.empty()) << all(check.warnings);
  const GazeRecording back = gaze_from_livelink(*cap, {LiveLinkConvention::automatic, BlinkDip::keep});
  ASSERT_EQ(back.samples.size(), rec.samples.size());
  for (size_t i = 0; i < rec.samples.size(); ++i)
    for (int e = 0; e < 2; ++e) {
      EXPECT_NEAR(deg_to_rad(back.samples[i].gaze.eye[size_t(e)].yaw_deg), deg_to_rad(rec.samples[i].gaze.eye[size_t(e)].yaw_deg), 1e-5);
      EXPECT_NEAR(deg_to_rad(back.samples[i].gaze.eye[size_t(e)].pitch_deg), deg_to_rad(rec.samples[i].gaze.eye[size_t(e)].pitch_deg), 1e-5);
    }
}
