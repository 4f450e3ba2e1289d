// The globe's meshes: sclera, iris, pupil and cornea (see eyeball.hpp for the
// body: sclera sphere joined with the corneal cap).
#include "eyeball_mesh.hpp"

#include <cmath>
#include <string>

namespace palpebra::detail {

namespace {

constexpr int kSegments = 48;  // around the optical axis

Vec2 disk_uv(float x, float y) { return {0.5f + x / (2 * kIrisRadiusMm), 0.5f + y / (2 * kIrisRadiusMm)}; }

// Rings r = 0..n_rings-1 of kSegments vertices each (s counter-clockwise seen
// from +Z). Unflipped, (a, b, c) is counter-clockwise seen from +Z when the rings
// shrink toward the axis; flipped when they grow away from it.
void grid_triangles(Mesh& m, uint32_t first, int n_rings, uint16_t part, bool flip) {
  for (int r = 0; r + 1 < n_rings; ++r)
    for (int s = 0; s < kSegments; ++s) {
      const int s1 = (s + 1) % kSegments;
      uint32_t a = first + r * kSegments + s, b = first + r * kSegments + s1;
      uint32_t c = first + (r + 1) * kSegments + s1, d = first + (r + 1) * kSegments + s;
      if (flip) {
        m.triangles.push_back({a, c, b});
        m.triangles.push_back({a, d, c});
      } else {
        m.triangles.push_back({a, b, c});
        m.triangles.push_back({a, c, d});
      }
      m.triangle_part.push_back(part);
      m.triangle_part.push_back(part);
    }
}

// Fan from a centre vertex to the ring starting at `ring`.
void fan(Mesh& m, uint32_t centre, uint32_t ring, uint16_t part, bool flip) {
  for (int s = 0; s < kSegments; ++s) {
    uint32_t a = ring + s, b = ring + (s + 1) % kSegments;
    m.triangles.push_back(flip ? Triangle{centre, b, a} : Triangle{centre, a, b});
    m.triangle_part.push_back(part);
  }
}

}  // namespace

Mesh make_eyeball_mesh(const Eyeball& eye) {
  Mesh m;
  const std::string side = side_name(eye.side);
  const uint16_t p_sclera = m.add_part("sclera_" + side, PartKind::sclera);
  const uint16_t p_iris = m.add_part("iris_" + side, PartKind::iris);
  const uint16_t p_pupil = m.add_part("pupil_" + side, PartKind::pupil);
  const uint16_t p_cornea = m.add_part("cornea_" + side, PartKind::cornea);
  const Vec3 c = eye.centre;
  const float R = eye.radius_mm;
  const float h = 0.5f * eye.cornea_diameter_mm;
  const float limbus_z = eye.limbus_depth_mm();
  const double two_pi = 2 * kPi;
  auto push = [&](const Vec3& p, const Vec2& uv) {
    m.positions.push_back(p);
    m.uvs.push_back(uv);
    return static_cast<uint32_t>(m.positions.size() - 1);
  };

  // Sclera: polar angle from the front pole, from the limbus to the back pole.
  {
    const double g0 = std::asin(h / R);
    // Dense near the limbus (seen between the lids), sparse at the back.
    const int rings = 16;
    const uint32_t first = static_cast<uint32_t>(m.positions.size());
    for (int r = 0; r < rings; ++r) {
      const double t = double(r) / rings;
      const double g = g0 + (kPi - g0) * t * (0.6 + 0.4 * t);
      for (int s = 0; s < kSegments; ++s) {
        const double a = two_pi * s / kSegments;
        const Vec3 p = c + R * Vec3(float(std::sin(g) * std::cos(a)), float(std::sin(g) * std::sin(a)), float(std::cos(g)));
        push(p, Vec2(float(s) / kSegments, float(g / kPi)));
      }
    }
    const uint32_t pole = push(c - R * Vec3::UnitZ(), Vec2(0.5f, 1.f));
    // Rings grow away from the front pole: flipped faces outward.
    grid_triangles(m, first, rings, p_sclera, true);
    fan(m, pole, first + (rings - 1) * kSegments, p_sclera, true);
  }

  // Iris: a shallow cone, highest at the pupil, its rim inside the sclera sphere.
  auto iris_z = [&](float r) { return limbus_z - 0.35f + 0.25f * (1.f - r / kIrisRadiusMm); };
  {
    const int rings = 9;
    const float r0 = kPupilRadiusMm - 0.15f;
    const uint32_t first = static_cast<uint32_t>(m.positions.size());
    for (int r = 0; r < rings; ++r) {
      const float rr = r0 + (kIrisRadiusMm - r0) * r / (rings - 1);
      for (int s = 0; s < kSegments; ++s) {
        const double a = two_pi * s / kSegments;
        const float x = rr * float(std::cos(a)), y = rr * float(std::sin(a));
        push(c + Vec3(x, y, iris_z(rr)), disk_uv(x, y));
      }
    }
    // Rings grow away from the axis: flipped faces +Z.
    grid_triangles(m, first, rings, p_iris, true);
  }

  // Pupil: a disk just in front of the iris.
  {
    const float z = iris_z(kPupilRadiusMm) + 0.05f;
    const uint32_t centre = push(c + Vec3(0, 0, z), disk_uv(0, 0));
    const uint32_t first = static_cast<uint32_t>(m.positions.size());
    for (int s = 0; s < kSegments; ++s) {
      const double a = two_pi * s / kSegments;
      const float x = kPupilRadiusMm * float(std::cos(a)), y = kPupilRadiusMm * float(std::sin(a));
      push(c + Vec3(x, y, z), disk_uv(x, y));
    }
    fan(m, centre, first, p_pupil, false);
  }

  // Cornea: the cap of the cornea sphere beyond the limbus plane.
  {
    const float rc = eye.cornea_radius_mm;
    const float cz = limbus_z - std::sqrt(rc * rc - h * h);  // cornea sphere centre on the axis
    const double g0 = std::asin(h / rc);
    const int rings = 9;
    const uint32_t apex = push(c + Vec3(0, 0, cz + rc), disk_uv(0, 0));
    const uint32_t first = static_cast<uint32_t>(m.positions.size());
    for (int r = 1; r <= rings; ++r) {
      const double g = g0 * r / rings;
      for (int s = 0; s < kSegments; ++s) {
        const double a = two_pi * s / kSegments;
        const float x = rc * float(std::sin(g) * std::cos(a)), y = rc * float(std::sin(g) * std::sin(a));
        push(c + Vec3(x, y, cz + rc * float(std::cos(g))), disk_uv(x, y));
      }
    }
    fan(m, apex, first, p_cornea, false);
    grid_triangles(m, first, rings, p_cornea, true);
  }
  return m;
}

}  // namespace palpebra::detail
