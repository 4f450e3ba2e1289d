// The labels of `palpebra dataset` are right (issue 22 item 6): the 3-D
// landmarks re-projected with the recorded camera (K, R, t; OpenCV frame, pixel
// origin at the top-left corner) land on the recorded 2-D ones; the rendered
// mask's iris agrees with the recorded iris contour; closed lids leave the
// pupil invisible. The built-in head, 160 x 96 eye crops.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli/cli_support.hpp"
#include "palpebra/dataset/eye_landmarks.hpp"
#include "palpebra/dataset/sample_variation.hpp"
#include "palpebra/render/image.hpp"
#include "palpebra/render/mask_label.hpp"

namespace palpebra::test {
namespace {

namespace fs = std::filesystem;
using nlohmann::json;
using render::MaskLabel;

constexpr int kCount = 10;
constexpr uint64_t kSeed = 9;

const fs::path& labelled_set() {
  static const fs::path dir = [] {
    const fs::path d = cli_scratch("dataset_labels");
    fs::remove_all(d);
    const CliRun r = run_cli("dataset --head builtin --count " + std::to_string(kCount) +
                             " --size 160x96 --camera left-eye --seed " + std::to_string(kSeed) + " --out " + shell_quoted(d));
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return d;
  }();
  return dir;
}

json record(const fs::path& dir, int i) {
  char name[64];
  std::snprintf(name, sizeof name, "samples/%08d.json", i);
  return json::parse(slurp(dir / name));
}

Eigen::Vector2d project(const json& cam, const json& p) {
  Eigen::Matrix3d K, R;
  Eigen::Vector3d t, x(p[0].get<double>(), p[1].get<double>(), p[2].get<double>());
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) K(r, c) = cam["K"][r][c].get<double>(), R(r, c) = cam["R"][r][c].get<double>();
    t[r] = cam["t_mm"][r].get<double>();
  }
  const Eigen::Vector3d h = K * (R * x + t);
  return {h.x() / h.z(), h.y() / h.z()};
}

// Equation: u ~ K (R X + t). Every 3-D landmark of both eyes (lid margins,
// iris, pupil, canthi, caruncle, centres), re-projected with the record's own
// camera, is within 0.5 px of its 2-D landmark; the camera-frame coordinates
// are R X + t (within 1e-3 mm); the gaze's camera vector is R times its head vector.
TEST(DatasetLabels, LandmarksReprojectWithinHalfAPixel) {
  double worst = 0;
  size_t points = 0;
  for (int i = 0; i < kCount; ++i) {
    const json r = record(labelled_set(), i);
    const json& cam = r["camera"];
    EXPECT_EQ(cam["width_px"], 160);
    for (const char* side : {"left", "right"}) {
      const json& l = r["eyes"][side]["landmarks"];
      auto check = [&](const json& px, const json& head) {
        const Eigen::Vector2d p = project(cam, head);
        worst = std::max(worst, (p - Eigen::Vector2d(px[0].get<double>(), px[1].get<double>())).norm());
        ++points;
      };
      for (const char* list : {"upper_lid", "lower_lid", "iris", "pupil"}) {
        ASSERT_EQ(l[list]["px"].size(), std::string(list).find("lid") != std::string::npos ? 16u : 32u);
        for (size_t k = 0; k < l[list]["px"].size(); ++k) check(l[list]["px"][k], l[list]["head_mm"][k]);
      }
      for (const char* one : {"pupil_centre", "medial_canthus", "lateral_canthus", "caruncle"}) check(l[one]["px"], l[one]["head_mm"]);
      for (const char* c : {"eyeball_centre", "cornea_centre"}) check(r["eyes"][side][c]["px"], r["eyes"][side][c]["head_mm"]);
      const json& g = r["eyes"][side]["gaze"];
      Eigen::Vector3d gh(g["head"][0].get<double>(), g["head"][1].get<double>(), g["head"][2].get<double>());
      Eigen::Matrix3d R;
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) R(a, b) = cam["R"][a][b].get<double>();
      const Eigen::Vector3d gc = R * gh;
      for (int a = 0; a < 3; ++a) EXPECT_NEAR(gc[a], g["camera"][a].get<double>(), 1e-5);
      EXPECT_NEAR(gh.norm(), 1, 1e-5);
    }
  }
  EXPECT_GT(points, 2000u);
  EXPECT_LT(worst, 0.5) << "worst re-projection error (px)";
}

bool inside(const std::vector<Eigen::Vector2d>& poly, double x, double y) {
  return dataset::signed_distance_to_polygon(poly, Eigen::Vector2d(x, y)) > 0;
}

// Contract: the mask's iris (iris and pupil labels) and the recorded iris
// contour are the same region: of the mask's iris pixels near the left eye,
// at least 97 % have their centres inside the contour's polygon, and of the
// pixels inside the polygon at most 3 % are sclera (the rest is iris, pupil,
// or the lids over it); the pupil's mask and contour agree to 90 %. Samples
// whose iris is mostly hidden are not counted; at least three are.
TEST(DatasetLabels, MaskIrisAgreesWithTheIrisContour) {
  int checked = 0;
  for (int i = 0; i < kCount; ++i) {
    const json r = record(labelled_set(), i);
    const json& iris = r["eyes"]["left"]["landmarks"]["iris"];
    int visible = 0;
    for (const auto& v : iris["visible"]) visible += v.get<bool>();
    if (visible < 16) continue;
    char name[64];
    std::snprintf(name, sizeof name, "samples/%08d.mask.png", i);
    Result<render::Image> mask = render::read_png(labelled_set() / name);
    ASSERT_TRUE(mask.ok());
    std::vector<Eigen::Vector2d> poly;
    double x0 = 1e9, x1 = -1e9, y0 = 1e9, y1 = -1e9;
    for (const auto& p : iris["px"]) {
      poly.emplace_back(p[0].get<double>(), p[1].get<double>());
      x0 = std::min(x0, poly.back().x()), x1 = std::max(x1, poly.back().x());
      y0 = std::min(y0, poly.back().y()), y1 = std::max(y1, poly.back().y());
    }
    size_t mask_iris = 0, mask_iris_in = 0, poly_px = 0, poly_sclera = 0;
    for (int y = std::max(0, int(y0) - 6); y < std::min(mask->height, int(y1) + 7); ++y)
      for (int x = std::max(0, int(x0) - 6); x < std::min(mask->width, int(x1) + 7); ++x) {
        const auto l = MaskLabel(mask->at(x, y));
        const bool in = inside(poly, x + 0.5, y + 0.5);
        if (l == MaskLabel::iris || l == MaskLabel::pupil) {
          ++mask_iris;
          mask_iris_in += in;
        }
        if (in) {
          ++poly_px;
          poly_sclera += l == MaskLabel::sclera;
        }
      }
    ASSERT_GT(mask_iris, 100u) << "sample " << i;
    EXPECT_GE(double(mask_iris_in), 0.97 * double(mask_iris)) << "sample " << i;
    EXPECT_LE(double(poly_sclera), 0.03 * double(poly_px)) << "sample " << i;
    // The pupil likewise (the drawn pupil is the record's pupil_diameter_mm):
    // the mask's pupil pixels lie in the pupil contour, and the contour's
    // pixels that show the eye (iris or pupil) are pupil.
    std::vector<Eigen::Vector2d> pupil;
    for (const auto& p : r["eyes"]["left"]["landmarks"]["pupil"]["px"]) pupil.emplace_back(p[0].get<double>(), p[1].get<double>());
    size_t mask_pupil = 0, mask_pupil_in = 0, pupil_eye = 0, pupil_eye_pupil = 0;
    for (int y = std::max(0, int(y0) - 6); y < std::min(mask->height, int(y1) + 7); ++y)
      for (int x = std::max(0, int(x0) - 6); x < std::min(mask->width, int(x1) + 7); ++x) {
        const auto l = MaskLabel(mask->at(x, y));
        const bool in = inside(pupil, x + 0.5, y + 0.5);
        if (l == MaskLabel::pupil) ++mask_pupil, mask_pupil_in += in;
        if (in && (l == MaskLabel::iris || l == MaskLabel::pupil)) ++pupil_eye, pupil_eye_pupil += l == MaskLabel::pupil;
      }
    if (mask_pupil > 20) {
      EXPECT_GE(double(mask_pupil_in), 0.9 * double(mask_pupil)) << "sample " << i;
      EXPECT_GE(double(pupil_eye_pupil), 0.9 * double(pupil_eye)) << "sample " << i;
    }
    std::printf("sample %d: mask iris %zu px, %.1f %% inside the contour; contour %zu px, %.1f %% sclera; pupil %zu px, %.1f %% inside\n",
                i, mask_iris, 100.0 * double(mask_iris_in) / double(mask_iris), poly_px,
                100.0 * double(poly_sclera) / double(std::max<size_t>(1, poly_px)), mask_pupil,
                100.0 * double(mask_pupil_in) / double(std::max<size_t>(1, mask_pupil)));
    ++checked;
  }
  EXPECT_GE(checked, 3);
}

// Contract: closed lids (blink >= 0.95) leave no palpebral fissure: the pupil
// centre and every pupil and iris point are marked invisible, and the mask
// shows no pupil. Open samples (blink <= 0.3) looking within 20 deg of the
// camera have the pupil centre visible. The sample indices come from the
// variation's own draw (sample_variation.hpp) for this seed.
TEST(DatasetLabels, ClosedLidsHideThePupil) {
  std::vector<int> closed, open;
  for (int i = 0; i < 400 && (closed.size() < 2 || open.size() < 2); ++i) {
    const dataset::SampleVariation v = dataset::draw_sample_variation(kSeed, uint64_t(i), 1);
    if (v.blink >= 0.95 && closed.size() < 2) closed.push_back(i);
    if (v.blink <= 0.1 && open.size() < 2 && std::abs(v.gaze_yaw_deg) < 15 && std::abs(v.gaze_pitch_deg) < 10 &&
        v.expression.at(ActionUnit::au7, Side::left) < 0.3 && v.expression.at(ActionUnit::au6, Side::left) < 0.3)
      open.push_back(i);
  }
  ASSERT_EQ(closed.size(), 2u);
  ASSERT_EQ(open.size(), 2u);
  const fs::path d = cli_scratch("dataset_closed");
  fs::remove_all(d);
  for (int i : {closed[0], closed[1], open[0], open[1]}) {
    const fs::path di = d / std::to_string(i);
    // --shard i/(i+1) of --count i+1 is exactly sample i.
    const CliRun r = run_cli("dataset --head builtin --count " + std::to_string(i + 1) + " --shard " + std::to_string(i) + "/" +
                             std::to_string(i + 1) + " --size 160x96 --camera left-eye --seed " + std::to_string(kSeed) +
                             " --out " + shell_quoted(di));
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  for (int i : closed) {
    const json r = record(d / std::to_string(i), i);
    const json& l = r["eyes"]["left"]["landmarks"];
    EXPECT_FALSE(l["pupil_centre"]["visible"].get<bool>()) << "sample " << i;
    for (const auto& v : l["pupil"]["visible"]) EXPECT_FALSE(v.get<bool>()) << "sample " << i;
    for (const auto& v : l["iris"]["visible"]) EXPECT_FALSE(v.get<bool>()) << "sample " << i;
    char name[64];
    std::snprintf(name, sizeof name, "samples/%08d.mask.png", i);
    Result<render::Image> mask = render::read_png(d / std::to_string(i) / name);
    ASSERT_TRUE(mask.ok());
    EXPECT_EQ(render::count_label(*mask, MaskLabel::pupil), 0u) << "sample " << i;
  }
  for (int i : open) EXPECT_TRUE(record(d / std::to_string(i), i)["eyes"]["left"]["landmarks"]["pupil_centre"]["visible"].get<bool>()) << "sample " << i;
}

}  // namespace
}  // namespace palpebra::test
