// Folds counted as flipped triangles (flipped_triangles.hpp): a triangle whose
// normal turned more than 90° from rest. A rigid motion flips none; turning one
// triangle inside out flips exactly it; a degenerate triangle has no normal and
// does not count.
#include <gtest/gtest.h>

#include <cmath>

#include "palpebra/evaluation/flipped_triangles.hpp"

using namespace palpebra;

namespace {
Mesh two_triangles() {
  Mesh m;
  m.positions = {Vec3(0, 0, 0), Vec3(1, 0, 0), Vec3(0, 1, 0), Vec3(1, 1, 0), Vec3(2, 0, 0)};
  m.triangles = {{0, 1, 2}, {1, 3, 2}};
  return m;
}
}  // namespace

TEST(FlippedTriangles, RigidMotionFlipsNone) {
  const Mesh rest = two_triangles();
  Mesh posed = rest;
  const float c = std::cos(2.5f), s = std::sin(2.5f);  // 143° about z, then shifted
  for (Vec3& p : posed.positions) p = Vec3(c * p.x() - s * p.y() + 3, s * p.x() + c * p.y(), p.z() - 1);
  EXPECT_EQ(count_flipped_triangles(rest, posed), 0u);
  EXPECT_EQ(count_flipped_triangles(rest, rest), 0u);
}

TEST(FlippedTriangles, FoldingOneTriangleOverItsEdgeFlipsExactlyIt) {
  const Mesh rest = two_triangles();
  Mesh posed = rest;
  posed.positions[3] = Vec3(0.2f, 0.2f, 0.1f);  // vertex 3 folded across the shared edge 1-2
  EXPECT_EQ(count_flipped_triangles(rest, posed), 1u);
  // Turned by 80° about the shared edge's line is not a flip (< 90°).
  Mesh tilted = rest;
  tilted.positions[3] = Vec3(0.5f + 0.5f * std::cos(1.396f), 0.5f + 0.5f * std::cos(1.396f), 0.7071f * std::sin(1.396f));
  EXPECT_EQ(count_flipped_triangles(rest, tilted), 0u);
}

TEST(FlippedTriangles, DegenerateTrianglesDoNotCount) {
  const Mesh rest = two_triangles();
  Mesh posed = rest;
  posed.positions[3] = posed.positions[1];  // triangle 1 collapses to an edge
  EXPECT_EQ(count_flipped_triangles(rest, posed), 0u);
}
