// The built-in head's skin field: smooth unions of simple solids.
//
// Smooth minimum: polynomial smin of Quilez ("smooth minimum", 2013). The
// ellipsoid distance is the first-order bound |q/r|·(|q/r| − 1)/|q/r²|, close to
// the true distance near the surface, which is all the marcher needs.
#include "head_surface.hpp"

#include <algorithm>
#include <cmath>

namespace palpebra::detail {

namespace {

float smin(float a, float b, float k) {
  const float h = std::max(k - std::abs(a - b), 0.f) / k;
  return std::min(a, b) - h * h * k * 0.25f;
}
float smax(float a, float b, float k) { return -smin(-a, -b, k); }

float ellipsoid(const Vec3& p, const Vec3& c, const Vec3& r) {
  const Vec3 q = p - c;
  const float k0 = q.cwiseQuotient(r).norm();
  const float k1 = q.cwiseQuotient(r.cwiseProduct(r)).norm();
  if (k1 < 1e-12f) return -r.minCoeff();
  return k0 * (k0 - 1.f) / k1;
}

// Rounded cone between a (radius ra) and b (radius rb): a capsule with varying
// radius, radius interpolated along the axis (not exact, smooth enough).
float round_cone(const Vec3& p, const Vec3& a, const Vec3& b, float ra, float rb) {
  const Vec3 ab = b - a;
  const float t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.f, 1.f);
  return (p - (a + t * ab)).norm() - (ra + t * (rb - ra));
}

}  // namespace

// Head frame, millimetres: origin midway between the eye centres (which sit at
// x = ±31.5, y = 0, z = 0), +Y up, the face looks along +Z. Landmarks aimed at
// (a neutral adult): crown 114 mm above the eyes and chin 111 mm below them
// (eyes about halfway), bizygomatic (cheekbone) width about 140 mm, nose tip
// 28 mm in front of the eye centres, mouth 66 mm below them.
float head_field(const Vec3& p_in) {
  // Symmetric in x: evaluate on the left half.
  const Vec3 p(std::abs(p_in.x()), p_in.y(), p_in.z());

  // Cranium: 146 mm wide, 192 mm front to back, top 114 mm above the eyes.
  float d = ellipsoid(p, {0, 28, -82}, {73, 86, 96});
  // Face mass: the orbits, cheeks and temples (the orbits themselves are where
  // the lid patches replace the skin). Below the nose it tapers toward the
  // jaw: half-width 58 mm down to 50 mm below the eyes, 36 mm at 110 mm.
  const float face_mass = ellipsoid(p, {0, -38, -36}, {58, 74, 54});
  const float taper = p.x() - (58.f - 0.37f * std::max(0.f, -50.f - p.y()));
  d = smin(d, smax(face_mass, taper, 12.f), 24.f);
  // Forehead: a flatter front over the brow.
  d = smin(d, ellipsoid(p, {0, 40, -24}, {56, 50, 40}), 14.f);
  // Cheekbones (zygoma) under the eyes, and the zygomatic arch running back to
  // the ear (half-width 70 mm there: face width about 140 mm).
  d = smin(d, ellipsoid(p, {44, -22, -14}, {15, 10, 15}), 10.f);
  d = smin(d, ellipsoid(p, {60, -14, -52}, {10, 10, 24}), 12.f);
  // Infraorbital cheek: the soft swell under the lower lid, 22 mm below the eye
  // centre and 10 mm in front of it, so that the lower lid runs into the cheek
  // without a ledge.
  d = smin(d, ellipsoid(p, {32, -22, -4}, {17, 8, 14}), 10.f);
  // Brow ridge (supraorbital rim): a broad, soft swell 15–25 mm above the eye
  // centres, blended wide so that it shows no edge.
  d = smin(d, ellipsoid(p, {27, 19, 0}, {26, 11, 16}), 18.f);

  // The features below reach only their own neighbourhoods (each test bounds
  // the solid plus its blend radius), so far points skip them: generation
  // evaluates this field millions of times.
  if (p.y() < 0.f) {
    // Lower face: maxilla and the muzzle the lips sit on, narrower than the
    // cheeks.
    d = smin(d, ellipsoid(p, {0, -58, -24}, {44, 34, 38}), 18.f);
    d = smin(d, ellipsoid(p, {0, -62, -8}, {28, 20, 19}), 12.f);
  }
  if (p.y() < -35.f) {
    // Mandible: the jaw (100 mm wide at its angles, 80 mm below the eyes) and
    // the chin (mentum), its underside 111 mm below the eyes.
    d = smin(d, ellipsoid(p, {0, -80, -40}, {50, 24, 46}), 16.f);
    d = smin(d, ellipsoid(p, {0, -99, -3}, {17, 12, 12}), 14.f);
    // Neck: 94 mm wide, set back behind the jaw; cut flat at the bottom.
    d = smin(d, round_cone(p, {0, -105, -66}, {0, -230, -68}, 47.f, 50.f), 16.f);
    d = std::max(d, -(p.y() + 175.f));
  }
  if (p.z() > -12.f && p.x() < 40.f && p.y() < 26.f && p.y() > -90.f) {
    // Nose: the bridge from the nasion down the dorsum, the tip 28 mm in front
    // of the eye centres and 37 mm below them, the alae beside it.
    d = smin(d, round_cone(p, {0, 10, 13}, {0, -33, 22}, 5.5f, 5.5f), 8.f);
    d = smin(d, ellipsoid(p, {0, -37, 21}, {7.5f, 7, 7}), 3.f);
    d = smin(d, ellipsoid(p, {10, -40, 14}, {6, 5.5f, 6}), 4.f);
    // Lips: the upper lip (its two philtral columns forming the cupid's bow
    // with the tubercle between them) and the fuller lower lip; the mouth
    // line, 50 mm wide, 66 mm below the eyes, is carved between them.
    d = smin(d, ellipsoid(p, {0, -60, 14}, {21, 5, 6}), 4.f);
    d = smin(d, ellipsoid(p, {3.5f, -55, 14}, {2.5f, 6, 3}), 2.f);
    d = smin(d, ellipsoid(p, {0, -64, 15}, {6, 2.5f, 3.5f}), 2.f);
    d = smin(d, ellipsoid(p, {0, -71.5f, 12.5f}, {18, 5.5f, 6.5f}), 4.f);
    d = smax(d, -ellipsoid(p, {0, -66.3f, 24}, {25, 1.3f, 14}), 1.2f);
  }
  if (p.x() > 58.f) {
    // Ears: 64 mm tall, from brow level to below the nose, 86 mm behind the
    // eyes, standing 9 mm off the head; an upper shell and a lobe, the concha
    // hollowed out of the outside so that a rim (helix) remains, the tragus in
    // front of it.
    float ear = ellipsoid(p, {77, -12, -86}, {5, 27, 15});
    ear = smin(ear, ellipsoid(p, {75, -40, -82}, {4.5f, 9, 8}), 6.f);
    ear = smax(ear, -ellipsoid(p, {82, -20, -84}, {4, 12, 8}), 2.f);
    ear = smin(ear, ellipsoid(p, {72, -22, -74}, {4, 6, 4}), 3.f);
    d = smin(d, ear, 5.f);
  }
  return d;
}

float outermost_skin_hit(const Vec3& origin, const Vec3& dir, float t_min, float t_max, float step) {
  float t_out = t_max;
  float f_out = head_field(origin + t_out * dir);
  if (f_out < 0) return t_max;
  for (float t = t_max - step; t >= t_min; t -= step) {
    const float f = head_field(origin + t * dir);
    if (f < 0) {
      float lo = t, hi = t_out;  // field(lo) < 0 <= field(hi)
      for (int i = 0; i < 30; ++i) {
        const float mid = 0.5f * (lo + hi);
        if (head_field(origin + mid * dir) < 0) lo = mid;
        else hi = mid;
      }
      return 0.5f * (lo + hi);
    }
    t_out = t;
  }
  return t_min;
}

Vec3 project_to_skin(const Vec3& start) {
  Vec3 p = start;
  const float h = 0.05f;
  for (int it = 0; it < 16; ++it) {
    const float f = head_field(p);
    if (std::abs(f) < 1e-4f) break;
    const Vec3 grad((head_field(p + Vec3(h, 0, 0)) - head_field(p - Vec3(h, 0, 0))) / (2 * h),
                    (head_field(p + Vec3(0, h, 0)) - head_field(p - Vec3(0, h, 0))) / (2 * h),
                    (head_field(p + Vec3(0, 0, h)) - head_field(p - Vec3(0, 0, h))) / (2 * h));
    const float g2 = grad.squaredNorm();
    if (g2 < 1e-12f) break;
    Vec3 step = (f / g2) * grad;
    if (step.norm() > 4.f) step *= 4.f / step.norm();
    p -= step;
  }
  return p;
}

}  // namespace palpebra::detail
