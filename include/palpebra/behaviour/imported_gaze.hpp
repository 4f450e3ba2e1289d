// palpebra/behaviour/imported_gaze.hpp: lid saccades and blinks for gaze that
// comes from outside (a gaze CSV, a Live Link capture).
//
// Fed one frame of measured gaze at a time, it produces the same FrameState the
// behaviour engine does: the lid pitch comes from LidDynamics (lid saccades on
// the imported eye pitch), and blinks come from the input when it has them,
// else from a BlinkGenerator (spontaneous blinks at the set rate, with the eye
// dip added to the imported gaze unless switched off); the pupils from
// PupilModel (pupil.hpp). Deterministic for a seed.
#pragma once

#include <array>
#include <cstdint>
#include <optional>

#include "palpebra/behaviour/behaviour_engine.hpp"

namespace palpebra {

struct ImportedGazeOptions {
  LidSaccadeParams lid;
  BlinkParams blink;          // used only for frames without a blink value
  bool lid_saccades = true;   // off: the lids follow the imported pitch directly
  bool blink_eye_dip = true;  // generated blinks dip the eyes
  PupilParams pupil;          // light level etc.; near response from the imported convergence
  uint64_t seed = 1;
};

class ImportedGazeAnimator {
 public:
  explicit ImportedGazeAnimator(const ImportedGazeOptions& options);

  // One imported frame at t_s (non-decreasing): gaze per eye (deg; index 0 =
  // left eye, as in Gaze) and, when the
  // input has a blink column, the closure per eye in [0, 1]. No allocation.
  FrameState step(double t_s, const Gaze& gaze, const std::optional<std::array<double, 2>>& blink = std::nullopt);

 private:
  ImportedGazeOptions o_;
  BlinkGenerator blinks_;
  std::array<LidDynamics, 2> lids_;
  PupilModel pupil_;
};

}  // namespace palpebra
