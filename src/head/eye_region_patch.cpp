// The lid patch: concentric rings around the palpebral fissure (see the header).
//
// Geometry of the opening (physiology.md): fissure 30 mm canthus to canthus, the
// lateral canthus 2 mm above the medial, the upper margin 1.5 mm below the top of
// the 12 mm iris, the lower margin at the lower limbus. The fissure (30 mm) is
// wider than the globe (24 mm), so towards the canthi the lids leave the globe:
// the conjunctiva there is lifted off it by a "canthal bulge" that is zero within
// 45° of the line of sight (where the margins rest on the globe) and grows toward
// the corners (medially it stands for the caruncle).
//
// Rings are parametrised by direction from the eye centre, (u, v) in an
// azimuthal equidistant map about +Z: ring w of spoke s looks along
// M(s) + w·(O(s) − M(s)), between the posterior margin's direction M(s) and an
// outer curve O(s). Along it the lid is a shell around the globe (radius: globe
// surface + clearance + canthal bulge + lid thickness, with the crease groove and
// the fold above it), blended outward into the face, which is reached along lines
// from a point behind the nose (face_point). Spokes that the projection would
// carry backward beside the nose keep going straight instead.
#include "eye_region_patch.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

#include "head_surface.hpp"
#include "mesh_stitching.hpp"

namespace palpebra::detail {

namespace {

// Opening, relative to the eye centre; x is lateral (+X for the left eye).
constexpr float kMedialX = -15.5f, kMedialY = -1.0f;
constexpr float kLateralX = 14.5f, kLateralY = 1.0f;
constexpr float kUpperMidY = 4.5f;   // iris top (6 mm) minus 1.5 mm coverage
constexpr float kLowerMidY = -5.8f;  // at the lower limbus (5.75 mm)
// Where the crease ring is placed (on the lid without its groove); the groove
// and the fold's shadowing lower it to about 9 mm above the margin.
constexpr float kCreaseAboveMarginMm = 10.5f;
// Canthal bulge: lift of the conjunctiva off the globe at the corners.
constexpr float kBulgeLateralMm = 5.5f, kBulgeMedialMm = 7.5f;
constexpr double kBulgeStartDeg = 45.0, kBulgeFullDeg = 75.0;
// Fornix depth: how far under the lid the conjunctiva goes, as a ring fraction.
constexpr float kFornixW = 0.09f;
// Lift of the lid shell toward the orbital rim before it is projected onto the face.
constexpr float kOuterLiftMm = 6.0f;
constexpr float kMedialLiftMm = 5.0f;
// Ring fraction out to which rings are lid_edge apart; beyond, 4 times that.
constexpr float kFineW = 0.9f;

float smoothstep(float e0, float e1, float x) {
  const float t = std::clamp((x - e0) / (e1 - e0), 0.f, 1.f);
  return t * t * (3 - 2 * t);
}

struct Geometry {
  Eyeball eye;
  Vec3 centre;  // eye centre
  float cornea_offset;  // cornea sphere centre along +Z from the eye centre
  // Spoke tables (size n): margin and outer curve, in (u, v).
  std::vector<Vec2> margin, outer;
  std::vector<float> upperness;  // +1 mid upper lid .. 0 canthi .. -1 mid lower lid
  float crease_w = 0.3f;
};

// Azimuthal equidistant map about the line of sight: |uv| is the angle (rad)
// from +Z, uv's direction the meridian.
Vec3 dir_of(const Vec2& uv) {
  const float g = uv.norm();
  if (g < 1e-9f) return Vec3::UnitZ();
  const float s = std::sin(g) / g;
  return Vec3(s * uv.x(), s * uv.y(), std::cos(g));
}

struct InnerPoint {
  Vec3 n;       // unit direction from the eye centre
  float rg;     // eyeball surface radius along n
  float bulge;  // canthal bulge along n
};

// The globe along direction uv from the eye centre, and the canthal bulge there.
InnerPoint inner_point(const Geometry& g, const Vec2& uv) {
  const Vec3 n = dir_of(uv);
  InnerPoint ip;
  ip.n = n;
  ip.rg = eyeball_surface_radius(g.eye, Vec3::UnitZ(), n);
  const double gamma = rad_to_deg(std::acos(std::clamp(double(n.z()), -1.0, 1.0)));
  const float cpsi = std::hypot(n.x(), n.y()) > 1e-9f ? n.x() / std::hypot(n.x(), n.y()) : 0.f;
  const float lat = std::max(cpsi, 0.f), med = std::max(-cpsi, 0.f);
  const float side = kBulgeLateralMm * lat * lat * lat * lat + kBulgeMedialMm * med * med * med * med;
  ip.bulge = side * smoothstep(float(kBulgeStartDeg), float(kBulgeFullDeg), float(gamma));
  return ip;
}

// Conjunctival point: on the globe plus clearance, plus a fraction of the bulge.
Vec3 conjunctiva_point(const Geometry& g, const Vec2& uv, float bulge_scale) {
  const InnerPoint ip = inner_point(g, uv);
  return g.centre + (ip.rg + kLidClearanceMm + bulge_scale * ip.bulge) * ip.n;
}

// (u, v) whose conjunctival point (full bulge) has frontal offset (x, y) from the
// eye centre. Newton's method with a finite-difference Jacobian.
Vec2 solve_frontal(const Geometry& g, float x, float y, Vec2 uv) {
  for (int it = 0; it < 40; ++it) {
    const Vec3 p = conjunctiva_point(g, uv, 1.f) - g.centre;
    const Vec2 r(p.x() - x, p.y() - y);
    if (r.norm() < 1e-5f) break;
    const float h = 1e-3f;
    const Vec3 pu = conjunctiva_point(g, uv + Vec2(h, 0), 1.f) - g.centre;
    const Vec3 pv = conjunctiva_point(g, uv + Vec2(0, h), 1.f) - g.centre;
    Eigen::Matrix2f J;
    J << (pu.x() - p.x()) / h, (pv.x() - p.x()) / h, (pu.y() - p.y()) / h, (pv.y() - p.y()) / h;
    Vec2 step = J.colPivHouseholderQr().solve(r);
    if (step.norm() > 0.1f) step *= 0.1f / step.norm();
    uv -= step;
  }
  return uv;
}

// Frontal margin curves: a sine arch over the canthus-to-canthus line.
float margin_y(float x, bool upper) {
  const float t = (x - kMedialX) / (kLateralX - kMedialX);
  const float t0 = -kMedialX / (kLateralX - kMedialX);
  const auto base = [&](float tt) { return kMedialY + (kLateralY - kMedialY) * tt; };
  const float target = upper ? kUpperMidY : kLowerMidY;
  const float amp = (target - base(t0)) / float(std::sin(kPi * t0));
  return base(t) + amp * float(std::sin(kPi * t));
}

// n + 1 points along one margin, medial to lateral, evenly spaced in 3D.
std::vector<Vec2> margin_curve(const Geometry& g, bool upper, int n, const Vec2& medial, const Vec2& lateral) {
  const int dense = 1200;
  std::vector<Vec2> uv(dense + 1);
  std::vector<float> len(dense + 1, 0.f);
  uv[0] = medial;
  uv[dense] = lateral;
  Vec2 guess = medial;
  for (int i = 1; i < dense; ++i) {
    const float x = kMedialX + (kLateralX - kMedialX) * float(i) / dense;
    guess = solve_frontal(g, x, margin_y(x, upper), guess);
    uv[i] = guess;
  }
  Vec3 prev = conjunctiva_point(g, uv[0], 1.f);
  for (int i = 1; i <= dense; ++i) {
    const Vec3 p = conjunctiva_point(g, uv[i], 1.f);
    len[i] = len[i - 1] + (p - prev).norm();
    prev = p;
  }
  std::vector<Vec2> out(n + 1);
  out[0] = medial;
  out[n] = lateral;
  int j = 0;
  for (int k = 1; k < n; ++k) {
    const float target = len[dense] * float(k) / n;
    while (len[j + 1] < target) ++j;
    const float t = (target - len[j]) / (len[j + 1] - len[j]);
    out[k] = (1 - t) * uv[j] + t * uv[j + 1];
  }
  return out;
}

// Outer curve: a superellipse in (u, v) around the opening, different reach on
// each side. phi runs from pi (medial) over the top (pi/2) to 0 (lateral) and
// on to -pi along the bottom.
Vec2 outer_point(double phi) {
  const double c = std::cos(phi), s = std::sin(phi);
  const double e = 2.0 / 2.6;  // superellipse exponent 2.6: a little boxy
  const double cx = (c < 0 ? -1 : 1) * std::pow(std::abs(c), e);
  const double sy = (s < 0 ? -1 : 1) * std::pow(std::abs(s), e);
  const double ax = c < 0 ? 1.38 : 1.37;   // medial / lateral reach
  const double ay = s < 0 ? 1.25 : 1.25;   // down / up reach
  return Vec2(float(0.08 + ax * cx), float(0.07 + ay * sy));
}

// Lid thickness over the globe, beyond the anterior margin, at ring fraction w.
float lid_thickness(const Geometry& g, float w, int s) {
  const float up = std::max(g.upperness[s], 0.f);
  const float lower = kMarginThicknessMm + 1.2f * smoothstep(0.f, 0.25f, w);
  const float wc = g.crease_w;
  // Tarsal lid thickening toward the crease, the crease groove, the fold above.
  const float crease = 1.2f * std::exp(-((w - wc) / 0.025f) * ((w - wc) / 0.025f));
  const float fold = 2.0f * smoothstep(wc, wc + 0.06f, w);
  const float upper = kMarginThicknessMm + 2.0f * smoothstep(0.f, 0.8f * wc, w) - crease + fold;
  const float k = smoothstep(0.f, 0.6f, up);
  return (1 - k) * lower + k * upper;
}

// Lift toward the orbital rim: most under the brow, least at the canthi.
float outer_lift(const Geometry& g, int s) {
  const float up = g.upperness[s];
  return up > 0 ? kOuterLiftMm * up : 0.4f * kOuterLiftMm * -up;
}

// Medially the skin beyond the lids climbs forward onto the side of the nose
// instead of wrapping round the globe: the shell grows along the spoke there.
float medial_lift(const Geometry& g, float w, int s) {
  const Vec2 dir = (g.outer[s] - g.margin[s]).normalized();
  const float medial = std::max(0.f, -dir.x());
  return kMedialLiftMm * medial * medial * smoothstep(0.2f, 1.0f, w);
}

float face_blend(const Geometry& g, float w, int s) {
  const float up = std::max(g.upperness[s], 0.f);
  const float b_lower = smoothstep(0.2f, 0.9f, w);
  const float b_upper = smoothstep(g.crease_w + 0.06f, 0.97f, w);
  const float k = smoothstep(0.f, 0.6f, up);
  return (1 - k) * b_lower + k * b_upper;
}

Vec2 ring_uv(const Geometry& g, float w, int s) { return g.margin[s] + w * (g.outer[s] - g.margin[s]); }

// The face along the line through p from a point behind the nose (50 mm behind
// the eye centre and 40 mm medial of it), nearest to p. Seen from there the face
// around the orbit (nose side, brow, cheek, temple) is star-shaped, so
// neighbouring points stay neighbours (a closest-point projection would bunch
// them up in the concave fold beside the nose).
Vec3 face_point(const Geometry& g, const Vec3& p) {
  const Vec3 dir = (p - (g.centre + Vec3(-40.f, 0.f, -50.f))).normalized();
  const float f0 = head_field(p);
  const float step = 0.25f;
  for (int i = 1; i <= 100; ++i) {
    for (float sgn : {1.f, -1.f}) {
      const float t = sgn * step * float(i);
      if ((head_field(p + t * dir) >= 0) != (f0 >= 0)) {
        float lo = t - sgn * step, hi = t;  // sign(field(lo)) == sign(f0)
        for (int k = 0; k < 30; ++k) {
          const float mid = 0.5f * (lo + hi);
          if ((head_field(p + mid * dir) >= 0) == (f0 >= 0)) lo = mid;
          else hi = mid;
        }
        return p + 0.5f * (lo + hi) * dir;
      }
    }
  }
  return project_to_skin(p);
}

// Lid skin at ring fraction w >= 0 (w = 0: anterior margin).
Vec3 skin_point(const Geometry& g, float w, int s, bool with_crease = true, bool with_face = true) {
  const Vec2 uv = ring_uv(g, w, s);
  const InnerPoint ip = inner_point(g, uv);
  float T;
  if (with_crease) T = lid_thickness(g, w, s);
  else T = kMarginThicknessMm + 2.0f;
  T += outer_lift(g, s) * smoothstep(std::max(0.65f, g.crease_w + 0.02f), 1.0f, w) + medial_lift(g, w, s);
  const Vec3 lid = g.centre + (ip.rg + kLidClearanceMm + ip.bulge + T) * ip.n;
  const float b = with_face ? face_blend(g, w, s) : 0.f;
  if (b <= 0.f) return lid;
  const Vec3 face = face_point(g, lid);
  Vec3 p = (1 - b) * lid + b * face;
  // Never closer to the globe than a lid's thickness.
  const float rmin = ip.rg + kLidClearanceMm + kMarginThicknessMm;
  const Vec3 q = p - g.centre;
  const float r = q.norm();
  if (r < rmin) p = g.centre + rmin * q / r;
  return p;
}

Vec3 conj_ring_point(const Geometry& g, float w, int s) {
  // w in [kFornixW, 0]: the bulge fades to zero at the fornix.
  return conjunctiva_point(g, ring_uv(g, w, s), 1.f - smoothstep(0.f, kFornixW, w));
}

// Ring positions in [w0, w1] at most `step` apart along every spoke (checked on
// every 4th spoke): inverse of the cumulative largest step.
std::vector<float> distribute(int n, float w0, float w1, float step, const std::function<Vec3(float, int)>& at) {
  const int samples = 160;
  std::vector<float> L(samples + 1, 0.f);
  std::vector<Vec3> prev;
  for (int s = 0; s < n; s += 4) prev.push_back(at(w0, s));
  for (int i = 1; i <= samples; ++i) {
    const float w = w0 + (w1 - w0) * float(i) / samples;
    float mx = 0;
    for (int s = 0, k = 0; s < n; s += 4, ++k) {
      const Vec3 p = at(w, s);
      mx = std::max(mx, (p - prev[k]).norm());
      prev[k] = p;
    }
    L[i] = L[i - 1] + mx;
  }
  const int count = std::max(1, int(std::ceil(L[samples] / step)));
  std::vector<float> out(count + 1);
  out[0] = w0;
  out[count] = w1;
  int j = 0;
  for (int k = 1; k < count; ++k) {
    const float target = L[samples] * float(k) / count;
    while (L[j + 1] < target) ++j;
    const float t = (target - L[j]) / std::max(L[j + 1] - L[j], 1e-12f);
    out[k] = w0 + (w1 - w0) * (float(j) + t) / samples;
  }
  return out;
}

// n + 1 points along the outer curve from phi0 to phi1, evenly spaced in (u, v).
std::vector<Vec2> outer_curve(double phi0, double phi1, int n) {
  const int dense = 2000;
  std::vector<Vec2> p(dense + 1);
  std::vector<float> len(dense + 1, 0.f);
  for (int i = 0; i <= dense; ++i) {
    p[i] = outer_point(phi0 + (phi1 - phi0) * i / dense);
    if (i) len[i] = len[i - 1] + (p[i] - p[i - 1]).norm();
  }
  std::vector<Vec2> out(n + 1);
  out[0] = p[0];
  out[n] = p[dense];
  int j = 0;
  for (int k = 1; k < n; ++k) {
    const float target = len[dense] * float(k) / n;
    while (len[j + 1] < target) ++j;
    const float t = (target - len[j]) / std::max(len[j + 1] - len[j], 1e-12f);
    out[k] = (1 - t) * p[j] + t * p[j + 1];
  }
  return out;
}

// Spokes on the upper lid: the upper lid region (margin to brow) is larger than
// the lower one, so it gets about 54 % of the spokes (the lower lid, running
// into the cheek swell, needs the rest to keep its edges under 0.6 mm).
int upper_spokes(int n) { return 8 * int(std::lround(0.54 * n / 8)); }

void build_tables(Geometry& g, int n) {
  const Vec2 medial = solve_frontal(g, kMedialX, kMedialY, Vec2(-1.1f, -0.05f));
  const Vec2 lateral = solve_frontal(g, kLateralX, kLateralY, Vec2(1.1f, 0.05f));
  const int half = upper_spokes(n), lower = n - half;
  const std::vector<Vec2> up = margin_curve(g, true, half, medial, lateral);
  const std::vector<Vec2> lo = margin_curve(g, false, lower, medial, lateral);
  const std::vector<Vec2> out_up = outer_curve(kPi, 0.0, half);
  const std::vector<Vec2> out_lo = outer_curve(-kPi, 0.0, lower);
  g.margin.assign(n, Vec2::Zero());
  g.outer.assign(n, Vec2::Zero());
  g.upperness.assign(n, 0.f);
  for (int s = 0; s <= half; ++s) {
    g.margin[s] = up[s];
    g.outer[s] = out_up[s];
    g.upperness[s] = float(std::sin(kPi * s / half));
  }
  for (int s = half + 1; s < n; ++s) {
    const int k = n - s;  // lower margin index, medial = 0
    g.margin[s] = lo[k];
    g.outer[s] = out_lo[k];
    g.upperness[s] = -float(std::sin(kPi * k / lower));
  }
}

// A closed ring of `count` points evenly spaced along the closed polyline through
// `pts` (so that projection onto a concave part of the face cannot bunch them
// up), starting at pts[0].
std::vector<Vec3> even_ring(const std::vector<Vec3>& pts, int count) {
  const size_t n = pts.size();
  std::vector<float> len(n + 1, 0.f);
  for (size_t i = 1; i <= n; ++i) len[i] = len[i - 1] + (pts[i % n] - pts[i - 1]).norm();
  std::vector<Vec3> out(count);
  size_t j = 0;
  for (int k = 0; k < count; ++k) {
    const float target = len[n] * float(k) / count;
    while (len[j + 1] < target) ++j;
    const float t = (target - len[j]) / std::max(len[j + 1] - len[j], 1e-12f);
    out[k] = (1 - t) * pts[j] + t * pts[(j + 1) % n];
  }
  return out;
}

}  // namespace

EyeRegionPatch make_eye_region_patch(const Eyeball& eye, float lid_edge_mm) {
  Geometry g;
  g.eye = eye;
  g.centre = eye.centre;
  {
    const float h = 0.5f * eye.cornea_diameter_mm;
    g.cornea_offset = eye.limbus_depth_mm() - std::sqrt(eye.cornea_radius_mm * eye.cornea_radius_mm - h * h);
  }
  // Spokes at most 0.8·lid_edge apart and rings at most 0.8·lid_edge: quad
  // diagonals stay under 1.13·lid_edge (0.57 mm at the default).
  const float step = 0.8f * lid_edge_mm;
  const float ring_step = 0.8f * lid_edge_mm;

  // Spoke count: from the longest segment of trial rings over the lid region.
  int n = 256;
  build_tables(g, n);
  {
    float mx = 0;
    for (float w : {0.f, 0.2f, 0.4f, 0.6f, 0.8f}) {
      Vec3 first = skin_point(g, w, 0, false), prev = first;
      for (int s = 1; s <= n; ++s) {
        const Vec3 p = s < n ? skin_point(g, w, s, false) : first;
        mx = std::max(mx, (p - prev).norm());
        prev = p;
      }
    }
    n = std::max(64, 16 * int(std::ceil(n * mx / step / 16)));
    n = std::min(n, 16 * int(std::ceil(7.5f / lid_edge_mm)));  // 240 at 0.5 mm
    build_tables(g, n);
  }
  const int half = upper_spokes(n);  // the lateral canthus spoke

  // Upper lid crease: kCreaseAboveMarginMm above the margin at the eye's mid-plane.
  {
    int s_mid = 0;
    for (int s = 0; s <= half; ++s)
      if (std::abs(conjunctiva_point(g, g.margin[s], 1.f).x() - g.centre.x()) <
          std::abs(conjunctiva_point(g, g.margin[s_mid], 1.f).x() - g.centre.x()))
        s_mid = s;
    const float y0 = conjunctiva_point(g, g.margin[s_mid], 1.f).y();
    float lo = 0.02f, hi = 0.8f;
    for (int i = 0; i < 40; ++i) {
      const float mid = 0.5f * (lo + hi);
      if (skin_point(g, mid, s_mid, false, false).y() - y0 < kCreaseAboveMarginMm) lo = mid;
      else hi = mid;
    }
    g.crease_w = 0.5f * (lo + hi);
  }

  EyeRegionPatch patch;
  patch.spokes = n;
  auto add_ring = [&](const std::function<Vec3(int)>& at, int count, int stride) {
    std::vector<uint32_t> ring(count);
    for (int k = 0; k < count; ++k) {
      ring[k] = static_cast<uint32_t>(patch.positions.size());
      patch.positions.push_back(at(k * stride));
    }
    return ring;
  };
  std::vector<std::vector<uint32_t>> rings;

  // Conjunctiva: from the fornix (the open boundary) to the posterior margin.
  const std::vector<float> wc = distribute(n, kFornixW, 0.f, ring_step, [&](float w, int s) { return conj_ring_point(g, w, s); });
  for (float w : wc) rings.push_back(add_ring([&](int s) { return conj_ring_point(g, w, s); }, n, 1));
  const size_t posterior_ring = rings.size() - 1;

  // Margin face: posterior to anterior margin, rounded slightly into the fissure.
  const int margin_steps = std::max(2, int(std::ceil(kMarginThicknessMm / ring_step)));
  for (int k = 1; k <= margin_steps; ++k) {
    const float t = float(k) / margin_steps;
    rings.push_back(add_ring(
        [&](int s) {
          const Vec2 uv = ring_uv(g, -0.012f * float(std::sin(kPi * t)), s);
          const InnerPoint ip = inner_point(g, uv);
          return Vec3(g.centre + (ip.rg + kLidClearanceMm + ip.bulge + t * kMarginThicknessMm) * ip.n);
        },
        n, 1));
  }

  // Lid skin out to the face, in three runs so that one ring lies on the crease:
  // margin to crease, crease to the end of the fine region, then coarser.
  auto skin_at = [&](float w, int s) { return skin_point(g, w, s); };
  std::vector<float> ws = distribute(n, 0.f, g.crease_w, ring_step, skin_at);
  const size_t crease_index = ws.size() - 1;
  for (const auto& run : {distribute(n, g.crease_w, kFineW, ring_step, skin_at),
                          distribute(n, kFineW, 1.f, 4.f * ring_step, skin_at)})
    ws.insert(ws.end(), run.begin() + 1, run.end());
  size_t crease_ring = 0, first_coarse_ring = 0;
  for (size_t i = 1; i < ws.size(); ++i) {
    const float w = ws[i];
    rings.push_back(add_ring([&](int s) { return skin_point(g, w, s); }, n, 1));
    if (i == crease_index) crease_ring = rings.size() - 1;
    if (w > kFineW && first_coarse_ring == 0) first_coarse_ring = rings.size() - 1;
  }
  patch.rings = static_cast<int>(rings.size());

  // Where the face turns away (beside the nose), projected outer rings can fall
  // back onto the previous one. Keep every spoke advancing: a point that does
  // not move at least a quarter ring step onward continues the spoke's last
  // direction instead.
  for (size_t r = first_coarse_ring + 1; r < rings.size(); ++r)
    for (int s = 0; s < n; ++s) {
      const Vec3 p0 = patch.positions[rings[r - 2][s]], p1 = patch.positions[rings[r - 1][s]];
      Vec3& p2 = patch.positions[rings[r][s]];
      const Vec3 d = (p1 - p0).normalized();
      if ((p2 - p1).dot(d) < 0.25f * ring_step) p2 = p1 + (p1 - p0).norm() * d;
    }

  for (size_t r = 0; r + 1 < rings.size(); ++r) join_rings(patch.positions, rings[r], rings[r + 1], patch.triangles);

  // Coarsening band: rings of n/2 and n/4 vertices a little beyond the outer
  // curve (offset along each spoke by a fixed distance in (u, v)), evenly spaced.
  // Each band point continues its spoke from the last two rings by `length` mm
  // and drops onto the face, unless that would not carry it onward (beside the
  // nose), where it keeps the straight continuation.
  // Shorter toward the nose, where the face turns toward the other eye.
  auto continue_spokes = [&](const std::vector<Vec3>& before, const std::vector<Vec3>& last, float length_mm) {
    std::vector<Vec3> out(last.size());
    for (size_t s = 0; s < last.size(); ++s) {
      const Vec2 spoke = (g.outer[s] - g.margin[s]).normalized();
      const float medial = std::max(0.f, -spoke.x());
      const float length = length_mm * (1.f - 0.6f * medial * medial);
      const Vec3 d = (last[s] - before[s]).normalized();
      const Vec3 straight = last[s] + length * d;
      const Vec3 on_face = face_point(g, straight);
      out[s] = (on_face - last[s]).dot(d) >= 0.5f * length ? on_face : straight;
    }
    return out;
  };
  auto positions_of = [&](const std::vector<uint32_t>& ring) {
    std::vector<Vec3> p(ring.size());
    for (size_t i = 0; i < ring.size(); ++i) p[i] = patch.positions[ring[i]];
    return p;
  };
  const std::vector<Vec3> last = positions_of(rings.back()), before = positions_of(rings[rings.size() - 2]);
  const std::vector<Vec3> band1 = continue_spokes(before, last, 1.2f);
  const std::vector<Vec3> band2 = continue_spokes(last, band1, 2.4f);
  const std::vector<Vec3> even1 = even_ring(band1, n / 2), even2 = even_ring(band2, n / 4);
  const std::vector<uint32_t> r2 = add_ring([&](int s) { return even1[s]; }, n / 2, 1);
  const std::vector<uint32_t> r4 = add_ring([&](int s) { return even2[s]; }, n / 4, 1);
  // Spokes run clockwise seen from outside; the zipper takes counter-clockwise loops.
  auto ccw = [](const std::vector<uint32_t>& ring) { return std::vector<uint32_t>(ring.rbegin(), ring.rend()); };
  zipper_loops(patch.positions, ccw(r2), ccw(rings.back()), patch.triangles);
  zipper_loops(patch.positions, ccw(r4), ccw(r2), patch.triangles);
  patch.outer_ring.assign(r4.rbegin(), r4.rend());

  const std::vector<uint32_t>& pm = rings[posterior_ring];
  for (int s = 0; s <= half; ++s) patch.upper_margin.push_back(pm[s]);
  patch.lower_margin.push_back(pm[0]);
  for (int s = n - 1; s >= half; --s) patch.lower_margin.push_back(pm[s]);
  // The crease row where the crease is formed (upperness >= 0.25), medial -> lateral.
  for (int s = 1; s < half; ++s)
    if (g.upperness[s] >= 0.25f) patch.upper_crease.push_back(rings[crease_ring][s]);
  return patch;
}

}  // namespace palpebra::detail
