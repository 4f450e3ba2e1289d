// Live Link Face CSV: export then import reproduces yaw, pitch and blink; bad rows name the line.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>
#include <algorithm>

#include "palpebra/io/livelink_csv.hpp"

using namespace palpebra;
using namespace palpebra::io;
namespace fs = std::filesystem;

namespace {
fs::path temp_dir() {
  fs::path d = fs::temp_directory_path() / ("palpebra_livelink_" + std::to_string(::testing::UnitTest::GetInstance()->random_seed()));
  fs::create_directories(d);
  return d;
}
std::string header() {
  std::string h = "Timecode,BlendShapeCount";
  for (const char* c : kLiveLinkColumns) h += std::string(",") + c;
  return h + "\n";
}
std::string row(const char* tc, double blink_l = 0.2, const char* yaw_l = "0.1") {
  std::ostringstream s;
  s << tc << ",61";
  for (size_t i = 0; i < kLiveLinkColumns.size(); ++i) {
    const std::string name = kLiveLinkColumns[i];
    if (name == "EyeBlinkLeft") s << "," << blink_l;
    else if (name == "LeftEyeYaw") s << "," << yaw_l;
    else s << ",0";
  }
  return s.str() + "\n";
}
}  // namespace

// Contract: export, then import, reproduces yaw, pitch and blink within 1e-4.
// The "capture" here is our own exporter's output, so it checks that reader and
// writer agree, not the device's convention (DeviceConventionFixture... does);
// read with BlinkDip::keep, as holding the gaze through blinks changes it.
TEST(LiveLinkCsv, ExportThenImportRoundTripsGazeAndBlink) {
  GazeRecording rec;
  rec.has_blink = true;
  for (int i = 0; i < 120; ++i) {
    GazeSample s;
    s.t_s = i / 60.0;
    s.gaze.eye[0] = {20 * std::sin(i * 0.1), -15 * std::cos(i * 0.07)};
    s.gaze.eye[1] = {20 * std::sin(i * 0.1) + 2, -15 * std::cos(i * 0.07)};
    s.blink = {0.5 + 0.5 * std::sin(i * 0.3), 0.5 + 0.5 * std::sin(i * 0.3 + 0.1)};
    rec.samples.push_back(s);
  }
  const fs::path p = temp_dir() / "roundtrip.csv";
  ASSERT_TRUE(write_livelink_csv(p, rec).ok());
  auto cap = read_livelink_csv(p);
  ASSERT_TRUE(cap.ok()) << cap.error().message;
  const GazeRecording back = gaze_from_livelink(*cap, {LiveLinkConvention::automatic, BlinkDip::keep});
  ASSERT_EQ(back.samples.size(), rec.samples.size());
  for (size_t i = 0; i < rec.samples.size(); ++i) {
    EXPECT_NEAR(back.samples[i].t_s, rec.samples[i].t_s, 1e-4);
    for (int e = 0; e < 2; ++e) {
      EXPECT_NEAR(back.samples[i].gaze.eye[e].yaw_deg, rec.samples[i].gaze.eye[e].yaw_deg, 1e-4);
      EXPECT_NEAR(back.samples[i].gaze.eye[e].pitch_deg, rec.samples[i].gaze.eye[e].pitch_deg, 1e-4);
      EXPECT_NEAR(back.samples[i].blink[e], rec.samples[i].blink[e], 1e-4);
    }
  }
  fs::remove_all(p.parent_path());
}

// Contract (livelink_csv.hpp): timecodes are written on the 60 fps base with
// the sub-frame thousandths, so a clip at any rate (film 24, NTSC 23.976 and
// 29.97, 30, 60) reads back with default options at its own times, within
// half a thousandth of a 60 fps frame (8.4e-6 s; the contract asks 1e-4 s).
// (The files are our own exporter's output; only their times are checked.)
TEST(LiveLinkCsv, TimesRoundTripAtAnyClipFrameRateWithDefaultOptions) {
  for (double fps : {24.0, 24000.0 / 1001, 30.0, 30000.0 / 1001, 60.0}) {
    GazeRecording rec;
    for (int i = 0; i < 3600; ++i) {  // 1 to 2.5 minutes: the minutes field too
      GazeSample s;
      s.t_s = i / fps;
      rec.samples.push_back(s);
    }
    const fs::path p = temp_dir() / "rates.csv";
    ASSERT_TRUE(write_livelink_csv(p, rec).ok());
    auto cap = read_livelink_csv(p);
    ASSERT_TRUE(cap.ok()) << cap.error().message;
    ASSERT_EQ(cap->frames.size(), rec.samples.size());
    double worst = 0;
    for (size_t i = 0; i < rec.samples.size(); ++i)
      worst = std::max(worst, std::abs(cap->frames[i].t_s - rec.samples[i].t_s));
    EXPECT_LE(worst, 0.5 / 60000 + 1e-9) << fps << " fps";
    fs::remove(p);
  }
}

// The sub-frame field never rounds up to 1000: 0.99996 of a frame is the next
// frame, not frame + .1000 or a lost frame.
TEST(LiveLinkCsv, SubFrameRoundingCarriesIntoTheFrame) {
  GazeRecording rec;
  for (double t : {0.0, (1 - 4e-5) / 60, 59.99999999 / 60}) rec.samples.push_back(GazeSample{t, {}, {}});
  const fs::path p = temp_dir() / "carry.csv";
  ASSERT_TRUE(write_livelink_csv(p, rec).ok());
  std::ifstream in(p);
  std::string line, text;
  std::vector<std::string> timecodes;
  std::getline(in, line);
  while (std::getline(in, line)) timecodes.push_back(line.substr(0, line.find(',')));
  ASSERT_EQ(timecodes.size(), 3u);
  EXPECT_EQ(timecodes[1], "00:00:00:01.000");
  EXPECT_EQ(timecodes[2], "00:00:01:00.000");
  fs::remove(p);
}

// Zeros are written as "0", never "-0" (a negative-zero yaw, and the clamped
// eyeLook weights of a gaze straight ahead).
TEST(LiveLinkCsv, NoNegativeZeroInTheFile) {
  GazeRecording rec;
  rec.has_blink = true;
  GazeSample s;
  s.gaze.eye[0] = {-0.0, -0.0};
  s.gaze.eye[1] = {-0.0, -0.0};
  s.blink = {-0.0, 0.0};
  rec.samples.push_back(s);
  const fs::path p = temp_dir() / "zeros.csv";
  ASSERT_TRUE(write_livelink_csv(p, rec).ok());
  std::ifstream in(p);
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str().find("-0"), std::string::npos) << text.str();
  fs::remove(p);
}

// The FF field counts whole frames: a non-integer timecode base is refused.
TEST(LiveLinkCsv, NonIntegerTimecodeBaseIsAnError) {
  GazeRecording rec;
  rec.samples.push_back(GazeSample{});
  const fs::path p = temp_dir() / "base.csv";
  auto r = write_livelink_csv(p, rec, 29.97);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("expected a whole number of frames per second"), std::string::npos)
      << r.error().message;
  EXPECT_FALSE(fs::exists(p));
}

// ARKit eyeLook* weights: looking toward the head's left (+X) is "out" for the
// left eye and "in" (toward the nose) for the right eye; up/down from pitch.
TEST(LiveLinkCsv, EyeLookWeightsFollowTheNoseConvention) {
  const auto l = eye_look_weights(Side::left, {15, -30});
  const auto r = eye_look_weights(Side::right, {15, -30});
  EXPECT_FLOAT_EQ(l[0], 1.0f);   // down
  EXPECT_FLOAT_EQ(l[2], 0.5f);   // out
  EXPECT_FLOAT_EQ(l[1], 0.0f);   // in
  EXPECT_FLOAT_EQ(r[1], 0.5f);   // in
  EXPECT_FLOAT_EQ(r[3], 0.0f);   // up
}

// Captures whose eye rotations are all zero: the gaze is rebuilt from the
// eyeLook curves (EyeLookUpLeft 0.5 is 15° up at the 30° full scale).
TEST(LiveLinkCsv, GazeFromEyeLookCurvesWhenRotationsAreZero) {
  std::string text = header();
  std::string r = row("00:00:01:00.000", 0, "0");
  // Set EyeLookUpLeft (index 4 + 2 leading cells) to 0.5.
  std::vector<std::string> cells;
  std::stringstream ss(r.substr(0, r.size() - 1));
  for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
  cells[2 + 4] = "0.5";
  std::string joined;
  for (size_t i = 0; i < cells.size(); ++i) joined += (i ? "," : "") + cells[i];
  text += joined + "\n";
  auto cap = parse_livelink_csv("c.csv", text);
  ASSERT_TRUE(cap.ok()) << cap.error().message;
  const GazeRecording g = gaze_from_livelink(*cap);
  EXPECT_NEAR(g.samples[0].gaze[Side::left].pitch_deg, 15.0, 1e-5);
}

TEST(LiveLinkCsv, TimecodesBecomeSecondsAtTheFrameRate) {
  auto cap = parse_livelink_csv("c.csv", header() + row("17:51:27:14.500") + row("17:51:27:15.500"), 60);
  ASSERT_TRUE(cap.ok()) << cap.error().message;
  EXPECT_NEAR(cap->frames[1].t_s, 1.0 / 60, 1e-9);
}

TEST(LiveLinkCsv, MalformedRowsNameTheLine) {
  struct Case {
    std::string text;
    const char* expect;
  } cases[] = {
      {header() + row("00:00:00:01") + row("00:00:00:02", 0.2, "abc"), "c.csv:3: column 58 (LeftEyeYaw): 'abc' is not a number"},
      {header() + row("00:00:00:01") + "00:00:00:02,61,0\n", "c.csv:3: expected 63 columns"},
      {header() + row("0:00:01"), "c.csv:2: column 1 (Timecode): timecode '0:00:01': expected HH:MM:SS:FF[.fff]"},
      {header() + row("00:00:00:05") + row("00:00:00:04"), "c.csv:3: column 1 (Timecode): timecode goes backwards"},
      {header() + row("00:00:00:05", 3.0),
       "c.csv:2: column 3 (EyeBlinkLeft): 3.000000: expected a blendshape weight in [0, 1]"},
      {"Frame,Yaw\n1,2\n", "c.csv:1: header: expected a Live Link Face header"},
      {header(), "no frames"},
  };
  for (const Case& c : cases) {
    auto r = parse_livelink_csv("c.csv", c.text);
    ASSERT_FALSE(r.ok()) << c.expect;
    EXPECT_NE(r.error().message.find(c.expect), std::string::npos) << r.error().message;
  }
}

// A writer never leaves a partial file: writing into a missing folder fails and creates nothing.
TEST(LiveLinkCsv, FailedWriteLeavesNoFile) {
  GazeRecording rec;
  rec.samples.push_back(GazeSample{});
  auto r = write_livelink_csv("/nonexistent-dir/x.csv", rec);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("/nonexistent-dir/x.csv"), std::string::npos);
  EXPECT_FALSE(fs::exists("/nonexistent-dir/x.csv"));
}
