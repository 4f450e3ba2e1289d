// Lid saccades (Becker & Fuchs 1988) and generated blinks for imported gaze.
#include "palpebra/behaviour/imported_gaze.hpp"

#include <algorithm>

namespace palpebra {

ImportedGazeAnimator::ImportedGazeAnimator(const ImportedGazeOptions& o)
    : o_(o), blinks_(o.blink, o.seed), lids_{LidDynamics(o.lid), LidDynamics(o.lid)}, pupil_(o.pupil, o.seed) {}

namespace {
constexpr double kMeanIpdMm = 63;  // adult mean interpupillary distance (docs/physiology.md)
}

FrameState ImportedGazeAnimator::step(double t, const Gaze& gaze, const std::optional<std::array<double, 2>>& blink) {
  FrameState f;
  f.t_s = t;
  f.gaze = gaze;
  const double pitch = 0.5 * (gaze.eye[0].pitch_deg + gaze.eye[1].pitch_deg);
  if (blink) {
    f.blink = {std::clamp((*blink)[0], 0.0, 1.0), std::clamp((*blink)[1], 0.0, 1.0)};
  } else {
    const BlinkSample b = blinks_.advance(t, pitch);
    if (b.started) f.events |= kEventBlink;
    f.blink = {b.closure, b.closure};
    if (o_.blink_eye_dip) {
      for (int i = 0; i < 2; ++i) {
        const double nasal = i == 0 ? -1.0 : 1.0;  // left eye (+X) turns toward -X
        f.gaze.eye[i].pitch_deg -= b.dip_deg;
        f.gaze.eye[i].yaw_deg += nasal * b.dip_deg * o_.blink.dip_nasal_ratio;
      }
    }
  }
  std::array<std::array<double, 2>, 2> lid_pitch{};
  for (int i = 0; i < 2; ++i) {
    const double lid = o_.lid_saccades ? lids_[i].step(t, gaze.eye[i].pitch_deg) : gaze.eye[i].pitch_deg;
    lid_pitch[i] = {lid, lid};
  }
  f.lid_pitch_deg = lid_pitch;
  // Convergence: the left eye (+X) turns toward -X for a near point, the right toward +X.
  const double pupil = pupil_.step(t, near_dioptres(gaze.eye[1].yaw_deg - gaze.eye[0].yaw_deg, kMeanIpdMm));
  f.pupil_mm = {pupil, pupil};
  return f;
}

}  // namespace palpebra
