// The built-in head: the coarse skin grid, the fine lid patches, the globes, and
// the rig that names them (see builtin_head.hpp).
//
// Built for the head's left half (+X) and mirrored (x -> −x, triangle winding
// reversed), so the two eyes are exact mirror images; vertices on the
// mid-sagittal plane are shared by both halves.
#include "palpebra/head/builtin_head.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "eye_region_patch.hpp"
#include "eyeball_mesh.hpp"
#include "skin_grid.hpp"

namespace palpebra {

namespace {

constexpr float kHalfInterpupillaryMm = 31.5f;  // IPD 63 mm

Eyeball left_eyeball() {
  Eyeball e;
  e.side = Side::left;
  e.centre = Vec3(kHalfInterpupillaryMm, 0.f, 0.f);
  e.primary_direction = Vec3::UnitZ();
  e.up = Vec3::UnitY();
  return e;
}

Vec3 mirrored(const Vec3& p) { return Vec3(-p.x(), p.y(), p.z()); }

// Cylindrical skin UVs about the vertical axis: u = azimuth from the back,
// v = height from the neck cut.
Vec2 skin_uv(const Vec3& p) {
  const float u = 0.5f + float(std::atan2(p.x(), p.z() + 70.f) / (2 * kPi));
  const float v = (p.y() + 180.f) / 300.f;
  return {u, v};
}

}  // namespace

Head make_builtin_head(const BuiltinHeadOptions& options) {
  const float lid_edge = std::clamp(options.lid_edge_mm, 0.2f, 3.0f);
  const Eyeball eye_l = left_eyeball();

  // Left half of the skin: grid, lid patch, zipper.
  const detail::EyeRegionPatch patch = detail::make_eye_region_patch(eye_l, lid_edge);
  size_t grid_count = 0;
  detail::HalfSkin half = detail::make_half_skin(patch.positions, patch.outer_ring, grid_count);
  const uint32_t patch_base = static_cast<uint32_t>(grid_count);
  for (const Triangle& t : patch.triangles)
    half.triangles.push_back({t[0] + patch_base, t[1] + patch_base, t[2] + patch_base});

  // Mirror: the right half reuses the mid-sagittal vertices.
  Head head;
  Mesh& m = head.mesh;
  const uint16_t skin_part = m.add_part("skin", PartKind::skin);
  m.positions = half.positions;
  std::vector<uint32_t> mirror(half.positions.size());
  for (uint32_t v = 0; v < half.positions.size(); ++v) {
    if (half.positions[v].x() == 0.f) {
      mirror[v] = v;
    } else {
      mirror[v] = static_cast<uint32_t>(m.positions.size());
      m.positions.push_back(mirrored(half.positions[v]));
    }
  }
  for (const Triangle& t : half.triangles) m.triangles.push_back(t);
  for (const Triangle& t : half.triangles) m.triangles.push_back({mirror[t[2]], mirror[t[1]], mirror[t[0]]});
  m.triangle_part.assign(m.triangles.size(), skin_part);
  m.uvs.resize(m.positions.size());
  for (size_t v = 0; v < m.positions.size(); ++v) m.uvs[v] = skin_uv(m.positions[v]);

  // Globes: the left one built, the right one its mirror.
  const Mesh globe_l = detail::make_eyeball_mesh(eye_l);
  Mesh globe_r = globe_l;
  for (Vec3& p : globe_r.positions) p = mirrored(p);
  for (Triangle& t : globe_r.triangles) std::swap(t[1], t[2]);
  for (Part& p : globe_r.parts) {
    const size_t at = p.name.rfind("_left");
    p.name = p.name.substr(0, at) + "_right";
  }
  const uint32_t globe_l_base = append_mesh(m, globe_l);
  const uint32_t globe_r_base = append_mesh(m, globe_r);

  // Rig.
  EyeRig& L = head.rig[Side::left];
  EyeRig& R = head.rig[Side::right];
  L.eyeball = eye_l;
  R.eyeball = eye_l;
  R.eyeball.side = Side::right;
  R.eyeball.centre = mirrored(eye_l.centre);
  for (uint32_t v = 0; v < globe_l.positions.size(); ++v) {
    L.eyeball.vertices.push_back(globe_l_base + v);
    R.eyeball.vertices.push_back(globe_r_base + v);
  }
  auto to_half = [&](const std::vector<uint32_t>& rows, std::vector<uint32_t>& left, std::vector<uint32_t>& right) {
    for (uint32_t v : rows) {
      left.push_back(patch_base + v);
      right.push_back(mirror[patch_base + v]);
    }
  };
  to_half(patch.upper_margin, L.upper_margin, R.upper_margin);
  to_half(patch.lower_margin, L.lower_margin, R.lower_margin);
  to_half(patch.upper_crease, L.upper_crease, R.upper_crease);

  compute_normals(m);
  return head;
}

}  // namespace palpebra
