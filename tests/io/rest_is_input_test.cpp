// Issue #17, item 4: rest is the input. At primary gaze with no blink and no
// expression every method (eyeball-only, waters-linear, eye-muscle, palpebra)
// returns the input mesh within 1e-4 mm, on every head: the built-in head, the
// built-in head read from a file in centimetres, and ICT-FaceKit (cm), whose
// skin partly rests inside its fitted globe (the lid rims and socket lining:
// the globe contact keeps each vertex at its own rest depth instead of pushing
// it out, lid_globe_contact.cpp). And nothing enters the eye: over a gaze ×
// blink grid the palpebra method's penetration, measured from each vertex's
// rest depth where the skin starts inside (penetration_grid.hpp), is 0, and no
// clearance vertex ends deeper than it rests (checked per vertex here too).
// ICT parts skip, saying why, when ../shared is absent.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "ict_head.hpp"
#include "io_test_support.hpp"
#include "palpebra/evaluation/penetration_grid.hpp"
#include "palpebra/auto_rig/auto_rig.hpp"
#include "palpebra/builtin_head/builtin_head.hpp"
#include "palpebra/io/mesh_file.hpp"
#include "palpebra/lids/eyelid_engine.hpp"
#include "palpebra/lids/lid_measurements.hpp"

using namespace palpebra;

namespace {

constexpr LidMethod kMethods[] = {LidMethod::eyeball_only, LidMethod::waters_linear, LidMethod::eye_muscle,
                                  LidMethod::palpebra};

// Every method at rest returns the input (largest vertex displacement ≤ 1e-4 mm);
// palpebra keeps every clearance vertex no deeper than it rests over a small grid.
void expect_rest_is_input(const Head& h, const std::string& what) {
  for (LidMethod m : kMethods) {
    auto e = EyelidEngine::create(h, m);
    ASSERT_TRUE(e.ok()) << what << ", " << lid_method_name(m) << ": " << e.error().message;
    Mesh out = h.mesh;
    e->pose(LidState{}, out);
    double worst = 0;
    size_t moved = 0;
    for (size_t v = 0; v < h.mesh.vertex_count(); ++v) {
      const double d = double((out.positions[v] - h.mesh.positions[v]).norm());
      worst = std::max(worst, d);
      moved += d > 1e-4 ? 1 : 0;
    }
    std::printf("[%s, %s] rest: %zu vertices moved by more than 1e-4 mm, at most %.2e mm\n", what.c_str(),
                lid_method_name(m), moved, worst);
    EXPECT_LE(worst, 1e-4) << what << ", " << lid_method_name(m);
    if (m != LidMethod::palpebra) continue;
    const PenetrationGrid g = penetration_grid(*e, {-30, 0, 30}, {-35, 0, 25}, {0, 0.5, 1});
    EXPECT_EQ(g.max_depth_mm, 0.0) << what << ": at yaw " << g.worst_yaw_deg << " pitch " << g.worst_pitch_deg
                                   << " blink " << g.worst_blink;
    // The same per vertex, from the definition: d_now − min(0, d_rest) ≥ 0.
    double worst_vs_rest = 1e9;
    for (int side = 0; side < 2; ++side) {
      const EyeRig& eye = h.rig.eyes[side];
      const std::vector<uint32_t> set = clearance_vertices(h.mesh, eye);
      for (double yaw : {-30.0, 30.0})
        for (double blink : {0.0, 1.0}) {
          LidState s;
          s.gaze = Gaze::both(yaw, -35);
          s.blink = {blink, blink};
          e->pose(s, out);
          const Vec3 gz = eye_gaze_direction(eye.eyeball, s.gaze.eye[side]);
          for (uint32_t v : set) {
            const double now = eyeball_signed_distance(eye.eyeball, gz, out.positions[v]);
            const double rest = eyeball_signed_distance(eye.eyeball, eye.eyeball.primary_direction, h.mesh.positions[v]);
            worst_vs_rest = std::min(worst_vs_rest, now - std::min(0.0, rest));
          }
        }
    }
    EXPECT_GE(worst_vs_rest, -1e-4) << what;
  }
}

}  // namespace

TEST(RestIsInput, BuiltinHeadEveryMethod) {
  const Head h = make_builtin_head();
  expect_rest_is_input(h, "built-in");
}

// The built-in head written in centimetres and read back with --units cm, then
// auto-rigged: the loaded mesh is the input.
TEST(RestIsInput, BuiltinHeadInCentimetresEveryMethod) {
  Mesh cm = make_builtin_head().mesh;
  for (Vec3& p : cm.positions) p *= 0.1f;
  cm.normals.clear();
  test::TempDir dir("rest_is_input_cm");
  ASSERT_TRUE(io::save_mesh(cm, dir / "builtin_cm.obj").ok());
  io::MeshLoadOptions o;
  o.units = io::Units::cm;
  auto mesh = io::load_mesh(dir / "builtin_cm.obj", o);
  ASSERT_TRUE(mesh.ok()) << mesh.error().message;
  Head h{std::move(*mesh), {}};
  auto rig = auto_rig(h.mesh);
  ASSERT_TRUE(rig.ok()) << rig.error().message;
  h.rig = *rig;
  expect_rest_is_input(h, "built-in in cm");
}

TEST(RestIsInput, IctEveryMethod) {
  if (!std::filesystem::exists(test::kIctHead))
    GTEST_SKIP() << "ICT-FaceKit head not found at " << test::kIctHead << " (../shared absent)";
  const Head* h = test::rigged_ict_head();
  ASSERT_NE(h, nullptr);
  // The scan's skin does rest inside its globe: the case this contract is about.
  size_t inside = 0;
  double deepest = 0;
  for (const EyeRig& eye : h->rig.eyes)
    for (uint32_t v : clearance_vertices(h->mesh, eye)) {
      const double d = eyeball_signed_distance(eye.eyeball, eye.eyeball.primary_direction, h->mesh.positions[v]);
      if (d < 0) ++inside, deepest = std::min(deepest, d);
    }
  std::printf("[ICT] skin inside the globe at rest: %zu vertices, deepest %.2f mm\n", inside, -deepest);
  EXPECT_GT(inside, 0u);
  expect_rest_is_input(*h, "ICT");
}
