// palpebra/lids/eyelid_engine.hpp: gaze in, posed eyes and lids out.
//
// The engine is built once per head and method (all per-vertex influence sets
// are precomputed then); pose() is a pure function of the current state, so no
// error accumulates over time.
//
//   auto cal = calibrate(head, LidMethod::palpebra, thesis_targets());   // or physiological_targets()
//   auto engine = EyelidEngine::create(head, LidMethod::palpebra, *cal);
//   LidState s;  s.gaze = Gaze::both(/*yaw*/ 10, /*pitch*/ -20);  s.blink = {0, 0};
//   if (validate_lid_state(s)) engine->pose(s, posed);   // posed: a copy of head.mesh
//
// Each frame: each eye's pitch -> the contraction of its upper and lower lid
// muscle from the calibrated tables (thesis eq. 3.10) -> the method's
// deformation -> blink closure -> (palpebra) globe contact. Methods:
//   eyeball-only   the lids stay put (they still blink)
//   waters-linear  a Waters linear muscle per lid (thesis eqs. 3.1-3.3)
//   eye-muscle     the thesis's eye muscle per lid (thesis eqs. 3.5-3.7)
//   palpebra       lids slide over the globe on arcs, follow horizontal gaze, and
//                  never enter the globe; falloff along the skin
#pragma once

#include <array>
#include <memory>
#include <vector>

#include "palpebra/error.hpp"
#include "palpebra/eyes/gaze.hpp"
#include "palpebra/expressions/face_muscles.hpp"
#include "palpebra/head/head_rig.hpp"
#include "palpebra/lids/calibration.hpp"
#include "palpebra/lids/lid_method.hpp"
#include "palpebra/lids/lid_state.hpp"
#include "palpebra/lids/placed_lid_muscles.hpp"

namespace palpebra {

namespace detail {
struct EngineData;
}

class EyelidEngine {
 public:
  // Builds the engine for `head` (which must outlive it) with the contraction
  // tables that `calibration` holds for `method` (see calibration.hpp). Errors
  // when the rig cannot be used or the calibration has no valid tables for the
  // method (eyeball-only needs none).
  static Result<EyelidEngine> create(const Head& head, LidMethod method, const Calibration& calibration);
  // The same, calibrated on the fly against thesis_targets() (Table 4.2).
  static Result<EyelidEngine> create(const Head& head, LidMethod method);

  LidMethod method() const { return method_; }
  const Head& head() const { return *head_; }

  // Writes the posed positions (and normals when the mesh has them) of every
  // vertex the method moves into `out`, which must start as a copy of the rest
  // mesh. Vertices the method never moves are not written. `state` must be
  // valid (validate_lid_state); pose() allocates nothing and is a pure function
  // of `state`.
  void pose(const LidState& state, Mesh& out) const;
  // The same pose through the unfused, scalar form of the same stages (one
  // pass over the lid region per stage, libm trigonometry): slower, kept as
  // the reference pose() is tested against (they agree within 1e-4 mm).
  void pose_reference(const LidState& state, Mesh& out) const;

  // Every vertex pose() may write, sorted (with expressions: the skin the
  // expression muscles reach too).
  const std::vector<uint32_t>& touched_vertices() const { return touched_; }
  // Every vertex pose() may write when state.expression is zero, sorted.
  const std::vector<uint32_t>& touched_without_expression() const;
  // The contraction tables in use: per eye (index by Side), upper and lower lid.
  const std::array<EyeCalibration, 2>& tables() const;
  // The contractions (upper, lower) the tables give for one eye's pitch.
  std::array<double, 2> contractions(Side eye, double pitch_deg) const;

  // Expressions (state.expression, docs/expressions.md). The lid action units
  // (AU5, AU7, AU6's lower lid) and closures work on every head and method but
  // eyeball-only (whose lids the muscles do not move); the skin action units
  // (AU1, AU2, AU4, AU6, AU9) need the muscles placed, which fails only on a
  // degenerate rig. Errors say why they could not be placed.
  Result<void> expressions_available() const;
  // The upper-face muscles as placed on the head (landmarks, contractions).
  const FaceMuscles& face_muscles() const;
  // The lid muscles this method placed on one eye (placed_lid_muscles.hpp;
  // none for eyeball-only and palpebra).
  PlacedLidMuscles placed_lid_muscles(Side eye) const;
  // The contraction each lid action unit adds at intensity 1, for one eye:
  // {AU5 upper, AU7 upper, AU7 lower, AU6 lower} (the method's unit, as tables()).
  std::array<double, 4> lid_action_contractions(Side eye) const;

 private:
  friend struct detail::EngineData;
  EyelidEngine() = default;
  // The engine from data built for `method` and the calibration's tables for it.
  static Result<EyelidEngine> finish(const Head& head, LidMethod method, detail::EngineData built,
                                     const Calibration& calibration);
  const Head* head_ = nullptr;
  LidMethod method_ = LidMethod::palpebra;
  std::vector<uint32_t> touched_;
  std::shared_ptr<const detail::EngineData> data_;
};

}  // namespace palpebra
