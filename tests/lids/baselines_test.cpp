// The bench baselines (dense_blendshapes.hpp, naive_waters.hpp) compute what
// they claim, so that `palpebra bench` compares like with like.
#include <gtest/gtest.h>

#include <cmath>

#include "baselines/dense_blendshapes.hpp"
#include "palpebra/lids/eyelid_engine.hpp"
#include "baselines/naive_waters.hpp"
#include "test_head.hpp"

using namespace palpebra;

namespace {

Mesh small_mesh(float shift) {
  Mesh m;
  m.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 2)};
  for (auto& p : m.positions) p += Vec3(shift, 2 * shift, -shift);
  m.triangles = {{0, 1, 2}, {1, 3, 2}};
  return m;
}

// Contract: P = P0 + Σ w_i·D_i with D_i = target_i − neutral, over every vertex.
TEST(DenseBlendshapes, EvaluatesTheWeightedSumOfDeltasOverEveryVertex) {
  const Mesh neutral = small_mesh(0);
  const std::vector<Mesh> targets = {small_mesh(1), small_mesh(-0.5f)};
  const std::vector<std::string> names = {"a", "b"};
  auto s = make_dense_blendshapes(neutral, targets, names);
  ASSERT_TRUE(s) << s.error().message;
  std::vector<float> out(3 * neutral.vertex_count());
  const std::vector<float> zero = {0, 0}, one_a = {1, 0}, mix = {0.25f, 0.5f};
  evaluate_dense_blendshapes(*s, zero, out);
  for (size_t v = 0; v < neutral.vertex_count(); ++v)
    for (int c = 0; c < 3; ++c) EXPECT_EQ(out[3 * v + c], neutral.positions[v][c]) << "zero weights give the neutral";
  evaluate_dense_blendshapes(*s, one_a, out);
  for (size_t v = 0; v < neutral.vertex_count(); ++v)
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(out[3 * v + c], targets[0].positions[v][c], 1e-6) << "w = 1 gives the target";
  evaluate_dense_blendshapes(*s, mix, out);
  for (size_t v = 0; v < neutral.vertex_count(); ++v)
    for (int c = 0; c < 3; ++c) {
      const double p0 = neutral.positions[v][c];
      const double want = p0 + 0.25 * (targets[0].positions[v][c] - p0) + 0.5 * (targets[1].positions[v][c] - p0);
      EXPECT_NEAR(out[3 * v + c], want, 1e-6);
    }
}

// Contract: a target whose vertex count differs from the neutral's is an error naming it.
TEST(DenseBlendshapes, TargetWithOtherTopologyIsAnErrorNamingIt) {
  Mesh bad = small_mesh(1);
  bad.positions.pop_back();
  const std::vector<Mesh> targets = {small_mesh(1), bad};
  const std::vector<std::string> names = {"eyeBlink_L", "eyeLookUp_L"};
  auto s = make_dense_blendshapes(small_mesh(0), targets, names);
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().message.find("eyeLookUp_L"), std::string::npos) << s.error().message;
}

// Contract (thesis eqs. 3.1-3.3): the naive loop over every vertex moves the
// lid margins as the waters-linear method's precomputed influence sets do (no
// blink, so neither closure nor globe contact runs; the method also blends the
// two lids' fields beyond the canthi, which Waters' plain loop does not, so the
// margins' middles are compared), lifts both lids when the eyes look up, and
// leaves the skin far from the eyes at rest; zero contraction moves nothing.
TEST(NaiveWaters, MovesTheLidMarginsAsTheWatersLinearMethod) {
  const Head& head = test::test_head();
  auto naive = make_naive_waters(head);
  ASSERT_TRUE(naive) << naive.error().message;
  auto engine = EyelidEngine::create(head, LidMethod::waters_linear);
  ASSERT_TRUE(engine) << engine.error().message;
  Mesh out = head.mesh;
  apply_naive_waters(*naive, head.mesh, {{{0, 0}, {0, 0}}}, out);
  for (size_t v = 0; v < out.vertex_count(); ++v) ASSERT_EQ(out.positions[v], head.mesh.positions[v]) << v;

  LidState s;
  s.gaze = Gaze::both(0, 20);  // looking up: both lids lifted
  std::array<std::array<double, 2>, 2> k;
  for (int e = 0; e < 2; ++e) k[e] = engine->contractions(Side(e), 20);
  apply_naive_waters(*naive, head.mesh, k, out);
  Mesh posed = head.mesh;
  engine->pose(s, posed);
  for (int e = 0; e < 2; ++e)
    for (const auto* margin : {&head.rig.eyes[e].upper_margin, &head.rig.eyes[e].lower_margin}) {
      const uint32_t v = (*margin)[margin->size() / 2];
      const Vec3 d_naive = out.positions[v] - head.mesh.positions[v];
      const Vec3 d_engine = posed.positions[v] - head.mesh.positions[v];
      EXPECT_GT(d_naive.y(), 0.1f) << "eye " << e << ": looking up lifts the lid margin";
      EXPECT_LT((d_naive - d_engine).norm(), 0.05f * d_engine.norm() + 1e-3f)
          << "eye " << e << ", margin middle vertex " << v;
    }
  // The chin (lowest skin vertices) is far outside every muscle's zone.
  size_t lowest = 0;
  for (size_t v = 0; v < out.vertex_count(); ++v)
    if (head.mesh.positions[v].y() < head.mesh.positions[lowest].y()) lowest = v;
  EXPECT_EQ(out.positions[lowest], head.mesh.positions[lowest]);
}

}  // namespace
