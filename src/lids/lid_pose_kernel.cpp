// The fused lid pass pose() runs per eye: the method's gaze stage, blink
// closure and globe contact of every lid-region vertex in one sweep over
// struct-of-arrays data, instead of one pass per stage through the mesh.
//
// The equations are the per-stage functions' (palpebra_lids.cpp,
// blink_closure.cpp, lid_globe_contact.cpp; those stay as the scalar reference
// EyelidEngine::pose_reference, and tests/lids/lid_kernel_test.cpp checks the
// two agree within 1e-4 mm). What differs is only the arrangement:
//   - the vertices go through in chunks of kChunk; each stage is one loop over
//     the chunk's coordinates in the eye frame (stack arrays, in L1), so the
//     loops vectorise (no calls: sine and cosine are poly_sincos.hpp's
//     polynomial, not libm's);
//   - the margins the closure reads are computed first, from the gaze stage
//     applied to the margin vertices alone, so the pass needs no second sweep;
//   - the mesh is written once per vertex, at the end.
// Vertices a stage leaves alone get exact identities (a zero angle gives
// sin 0 = 0, cos 0 = 1 exactly, a zero weight adds exactly 0), so no stage
// needs a per-vertex branch.
#include <algorithm>
#include <cmath>

#include "lid_engine_data.hpp"
#include "palpebra/geometry/poly_sincos.hpp"

#if defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__) && defined(__linux__) && !defined(PALPEBRA_NO_KERNEL_CLONES)
#define PALPEBRA_KERNEL_CLONES [[gnu::target_clones("avx2", "default")]]
#else
#define PALPEBRA_KERNEL_CLONES
#endif

namespace palpebra::detail {

namespace {

constexpr size_t kChunk = 256;

template <class T>
std::vector<float> per_entry(size_t n, T f) {
  std::vector<float> v(n);
  for (size_t i = 0; i < n; ++i) v[i] = float(f(i));
  return v;
}

// The gaze-stage drive in the kernel's units (radians; the muscle methods' k).
struct GazeDrive {
  float yaw = 0, ku = 0, kl = 0;
};

GazeDrive gaze_drive(LidMethod method, const EyeDrive& d) {
  const LidModel model = lid_method_traits(method).model;
  if (model == LidModel::globe_arcs)
    return {float(deg_to_rad(kHorizontalFollow * d.angles.yaw_deg)), float(deg_to_rad(d.k_upper)),
            float(deg_to_rad(d.k_lower))};
  if (model == LidModel::none) return {};
  return {0, float(d.k_upper), float(d.k_lower)};
}

// Gaze stage of entries [b, e) into x, y, z (eye frame), the equations of
// deform_palpebra / deform_muscles / deform_static.
[[gnu::always_inline]] inline void gaze_stage(const LidKernelData& K, LidMethod method, const GazeDrive& g, size_t b, size_t e, float* __restrict x,
                float* __restrict y, float* __restrict z) {
  const float *lx = K.lx.data() + b, *ly = K.ly.data() + b, *lz = K.lz.data() + b;
  const size_t n = e - b;
  const LidModel model = lid_method_traits(method).model;
  if (model == LidModel::globe_arcs) {
    const float *share = K.share.data() + b, *lift = K.lift.data() + b, *turn = K.turn.data() + b;
    for (size_t i = 0; i < n; ++i) {
      // Lift: rotation about −x (front moves up for positive angles).
      const float a = (share[i] * g.ku + (1 - share[i]) * g.kl) * lift[i];
      float sa, ca;
      sincos_poly(a, sa, ca);
      const float yy = ly[i] * ca + lz[i] * sa;
      const float zz = -ly[i] * sa + lz[i] * ca;
      // Turn: rotation about +y (front moves toward +x for positive yaw).
      float sb, cb;
      sincos_poly(g.yaw * turn[i], sb, cb);
      x[i] = lx[i] * cb + zz * sb;
      y[i] = yy;
      z[i] = -lx[i] * sb + zz * cb;
    }
  } else if (model == LidModel::none) {
    for (size_t i = 0; i < n; ++i) x[i] = lx[i], y[i] = ly[i], z[i] = lz[i];
  } else {
    // rest + k_upper · unit_upper + k_lower · unit_lower (thesis eqs. 3.1, 3.5)
    const float *ux = K.ux.data() + b, *uy = K.uy.data() + b, *uz = K.uz.data() + b;
    const float *vx = K.vx.data() + b, *vy = K.vy.data() + b, *vz = K.vz.data() + b;
    for (size_t i = 0; i < n; ++i) {
      x[i] = lx[i] + g.ku * ux[i] + g.kl * vx[i];
      y[i] = ly[i] + g.ku * uy[i] + g.kl * vy[i];
      z[i] = lz[i] + g.ku * uz[i] + g.kl * vz[i];
    }
  }
}

// The margins in cylindrical coordinates about the eye's horizontal axis, as
// the gaze stage leaves them (apply_blink_closure's mx, mr, mphi).
struct Margins {
  std::array<float, EyeLids::kMaxMarginVertices> x, r, phi;
};

void margins_after_gaze(const LidKernelData& K, LidMethod method, const GazeDrive& g, Margins& m) {
  for (size_t j = 0; j < K.margin_entry.size(); ++j) {
    float x, y, z;
    if (const int32_t i = K.margin_entry[j]; i >= 0) {
      gaze_stage(K, method, g, size_t(i), size_t(i) + 1, &x, &y, &z);
    } else {
      const Vec3& l = K.margin_rest_local[j];
      x = l.x(), y = l.y(), z = l.z();
    }
    m.x[j] = x;
    m.r[j] = std::sqrt(y * y + z * z);
    m.phi[j] = std::atan2(y, z);
  }
}

// Blink closure of entries [b, e) (apply_blink_closure's equations): the lid
// turns by b·w·Δφ about the eye's horizontal axis, moves b·w·Δρ off it and
// b·w·Δx along it, then the nasal shift turns it about the vertical axis.
[[gnu::always_inline]] inline void closure_stage(const LidKernelData& K, const Margins& m, float blink, size_t b, size_t e, float* __restrict x,
                   float* __restrict y, float* __restrict z) {
  const size_t n = e - b;
  const float lam = float(kLowerLidClosureShare);
  alignas(64) float dphi[kChunk], dx[kChunk], dr[kChunk], bw[kChunk];
  {
    // The margin targets (gathers from the small margin arrays).
    const float *share = K.closure_share.data() + b, *w = K.closure.data() + b;
    const int32_t *ua = K.ua.data() + b, *ub = K.ub.data() + b, *la = K.la.data() + b, *lb = K.lb.data() + b;
    const float *ut = K.ut.data() + b, *lt = K.lt.data() + b;
    for (size_t i = 0; i < n; ++i) {
      auto at = [&](const std::array<float, EyeLids::kMaxMarginVertices>& a, int32_t s0, int32_t s1, float t) {
        return (1 - t) * a[size_t(s0)] + t * a[size_t(s1)];
      };
      const float f = lam - share[i];
      const float gap = std::max(0.f, at(m.phi, ua[i], ub[i], ut[i]) - at(m.phi, la[i], lb[i], lt[i]));
      bw[i] = blink * std::max(w[i], 0.f);  // the reference skips w <= 0
      dphi[i] = bw[i] * (f * gap);
      dx[i] = bw[i] * (f * (at(m.x, ua[i], ub[i], ut[i]) - at(m.x, la[i], lb[i], lt[i])));
      dr[i] = bw[i] * (f * (at(m.r, ua[i], ub[i], ut[i]) - at(m.r, la[i], lb[i], lt[i])));
    }
  }
  const float* nasal = K.nasal.data() + b;
  for (size_t i = 0; i < n; ++i) {
    const float rho = std::sqrt(y[i] * y[i] + z[i] * z[i]);
    float sa, ca;
    sincos_poly(dphi[i], sa, ca);
    const float scale = rho > 1e-6f ? (rho + dr[i]) / rho : 1.f;
    const float xx = x[i] + dx[i];
    const float yy = scale * (y[i] * ca + z[i] * sa);
    const float zz = scale * (-y[i] * sa + z[i] * ca);
    // Nasal shift (0 where the vertex takes none: an exact identity).
    const float rxz = std::max(1.f, std::sqrt(xx * xx + zz * zz));
    float sb, cb;
    sincos_poly(bw[i] * nasal[i] / rxz, sb, cb);
    x[i] = xx * cb + zz * sb;
    y[i] = yy;
    z[i] = -xx * sb + zz * cb;
  }
}

// Eye frame -> head frame, in place (EyeFrame::to_world).
[[gnu::always_inline]] inline void to_head_frame(const EyeFrame& F, size_t n, float* __restrict x, float* __restrict y, float* __restrict z) {
  for (size_t i = 0; i < n; ++i) {
    const float lx = x[i], ly = y[i], lz = z[i];
    x[i] = F.origin.x() + lx * F.x.x() + ly * F.y.x() + lz * F.z.x();
    y[i] = F.origin.y() + lx * F.x.y() + ly * F.y.y() + lz * F.z.y();
    z[i] = F.origin.z() + lx * F.x.z() + ly * F.y.z() + lz * F.z.z();
  }
}

// Globe contact of entries [b, e), head frame (keep_lid_on_globe's equations,
// through the same EyeballSurface: radius_along's arithmetic, written out per
// model with the model chosen outside the loops). Three loops, so that the two
// heavy ones vectorise: directions and the profile's table position, then the
// table lookups alone (scalar loads: this compiler's x86 tuning makes no
// gathers), then the push onto the surface. The sphere-and-cap model needs no
// table and does the radius in the first loop.
template <bool kMeasured>
[[gnu::always_inline]] inline void contact_loop(const LidKernelData& K, const Eyeball& eye, const EyeballSurface& surface,
                                                float strength, size_t b, size_t e, float* __restrict x, float* __restrict y,
                                                float* __restrict z) {
  const float *cw = K.contact.data() + b, *keep = K.keep.data() + b;
  const size_t n = e - b;
  const float cx = eye.centre.x(), cy = eye.centre.y(), cz = eye.centre.z();
  const float ax = surface.axis.x(), ay = surface.axis.y(), az = surface.axis.z();
  constexpr int kLast = GlobeProfile::kSamples - 1;
  const float o = surface.cornea_offset_mm, rc = surface.cornea_radius_mm, rs = surface.radius_mm;
  alignas(64) float rr[kChunk], ux[kChunk], uy[kChunk], uz[kChunk], radius[kChunk], frac[kChunk];
  alignas(64) int32_t slot[kChunk];
  for (size_t i = 0; i < n; ++i) {
    const float qx = x[i] - cx, qy = y[i] - cy, qz = z[i] - cz;
    const float r = std::sqrt(qx * qx + qy * qy + qz * qz);
    const float inv = r > 1e-6f ? 1 / r : 0.f;
    const float dx = qx * inv, dy = qy * inv, dz = qz * inv;
    const float c = dx * ax + dy * ay + dz * az;
    rr[i] = r, ux[i] = dx, uy[i] = dy, uz[i] = dz;
    if constexpr (kMeasured) {  // GlobeProfile::at_half_chord's position
      const float h = std::sqrt(std::max(0.f, 0.5f * (1.f - c)));
      const float t = std::min(std::max(h, 0.f), 1.f) * float(kLast);
      const int32_t k = std::min(int32_t(t), kLast - 1);
      slot[i] = k;
      frac[i] = t - float(k);
    } else {  // the ray against the corneal sphere, or the sclera
      const float bb = o * c;
      const float disc = bb * bb - o * o + rc * rc;
      const float t_cornea = disc >= 0 ? bb + std::sqrt(std::max(disc, 0.f)) : 0.f;
      radius[i] = std::max(rs, t_cornea);
    }
  }
  if constexpr (kMeasured) {
    const float* table = surface.profile.radius_mm.data();
    for (size_t i = 0; i < n; ++i) {
      const int32_t k = slot[i];
      radius[i] = table[k] + frac[i] * (table[k + 1] - table[k]);
    }
  }
  for (size_t i = 0; i < n; ++i) {
    const float w = strength * cw[i];
    const float r = rr[i];
    const float target = radius[i] + keep[i];
    const bool push = w > 0 && r > 1e-6f && r < target;
    const float nr = r + w * (target - r);
    x[i] = push ? cx + nr * ux[i] : x[i];
    y[i] = push ? cy + nr * uy[i] : y[i];
    z[i] = push ? cz + nr * uz[i] : z[i];
  }
}

[[gnu::always_inline]] inline void contact_stage(const LidKernelData& K, const Eyeball& eye, const EyeballSurface& surface, float strength,
                   size_t b, size_t e, float* __restrict x, float* __restrict y, float* __restrict z) {
  if (surface.measured) contact_loop<true>(K, eye, surface, strength, b, e, x, y, z);
  else contact_loop<false>(K, eye, surface, strength, b, e, x, y, z);
}

}  // namespace

void build_lid_kernel(const Mesh& rest, LidMethod method, EyeLids& L) {
  const LidRegions& R = L.regions;
  LidKernelData& K = L.kernel;
  const size_t n = R.vertices.size();
  K = {};
  // Entry order: globe contact only, contact and closure, closure only,
  // neither; so each of the two stages runs over one contiguous range and
  // skips the vertices it leaves alone (the vertices are independent: the
  // order changes no result).
  auto group = [&](size_t i) {
    const bool contact = L.contact_weight[i] > 0, closure = L.closure_weight[i] > 0;
    return contact ? (closure ? 1 : 0) : (closure ? 2 : 3);
  };
  std::vector<uint32_t> order(n);
  for (size_t i = 0; i < n; ++i) order[i] = uint32_t(i);
  std::stable_sort(order.begin(), order.end(), [&](uint32_t a, uint32_t b) { return group(a) < group(b); });
  std::array<size_t, 4> count{};
  for (size_t i = 0; i < n; ++i) ++count[size_t(group(i))];
  K.closure_begin = count[0];
  K.closure_end = count[0] + count[1] + count[2];
  K.contact_end = count[0] + count[1];
  auto per = [&](auto f) { return per_entry(n, [&](size_t i) { return f(size_t(order[i])); }); };
  K.vertex.resize(n);
  for (size_t i = 0; i < n; ++i) K.vertex[i] = R.vertices[order[i]];
  K.lx = per([&](size_t i) { return L.rest_local[i].x(); });
  K.ly = per([&](size_t i) { return L.rest_local[i].y(); });
  K.lz = per([&](size_t i) { return L.rest_local[i].z(); });
  K.share = per([&](size_t i) { return R.upper_share[i]; });
  if (lid_method_traits(method).model == LidModel::globe_arcs) {
    K.lift = per([&](size_t i) { return L.lift_weight[i]; });
    K.turn = per([&](size_t i) { return L.turn_weight[i]; });
  } else if (lid_method_traits(method).muscle_field()) {
    auto local = [&](const std::vector<Vec3>& u, const Vec3& axis) {
      // A displacement: the frame's axes only, no centre.
      return per([&](size_t i) { return u[i].dot(axis); });
    };
    K.ux = local(L.unit_upper, R.frame.x), K.uy = local(L.unit_upper, R.frame.y), K.uz = local(L.unit_upper, R.frame.z);
    K.vx = local(L.unit_lower, R.frame.x), K.vy = local(L.unit_lower, R.frame.y), K.vz = local(L.unit_lower, R.frame.z);
  }
  K.closure = per([&](size_t i) { return L.closure_weight[i]; });
  K.closure_share = per([&](size_t i) { return R.edge_share[i]; });
  K.nasal = per([&](size_t i) {
    return L.nasal_reach[i] > 0 ? R.medial_sign * L.nasal_reach[i] * L.nasal_taper[i] * float(kLowerLidNasalMm) : 0.f;
  });
  K.ua.resize(n), K.ub.resize(n), K.la.resize(n), K.lb.resize(n), K.ut.resize(n), K.lt.resize(n);
  for (size_t k = 0; k < n; ++k) {
    const size_t i = order[k];
    K.ua[k] = L.upper_slot[i].a, K.ub[k] = L.upper_slot[i].b, K.ut[k] = L.upper_slot[i].t;
    K.la[k] = L.lower_slot[i].a, K.lb[k] = L.lower_slot[i].b, K.lt[k] = L.lower_slot[i].t;
  }
  K.contact = per([&](size_t i) { return L.contact_weight[i]; });
  K.keep = per([&](size_t i) { return contact_keep_mm(R.rest_clearance_mm[i]); });
  std::vector<int32_t> entry_of(n);
  for (size_t k = 0; k < n; ++k) entry_of[order[k]] = int32_t(k);
  for (uint32_t v : L.margin_vertices) {
    const auto it = std::lower_bound(R.vertices.begin(), R.vertices.end(), v);
    const bool in_region = it != R.vertices.end() && *it == v;
    K.margin_entry.push_back(in_region ? entry_of[size_t(it - R.vertices.begin())] : -1);
    K.margin_rest_local.push_back(R.frame.to_local(rest.positions[v]));
  }
}

// Built twice on x86-64 (baseline SSE2 and AVX2, chosen at load time by the
// CPU): the same IEEE operations per vertex (no FMA: -ffp-contract=off), so
// both give the same bits; only the vector width differs.
PALPEBRA_KERNEL_CLONES
void pose_lid_kernel(const EyeLids& L, LidMethod method, const EyeDrive& drive, double contact, Mesh& out) {
  const LidKernelData& K = L.kernel;
  const size_t n = K.vertex.size();
  const GazeDrive g = gaze_drive(method, drive);
  const float blink = float(drive.blink);
  Margins m;
  if (blink > 0) margins_after_gaze(K, method, g, m);
  const EyeballSurface& surface = drive.surface;  // per-eye constants, once per frame (eye_drive)
  Vec3* __restrict pos = out.positions.data();
  alignas(64) float x[kChunk], y[kChunk], z[kChunk];
  for (size_t b = 0; b < n; b += kChunk) {
    const size_t e = std::min(n, b + kChunk);
    gaze_stage(K, method, g, b, e, x, y, z);
    // The closure and contact stages run over their own entry ranges only.
    const size_t cb = std::max(b, K.closure_begin), ce = std::min(e, K.closure_end);
    if (blink > 0 && cb < ce) closure_stage(K, m, blink, cb, ce, x + (cb - b), y + (cb - b), z + (cb - b));
    to_head_frame(L.regions.frame, e - b, x, y, z);
    const size_t ke = std::min(e, K.contact_end);
    if (contact > 0 && b < ke) contact_stage(K, L.eyeball, surface, float(contact), b, ke, x, y, z);
    const uint32_t* v = K.vertex.data() + b;
    for (size_t i = 0; i < e - b; ++i) pos[v[i]] = Vec3(x[i], y[i], z[i]);
  }
}

// The contact stage alone over the mesh as it stands (the expression's skin
// field goes in between the closure and the contact): the same loads, the same
// contact_stage, so the same bits as the fused pass for a vertex the skin field
// leaves alone.
PALPEBRA_KERNEL_CLONES
void contact_lid_kernel(const EyeLids& L, const EyeDrive& drive, double contact, Mesh& out) {
  const LidKernelData& K = L.kernel;
  if (!(contact > 0)) return;
  const EyeballSurface& surface = drive.surface;
  Vec3* __restrict pos = out.positions.data();
  alignas(64) float x[kChunk], y[kChunk], z[kChunk];
  for (size_t b = 0; b < K.contact_end; b += kChunk) {
    const size_t e = std::min(K.contact_end, b + kChunk);
    const uint32_t* v = K.vertex.data() + b;
    for (size_t i = 0; i < e - b; ++i) x[i] = pos[v[i]].x(), y[i] = pos[v[i]].y(), z[i] = pos[v[i]].z();
    contact_stage(K, L.eyeball, surface, float(contact), b, e, x, y, z);
    for (size_t i = 0; i < e - b; ++i) pos[v[i]] = Vec3(x[i], y[i], z[i]);
  }
}

}  // namespace palpebra::detail
