// `palpebra rig HEAD` (issue #7): on the built-in head (exported as a user's OBJ)
// and on the ICT-FaceKit scan (the shipped .glb) it exits 0; the rig it writes loads
// back (`--rig` gives the same pose JSON as rigging on the fly); `--report`
// writes a picture of the rig (a PNG of the stated size with the margins drawn)
// and the text summary with a confidence for each part, and both show the lid
// muscles the muscle methods place (Waters linear muscles, the levator and
// lower-lid retractor insertions, the orbicularis ellipse).
#include <gtest/gtest.h>

#include <array>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <regex>

#include "cli_support.hpp"
#include "palpebra/render/image.hpp"

using palpebra::test::cli_scratch;
using palpebra::test::run_cli;
using palpebra::test::shell_quoted;
using palpebra::test::slurp;
namespace fs = std::filesystem;

namespace {
const fs::path& kIct = palpebra::test::kIctHeadFile;


// Pixels of exactly this colour (the picture's markers are drawn opaque).
size_t pixels_of(const palpebra::render::Image& img, std::array<int, 3> rgb) {
  size_t n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x)
      n += img.at(x, y, 0) == rgb[0] && img.at(x, y, 1) == rgb[1] && img.at(x, y, 2) == rgb[2];
  return n;
}

// Rigs `head_args` with --out and --report, and checks everything the command
// promises; returns the rig file's path.
fs::path rig_and_check_report(const std::string& tag, const std::string& head_args) {
  const fs::path rig = cli_scratch(tag + ".rig.json");
  const fs::path txt = rig.string() + ".report.txt", png = rig.string() + ".report.png";
  for (const fs::path& p : {rig, txt, png}) fs::remove(p);
  const auto r = run_cli("rig " + head_args + " --out " + shell_quoted(rig) + " --report");
  EXPECT_EQ(r.exit_code, 0) << r.err;
  if (r.exit_code != 0) return {};

  // The rig file: JSON of the documented format, both eyes.
  const auto j = nlohmann::json::parse(slurp(rig), nullptr, false);
  EXPECT_FALSE(j.is_discarded()) << rig;
  EXPECT_EQ(j.value("format", ""), "palpebra-rig");
  EXPECT_TRUE(j["eyes"].contains("left") && j["eyes"].contains("right"));

  // The text summary: the same text as stdout, one line per eye, and a
  // confidence in [0, 1] for each part (globe, lid opening, attached parts).
  const std::string text = slurp(txt);
  EXPECT_EQ(text, r.out);
  EXPECT_NE(text.find("left  eye: centre"), std::string::npos) << text;
  EXPECT_NE(text.find("right eye: centre"), std::string::npos) << text;
  const std::regex conf(R"(\(confidence ([0-9.]+)\))");
  size_t parts = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), conf); it != std::sregex_iterator(); ++it, ++parts) {
    const double c = std::stod((*it)[1].str());
    EXPECT_GE(c, 0.0);
    EXPECT_LE(c, 1.0);
  }
  // Per eye the globe and the lid opening (and the attached parts, when the
  // head has any), per part class found one (skin and eyeballs at least; a
  // class that is not found says "none found" instead), and the pairing.
  EXPECT_GE(parts, 2u * 2u + 2u + 1u) << text;
  for (const char* cls : {"part class skin:", "part class eyeballs:", "part class lashes:", "part class lid attachments:",
                          "part class teeth:", "part class other:"})
    EXPECT_NE(text.find(cls), std::string::npos) << cls << "\n" << text;
  EXPECT_NE(text.find("pairing:"), std::string::npos) << text;
  EXPECT_NE(text.find("lid opening:"), std::string::npos);
  EXPECT_NE(text.find("attached to the lids"), std::string::npos);
  // The placed muscles, per eye: the levator inserts above the lower-lid
  // retractor (head frame +Y up), each Waters muscle and the orbicularis is listed.
  const std::regex insertions(
      R"(levator insertion \(([-0-9.]+), ([-0-9.]+), ([-0-9.]+)\) mm, lower-lid retractor insertion \(([-0-9.]+), ([-0-9.]+), ([-0-9.]+)\) mm)");
  size_t eyes_with_muscles = 0;
  for (auto it = std::sregex_iterator(text.begin(), text.end(), insertions); it != std::sregex_iterator(); ++it) {
    ++eyes_with_muscles;
    EXPECT_GT(std::stod((*it)[2].str()), std::stod((*it)[5].str()) + 5.0) << (*it)[0].str();
  }
  EXPECT_EQ(eyes_with_muscles, 2u) << text;
  auto count = [&](const std::string& what) {
    size_t n = 0;
    for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
    return n;
  };
  EXPECT_EQ(count("waters-linear, upper lid: attachment V1"), 2u) << text;
  EXPECT_EQ(count("waters-linear, lower lid: attachment V1"), 2u) << text;
  EXPECT_EQ(count("orbicularis (closure): centre"), 2u) << text;
  EXPECT_EQ(count("not placed"), 0u) << text;

  // The picture: a 1280x720 PNG (the stated size), a render (not one flat
  // colour) with the upper (red) and lower (blue) margins and canthi (white) drawn.
  auto img = palpebra::render::read_png(png);
  EXPECT_TRUE(img.ok()) << (img.ok() ? "" : img.error().message);
  if (img.ok()) {
    EXPECT_EQ(img->width, 1280);
    EXPECT_EQ(img->height, 720);
    const std::array<int, 3> corner = {img->at(0, 0, 0), img->at(0, 0, 1), img->at(0, 0, 2)};
    EXPECT_LT(pixels_of(*img, corner), size_t(img->width) * size_t(img->height) * 9 / 10) << "a blank picture";
    EXPECT_GT(pixels_of(*img, {235, 40, 40}), 50u) << "upper margins not drawn";
    EXPECT_GT(pixels_of(*img, {50, 110, 255}), 50u) << "lower margins not drawn";
    EXPECT_GT(pixels_of(*img, {255, 255, 255}), 20u) << "canthi not drawn";
    EXPECT_GT(pixels_of(*img, {255, 0, 255}), 50u) << "Waters linear muscles not drawn";
    EXPECT_GT(pixels_of(*img, {0, 230, 230}), 50u) << "eye-muscle insertions not drawn";
    EXPECT_GT(pixels_of(*img, {255, 140, 0}), 200u) << "orbicularis not drawn";
  }
  return rig;
}

// `--rig FILE` gives the same pose JSON as rigging the head on the fly.
void expect_saved_rig_poses_like_on_the_fly(const std::string& head_args, const fs::path& rig) {
  for (const char* method : {"waters-linear", "palpebra"}) {
    const std::string pose = std::string("pose --method ") + method + " --pitch 15 --yaw -10 --blink 0.3 --json ";
    const auto fly = run_cli(pose + head_args);
    const auto saved = run_cli(pose + head_args + " --rig " + shell_quoted(rig));
    ASSERT_EQ(fly.exit_code, 0) << fly.err;
    ASSERT_EQ(saved.exit_code, 0) << saved.err;
    EXPECT_EQ(nlohmann::json::parse(fly.out), nlohmann::json::parse(saved.out)) << method;
  }
}
}  // namespace

TEST(RigCommand, BuiltinHeadExportedAsObjRigsReportsAndLoadsBack) {
  const fs::path head = cli_scratch("builtin_head.obj");
  // The built-in head at rest, written as a user's OBJ (mm).
  const auto w = run_cli("pose --head builtin --method eyeball-only --out " + shell_quoted(head));
  ASSERT_EQ(w.exit_code, 0) << w.err;
  const fs::path rig = rig_and_check_report("builtin", shell_quoted(head));
  ASSERT_FALSE(rig.empty());
  expect_saved_rig_poses_like_on_the_fly("--head " + shell_quoted(head), rig);
}

TEST(RigCommand, IctHeadRigsReportsAndLoadsBack) {
  if (!fs::exists(kIct)) GTEST_SKIP() << "ICT-FaceKit head not found at " << kIct << " (the shipped head is missing)";
  const fs::path rig = rig_and_check_report("ict", shell_quoted(kIct));
  ASSERT_FALSE(rig.empty());
  expect_saved_rig_poses_like_on_the_fly("--head " + shell_quoted(kIct), rig);
}

// A rig for another mesh is refused with an error naming the field, non-zero exit.
TEST(RigCommand, RigForAnotherMeshIsAClearError) {
  if (!fs::exists(kIct)) GTEST_SKIP() << "ICT-FaceKit head not found at " << kIct << " (the shipped head is missing)";
  const fs::path rig = cli_scratch("builtin_for_mismatch.rig.json");
  const auto w = run_cli("rig builtin --out " + shell_quoted(rig));
  ASSERT_EQ(w.exit_code, 0) << w.err;
  const auto r = run_cli("pose --head " + shell_quoted(kIct) + " --rig " + shell_quoted(rig) + " --json");
  EXPECT_NE(r.exit_code, 0);
  EXPECT_NE(r.err.find("mesh.vertices: the rig was made for a mesh of"), std::string::npos) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
}
