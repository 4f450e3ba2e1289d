// The eyelid engine's expression stage: FACS action units composed with the
// gaze-driven lids (docs/expressions.md).
#include "expression_stage.hpp"

#include <algorithm>
#include <cmath>

#include "lid_engine_data.hpp"
#include "palpebra/eyes/eye_pose.hpp"
#include "palpebra/expressions/lid_actions.hpp"

namespace palpebra {

namespace detail {

float expression_fade(float band) { return 1 - band_falloff(band / 0.7f); }

void record_expression_fade(const LidRegions& R, std::vector<float>& fade, size_t nv) {
  fade.assign(nv, -1.f);
  for (size_t i = 0; i < R.vertices.size(); ++i)
    if (R.vertices[i] < nv) fade[R.vertices[i]] = expression_fade(R.band[i]);
}

void build_expression_stage(const Head& head, EngineData& data, const std::array<std::vector<float>, 2>& fade) {
  ExpressionStage& st = data.expression;
  auto fm = place_face_muscles(head);
  if (!fm) {
    st.unavailable = fm.error().message;
    return;
  }
  st.muscles = *fm;
  const ExpressionField field = build_expression_field(head, st.muscles);
  for (size_t i = 0; i < field.vertices.size(); ++i) {
    const uint32_t v = field.vertices[i];
    int eye = 0;
    if (fade[0][v] >= 0) eye = 0;
    else if (fade[1][v] >= 0) eye = 1;
    else eye = st.muscles.frame.to_local(head.mesh.positions[v]).x() >= 0 ? 0 : 1;
    float f = fade[size_t(eye)][v] >= 0 ? fade[size_t(eye)][v] : 1.f;
    // Skin near a globe (the canthal folds, the conjunctival rims) is left to
    // the lid stages: the field fades out from 8 mm clearance to 0 at 3 mm
    // (the cornea's bulge turned anywhere included), so it cannot push skin
    // the globe contact does not watch into the eye.
    const Vec3& p = head.mesh.positions[v];
    float clearance = 1e9f;
    for (const Eyeball& b : data.eyeballs)
      clearance = std::min(clearance, (p - b.centre).norm() - b.apex_distance_mm());
    f *= 1 - band_falloff((clearance - 3.f) / 5.f);
    if (f <= 0) continue;
    ExpressionEye& E = st.eyes[size_t(eye)];
    const auto& kept = data.eyes[size_t(eye)].regions.vertices;
    const bool in_lids = std::binary_search(kept.begin(), kept.end(), v);
    std::array<Vec3, kSkinChannelCount> u = field.unit[i];
    for (Vec3& d : u) d *= f;
    E.vertices.push_back(v);
    E.in_lids.push_back(in_lids ? 1 : 0);
    E.unit.push_back(u);
    if (!in_lids) E.rest_only.push_back(v);
    st.vertices.push_back(v);
  }
  std::sort(st.vertices.begin(), st.vertices.end());
}

void solve_expression_lids(const Head& head, EngineData& data) {
  Mesh work = head.mesh;
  for (int e = 0; e < 2; ++e) {
    const EyeRig& rig = head.rig.eyes[size_t(e)];
    LidExpressionDrive& L = data.expression.lids[size_t(e)];
    L = {};
    if (!lid_method_traits(data.method).moves_lids()) continue;  // its lids do not move with the muscles
    const EyeCalibration& t = data.tables[size_t(e)];
    L.k_primary_upper = contraction_at(t.upper, 0);
    L.k_primary_lower = contraction_at(t.lower, 0);
    // On the visible lid edge, where the calibration and the measurements take
    // the lids (issue #17): the AUs' millimetres are the same millimetres.
    const MarginPoint mu = visible_margin_midpoint(head.mesh, rig, true),
                      ml = visible_margin_midpoint(head.mesh, rig, false);
    EyeDrive d = eye_drive(rig.eyeball, EyeAngles{0, 0}, L.k_primary_upper, L.k_primary_lower);
    // Vertical displacement of one lid's margin midpoint with its contraction
    // offset by dk from primary (the other lid at primary).
    auto lift = [&](bool upper, double dk) {
      d.k_upper = L.k_primary_upper + (upper ? dk : 0);
      d.k_lower = L.k_primary_lower + (upper ? 0 : dk);
      data.pose_eye(head, e, d, work);
      const MarginPoint& m = upper ? mu : ml;
      return double(m.at(work.positions).y() - m.at(head.mesh.positions).y());
    };
    const double base_u = lift(true, 0), base_l = lift(false, 0);
    const double span_u = t.upper.k_max - t.upper.k_min, span_l = t.lower.k_max - t.lower.k_min;
    // Secant iteration on the measured displacement (as the calibration solves
    // its rows; the linear muscle methods land at once, thesis eqs. 3.4/3.8).
    auto solve = [&](bool upper, double target_mm) {
      const double base = upper ? base_u : base_l;
      auto g = [&](double dk) { return lift(upper, dk) - base - target_mm; };
      const double probe = 1.0;
      double x0 = probe, f0 = g(x0);
      const double slope = (f0 + target_mm) / probe;
      if (!(std::abs(slope) > 1e-4)) return 0.0;  // the lid does not respond
      double x1 = target_mm / slope, f1 = g(x1);
      for (int it = 0; it < 12 && std::abs(f1) > 0.002; ++it) {
        if (f1 == f0) break;
        const double x2 = x1 - f1 * (x1 - x0) / (f1 - f0);
        x0 = x1, f0 = f1;
        x1 = std::clamp(x2, -(upper ? span_u : span_l), upper ? span_u : span_l);
        f1 = g(x1);
      }
      return x1;
    };
    L.au5_upper = solve(true, kAu5UpperLidMm);
    L.au7_upper = solve(true, kAu7UpperLidMm);
    L.au7_lower = solve(false, kAu7LowerLidMm);
    L.au6_lower = solve(false, kAu6LowerLidMm);
    // Limits, from the contraction per millimetre the AUs showed.
    L.upper_max = L.au5_upper * (kUpperLidHighestMm / kAu5UpperLidMm);
    L.upper_min = L.au7_upper * (kUpperLidLowestMm / kAu7UpperLidMm);
    L.lower_max = L.au7_lower * (kLowerLidLimitMm / kAu7LowerLidMm);
    L.lower_min = -L.lower_max;
    if (L.upper_min > L.upper_max) std::swap(L.upper_min, L.upper_max);
    if (L.lower_min > L.lower_max) std::swap(L.lower_min, L.lower_max);
  }
}

namespace {
// k + dk, but never past the limit unless gaze alone already is.
double add_within(double k, double dk, double lo, double hi) {
  if (dk > 0) return std::min(k + dk, std::max(k, hi));
  if (dk < 0) return std::max(k + dk, std::min(k, lo));
  return k;
}
}  // namespace

void drive_expression(const ExpressionStage& st, int e, const Expression& x, const SkinIntensities& skin,
                      EyeDrive& drive) {
  const Side side = Side(e);
  const LidExpressionDrive& L = st.lids[size_t(e)];
  const double du = x.at(ActionUnit::au5, side) * L.au5_upper + x.at(ActionUnit::au7, side) * L.au7_upper;
  const double dl = x.at(ActionUnit::au7, side) * L.au7_lower + x.at(ActionUnit::au6, side) * L.au6_lower;
  drive.k_upper = add_within(drive.k_upper, du, L.k_primary_upper + L.upper_min, L.k_primary_upper + L.upper_max);
  drive.k_lower = add_within(drive.k_lower, dl, L.k_primary_lower + L.lower_min, L.k_primary_lower + L.lower_max);
  drive.blink = combined_blink(drive.blink, x.closure(side));
  if (st.unavailable.empty()) drive.skin = &skin;
}

void apply_expression_skin(const ExpressionEye& E, const SkinIntensities& w, const Mesh& rest, Mesh& out) {
  for (size_t i = 0; i < E.vertices.size(); ++i) {
    const uint32_t v = E.vertices[i];
    Vec3 d = Vec3::Zero();
    for (size_t c = 0; c < kSkinChannelCount; ++c)
      if (w[c] != 0) d += w[c] * E.unit[i][c];
    out.positions[v] = (E.in_lids[i] ? out.positions[v] : rest.positions[v]) + d;
  }
}

void reset_expression_normals(const ExpressionStage& st, const Mesh& rest, Mesh& out) {
  if (out.normals.size() != out.positions.size() || rest.normals.size() != rest.positions.size()) return;
  for (uint32_t v : st.normals_outside_lids) out.normals[v] = rest.normals[v];
}

void reset_expression_skin(const ExpressionEye& E, const Mesh& rest, Mesh& out) {
  const bool normals = out.normals.size() == out.positions.size() && rest.normals.size() == rest.positions.size();
  for (uint32_t v : E.rest_only) {
    out.positions[v] = rest.positions[v];
    if (normals) out.normals[v] = rest.normals[v];
  }
}

}  // namespace detail

Result<void> EyelidEngine::expressions_available() const {
  if (!data_->expression.unavailable.empty()) return Error{data_->expression.unavailable};
  return {};
}

const std::vector<uint32_t>& EyelidEngine::touched_without_expression() const {
  return data_->expression.touched_without;
}

const FaceMuscles& EyelidEngine::face_muscles() const { return data_->expression.muscles; }

std::array<double, 4> EyelidEngine::lid_action_contractions(Side eye) const {
  const detail::LidExpressionDrive& L = data_->expression.lids[size_t(eye)];
  return {L.au5_upper, L.au7_upper, L.au7_lower, L.au6_lower};
}

}  // namespace palpebra
