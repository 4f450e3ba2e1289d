// Placing the upper-face expression muscles from the rig's landmarks.
#include "palpebra/expressions/face_muscles.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "skin_vertices.hpp"

namespace palpebra {

float FaceMuscles::side_weight(Side s, float x) const {
  const float sx = s == Side::left ? x : -x;
  const float t = std::clamp((sx + 0.5f * midline_mm) / midline_mm, 0.f, 1.f);
  return t * t * (3 - 2 * t);
}

namespace {

struct Placer {
  const Head& head;
  FaceFrame frame;
  std::vector<uint32_t> skin;
  std::vector<Vec3> local;  // per skin entry

  // The front-most skin vertex at face-frame (x, y), searching a growing square.
  Result<uint32_t> front(float x, float y, const char* what, Side side) const {
    for (float tol = 1.5f; tol <= 12.f; tol *= 2) {
      float best = -std::numeric_limits<float>::infinity();
      int found = -1;
      for (size_t i = 0; i < skin.size(); ++i) {
        const Vec3& p = local[i];
        if (std::abs(p.x() - x) <= tol && std::abs(p.y() - y) <= tol && p.z() > best) best = p.z(), found = int(i);
      }
      if (found >= 0) return skin[size_t(found)];
    }
    return Error{std::string("expression muscles, ") + side_name(side) + " side: no skin where the " + what +
                 " should be (face-frame x " + std::to_string(x) + " mm, y " + std::to_string(y) + " mm)"};
  }
  // The skin vertex nearest the face-frame point l.
  uint32_t nearest(const Vec3& l) const {
    size_t best = 0;
    for (size_t i = 1; i < skin.size(); ++i)
      if ((local[i] - l).squaredNorm() < (local[best] - l).squaredNorm()) best = i;
    return skin[best];
  }
  Vec3 at(uint32_t v) const { return head.mesh.positions[v]; }
  // A point `depth` mm under the skin vertex v (against the face's forward).
  Vec3 under(uint32_t v, float depth) const { return at(v) - depth * frame.z; }
};

Result<LinearMuscle> linear(const Vec3& v1, const Vec3& v2, double zone_deg, double reach_below_mm) {
  LinearMuscle m;
  m.attachment = v1;
  m.insertion = v2;
  m.zone_deg = zone_deg;
  m.falloff_start_mm = double((v2 - v1).norm());
  m.falloff_finish_mm = m.falloff_start_mm + reach_below_mm;
  if (Result<void> ok = validate_linear_muscle(m); !ok) return ok.error();
  return m;
}

}  // namespace

Result<FaceMuscles> place_face_muscles(const Head& head) {
  const Eyeball& L = head.rig.eyes[0].eyeball;
  const Eyeball& R = head.rig.eyes[1].eyeball;
  FaceMuscles fm;
  FaceFrame& f = fm.frame;
  f.origin = 0.5f * (L.centre + R.centre);
  const Vec3 across = L.centre - R.centre;
  if (!(across.norm() > 1.f) || !(L.radius_mm > 0.5f) || !(R.radius_mm > 0.5f))
    return Error{"expression muscles: the rig's eyes are degenerate (centres less than 1 mm apart or radius under 0.5 mm)"};
  f.x = across.normalized();
  Vec3 up = (L.up + R.up);
  up -= up.dot(f.x) * f.x;
  if (!(up.norm() > 1e-3f)) return Error{"expression muscles: the rig's eye up directions are degenerate"};
  f.y = up.normalized();
  f.z = f.x.cross(f.y);

  Placer P{head, f, {}, {}};
  const std::vector<uint8_t> mask = detail::skin_vertex_mask(head);
  for (uint32_t v = 0; v < mask.size(); ++v)
    if (mask[v]) {
      P.skin.push_back(v);
      P.local.push_back(f.to_local(head.mesh.positions[v]));
    }
  if (P.skin.empty()) return Error{"expression muscles: the head has no skin vertices"};

  auto brows = find_brow_lines(head, f);
  if (!brows) return Error{"expression muscles: " + brows.error().message};

  for (Side side : {Side::left, Side::right}) {
    const Eyeball& eye = head.rig[side].eyeball;
    SideMuscles& m = fm.sides[size_t(side)];
    m.brow = (*brows)[size_t(side)];
    const Vec3 c = f.to_local(eye.centre);
    const Vec3 mc = f.to_local(head.mesh.positions[head.rig[side].medial_canthus()]);
    const float s = side == Side::left ? 1.f : -1.f;
    const float h = std::abs(c.x()), r = eye.radius_mm;
    auto front = [&](float x, float y, const char* what) { return P.front(s * x, y, what, side); };
    // The brow's landmarks (brow_line.hpp); x below are distances from the midline.
    const Vec3 b_med = m.brow.medial.local, b_mid = m.brow.middle.local, b_tail = m.brow.tail.local;
    const float xm = std::abs(b_med.x()), xt = std::abs(b_tail.x());
    // The medial canthus's height (the eye centre's when the canthi were not used).
    const float mc_y = m.brow.from_canthi ? mc.y() : c.y() - 1.f;

    // The brow's vertices: the skin nearest its landmarks.
    Result<uint32_t> bm = P.nearest(b_med), bc = P.nearest(b_mid), bl = P.nearest(b_tail);
    // Glabella between the brows' heads, a little below them.
    auto gl = front(0.27f * xm, b_med.y() - 2, "glabella");
    auto ck = front(h, c.y() - 1.5f * r, "cheek");
    // The ala's lateral edge under the brow's head (the classic proportions'
    // vertical through the ala and the medial canthus), at C.y − 3R.
    auto al = front(0.9f * xm, c.y() - 3.0f * r, "ala of the nose");
    // Frontalis: its fibres rise from the brow to the galea, medially straight
    // up over the brow's head, laterally obliquely, up and medially from the
    // tail to above the point midway between the eye centre and the tail.
    auto fr_m = front(0.93f * xm, b_med.y() + 48, "frontalis origin (medial)");
    auto fr_l = front(0.5f * (h + xt), b_tail.y() + 44, "frontalis origin (lateral)");
    // Corrugator: from the medial end of the superciliary arch, halfway between
    // the midline and the brow's head, below the brow.
    auto co = front(0.35f * xm, b_med.y() - 4, "corrugator origin");
    // Procerus on the nasal bone below the nasion; depressor supercilii on the
    // frontal process of the maxilla above the medial canthus; levator labii
    // superioris alaeque nasi on the same process, medial of the canthus (so
    // it lifts the ala up and toward the midline).
    auto pr = front(0.22f * xm, mc_y - 3, "procerus origin (nasal bone)");
    auto ds = front(0.78f * xm, mc_y + 7, "depressor supercilii origin");
    auto ln = front(0.6f * xm, mc_y - 1, "levator labii alaeque nasi origin");
    for (const Result<uint32_t>* x : {&bm, &bc, &bl, &gl, &ck, &al, &fr_m, &fr_l, &co, &pr, &ds, &ln})
      if (!*x) return x->error();
    m.brow_medial = *bm, m.brow_middle = *bc, m.brow_lateral = *bl, m.cheek = *ck, m.ala = *al;

    struct Spec {
      LinearMuscle* muscle;
      double* k;
      Vec3 v1, v2;
      double zone_deg, reach_mm, distance_mm;
      const char* name;
    };
    const Spec specs[] = {
        {&m.frontalis_medial, &m.k_frontalis_medial, P.under(*fr_m, 5), P.at(*bm), 30, 14, kFrontalisMedialMm,
         "frontalis (medial part)"},
        {&m.frontalis_lateral, &m.k_frontalis_lateral, P.under(*fr_l, 5), P.at(*bl), 30, 14, kFrontalisLateralMm,
         "frontalis (lateral part)"},
        {&m.corrugator, &m.k_corrugator, P.under(*co, 8), P.at(*bc), 25, 10, kCorrugatorMm, "corrugator supercilii"},
        {&m.procerus, &m.k_procerus, P.under(*pr, 3), P.at(*gl), 35, 10, kProcerusMm, "procerus"},
        {&m.depressor_supercilii, &m.k_depressor, P.under(*ds, 6), P.at(*bm), 25, 8, kDepressorSuperciliiMm,
         "depressor supercilii"},
        {&m.levator_alaeque_nasi, &m.k_levator_alaeque_nasi, P.under(*ln, 6), P.at(*al), 20, 8, kLevatorAlaeNasiMm,
         "levator labii superioris alaeque nasi"},
    };
    for (const Spec& sp : specs) {
      auto lm = linear(sp.v1, sp.v2, sp.zone_deg, sp.reach_mm);
      if (!lm) return Error{std::string("expression muscles, ") + side_name(side) + " " + sp.name + ": " + lm.error().message};
      *sp.muscle = *lm;
      // Thesis eq. 3.4: the contraction that moves the insertion by the distance.
      auto k = linear_muscle_contraction_for(*sp.muscle, sp.v2, sp.distance_mm);
      if (!k) return Error{std::string("expression muscles, ") + side_name(side) + " " + sp.name + ": " + k.error().message};
      *sp.k = *k;
    }
    // Frontalis, central fibres: straight up from the middle of the brow; its
    // contraction makes up what the medial and lateral parts leave of
    // kFrontalisMiddleMm there (AU1 and AU2 drive it half each).
    {
      auto fr_c = front(std::abs(b_mid.x()), b_mid.y() + 46, "frontalis origin (central)");
      if (!fr_c) return fr_c.error();
      auto lm = linear(P.under(*fr_c, 5), P.at(*bc), 30, 14);
      if (!lm) return Error{std::string("expression muscles, ") + side_name(side) + " frontalis (central fibres): " + lm.error().message};
      m.frontalis_central = *lm;
      const Vec3 pm = P.at(*bc);
      const double lifted = double(f.y.dot(m.frontalis_medial.displacement(pm, m.k_frontalis_medial) +
                                           m.frontalis_lateral.displacement(pm, m.k_frontalis_lateral)));
      const double rest = kFrontalisMiddleMm - lifted;
      if (rest > 0.05) {
        auto k = linear_muscle_contraction_for(m.frontalis_central, pm, rest);
        if (!k) return Error{std::string("expression muscles, ") + side_name(side) + " frontalis (central fibres): " + k.error().message};
        m.k_frontalis_central = *k;
      }
    }
    // Orbicularis oculi, orbital part: a sphincter about the orbit, its centre
    // a little below and in front of the eye centre.
    SphincterMuscle& o = m.orbicularis_orbital;
    o.centre = f.to_world(Vec3(c.x(), c.y() - 0.3f * r, c.z() + 0.6f * r));
    o.axis_x = f.x;
    o.axis_y = f.y;
    o.semi_x_mm = 2.2 * r;
    o.semi_y_mm = 2.1 * r;
    o.depth_start_mm = 12;
    o.depth_finish_mm = 24;
    if (const Result<void> ok = validate_sphincter_muscle(o); !ok)
      return Error{std::string("expression muscles, ") + side_name(side) + " orbicularis (orbital part): " +
                   ok.error().message};
    const Vec3 pc = P.at(*ck);
    const double per_k = double(o.displacement(pc, 1.0).norm());
    if (!(per_k > 1e-6))
      return Error{std::string("expression muscles, ") + side_name(side) +
                   " orbicularis (orbital part): the cheek point lies outside the sphincter"};
    m.k_orbicularis_orbital = kOrbicularisOrbitalMm / per_k;
  }
  return fm;
}

}  // namespace palpebra
