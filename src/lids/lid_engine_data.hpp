// Private to src/lids: what EyelidEngine precomputes per eye, and the stages
// pose() runs. Each method's setup and deformation lives in its own file:
//   waters_linear_lids.cpp  Waters linear muscles on the lids (thesis §3.3)
//   eye_muscle_lids.cpp     the thesis's eye muscle (thesis §3.4)
//   palpebra_lids.cpp       lids sliding on the globe (ours)
//   blink_closure.cpp       blink closure, all methods
//   lid_globe_contact.cpp   keeping the lid skin off the globe
//   lid_pose_kernel.cpp     what pose() runs: the stages above, fused into one
//                           struct-of-arrays pass per eye (the per-stage
//                           functions are its scalar reference)
#pragma once

#include <algorithm>
#include <array>
#include <vector>

#include "expression_stage.hpp"
#include "palpebra/lids/calibration.hpp"
#include "palpebra/eyes/eye_pose.hpp"
#include "palpebra/lids/eyelid_engine.hpp"
#include "palpebra/lids/lid_method_traits.hpp"
#include "palpebra/lids/lid_regions.hpp"
#include "palpebra/muscles/eye_muscle.hpp"
#include "palpebra/muscles/linear_muscle.hpp"
#include "palpebra/muscles/sphincter_muscle.hpp"

namespace palpebra::detail {

// The inputs of one eye's lid pose. Made by eye_drive only.
struct EyeDrive {
  EyeAngles angles;               // the eye's rotation
  Vec3 gaze = Vec3::UnitZ();      // its line of sight (head frame)
  EyeballSurface surface;         // the globe turned to it (the contact stage's)
  double k_upper = 0, k_lower = 0;  // contractions (method's unit)
  double blink = 0;               // [0, 1]
  const SkinIntensities* skin = nullptr;  // skin action units (expression_stage.hpp); null: no expression
};

// The drive of one eye turned by `turn` (eye_turn of `angles`, computed once
// per frame), its lids' contractions and its blink (clamped to [0, 1]).
inline EyeDrive eye_drive(const Eyeball& eye, const EyeAngles& angles, const EyeTurn& turn, double k_upper,
                          double k_lower, double blink) {
  EyeDrive d;
  d.angles = angles;
  d.gaze = turn.gaze;
  d.surface = eyeball_surface(eye, turn.gaze, turn.rotation);
  d.k_upper = k_upper;
  d.k_lower = k_lower;
  d.blink = std::clamp(blink, 0.0, 1.0);
  return d;
}
// The same for an eye held at `angles` (the calibration's and the expression
// solve's poses), its turn computed here.
inline EyeDrive eye_drive(const Eyeball& eye, const EyeAngles& angles, double k_upper, double k_lower,
                          double blink = 0) {
  return eye_drive(eye, angles, eye_turn(eye, angles), k_upper, k_lower, blink);
}

// Fraction of the closing gap the lower lid travels, and its nasal shift at full
// closure (Doane 1980: the upper lid does nearly all of it; the lower lid moves
// a little, mostly nasally).
constexpr double kLowerLidClosureShare = 0.08;
constexpr double kLowerLidNasalMm = 1.2;
// Fraction of horizontal eye rotation the palpebra method's lids follow
// (Blender Rigify face.skin_eye: 0.2 horizontally).
constexpr double kHorizontalFollow = 0.2;


// One eye's lid vertices as struct-of-arrays for the fused pass
// (lid_pose_kernel.cpp), one entry per region vertex of EyeLids (in the
// order below, not the region's). Built at create() from the per-stage data
// below, after the non-moving vertices are dropped.
struct LidKernelData {
  // Entries are ordered so that the closure stage's vertices (closure weight
  // > 0) are [closure_begin, closure_end) and the contact stage's (contact
  // weight > 0) are [0, contact_end).
  size_t closure_begin = 0, closure_end = 0, contact_end = 0;
  std::vector<uint32_t> vertex;  // mesh vertex
  std::vector<float> lx, ly, lz;  // rest position, eye frame
  // Gaze stage. palpebra: share = upper_share, lift and turn weights.
  std::vector<float> share, lift, turn;
  // Muscle methods: unit_upper and unit_lower in the eye frame.
  std::vector<float> ux, uy, uz, vx, vy, vz;
  // Closure: weight, the margin slots at the vertex's canthal coordinate, and
  // the nasal shift's constant medial_sign · reach · taper · kLowerLidNasalMm.
  std::vector<float> closure, nasal, closure_share;  // closure_share: the visible edges' upper_share (edge_share)
  std::vector<int32_t> ua, ub, la, lb;
  std::vector<float> ut, lt;
  // Contact: weight and the clearance to keep.
  std::vector<float> contact, keep;
  // Per margin slot (EyeLids::margin_vertices): its entry here, or -1 for a
  // margin vertex no stage moves, and then its rest position (eye frame).
  std::vector<int32_t> margin_entry;
  std::vector<Vec3> margin_rest_local;
};

struct EyeLids {
  Eyeball eyeball;
  LidRegions regions;
  std::vector<Vec3> rest_local;  // per region vertex: rest position in the eye frame
  // Gaze stage.
  std::vector<float> lift_weight;        // palpebra: fraction of the margin's rotation
  std::vector<float> turn_weight;        // palpebra: fraction of the horizontal follow
  // Muscle methods: displacement per unit k of the upper and of the lower lid's
  // muscle (head frame), already weighted by the vertex's upper_share (1 − share
  // for the lower), so the two lids' fields join continuously beyond the canthi.
  std::vector<Vec3> unit_upper, unit_lower;
  // Closure stage.
  std::vector<float> closure_weight;
  // Per vertex, constant: how much of the lower lid's nasal shift it takes
  // (its reach) and its canthal taper (blink_closure.cpp).
  std::vector<float> nasal_reach, nasal_taper;
  // Globe contact stage.
  std::vector<float> contact_weight;
  std::vector<std::array<uint32_t, 2>> attached;  // (vertex, margin vertex it follows), as the rig gives them
  std::vector<MarginLerp> attached_root;          // per attached vertex: its nearest point on that margin
  std::vector<Vec3> attached_offset;              // per attached vertex: its rest position minus its root's
  // Per attached vertex: its root's slots in attach_margin_vertices (below),
  // and its rest offset in the root's rest margin frame (margin_frames), or NaN
  // where that frame is degenerate (then it translates).
  std::vector<std::array<uint16_t, 2>> attached_slot;
  std::vector<Vec3> attached_local;
  // The margin rows the attached parts are bound to, as the rig binds them:
  // the upper then the lower boundary row (the closure's margin_vertices,
  // below, are the visible edge, which may be another loop).
  std::vector<uint32_t> attach_margin_vertices;
  // The margin's local frame at each of those slots at rest (margin_frames).
  std::vector<std::array<Vec3, 3>> margin_rest_frame;
  size_t upper_slots = 0;  // attach_margin_vertices[0, upper_slots) is the upper row
  // Canthal tissue (rig.canthal): entries of `attached`, and each one's rest
  // depth below its root, |root − centre| − |vertex − centre| (mm).
  std::vector<uint32_t> canthal_entry;
  std::vector<float> canthal_depth;
  // Margins for the closure stage: upper margin vertices then lower (each sorted
  // medial -> lateral), and per region vertex where its canthal coordinate falls
  // on each margin, as slots into margin_vertices.
  std::vector<uint32_t> margin_vertices;
  struct SlotLerp {
    uint16_t a = 0, b = 0;
    float t = 0;
  };
  std::vector<SlotLerp> upper_slot, lower_slot;
  static constexpr size_t kMaxMarginVertices = 1024;
  // The muscles placed (for muscle methods and reports).
  LinearMuscle upper_linear, lower_linear;
  EyeMuscle upper_eye_muscle, lower_eye_muscle;
  SphincterMuscle orbicularis;
  LidKernelData kernel;
};


// Skin standing off the globe by more than a lid's thickness (2.5 mm) turns by
// a smaller angle, (r − excess)/r of the lid's, so it moves about as far as the
// lid shell beneath it instead of swinging wide on its longer arm about the
// eye's centre (which folds the skin under the brow).
// The excess is a C1 soft ramp (quadratic over ±kArcArmEaseMm about 2.5 mm):
// a hard max(0, ·) would crease the skin along the 2.5 mm contour.
constexpr float kArcArmEaseMm = 1.5f;
inline float arc_arm(const EyeLids& lids, size_t i) {
  const float r = lids.rest_local[i].norm();
  const float x = lids.regions.rest_clearance_mm[i] - 2.5f;
  const float w = kArcArmEaseMm;
  const float off = x <= -w ? 0.f : (x >= w ? x : (x + w) * (x + w) / (4 * w));
  return r > off ? (r - off) / r : 1.f;
}

// The radial clearance a lid vertex keeps over the turned globe in the contact
// stage: its own rest clearance, plus kContactMm so that float rounding (head
// coordinates of 100 mm carry 8e-6 mm) never leaves it deeper than it rests.
// Skin the head itself puts inside the globe at rest (a negative clearance)
// keeps its rest depth and goes no deeper, so the rest pose is the input within
// 1e-4 mm (lid_globe_contact.cpp).
constexpr float kContactMm = 3e-5f;
inline float contact_keep_mm(float rest_clearance_mm) { return rest_clearance_mm + kContactMm; }

struct EngineData {
  LidMethod method = LidMethod::palpebra;
  std::array<EyeLids, 2> eyes;
  std::array<Eyeball, 2> eyeballs;  // the rig's globes, kept so pose() copies nothing
  std::array<EyeCalibration, 2> tables;
  NormalUpdate normals;
  bool update_normals = false;
  ExpressionStage expression;  // the FACS action units (expression_stage.hpp)

  // Builds everything but the tables.
  static Result<EngineData> build(const Head& head, LidMethod method);
  // Poses one eye's lids (not its globe) for an explicit drive: the fused pass
  // (pose_lid_kernel), then the attached parts.
  void pose_eye(const Head& head, int eye, const EyeDrive& drive, Mesh& out) const;
  // The same through the per-stage scalar functions (the reference the fused
  // pass is tested against).
  void pose_eye_reference(const Head& head, int eye, const EyeDrive& drive, Mesh& out) const;
  static void attach(EyelidEngine& engine, std::shared_ptr<const EngineData> data) { engine.data_ = std::move(data); }
};

// Solves the contraction tables of data.method against checked `targets`
// (calibration.cpp) on engine data already built (no tables needed).
Result<MethodCalibration> calibrate_method(const Head& head, const EngineData& data,
                                           const CalibrationTargets& targets);

// Per-method setup (fills the gaze-stage and closure weights) and deformation
// (writes every region vertex of `lids` into out from the rest mesh).
Result<void> setup_palpebra(const Mesh& rest, const EyeRig& rig, EyeLids& lids);
void deform_palpebra(const EyeLids& lids, const EyeDrive& drive, const Mesh& rest, Mesh& out);
Result<void> setup_waters_linear(const Mesh& rest, const EyeRig& rig, EyeLids& lids);
Result<void> setup_eye_muscle(const Mesh& rest, const EyeRig& rig, EyeLids& lids);
// Muscle methods: rest + k_upper · unit_upper + k_lower · unit_lower (thesis eqs. 3.1, 3.5).
void deform_muscles(const EyeLids& lids, const EyeDrive& drive, const Mesh& rest, Mesh& out);
// Eyeball-only: rest positions.
void deform_static(const EyeLids& lids, const Mesh& rest, Mesh& out);

// Closure weights: geodesic (palpebra, eyeball-only) or the orbicularis
// sphincter's field (muscle methods).
void closure_weights_geodesic(EyeLids& lids);
Result<void> closure_weights_sphincter(const Mesh& rest, const EyeRig& rig, EyeLids& lids);
// Rotates the lids shut on arcs about the eye's horizontal axis by `blink`.
void apply_blink_closure(const EyeLids& lids, double blink, Mesh& out);
// Pushes lid skin out along the ray from the eye's centre so it keeps at least
// its rest clearance over the current globe (cornea turned to `gaze`), scaled by
// `strength` in [0, 1].
void keep_lid_on_globe(const EyeLids& lids, const Vec3& gaze, double strength, Mesh& out);

// The fused pass (lid_pose_kernel.cpp): the method's gaze stage, blink closure
// and globe contact (with `contact` strength) of every region vertex in one
// struct-of-arrays sweep, written to out.positions. The same equations as the
// per-stage functions above.
void build_lid_kernel(const Mesh& rest, LidMethod method, EyeLids& lids);
void pose_lid_kernel(const EyeLids& lids, LidMethod method, const EyeDrive& drive, double contact, Mesh& out);
// Its contact stage alone, over the positions `out` holds.
void contact_lid_kernel(const EyeLids& lids, const EyeDrive& drive, double contact, Mesh& out);
// The lid margin's local frame at each margin slot, from positions `pos`: T
// along the margin (central differences within the slot's own margin, one-
// sided at the canthi), N the direction from the eye's centre to the vertex
// made orthogonal to T, B = T × N. Where degenerate, the slot's rest frame
// (`fallback`, when given) or the head's axes. Between two slots an attached
// vertex uses the frames interpolated by its root's t (frames of neighbouring
// margin vertices differ by a few degrees, so the interpolation is orthonormal
// to within a fraction of a per cent, and continuous along the margin).
inline void margin_frames(const Vec3* pos, const Vec3& centre, const std::vector<uint32_t>& slots, size_t upper_slots,
                          const std::array<Vec3, 3>* fallback, std::array<Vec3, 3>* frames) {
  const size_t n = slots.size();
  for (size_t k = 0; k < n; ++k) {
    const size_t begin = k < upper_slots ? 0 : upper_slots, end = k < upper_slots ? upper_slots : n;
    const size_t prev = k > begin ? k - 1 : k, next = k + 1 < end ? k + 1 : k;
    const Vec3 T = pos[slots[next]] - pos[slots[prev]];
    const Vec3 r = pos[slots[k]] - centre;
    const float tl = T.norm();
    const Vec3 t = tl > 1e-6f ? Vec3(T / tl) : Vec3::UnitX();
    const Vec3 N = r - r.dot(t) * t;
    const float nl = N.norm();
    if (!(tl > 1e-6f && nl > 1e-6f)) {
      frames[k] = fallback ? fallback[k] : std::array<Vec3, 3>{Vec3::UnitX(), Vec3::UnitY(), Vec3::UnitZ()};
      continue;
    }
    frames[k][0] = t;
    frames[k][1] = N / nl;
    frames[k][2] = t.cross(frames[k][1]);
  }
}
// Moves each attached vertex with its root on the margin: lashes and canthal
// tissue turn rigidly about their root with the margin's local frame
// (margin_frames; translation where it was degenerate at rest), then canthal
// tissue is kept behind the lid skin: no farther from the eye's centre than
// its root now is, less its rest depth below it. move_attached_reference
// computes the same from the rest mesh (the reference the fused pass is tested
// against).
void move_attached(const EyeLids& lids, Mesh& out);
void move_attached_reference(const EyeLids& lids, const Mesh& rest, Mesh& out);

}  // namespace palpebra::detail
