// The eyelid engine: precomputes each method's per-vertex influence once, then
// poses the globes and lids as a pure function of the state.
#include "palpebra/lids/eyelid_engine.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <limits>

#include <Eigen/LU>

#include "lid_engine_data.hpp"
#include "palpebra/eyes/eye_pose.hpp"

namespace palpebra {

namespace detail {

namespace {
template <class T>
void keep_entries(std::vector<T>& v, const std::vector<uint8_t>& keep) {
  if (v.empty()) return;
  size_t o = 0;
  for (size_t i = 0; i < v.size(); ++i)
    if (keep[i]) v[o++] = v[i];
  v.resize(o);
}

// Drops the region vertices no stage of this method can move: zero gaze,
// closure and contact weights (contact only matters within the cornea's reach:
// the surface's relief, about 1 mm beyond the sclera sphere for the built-in
// globe, 2.7 mm for ICT-FaceKit's measured one).
void keep_only_moving(EyeLids& L) {
  LidRegions& R = L.regions;
  const size_t n = R.vertices.size();
  std::vector<uint8_t> keep(n, 0);
  const float bulge = L.eyeball.surface_relief_mm();
  for (size_t i = 0; i < n; ++i) {
    const bool gaze = (!L.lift_weight.empty() && (L.lift_weight[i] > 0 || L.turn_weight[i] > 0)) ||
                      (!L.unit_upper.empty() && (L.unit_upper[i] != Vec3::Zero() || L.unit_lower[i] != Vec3::Zero()));
    const bool close = L.closure_weight[i] > 0;
    const bool contact = L.contact_weight[i] > 0 && R.rest_clearance_mm[i] < bulge + 0.5f;
    keep[i] = (gaze || close || contact) ? 1 : 0;
  }
  keep_entries(R.vertices, keep);
  keep_entries(R.upper, keep);
  keep_entries(R.distance_mm, keep);
  keep_entries(R.upper_share, keep);
  keep_entries(R.band, keep);
  keep_entries(R.canthal, keep);
  keep_entries(R.rest_clearance_mm, keep);
  keep_entries(R.on_upper, keep);
  keep_entries(R.on_lower, keep);
  keep_entries(R.edge_distance_mm, keep);
  keep_entries(R.edge_upper, keep);
  keep_entries(R.edge_lower, keep);
  keep_entries(R.edge_share, keep);
  keep_entries(L.rest_local, keep);
  keep_entries(L.lift_weight, keep);
  keep_entries(L.turn_weight, keep);
  keep_entries(L.unit_upper, keep);
  keep_entries(L.unit_lower, keep);
  keep_entries(L.closure_weight, keep);
  keep_entries(L.nasal_reach, keep);
  keep_entries(L.nasal_taper, keep);
  keep_entries(L.contact_weight, keep);
  keep_entries(L.upper_slot, keep);
  keep_entries(L.lower_slot, keep);
}

// The method's set-up (lid_method_traits.hpp): the gaze-stage weights of its
// lid model, then its closure weights.
Result<void> set_up_lids(const LidMethodTraits& traits, const Mesh& rest, const EyeRig& rig, EyeLids& L) {
  Result<void> ok;
  switch (traits.model) {
    case LidModel::none: break;
    case LidModel::globe_arcs: ok = setup_palpebra(rest, rig, L); break;
    case LidModel::linear_muscles: ok = setup_waters_linear(rest, rig, L); break;
    case LidModel::eye_muscles: ok = setup_eye_muscle(rest, rig, L); break;
  }
  if (traits.closure == LidClosure::geodesic) closure_weights_geodesic(L);
  else if (ok) ok = closure_weights_sphincter(rest, rig, L);
  return ok;
}
}  // namespace

Result<EngineData> EngineData::build(const Head& head, LidMethod method) {
  if (const Result<void> ok = validate_mesh(head.mesh); !ok) return Error{"head mesh: " + ok.error().message};
  auto regions = build_lid_regions(head);
  if (!regions) return regions.error();
  EngineData d;
  d.method = method;
  d.eyeballs = head.rig.eyeballs();
  const Mesh& rest = head.mesh;
  std::array<std::vector<float>, 2> expression_fade;
  for (int e = 0; e < 2; ++e) {
    const EyeRig& rig = head.rig.eyes[e];
    EyeLids& L = d.eyes[e];
    L.eyeball = rig.eyeball;
    L.regions = std::move(regions.value()[e]);
    const LidRegions& R = L.regions;
    L.rest_local.reserve(R.vertices.size());
    for (uint32_t v : R.vertices) L.rest_local.push_back(R.frame.to_local(rest.positions[v]));
    // Margin slots for the closure stage: the visible lid edge (the lash
    // line), which is what must meet; on a scan whose skin runs on behind it
    // into the socket, closing the boundary loop instead would push the
    // visible lid past the lower one.
    const std::vector<uint32_t>& vis_up = rig.visible_margin(true);
    const std::vector<uint32_t>& vis_lo = rig.visible_margin(false);
    const size_t nm = vis_up.size() + vis_lo.size();
    if (nm > EyeLids::kMaxMarginVertices)
      return Error{std::string("rig, ") + side_name(Side(e)) + " eye: the margins have " + std::to_string(nm) +
                   " vertices; at most " + std::to_string(EyeLids::kMaxMarginVertices) + " are supported"};
    L.margin_vertices = vis_up;
    L.margin_vertices.insert(L.margin_vertices.end(), vis_lo.begin(), vis_lo.end());
    auto slot_of = [&](uint32_t v, bool upper) -> uint16_t {
      const size_t begin = upper ? 0 : vis_up.size();
      const size_t end = upper ? vis_up.size() : nm;
      for (size_t j = begin; j < end; ++j)
        if (L.margin_vertices[j] == v) return uint16_t(j);
      return uint16_t(begin);
    };
    L.upper_slot.resize(R.vertices.size());
    L.lower_slot.resize(R.vertices.size());
    for (size_t i = 0; i < R.vertices.size(); ++i) {
      L.upper_slot[i] = {slot_of(R.edge_upper[i].a, true), slot_of(R.edge_upper[i].b, true), R.edge_upper[i].t};
      L.lower_slot[i] = {slot_of(R.edge_lower[i].a, false), slot_of(R.edge_lower[i].b, false), R.edge_lower[i].t};
    }
    const Result<void> ok = set_up_lids(lid_method_traits(method), rest, rig, L);
    if (!ok) return Error{std::string(side_name(Side(e))) + " eye: " + ok.error().message};
    L.contact_weight.resize(R.vertices.size());
    for (size_t i = 0; i < R.vertices.size(); ++i) {
      const float c0 = R.rest_clearance_mm[i];
      L.contact_weight[i] = 1 - band_falloff((5.0f - c0) / 2.0f);  // 1 up to 3 mm, 0 from 5 mm
    }
    for (const auto& a : rig.attached) {
      if (a[0] >= rest.positions.size() || a[1] >= rest.positions.size()) continue;
      // Root the attached vertex on the nearest point of its margin polyline, so
      // neighbouring lashes follow the margin smoothly.
      const bool upper = std::find(rig.upper_margin.begin(), rig.upper_margin.end(), a[1]) != rig.upper_margin.end();
      const auto& margin = upper ? rig.upper_margin : rig.lower_margin;
      MarginLerp root{a[1], a[1], 0};
      const size_t slot0 = upper ? 0 : rig.upper_margin.size();
      std::array<uint16_t, 2> slot{uint16_t(slot0), uint16_t(slot0)};
      if (std::find(margin.begin(), margin.end(), a[1]) != margin.end()) {
        float best = std::numeric_limits<float>::infinity();
        const Vec3& p = rest.positions[a[0]];
        for (size_t k = 0; k + 1 < margin.size(); ++k) {
          const Vec3 &A = rest.positions[margin[k]], &B = rest.positions[margin[k + 1]];
          const Vec3 ab = B - A;
          const float len2 = ab.squaredNorm();
          const float t = len2 > 0 ? std::clamp((p - A).dot(ab) / len2, 0.f, 1.f) : 0.f;
          const float d = (A + t * ab - p).squaredNorm();
          if (d < best)
            best = d, root = {margin[k], margin[k + 1], t}, slot = {uint16_t(slot0 + k), uint16_t(slot0 + k + 1)};
        }
      }
      const Vec3 at = (1 - root.t) * rest.positions[root.a] + root.t * rest.positions[root.b];
      const Vec3 offset = rest.positions[a[0]] - at;
      // Its offset in the interpolated rest frame: F⁻¹ · offset.
      Vec3 local = Vec3::Constant(std::numeric_limits<float>::quiet_NaN());  // NaN: translate only
      if (L.margin_rest_frame.empty()) {
        L.attach_margin_vertices = rig.upper_margin;
        L.attach_margin_vertices.insert(L.attach_margin_vertices.end(), rig.lower_margin.begin(), rig.lower_margin.end());
        if (L.attach_margin_vertices.size() > EyeLids::kMaxMarginVertices)
          return Error{std::string("rig, ") + side_name(Side(e)) + " eye: the margins have " +
                       std::to_string(L.attach_margin_vertices.size()) + " vertices; at most " +
                       std::to_string(EyeLids::kMaxMarginVertices) + " are supported"};
        L.margin_rest_frame.resize(L.attach_margin_vertices.size());
        L.upper_slots = rig.upper_margin.size();
        margin_frames(rest.positions.data(), L.eyeball.centre, L.attach_margin_vertices, L.upper_slots, nullptr,
                      L.margin_rest_frame.data());
      }
      Eigen::Matrix3f F;
      for (int c = 0; c < 3; ++c)
        F.col(c) = (1 - root.t) * L.margin_rest_frame[slot[0]][size_t(c)] + root.t * L.margin_rest_frame[slot[1]][size_t(c)];
      if (std::abs(F.determinant()) > 0.5f) local = F.inverse() * offset;
      if (std::binary_search(rig.canthal.begin(), rig.canthal.end(), a[0])) {
        L.canthal_entry.push_back(uint32_t(L.attached.size()));
        L.canthal_depth.push_back((at - L.eyeball.centre).norm() - (rest.positions[a[0]] - L.eyeball.centre).norm());
      }
      L.attached.push_back(a);
      L.attached_root.push_back(root);
      L.attached_slot.push_back(slot);
      L.attached_offset.push_back(offset);
      L.attached_local.push_back(local);
    }
    record_expression_fade(L.regions, expression_fade[size_t(e)], rest.positions.size());
    keep_only_moving(L);
    build_lid_kernel(rest, method, L);
  }
  build_expression_stage(head, d, expression_fade);
  return d;
}

void EngineData::pose_eye(const Head& head, int e, const EyeDrive& drive, Mesh& out) const {
  const EyeLids& L = eyes[e];
  const double contact = lid_method_traits(method).contact_strength(drive.blink);
  if (drive.skin) {
    // With an expression the skin field goes in between the blink closure and
    // the globe contact (as in pose_eye_reference), so the fused pass runs
    // without its contact stage, and the kernel's contact stage follows.
    pose_lid_kernel(L, method, drive, 0.0, out);
    apply_expression_skin(expression.eyes[size_t(e)], *drive.skin, head.mesh, out);
    contact_lid_kernel(L, drive, contact, out);
  } else {
    // Gaze stage, blink closure and globe contact, fused (lid_pose_kernel.cpp).
    pose_lid_kernel(L, method, drive, contact, out);
    reset_expression_skin(expression.eyes[size_t(e)], head.mesh, out);
  }
  move_attached(L, out);
}

void EngineData::pose_eye_reference(const Head& head, int e, const EyeDrive& drive, Mesh& out) const {
  const EyeLids& L = eyes[e];
  const Mesh& rest = head.mesh;
  switch (lid_method_traits(method).model) {
    case LidModel::none: deform_static(L, rest, out); break;
    case LidModel::globe_arcs: deform_palpebra(L, drive, rest, out); break;
    case LidModel::linear_muscles:
    case LidModel::eye_muscles: deform_muscles(L, drive, rest, out); break;
  }
  if (drive.blink > 0) apply_blink_closure(L, drive.blink, out);
  if (drive.skin) apply_expression_skin(expression.eyes[size_t(e)], *drive.skin, rest, out);
  else reset_expression_skin(expression.eyes[size_t(e)], rest, out);
  const double contact = lid_method_traits(method).contact_strength(drive.blink);
  if (contact > 0) keep_lid_on_globe(L, drive.gaze, contact, out);
  move_attached_reference(L, rest, out);
}

namespace {
// Canthal tissue no farther from the eye's centre c than its root now is,
// less its rest depth below it.
void keep_behind_skin(const EyeLids& L, size_t k, const Vec3& root, Vec3& p) {
  const Vec3& c = L.eyeball.centre;
  const float limit = (root - c).norm() - L.canthal_depth[k];
  const Vec3 q = p - c;
  const float r = q.norm();
  if (r > limit && r > 0 && limit > 0) p = c + (limit / r) * q;
}
}  // namespace

// Attached parts (lashes, canthal tissue) turn rigidly about their root on the
// margin polyline with the margin's local frame, so lashes swing down with
// the lid in a blink. Each vertex is rooted at its own nearest margin point;
// a lash's root and tip share about the same one (a lash stands across the
// margin, so its points' nearest margin points nearly coincide), and the
// frame varies smoothly along the margin (interpolated tangents), so a strip
// turns without twisting.
void move_attached(const EyeLids& L, Mesh& out) {
  if (L.attached.empty()) return;
  Vec3* __restrict pos = out.positions.data();
  // The margin's frames now, once per eye (on the stack: no allocation).
  std::array<std::array<Vec3, 3>, EyeLids::kMaxMarginVertices> frames;
  margin_frames(pos, L.eyeball.centre, L.attach_margin_vertices, L.upper_slots, L.margin_rest_frame.data(),
                frames.data());
  size_t k = 0;
  for (size_t j = 0; j < L.attached.size(); ++j) {
    const MarginLerp& r = L.attached_root[j];
    const Vec3& local = L.attached_local[j];
    const Vec3 root = (1 - r.t) * pos[r.a] + r.t * pos[r.b];
    Vec3 p;
    if (std::isnan(local.x())) {
      p = root + L.attached_offset[j];
    } else {
      const auto& fa = frames[L.attached_slot[j][0]];
      const auto& fb = frames[L.attached_slot[j][1]];
      p = root + (1 - r.t) * (local.x() * fa[0] + local.y() * fa[1] + local.z() * fa[2]) +
          r.t * (local.x() * fb[0] + local.y() * fb[1] + local.z() * fb[2]);
    }
    if (k < L.canthal_entry.size() && L.canthal_entry[k] == j) keep_behind_skin(L, k++, root, p);
    pos[L.attached[j][0]] = p;
  }
}

void move_attached_reference(const EyeLids& L, const Mesh& rest, Mesh& out) {
  std::vector<std::array<Vec3, 3>> f0(L.attach_margin_vertices.size()), f1(L.attach_margin_vertices.size());
  margin_frames(rest.positions.data(), L.eyeball.centre, L.attach_margin_vertices, L.upper_slots, nullptr, f0.data());
  margin_frames(out.positions.data(), L.eyeball.centre, L.attach_margin_vertices, L.upper_slots, f0.data(), f1.data());
  for (size_t j = 0; j < L.attached.size(); ++j) {
    const uint32_t v = L.attached[j][0];
    const MarginLerp& r = L.attached_root[j];
    const Vec3 root0 = (1 - r.t) * rest.positions[r.a] + r.t * rest.positions[r.b];
    const Vec3 root1 = (1 - r.t) * out.positions[r.a] + r.t * out.positions[r.b];
    const Vec3 d = rest.positions[v] - root0;
    Vec3 p = root1 + d;
    Eigen::Matrix3f F0, F1;
    for (int c = 0; c < 3; ++c) {
      F0.col(c) = (1 - r.t) * f0[L.attached_slot[j][0]][size_t(c)] + r.t * f0[L.attached_slot[j][1]][size_t(c)];
      F1.col(c) = (1 - r.t) * f1[L.attached_slot[j][0]][size_t(c)] + r.t * f1[L.attached_slot[j][1]][size_t(c)];
    }
    if (std::abs(F0.determinant()) > 0.5f) p = root1 + F1 * (F0.inverse() * d);
    const auto it = std::lower_bound(L.canthal_entry.begin(), L.canthal_entry.end(), uint32_t(j));
    if (it != L.canthal_entry.end() && *it == j) keep_behind_skin(L, size_t(it - L.canthal_entry.begin()), root1, p);
    out.positions[v] = p;
  }
}

}  // namespace detail

Result<EyelidEngine> EyelidEngine::finish(const Head& head, LidMethod method, detail::EngineData built,
                                          const Calibration& calibration) {
  auto data = std::make_shared<detail::EngineData>(std::move(built));
  if (lid_method_traits(method).moves_lids()) {
    const MethodCalibration* mc = calibration.find(method);
    if (!mc)
      return Error{"calibration (targets '" + calibration.targets_name + "') has no tables for method '" +
                   lid_method_name(method) + "'; calibrate that method first"};
    for (Side s : {Side::left, Side::right}) {
      const EyeCalibration& ec = mc->eyes[static_cast<int>(s)];
      for (const ContractionTable* t : {&ec.upper, &ec.lower}) {
        const Result<void> ok = validate_contraction_table(*t);
        if (!ok) return Error{std::string("calibration, ") + side_name(s) + " eye: " + ok.error().message};
        if (t->pitch_deg.empty())
          return Error{std::string("calibration, ") + side_name(s) + " eye: empty contraction table for method '" +
                       lid_method_name(method) + "'"};
      }
    }
    data->tables = mc->eyes;
  }
  detail::solve_expression_lids(head, *data);
  EyelidEngine e;
  e.head_ = &head;
  e.method_ = method;
  for (const EyeRig& eye : head.rig.eyes)
    e.touched_.insert(e.touched_.end(), eye.eyeball.vertices.begin(), eye.eyeball.vertices.end());
  std::vector<uint32_t> lid;
  for (const detail::EyeLids& L : data->eyes) {
    lid.insert(lid.end(), L.regions.vertices.begin(), L.regions.vertices.end());
    for (const auto& a : L.attached) lid.push_back(a[0]);
  }
  std::sort(lid.begin(), lid.end());
  lid.erase(std::unique(lid.begin(), lid.end()), lid.end());
  e.touched_.insert(e.touched_.end(), lid.begin(), lid.end());
  std::sort(e.touched_.begin(), e.touched_.end());
  e.touched_.erase(std::unique(e.touched_.begin(), e.touched_.end()), e.touched_.end());
  data->expression.touched_without = e.touched_;
  e.touched_.insert(e.touched_.end(), data->expression.vertices.begin(), data->expression.vertices.end());
  std::sort(e.touched_.begin(), e.touched_.end());
  e.touched_.erase(std::unique(e.touched_.begin(), e.touched_.end()), e.touched_.end());
  if (head.mesh.normals.size() == head.mesh.positions.size()) {
    data->normals = make_normal_update(head.mesh, lid);
    data->update_normals = true;
    std::vector<uint32_t> with_skin = lid;
    with_skin.insert(with_skin.end(), data->expression.vertices.begin(), data->expression.vertices.end());
    data->expression.normals = make_normal_update(head.mesh, with_skin);
    std::set_difference(data->expression.normals.vertices.begin(), data->expression.normals.vertices.end(),
                        data->normals.vertices.begin(), data->normals.vertices.end(),
                        std::back_inserter(data->expression.normals_outside_lids));
  }
  detail::EngineData::attach(e, std::move(data));
  return e;
}

Result<EyelidEngine> EyelidEngine::create(const Head& head, LidMethod method, const Calibration& calibration) {
  auto built = detail::EngineData::build(head, method);
  if (!built) return built.error();
  return finish(head, method, std::move(built.value()), calibration);
}

Result<EyelidEngine> EyelidEngine::create(const Head& head, LidMethod method) {
  // Built once: the tables are solved on the engine's own data (as calibrate()
  // would on a build of its own).
  const CalibrationTargets targets = thesis_targets();
  if (auto checked = targets_from_rows(targets.name, targets.rows); !checked) return checked.error();
  const bool moves = lid_method_traits(method).moves_lids();
  auto built = detail::EngineData::build(head, method);
  if (!built)
    return moves ? Error{std::string("calibrate ") + lid_method_name(method) + ": " + built.error().message}
                 : built.error();
  Result<MethodCalibration> tables = detail::calibrate_method(head, *built, targets);
  if (!tables) return tables.error();
  Calibration calibration;
  calibration.targets_name = targets.name;
  calibration.targets = targets.rows;
  calibration.methods.push_back(std::move(*tables));
  return finish(head, method, std::move(built.value()), calibration);
}

const std::array<EyeCalibration, 2>& EyelidEngine::tables() const { return data_->tables; }

std::array<double, 2> EyelidEngine::contractions(Side eye, double pitch_deg) const {
  const EyeCalibration& t = data_->tables[static_cast<int>(eye)];
  if (!lid_method_traits(method_).moves_lids()) return {0, 0};
  return {contraction_at(t.upper, pitch_deg), contraction_at(t.lower, pitch_deg)};  // thesis eq. 3.10
}

namespace {
// One eye's drive for a state, the eye turned by `turn`: the contractions its
// lids' tables give (thesis eq. 3.10), its blink, and the expression's lid
// contractions, closure and skin field (docs/expressions.md; no expression:
// exactly the gaze-only drive). `skin` (the state's skin-muscle intensities)
// must outlive the drive.
detail::EyeDrive state_drive(const detail::EngineData& d, const Head& head,
                             const std::array<EyeCalibration, 2>& tables, const LidState& state,
                             const detail::SkinIntensities& skin, const EyeTurn& turn, int e) {
  // Each lid's table is read at the angle that lid follows (its lid saccade
  // may lag the eye), thesis eq. 3.10.
  const EyeCalibration& t = tables[size_t(e)];
  detail::EyeDrive drive = detail::eye_drive(head.rig.eyes[e].eyeball, state.gaze.eye[e], turn,
                                             contraction_at(t.upper, state.lid_pitch(Side(e), 0)),
                                             contraction_at(t.lower, state.lid_pitch(Side(e), 1)), state.blink[e]);
  if (!state.expression.is_zero()) detail::drive_expression(d.expression, e, state.expression, skin, drive);
  return drive;
}

// Normals of the posed region: the lids', or the lids' and the expression
// skin's while an expression is on (the skin outside the lids is reset first).
void update_posed_normals(const detail::EngineData& d, const Head& head, const LidState& state, Mesh& out) {
  const bool with_skin = !state.expression.is_zero() && d.expression.unavailable.empty();
  if (!with_skin) detail::reset_expression_normals(d.expression, head.mesh, out);
  if (d.update_normals && out.normals.size() == out.positions.size())
    update_normals(out, with_skin ? d.expression.normals : d.normals);
}

// Each eye's turn for the frame, computed once (the globe's pose and the
// lids' contact stage both read it).
std::array<EyeTurn, 2> eye_turns(const std::array<Eyeball, 2>& eyeballs, const Gaze& gaze) {
  return {eye_turn(eyeballs[0], gaze.eye[0]), eye_turn(eyeballs[1], gaze.eye[1])};
}
}  // namespace

void EyelidEngine::pose(const LidState& state, Mesh& out) const {
  const Head& head = *head_;
  const std::array<EyeTurn, 2> turns = eye_turns(data_->eyeballs, state.gaze);
  pose_eyeballs(head.mesh, data_->eyeballs, turns, out);
  const detail::SkinIntensities skin = ExpressionField::intensities(state.expression);
  for (int e = 0; e < 2; ++e)
    data_->pose_eye(head, e, state_drive(*data_, head, tables(), state, skin, turns[size_t(e)], e), out);
  update_posed_normals(*data_, head, state, out);
}

void EyelidEngine::pose_reference(const LidState& state, Mesh& out) const {
  const Head& head = *head_;
  const std::array<EyeTurn, 2> turns = eye_turns(data_->eyeballs, state.gaze);
  pose_eyeballs(head.mesh, data_->eyeballs, turns, out);
  const detail::SkinIntensities skin = ExpressionField::intensities(state.expression);
  for (int e = 0; e < 2; ++e)
    data_->pose_eye_reference(head, e, state_drive(*data_, head, tables(), state, skin, turns[size_t(e)], e), out);
  update_posed_normals(*data_, head, state, out);
}

}  // namespace palpebra
