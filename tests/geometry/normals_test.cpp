// Vertex normals: full recomputation and the changed-subset update agree.
#include <gtest/gtest.h>

#include <cmath>

#include "palpebra/geometry/mesh.hpp"

using namespace palpebra;

namespace {
Mesh grid(int n) {
  Mesh m;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) m.positions.emplace_back(float(i), float(j), 0.f);
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      uint32_t a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      m.triangles.push_back({a, b, d});
      m.triangles.push_back({a, d, c});
    }
  return m;
}
}  // namespace

// Contract: recomputing normals for a changed subset gives the same normals as a
// full recomputation, and leaves the normals of untouched vertices alone.
TEST(Normals, SubsetUpdateMatchesFullRecompute) {
  Mesh m = grid(10);
  compute_normals(m);
  for (const Vec3& n : m.normals) EXPECT_NEAR(n.z(), 1.f, 1e-6f);
  std::vector<uint32_t> moving = {60, 61, 62};
  const NormalUpdate u = make_normal_update(m, moving);
  for (uint32_t v : moving) m.positions[v].z() += 0.7f;
  update_normals(m, u);
  Mesh full = m;
  compute_normals(full);
  for (size_t v = 0; v < m.positions.size(); ++v)
    EXPECT_LT((m.normals[v] - full.normals[v]).norm(), 1e-5f) << v;
  // The update refreshes only the moving vertices and their one-ring.
  EXPECT_LT(u.vertices.size(), 20u);
}

// Contract: every normal is finite and of unit length whatever the mesh's scale,
// up to the ends of the float range the loaders accept. A triangle 2e38 across
// overflows a float cross product (found by fuzzing OBJ); one 1.2e-11 across
// makes its squared length a denormal that loses precision.
TEST(Normals, UnitAndFiniteAtBothEndsOfTheFloatRange) {
  for (float size : {2e38f, 1e30f, 1.f, 1.2e-11f, 1e-30f}) {
    Mesh m;
    m.positions = {Vec3(0, 0, 0), Vec3(size, 0, 0), Vec3(0, size, size)};
    m.triangles = {{0, 1, 2}};
    compute_normals(m);
    for (const Vec3& n : m.normals) {
      ASSERT_TRUE(std::isfinite(n.x()) && std::isfinite(n.y()) && std::isfinite(n.z())) << size;
      EXPECT_NEAR(n.norm(), 1.f, 1e-5f) << size;
      EXPECT_NEAR(n.y(), -std::sqrt(0.5f), 1e-5f) << size;  // (1,0,0) x (0,1,1) = (0,-1,1)
    }
  }
}

// Contract: the blocked refresh (blocks of at most kMaxBlockVertices local
// vertices, a refreshed vertex with all its triangles in its block) gives the
// full recomputation's normals when the region spans many blocks, and a vertex
// with more neighbours than a block holds falls back to the triangle lists,
// with the same normals.
TEST(Normals, BlockedRefreshOverManyBlocksAndHighValenceFallbackMatchFullRecompute) {
  Mesh m = grid(120);  // 14,641 vertices
  std::vector<uint32_t> moving;
  for (uint32_t v = 0; v < m.positions.size(); v += 2) moving.push_back(v);
  const NormalUpdate u = make_normal_update(m, moving);
  ASSERT_GT(u.blocks.size(), 3u);
  for (const NormalUpdate::Block& b : u.blocks) EXPECT_LE(b.vertex_count, NormalUpdate::kMaxBlockVertices);
  compute_normals(m);
  for (uint32_t v : moving) m.positions[v].z() += 0.3f * std::sin(0.37f * float(v));
  update_normals(m, u);
  Mesh full = m;
  compute_normals(full);
  for (size_t v = 0; v < m.positions.size(); ++v) ASSERT_LT((m.normals[v] - full.normals[v]).norm(), 1e-5f) << v;

  // A fan of 3,000 triangles around one apex: its one-ring exceeds any block.
  Mesh fan;
  const uint32_t n = 3000;
  fan.positions.emplace_back(0.f, 0.f, 1.f);
  for (uint32_t i = 0; i < n; ++i) {
    const float a = 6.2831853f * float(i) / float(n);
    fan.positions.emplace_back(std::cos(a), std::sin(a), 0.f);
  }
  for (uint32_t i = 0; i < n; ++i) fan.triangles.push_back({0, 1 + i, 1 + (i + 1) % n});
  compute_normals(fan);
  const std::vector<uint32_t> apex = {0};
  const NormalUpdate f = make_normal_update(fan, apex);
  EXPECT_TRUE(f.blocks.empty());
  fan.positions[0].z() = 2.f;
  update_normals(fan, f);
  Mesh fan_full = fan;
  compute_normals(fan_full);
  for (size_t v = 0; v < fan.positions.size(); ++v) ASSERT_LT((fan.normals[v] - fan_full.normals[v]).norm(), 1e-5f) << v;
}

TEST(MeshValidation, ReportsOutOfRangeIndicesAndNonFiniteCoordinates) {
  Mesh m = grid(2);
  EXPECT_EQ(error_message(validate_mesh(m)), "");
  m.triangles.push_back({0, 1, 99});
  EXPECT_NE(error_message(validate_mesh(m)).find("vertex 99"), std::string::npos);
  m.triangles.pop_back();
  m.positions[3].x() = std::nanf("");
  EXPECT_NE(error_message(validate_mesh(m)).find("vertex 3"), std::string::npos);
}
