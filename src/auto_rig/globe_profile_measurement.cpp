// A globe's radial profile by ray casting from its centre (see
// palpebra/auto_rig/globe_profile_measurement.hpp).
#include "palpebra/auto_rig/globe_profile_measurement.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace palpebra {

namespace {

constexpr int kAzimuths = 48;

struct Tri {
  Vec3 a, e1, e2;     // relative to the eye's centre
  Vec3 direction;     // unit direction of the centroid
  float cos_reach;    // rays at a larger angle from `direction` miss it
};

// Möller–Trumbore from the origin along unit d: the hit distance, or -1.
float hit(const Tri& t, const Vec3& d) {
  const Vec3 p = d.cross(t.e2);
  const float det = t.e1.dot(p);
  if (std::abs(det) < 1e-12f) return -1;
  const float inv = 1.f / det;
  const Vec3 s = -t.a;
  const float u = s.dot(p) * inv;
  if (u < -1e-5f || u > 1 + 1e-5f) return -1;
  const Vec3 q = s.cross(t.e1);
  const float v = d.dot(q) * inv;
  if (v < -1e-5f || u + v > 1 + 1e-5f) return -1;
  const float dist = t.e2.dot(q) * inv;
  return dist > 0 ? dist : -1;
}

}  // namespace

Result<GlobeProfileMeasurement> measure_globe_profile(const Mesh& mesh, const Eyeball& eye) {
  std::vector<char> in_eye(mesh.positions.size(), 0);
  for (uint32_t v : eye.vertices)
    if (v < in_eye.size()) in_eye[v] = 1;
  std::vector<Tri> tris;
  for (const Triangle& f : mesh.triangles) {
    if (f[0] >= in_eye.size() || f[1] >= in_eye.size() || f[2] >= in_eye.size()) continue;
    if (!in_eye[f[0]] || !in_eye[f[1]] || !in_eye[f[2]]) continue;
    Tri t;
    const Vec3 a = mesh.positions[f[0]] - eye.centre, b = mesh.positions[f[1]] - eye.centre,
               c = mesh.positions[f[2]] - eye.centre;
    t.a = a;
    t.e1 = b - a;
    t.e2 = c - a;
    const Vec3 m = (a + b + c) / 3.f;
    if (m.norm() < 1e-6f) continue;
    t.direction = m.normalized();
    float cos_reach = 1;
    for (const Vec3& p : {a, b, c}) {
      const float n = p.norm();
      cos_reach = std::min(cos_reach, n > 0 ? p.dot(t.direction) / n : -1.f);
    }
    t.cos_reach = cos_reach - 1e-4f;  // a little wider, for rounding
    tris.push_back(t);
  }
  if (tris.empty()) return Error{"globe profile: the eyeball has no triangles"};

  const Vec3 z = eye.optical_axis.normalized();
  Vec3 x = eye.up.cross(z);
  if (x.norm() < 1e-4f) x = Vec3::UnitX().cross(z);
  x.normalize();
  const Vec3 y = z.cross(x);
  GlobeProfileMeasurement out;
  constexpr int N = GlobeProfile::kSamples;
  std::array<float, N> r{};
  std::array<bool, N> measured{};
  for (int i = 0; i < N; ++i) {
    const double t = double(i) / (N - 1);
    const double theta = 2 * std::asin(t);
    const int azimuths = (i == 0 || i == N - 1) ? 1 : kAzimuths;
    float lo = std::numeric_limits<float>::infinity(), hi = 0;
    for (int j = 0; j < azimuths; ++j) {
      const double phi = 2 * kPi * j / azimuths;
      const Vec3 d = (float(std::cos(theta)) * z +
                      float(std::sin(theta)) * (float(std::cos(phi)) * x + float(std::sin(phi)) * y))
                         .normalized();
      float far = -1;
      for (const Tri& tri : tris)
        if (d.dot(tri.direction) >= tri.cos_reach) far = std::max(far, hit(tri, d));
      ++out.rays_cast;
      if (far <= 0) {
        ++out.rays_missed;
        continue;
      }
      lo = std::min(lo, far);
      hi = std::max(hi, far);
    }
    if (hi > 0) {
      r[size_t(i)] = hi;
      measured[size_t(i)] = true;
      out.max_azimuthal_spread_mm = std::max(out.max_azimuthal_spread_mm, hi - lo);
    }
  }
  // Fill unmeasured samples from their nearest measured neighbours.
  int first = -1;
  for (int i = 0; i < N; ++i)
    if (measured[size_t(i)]) {
      first = i;
      break;
    }
  if (first < 0) return Error{"globe profile: no ray from the centre hits the eyeball"};
  for (int i = 0; i < N; ++i) {
    if (measured[size_t(i)]) continue;
    int a = i - 1, b = i + 1;
    while (a >= 0 && !measured[size_t(a)]) --a;
    while (b < N && !measured[size_t(b)]) ++b;
    if (a < 0) r[size_t(i)] = r[size_t(b)];
    else if (b >= N) r[size_t(i)] = r[size_t(a)];
    else r[size_t(i)] = std::max(r[size_t(a)], r[size_t(b)]);
  }
  // Between samples the profile is linear in sin(θ/2); where a shell vertex
  // would stand out of it there (a bump between two sampled rays), raise the
  // two samples around it by that much, so every vertex lies within the profile.
  for (uint32_t v : eye.vertices) {
    if (v >= mesh.positions.size()) continue;
    const Vec3 q = mesh.positions[v] - eye.centre;
    const float len = q.norm();
    if (len <= 0) continue;
    const float t = std::sqrt(std::max(0.f, 0.5f * (1.f - q.dot(z) / len)));
    const float xs = std::min(t, 1.f) * float(N - 1);
    const int i = std::min(int(xs), N - 2);
    const float f = xs - float(i);
    const float deficit = len - (r[size_t(i)] + f * (r[size_t(i) + 1] - r[size_t(i)]));
    if (deficit > 0) {
      r[size_t(i)] += deficit;
      r[size_t(i) + 1] += deficit;
      ++out.samples_raised;
    }
  }
  out.profile.radius_mm = r;
  return out;
}

}  // namespace palpebra
