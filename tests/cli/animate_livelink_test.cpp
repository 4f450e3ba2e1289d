// `palpebra animate --livelink` on a capture in the iPhone's own convention
// (issue #15): the eyes and lids go down when the actor looks down; a flipped
// copy is warned about on stderr, naming the columns and the correlation, and
// auto reads it the same; --livelink-convention and --livelink-blink-dip are
// applied; bad values are refused naming the option.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "cli_support.hpp"

using palpebra::test::cli_scratch;
using palpebra::test::run_cli;
using palpebra::test::slurp;
namespace fs = std::filesystem;

namespace {
// Written by tests/data/livelink/make_device_capture.py from the table
// of correlations on real iPhone captures, not by our exporter.
const fs::path kDeviceCapture = fs::path(PALPEBRA_TEST_DATA_DIR) / "livelink/device_convention.csv";

std::vector<std::vector<std::string>> rows_of(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::stringstream ss(text);
  for (std::string line; std::getline(ss, line);) {
    std::vector<std::string> cells;
    std::stringstream ls(line);
    for (std::string c; std::getline(ls, c, ',');) cells.push_back(c);
    rows.push_back(cells);
  }
  return rows;
}

size_t index_of(const std::vector<std::string>& header, const std::string& name) {
  for (size_t i = 0; i < header.size(); ++i)
    if (header[i] == name) return i;
  ADD_FAILURE() << "no column " << name;
  return 0;
}

// The device capture with its four eye rotations negated (the convention
// palpebra wrote before issue #15), as a file.
fs::path flipped_copy() {
  const fs::path p = cli_scratch("livelink_flipped.csv");
  auto rows = rows_of(slurp(kDeviceCapture));
  std::ofstream out(p);
  std::vector<size_t> eyes;
  for (const char* c : {"LeftEyeYaw", "LeftEyePitch", "RightEyeYaw", "RightEyePitch"}) eyes.push_back(index_of(rows[0], c));
  for (size_t r = 0; r < rows.size(); ++r) {
    for (size_t c = 0; c < rows[r].size(); ++c) {
      std::string cell = rows[r][c];
      if (r > 0 && std::find(eyes.begin(), eyes.end(), c) != eyes.end())
        cell = cell[0] == '-' ? cell.substr(1) : "-" + cell;
      out << (c ? "," : "") << cell;
    }
    out << "\n";
  }
  return p;
}

struct Animated {
  int exit_code = -1;
  std::string err, state;
};
// Animates a capture once per process for each set of options (tests share them).
const Animated& animate(const fs::path& capture, const std::string& options) {
  static std::map<std::string, Animated> done;
  const std::string key = capture.string() + " " + options;
  if (auto it = done.find(key); it != done.end()) return it->second;
  const fs::path state = cli_scratch("livelink_state_" + std::to_string(done.size()) + ".csv");
  const auto r = run_cli("animate --livelink '" + capture.string() + "' " + options + " --csv '" + state.string() + "'");
  return done[key] = Animated{r.exit_code, r.err, slurp(state)};
}
}  // namespace

// Anatomy: where the device capture looks down (EyeLookDownLeft > 0.4, lids
// open), the character's left eye pitches down (palpebra pitch + up: below
// -8°) and its upper lid follows the eye down (upper_lid_mm < 0); where it
// looks up (EyeLookUpLeft > 0.2) both are up. No warning: the rotations agree
// with the curves. The blink dip is held by default, and said so.
TEST(AnimateLiveLink, DeviceCaptureLooksDownWithTheLidsFollowing) {
  const Animated& a = animate(kDeviceCapture, "");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_EQ(a.err.find("warning"), std::string::npos) << a.err;
  EXPECT_NE(a.err.find("gaze held through 2 blink spans"), std::string::npos) << a.err;
  const auto in = rows_of(slurp(kDeviceCapture)), out = rows_of(a.state);
  ASSERT_EQ(out.size(), in.size());
  const size_t down = index_of(in[0], "EyeLookDownLeft"), up = index_of(in[0], "EyeLookUpLeft"),
               blink = index_of(in[0], "EyeBlinkLeft");
  const size_t pitch = index_of(out[0], "left_pitch_deg"), lid = index_of(out[0], "left_upper_lid_mm");
  size_t looked_down = 0, looked_up = 0;
  for (size_t i = 1; i < in.size(); ++i) {
    if (std::stod(in[i][blink]) > 0.05) continue;
    if (std::stod(in[i][down]) > 0.4) {
      EXPECT_LT(std::stod(out[i][pitch]), -8) << "frame " << i;
      EXPECT_LT(std::stod(out[i][lid]), 0) << "frame " << i;
      ++looked_down;
    }
    if (std::stod(in[i][up]) > 0.2) {
      EXPECT_GT(std::stod(out[i][pitch]), 4) << "frame " << i;
      EXPECT_GT(std::stod(out[i][lid]), 0) << "frame " << i;
      ++looked_up;
    }
  }
  EXPECT_GT(looked_down, 10u);
  EXPECT_GT(looked_up, 10u);
}

// The flipped copy: a warning on stderr naming the file, the columns and the
// correlation for each axis, and auto follows the curves, giving the same
// state CSV byte for byte as the device capture.
TEST(AnimateLiveLink, FlippedCopyWarnsAndAutoGivesTheSameAnimation) {
  const fs::path bad = flipped_copy();
  const Animated &good = animate(kDeviceCapture, ""), &a = animate(bad, "");
  ASSERT_EQ(a.exit_code, 0) << a.err;
  EXPECT_NE(a.err.find("palpebra animate: warning: " + bad.string() +
                       ": eye pitch disagrees with the eyeLook* curves in Live Link Face's convention (pitch + down): "
                       "LeftEyePitch with EyeLookDownLeft r = -0.9"),
            std::string::npos)
      << a.err;
  EXPECT_NE(a.err.find(": eye yaw disagrees with the eyeLook* curves"), std::string::npos) << a.err;
  EXPECT_NE(a.err.find("RightEyeYaw with EyeLookInRight r = +0.9"), std::string::npos) << a.err;
  EXPECT_EQ(a.state, good.state);
}

// --livelink-convention device forces the device reading on the flipped copy
// (the eyes then go up where the curves say down) with a warning;
// --livelink-blink-dip keep leaves the tracked dip (the left eye lower at the
// blink's peak than when held); bad values are refused naming the option.
TEST(AnimateLiveLink, ConventionAndBlinkDipOptionsAreApplied) {
  const Animated& forced = animate(flipped_copy(), "--livelink-convention device");
  ASSERT_EQ(forced.exit_code, 0) << forced.err;
  EXPECT_NE(forced.err.find("under --livelink-convention device (pitch + down)"), std::string::npos) << forced.err;
  const Animated &held = animate(kDeviceCapture, ""), &kept = animate(kDeviceCapture, "--livelink-blink-dip keep");
  ASSERT_EQ(kept.exit_code, 0) << kept.err;
  EXPECT_EQ(kept.err.find("gaze held"), std::string::npos) << kept.err;
  const auto f = rows_of(forced.state), h = rows_of(held.state), k = rows_of(kept.state);
  const size_t pitch = index_of(h[0], "left_pitch_deg");
  const size_t peak = 1 + 72;  // t = 1.2 s, the blink's peak
  EXPECT_NEAR(std::stod(f[10][pitch]), -std::stod(h[10][pitch]), 1e-5);
  // The dip is 8.6° at the peak; the span's neighbours (33 ms beyond it) still
  // carry about 2.5° of it, so the held gaze is some 6° above the kept one.
  EXPECT_LT(std::stod(k[peak][pitch]), std::stod(h[peak][pitch]) - 4);
  for (const std::string& bad : {std::string("--livelink-convention sideways"), std::string("--livelink-blink-dip drop")}) {
    const auto r = run_cli("animate --livelink '" + kDeviceCapture.string() + "' " + bad + " --csv /tmp/never.csv");
    EXPECT_NE(r.exit_code, 0) << bad;
    EXPECT_NE(r.err.find(bad.substr(0, bad.find(' '))), std::string::npos) << r.err;
  }
  EXPECT_FALSE(fs::exists("/tmp/never.csv"));
}
