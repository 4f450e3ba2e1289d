// Helpers for the io tests: a small multi-part mesh, temporary folders, comparisons.
#pragma once

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <string>

#include "palpebra/geometry/mesh.hpp"

namespace palpebra::test {

// The mesh with only the triangles for which keep(triangle index) holds (same
// vertices and parts): to remove an eye, the lashes or every non-skin part.
template <class Keep>
Mesh keep_triangles(const Mesh& mesh, Keep&& keep) {
  Mesh out = mesh;
  out.triangles.clear();
  out.triangle_part.clear();
  out.corner_uvs.clear();
  for (size_t f = 0; f < mesh.triangles.size(); ++f)
    if (keep(f)) {
      out.triangles.push_back(mesh.triangles[f]);
      out.triangle_part.push_back(mesh.part_of(f));
      if (!mesh.corner_uvs.empty())
        for (int c = 0; c < 3; ++c) out.corner_uvs.push_back(mesh.corner_uvs[3 * f + size_t(c)]);
    }
  return out;
}

// A mesh with four parts of different kinds: a skin quad grid, a closed sclera
// octahedron, an iris cap, and a part whose name gives no kind ("Widget", kind
// lashes) so only an explicit kind record can round-trip it. Coordinates are not
// round numbers, so float formatting is exercised.
inline Mesh make_parts_mesh() {
  Mesh m;
  const uint16_t skin = m.add_part("M_Face", PartKind::skin);
  const uint16_t sclera = m.add_part("M_ScleraLeft", PartKind::sclera);
  const uint16_t iris = m.add_part("M_IrisLeft", PartKind::iris);
  const uint16_t widget = m.add_part("Widget part", PartKind::lashes);
  auto add = [&](Vec3 p, Vec2 uv) {
    m.positions.push_back(p);
    m.uvs.push_back(uv);
    return static_cast<uint32_t>(m.positions.size() - 1);
  };
  // 3 x 3 grid of skin vertices, 8 triangles.
  for (int j = 0; j < 3; ++j)
    for (int i = 0; i < 3; ++i)
      add(Vec3(-10.1234567f + 10.5f * i, -7.654321f + 9.87f * j, 95.0f + 0.333f * i * j), Vec2(i / 2.0f, j / 2.0f));
  for (int j = 0; j < 2; ++j)
    for (int i = 0; i < 2; ++i) {
      uint32_t a = j * 3 + i, b = a + 1, c = a + 3, d = c + 1;
      m.triangles.push_back({a, b, d});
      m.triangle_part.push_back(skin);
      m.triangles.push_back({a, d, c});
      m.triangle_part.push_back(skin);
    }
  // Octahedron "sclera", radius 12 mm around (31.2, 36.0, 79.8).
  const Vec3 c(31.2f, 36.0f, 79.8f);
  const uint32_t o = add(c + Vec3(12, 0, 0), Vec2(0.1f, 0.2f));
  add(c + Vec3(-12, 0, 0), Vec2(0.3f, 0.2f));
  add(c + Vec3(0, 12, 0), Vec2(0.5f, 0.2f));
  add(c + Vec3(0, -12, 0), Vec2(0.7f, 0.2f));
  add(c + Vec3(0, 0, 12), Vec2(0.9f, 0.2f));
  add(c + Vec3(0, 0, -12), Vec2(0.2f, 0.8f));
  const int faces[8][3] = {{0, 2, 4}, {2, 1, 4}, {1, 3, 4}, {3, 0, 4}, {2, 0, 5}, {1, 2, 5}, {3, 1, 5}, {0, 3, 5}};
  for (auto& f : faces) {
    m.triangles.push_back({o + f[0], o + f[1], o + f[2]});
    m.triangle_part.push_back(sclera);
  }
  // Iris: a triangle fan in front; shares the octahedron's front vertex (welded
  // across parts, as in a scan).
  const uint32_t front = o + 4;
  const uint32_t r0 = add(c + Vec3(3, 0, 11.5f), Vec2(0.4f, 0.4f));
  const uint32_t r1 = add(c + Vec3(0, 3, 11.5f), Vec2(0.6f, 0.4f));
  const uint32_t r2 = add(c + Vec3(-3, -2, 11.5f), Vec2(0.5f, 0.6f));
  m.triangles.push_back({front, r0, r1});
  m.triangle_part.push_back(iris);
  m.triangles.push_back({front, r1, r2});
  m.triangle_part.push_back(iris);
  // Widget: one triangle.
  const uint32_t w0 = add(Vec3(1e-3f, 52.0f, -3.25f), Vec2(0, 0));
  const uint32_t w1 = add(Vec3(5.5f, 52.0f, -3.25f), Vec2(1, 0));
  const uint32_t w2 = add(Vec3(1e-3f, 52.0f + 7, 1.0f / 3.0f), Vec2(0, 1));
  m.triangles.push_back({w0, w1, w2});
  m.triangle_part.push_back(widget);
  compute_normals(m);
  return m;
}

// A fresh, empty folder under the build tree, removed when the object dies.
struct TempDir {
  std::filesystem::path path;
  explicit TempDir(const std::string& name) {
    path = std::filesystem::path(PALPEBRA_BINARY_DIR) / "test-tmp" / name;
    std::filesystem::remove_all(path);
    std::filesystem::create_directories(path);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
  std::filesystem::path operator/(const std::string& f) const { return path / f; }
  // Names of the files in the folder (to check that nothing was left behind).
  std::set<std::string> files() const {
    std::set<std::string> out;
    for (auto& e : std::filesystem::directory_iterator(path)) out.insert(e.path().filename().string());
    return out;
  }
};

inline void write_text(const std::filesystem::path& p, const std::string& s) {
  std::ofstream out(p, std::ios::binary);
  out << s;
}

// Per part name: kind and the set of triangles as position triples (so meshes
// whose vertex numbering differs can be compared), with positions to `tol_mm`.
inline void expect_same_geometry_per_part(const Mesh& a, const Mesh& b, float tol_mm) {
  ASSERT_EQ(a.triangle_count(), b.triangle_count());
  std::map<std::string, std::vector<size_t>> ta, tb;
  for (size_t f = 0; f < a.triangle_count(); ++f) ta[a.parts[a.part_of(f)].name].push_back(f);
  for (size_t f = 0; f < b.triangle_count(); ++f) tb[b.parts[b.part_of(f)].name].push_back(f);
  ASSERT_EQ(ta.size(), tb.size());
  for (auto& [name, fa] : ta) {
    ASSERT_TRUE(tb.count(name)) << "part " << name << " lost";
    const auto& fb = tb[name];
    ASSERT_EQ(fa.size(), fb.size()) << name;
    EXPECT_EQ(a.parts[a.find_part(name)].kind, b.parts[b.find_part(name)].kind) << name;
    for (size_t i = 0; i < fa.size(); ++i)
      for (int k = 0; k < 3; ++k) {
        const Vec3 pa = a.positions[a.triangles[fa[i]][k]], pb = b.positions[b.triangles[fb[i]][k]];
        EXPECT_LE((pa - pb).norm(), tol_mm) << name << " triangle " << i << " corner " << k;
      }
  }
}

}  // namespace palpebra::test
