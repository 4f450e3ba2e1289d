// A stand-in head for renderer development: a skin height field with two eye
// openings whose lids rest on two modelled eyeballs, plus upper and lower lashes.
#include "test_scene.hpp"

#include <algorithm>
#include <cmath>

namespace palpebra::render {
namespace {

constexpr float kHalfIpd = 31.5f;   // interpupillary distance 63 mm (physiology.md)
constexpr float kMedial = 12.5f;    // eye centre to medial canthus, projected
constexpr float kLateral = 13.8f;   // eye centre to lateral canthus, projected
constexpr float kUpperHeight = 4.6f;
constexpr float kLowerHeight = 5.9f;
constexpr float kMedialY = -0.5f, kLateralY = 1.5f;  // lateral canthus sits higher

float smoothstep(float e0, float e1, float x) {
  const float t = std::clamp((x - e0) / (e1 - e0), 0.0f, 1.0f);
  return t * t * (3 - 2 * t);
}
float sq(float x) { return x * x; }

struct EyeShape {
  float cx;      // eye centre x
  float xm, xl;  // medial and lateral canthus x
  bool in_band(float x) const { return (x - xm) * (x - xl) < 0; }
  float t(float x) const { return (x - xm) / (xl - xm); }
  float canthus_y(float x) const { return kMedialY + (kLateralY - kMedialY) * std::clamp(t(x), 0.f, 1.f); }
  float upper(float x) const {
    if (!in_band(x)) return canthus_y(x);
    return canthus_y(x) + kUpperHeight * std::pow(std::sin(float(kPi) * t(x)), 0.75f);
  }
  float lower(float x) const {
    if (!in_band(x)) return canthus_y(x);
    return canthus_y(x) - kLowerHeight * std::pow(std::sin(float(kPi) * t(x)), 0.9f);
  }
  // Distance from the eye opening (0 on the margins), and whether above it.
  float opening_distance(float x, float y, bool* above) const {
    if (in_band(x)) {
      *above = y >= upper(x);
      return std::max({y - upper(x), lower(x) - y, 0.0f});
    }
    const float cxn = std::abs(x - xm) < std::abs(x - xl) ? xm : xl;
    const float cy = cxn == xm ? kMedialY : kLateralY;
    *above = y >= cy;
    return std::hypot(x - cxn, y - cy);
  }
};

const EyeShape kEyes[2] = {{kHalfIpd, kHalfIpd - kMedial, kHalfIpd + kLateral},
                           {-kHalfIpd, -kHalfIpd + kMedial, -kHalfIpd - kLateral}};

const EyeShape& nearest_eye(float x) { return x >= 0 ? kEyes[0] : kEyes[1]; }

// The rest surface the lids lie on: the globe (sclera sphere and corneal cap,
// primary gaze), continued smoothly beyond the globe's outline.
float globe_surface_z(const Eyeball& b, float x, float y) {
  const float r = std::hypot(x - b.centre.x(), y - b.centre.y());
  const float R = b.radius_mm + 0.05f;
  const float rc = std::min(r, R - 0.4f);
  float z = std::sqrt(R * R - rc * rc) - std::max(r - (R - 0.4f), 0.0f) * 0.8f;
  const float half_limbus = 0.5f * b.cornea_diameter_mm;
  if (r < half_limbus) {
    const float off = b.apex_distance_mm() - b.cornea_radius_mm;
    z = std::max(z, off + std::sqrt(sq(b.cornea_radius_mm) - r * r) + 0.05f);
  }
  return b.centre.z() + z;
}

float face_z(float x, float y) {
  const float ax = std::abs(x);
  float z = 17.0f - 0.0032f * x * x - (y > 0 ? 0.0018f : 0.0009f) * y * y;
  z += 4.5f * std::exp(-sq((y - 19) / 6)) * std::exp(-sq((ax - 30) / 22));              // brow ridge
  const float nose_sigma = 5.0f + 0.12f * std::max(-y, 0.0f);
  z += 24.0f * std::exp(-0.5f * sq(x / nose_sigma)) * smoothstep(8, -8, y) * smoothstep(-54, -42, y);  // nose
  z += 3.0f * std::exp(-(sq((ax - 38) / 14) + sq((y + 22) / 10)));                     // cheekbones
  z -= 7.0f * std::exp(-(sq((ax - kHalfIpd) / 17) + sq((y - 1) / 13)));                 // orbits
  z += 4.0f * std::exp(-sq((y + 70) / 5)) * std::exp(-sq(x / 22));                      // lips
  z -= 2.0f * std::exp(-sq((y + 70) / 1.0f)) * std::exp(-sq(x / 22));                   // mouth line
  z += 3.0f * std::exp(-sq((y + 98) / 9)) * std::exp(-sq(x / 20));                      // chin
  return z;
}

float skin_z(const std::array<Eyeball, 2>& balls, float x, float y) {
  const EyeShape& s = nearest_eye(x);
  const Eyeball& b = balls[x >= 0 ? 0 : 1];
  bool above = false;
  const float d = s.opening_distance(x, y, &above);
  // Lid: about 2 mm thick at the margin, a soft bulge over the globe, the
  // upper-lid crease about 8 mm above the margin.
  float lid = globe_surface_z(b, x, y) + 2.1f * smoothstep(0.0f, 0.9f, d) + 1.0f * smoothstep(2.0f, 8.0f, d);
  if (above && s.in_band(x)) lid -= 1.3f * std::exp(-sq((d - 8.5f) / 1.5f)) * std::sin(float(kPi) * s.t(x));
  const float q = std::hypot((x - s.cx) / 16.5f, (y - 0.5f) / 11.5f);
  const float w = smoothstep(0.95f, 1.75f, q);
  return std::max(lid + (face_z(x, y) - lid) * w, globe_surface_z(b, x, y) + 0.05f);
}

void columns(std::vector<float>& xs, float a, float b, float step) {
  const int n = std::max(1, int(std::ceil((b - a) / step)));
  for (int i = 0; i < n; ++i) xs.push_back(a + (b - a) * float(i) / float(n));
}

// Row offsets from a margin: k = 0 (margin) .. n (far edge), fine near the margin.
float row_offset(int k, int n, float span) {
  const float s = float(k) / float(n);
  const float a = std::min(0.35f * n / span, 1.0f);
  return span * (a * s + (1 - a) * std::pow(s, 2.0f));
}

float hash01(uint32_t i) {
  i ^= i >> 16; i *= 0x7feb352dU; i ^= i >> 15; i *= 0x846ca68bU; i ^= i >> 16;
  return float(i & 0xffffff) / float(0xffffff);
}

uint16_t part(Mesh& m, const char* name, PartKind kind) {
  const int p = m.find_part(name);
  return p >= 0 ? uint16_t(p) : m.add_part(name, kind);
}

void add_tri(Mesh& m, uint32_t a, uint32_t b, uint32_t c, uint16_t p) {
  m.triangles.push_back({a, b, c});
  m.triangle_part.push_back(p);
}

// One eyeball in primary position: sclera sphere outside the limbus, iris
// annulus in the limbus plane (slightly recessed toward the pupil), pupil disk,
// corneal cap. Returns its vertex indices.
std::vector<uint32_t> add_eyeball(Mesh& m, const Eyeball& b) {
  const uint32_t first = uint32_t(m.vertex_count());
  const int nphi = 72;
  const float R = b.radius_mm, half_limbus = 0.5f * b.cornea_diameter_mm;
  const float limbus_theta = std::asin(half_limbus / R);
  const float zl = b.limbus_depth_mm();
  auto ring_point = [&](float rho, float z, int j) -> Vec3 {
    const float phi = 2 * float(kPi) * float(j) / float(nphi);
    return b.centre + Vec3(rho * std::cos(phi), rho * std::sin(phi), z);
  };
  auto grid = [&](int rings, auto&& point, auto&& normal, uint16_t p, bool flip) {
    const uint32_t base = uint32_t(m.vertex_count());
    for (int i = 0; i <= rings; ++i)
      for (int j = 0; j <= nphi; ++j) {
        m.positions.push_back(point(i, j));
        m.normals.push_back(normal(i, j));
        m.uvs.push_back(Vec2(float(j) / nphi, float(i) / rings));
      }
    for (int i = 0; i < rings; ++i)
      for (int j = 0; j < nphi; ++j) {
        const uint32_t a = base + i * (nphi + 1) + j, c = a + nphi + 1;
        if (flip) { add_tri(m, a, a + 1, c + 1, p); add_tri(m, a, c + 1, c, p); }
        else { add_tri(m, a, c + 1, a + 1, p); add_tri(m, a, c, c + 1, p); }
      }
  };
  // sclera: theta from the limbus to nearly the back pole
  const int sr = 40;
  auto sclera_theta = [&](int i) { return limbus_theta + (float(kPi) - 0.02f - limbus_theta) * float(i) / sr; };
  grid(sr, [&](int i, int j) -> Vec3 { const float t = sclera_theta(i); return ring_point(R * std::sin(t), R * std::cos(t), j); },
       [&](int i, int j) -> Vec3 { const float t = sclera_theta(i); return (ring_point(std::sin(t), std::cos(t), j) - b.centre).eval(); },
       part(m, "sclera", PartKind::sclera), false);
  // iris annulus, from the limbus inward to the pupil, dipping 0.45 mm
  const float pupil = 1.75f;
  const int ir = 14;
  auto iris_rho = [&](int i) { return half_limbus + (pupil - half_limbus) * float(i) / ir; };
  grid(ir, [&](int i, int j) -> Vec3 { return ring_point(iris_rho(i), zl - 0.45f * float(i) / ir, j); },
       [&](int, int) -> Vec3 { return Vec3::UnitZ(); }, part(m, "iris", PartKind::iris), true);
  // pupil disk
  const int pr = 3;
  grid(pr, [&](int i, int j) -> Vec3 { return ring_point(pupil * (1 - float(i) / pr), zl - 0.45f, j); },
       [&](int, int) -> Vec3 { return Vec3::UnitZ(); }, part(m, "pupil", PartKind::pupil), true);
  // cornea cap, from the limbus to the apex
  const float cr = b.cornea_radius_mm, off = b.apex_distance_mm() - cr;
  const float cap_theta = std::asin(std::min(half_limbus / cr, 1.0f));
  const int cn = 16;
  auto ct = [&](int i) { return cap_theta * (1 - float(i) / cn); };
  grid(cn, [&](int i, int j) -> Vec3 { const float t = ct(i); return ring_point(cr * std::sin(t), off + cr * std::cos(t), j); },
       [&](int i, int j) -> Vec3 { const float t = ct(i); return Vec3(std::sin(t) * std::cos(2 * float(kPi) * j / nphi), std::sin(t) * std::sin(2 * float(kPi) * j / nphi), std::cos(t)); },
       part(m, "cornea", PartKind::cornea), true);
  std::vector<uint32_t> verts;
  for (uint32_t v = first; v < m.vertex_count(); ++v) verts.push_back(v);
  return verts;
}

}  // namespace

Head make_test_scene() {
  Head head;
  Mesh& m = head.mesh;
  std::array<Eyeball, 2> balls;
  for (int e = 0; e < 2; ++e) {
    balls[e].side = e == 0 ? Side::left : Side::right;
    balls[e].centre = Vec3(e == 0 ? kHalfIpd : -kHalfIpd, 0, 0);
  }

  // --- skin: columns fine over the eyes, rows fine near the margins
  std::vector<float> xs;
  columns(xs, -90, kEyes[1].xl, 2.0f);
  columns(xs, kEyes[1].xl, kEyes[1].xm, 0.45f);
  columns(xs, kEyes[1].xm, kEyes[0].xm, 1.2f);
  columns(xs, kEyes[0].xm, kEyes[0].xl, 0.45f);
  columns(xs, kEyes[0].xl, 90, 2.0f);
  xs.push_back(90);
  const int nb = 60, nt = 60;  // rows below the lower margin, above the upper margin
  const float y_bottom = -115, y_top = 85;
  const uint16_t skin = part(m, "skin", PartKind::skin);
  const int ncol = int(xs.size()), nrow = nb + 1 + nt + 1;  // rows: bottom..lower margin | upper margin..top
  std::vector<uint32_t> index(size_t(ncol) * nrow);
  for (int i = 0; i < ncol; ++i) {
    const float x = xs[i];
    const EyeShape& s = nearest_eye(x);
    const float lo = s.lower(x), up = s.upper(x);
    const bool open = s.in_band(x);
    for (int r = 0; r < nrow; ++r) {
      float y;
      if (r <= nb) y = lo - row_offset(nb - r, nb, lo - y_bottom);
      else y = up + row_offset(r - nb - 1, nt, y_top - up);
      if (r == nb + 1 && !open) {  // closed column: the upper margin row is the lower's vertex
        index[size_t(i) * nrow + r] = index[size_t(i) * nrow + nb];
        continue;
      }
      index[size_t(i) * nrow + r] = uint32_t(m.vertex_count());
      m.positions.push_back(Vec3(x, y, skin_z(balls, x, y)));
      m.uvs.push_back(Vec2((x + 90) / 180, (y - y_bottom) / (y_top - y_bottom)));
    }
  }
  auto at = [&](int i, int r) { return index[size_t(i) * nrow + r]; };
  for (int i = 0; i + 1 < ncol; ++i)
    for (int r = 0; r + 1 < nrow; ++r) {
      if (r == nb) continue;  // the eye opening (degenerate outside the eyes)
      const uint32_t a = at(i, r), b = at(i + 1, r), c = at(i + 1, r + 1), d = at(i, r + 1);
      if (a != b && b != c && a != c) add_tri(m, a, b, c, skin);
      if (a != c && c != d && a != d) add_tri(m, a, c, d, skin);
    }
  // margins, medial to lateral
  for (int e = 0; e < 2; ++e) {
    EyeRig& rig = head.rig.eyes[e];
    std::vector<int> cols;
    for (int i = 0; i < ncol; ++i)
      if ((xs[i] - kEyes[e].xm) * (xs[i] - kEyes[e].xl) <= 1e-4f) cols.push_back(i);
    if (e == 1) std::reverse(cols.begin(), cols.end());  // right eye: medial is toward +X
    if (e == 0 && xs[cols.front()] > xs[cols.back()]) std::reverse(cols.begin(), cols.end());
    for (int i : cols) {
      rig.upper_margin.push_back(at(i, nb + 1));
      rig.lower_margin.push_back(at(i, nb));
    }
  }

  // --- lashes: thin curved dark strips rooted just in front of each margin
  const uint16_t lashes = part(m, "lashes", PartKind::lashes);
  uint32_t seed = 1;
  for (int e = 0; e < 2; ++e) {
    EyeRig& rig = head.rig.eyes[e];
    for (int upper = 1; upper >= 0; --upper) {
      const std::vector<uint32_t>& margin = upper ? rig.upper_margin : rig.lower_margin;
      const int per = 1;
      const size_t stride = upper ? 1 : 2;
      for (size_t k = 1; k + 1 < margin.size(); k += stride)
        for (int l = 0; l < per; ++l) {
          const float u = float(k) / float(margin.size() - 1);
          const Vec3 mp = m.positions[margin[k]];
          const float sign = upper ? 1.f : -1.f;
          const float jitter = hash01(seed++) - 0.5f;
          const float len = (upper ? 7.0f : 3.2f) * (0.45f + 0.55f * std::sin(float(kPi) * u)) * (0.7f + 0.5f * hash01(seed++));
          const float lateral = (kEyes[e].xl > kEyes[e].xm ? 1.f : -1.f) * (u - 0.35f) * 0.9f;
          Vec3 root = mp + Vec3(jitter * 0.4f, sign * (0.35f + 0.3f * hash01(seed++)), 1.35f);
          root.z() = std::max(root.z(), skin_z(balls, root.x(), root.y()) - 0.2f);
          const uint32_t base = uint32_t(m.vertex_count());
          const int segs = 5;
          for (int s = 0; s <= segs; ++s) {
            const float f = float(s) / segs;
            // curls up (down for the lower lid) as it leaves the lid
            const Vec3 p = root + len * Vec3(lateral * f * 0.5f, sign * (0.15f * f + 0.55f * f * f), 0.85f * f - 0.25f * f * f);
            const float w = 0.055f * (1 - 0.85f * f);
            m.positions.push_back(p + Vec3(w, 0, 0));
            m.positions.push_back(p - Vec3(w, 0, 0));
            m.uvs.push_back(Vec2(0, f));
            m.uvs.push_back(Vec2(1, f));
          }
          for (int s = 0; s < segs; ++s) {
            const uint32_t a = base + 2 * s;
            add_tri(m, a, a + 1, a + 3, lashes);
            add_tri(m, a, a + 3, a + 2, lashes);
          }
          for (uint32_t v = base; v < m.vertex_count(); ++v) rig.attached.push_back({v, margin[k]});
        }
    }
  }
  m.normals.clear();
  compute_normals(m);

  // --- conjunctiva: a dark pink backing in the orbit, seen at the canthi
  // where the opening extends past the globe's outline.
  const uint16_t conj = part(m, "conjunctiva", PartKind::other);
  for (int e = 0; e < 2; ++e) {
    const uint32_t base = uint32_t(m.vertex_count());
    const int n = 48;
    m.positions.push_back(balls[e].centre + Vec3(0, 0, 0.5f));
    m.normals.push_back(Vec3::UnitZ());
    m.uvs.push_back(Vec2(0.5f, 0.5f));
    for (int j = 0; j < n; ++j) {
      const float phi = 2 * float(kPi) * float(j) / n;
      m.positions.push_back(balls[e].centre + Vec3(18 * std::cos(phi), 12 * std::sin(phi), 0.5f));
      m.normals.push_back(Vec3::UnitZ());
      m.uvs.push_back(Vec2(0.5f + 0.5f * std::cos(phi), 0.5f + 0.5f * std::sin(phi)));
    }
    for (int j = 0; j < n; ++j) add_tri(m, base, base + 1 + j, base + 1 + (j + 1) % n, conj);
  }

  // --- eyeballs (analytic normals kept)
  for (int e = 0; e < 2; ++e) {
    balls[e].vertices = add_eyeball(m, balls[e]);
    head.rig.eyes[e].eyeball = balls[e];
  }
  return head;
}

}  // namespace palpebra::render
