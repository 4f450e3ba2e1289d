// palpebra/dataset/sample_variation.hpp: what varies from one dataset sample to
// the next, drawn from (seed, index) only.
//
// Each group is drawn from its own stream (sample_seed.hpp):
//   head        which of the dataset's heads (uniform)
//   gaze        a fixation point: direction uniform over a fraction of the
//               eye's range (GazeLimits: +-45 deg across, +35 up, -45 down)
//               from the point between the eyes, at a distance log-uniform in
//               [250, 3000] mm; each eye looks at it (look_at: vergence)
//   camera      an orbit about the named camera's target (yaw, pitch, roll,
//               distance factor, field-of-view factor, target offset): the head
//               pose relative to the camera
//   lighting    key light direction (azimuth, elevation about the camera's
//               line of sight), intensity and warmth; fill and rim intensities;
//               the environment (background top and bottom colours)
//   appearance  iris colour (a tone from a palette of brown, hazel, green,
//               grey and blue, jittered), skin tone (light to dark, jittered),
//               pupil diameter (uniform in [2, 8] mm)
//   lids        blink level (70 % open 0..0.3, 20 % partly closed 0.3..0.85,
//               10 % closed 0.95..1) and the action units around the eyes
//               (each of AU1, 2, 4, 5, 6, 7 with probability 0.3, AU9 with 0.1,
//               intensity uniform in [0, 0.7], per side within +-0.1)
// Angles in degrees, lengths in millimetres, colours sRGB in [0, 1].
#pragma once

#include <array>
#include <cstdint>

#include "palpebra/expressions/expression_state.hpp"
#include "palpebra/eyes/gaze.hpp"

namespace palpebra::dataset {

struct VariationRanges {
  double gaze_range_fraction = 0.8;  // of GazeLimits, each way
  GazeLimits limits;
  double fixation_near_mm = 250, fixation_far_mm = 3000;
  double camera_yaw_deg = 20, camera_pitch_deg = 15, camera_roll_deg = 10;
  double camera_distance_min = 0.9, camera_distance_max = 1.25;  // times the named camera's distance
  double camera_fov_min = 0.85, camera_fov_max = 1.15;          // times its field of view
  double camera_target_mm = 2;                                  // offset of the aim point, each axis
  double pupil_min_mm = 2, pupil_max_mm = 8;
};

struct CameraVariation {
  double yaw_deg = 0, pitch_deg = 0, roll_deg = 0;  // orbit about the target; roll about the line of sight
  double distance_factor = 1, fov_factor = 1;
  Vec3d target_offset_mm = Vec3d::Zero();
};

struct LightingVariation {
  double key_azimuth_deg = -30;   // + toward the camera's right
  double key_elevation_deg = 35;  // + above the line of sight
  double key_intensity = 1;
  double key_warmth = 0.5;        // 0 cool (bluish) .. 1 warm (orange)
  double fill_intensity = 0.3;
  double rim_intensity = 0.35;
  Vec3d background_top{0.16, 0.17, 0.19};
  Vec3d background_bottom{0.06, 0.06, 0.07};
};

struct SampleVariation {
  uint64_t seed = 0, index = 0;
  int head = 0;              // index into the dataset's head list
  Vec3d fixation_mm = Vec3d(0, 0, 1000);  // head frame; the gaze is look_at of it
  double gaze_yaw_deg = 0, gaze_pitch_deg = 0, fixation_distance_mm = 1000;  // as drawn
  CameraVariation camera;
  LightingVariation lighting;
  Vec3d iris_colour{0.33, 0.47, 0.60};
  Vec3d skin_colour{0.86, 0.66, 0.57};
  double pupil_diameter_mm = 4;
  double blink = 0;          // closure of both eyes in [0, 1]
  Expression expression;     // action units, per side
};

// The variation of sample `index` of the dataset seeded `seed` with
// `head_count` heads (>= 1). A pure function of its arguments.
SampleVariation draw_sample_variation(uint64_t seed, uint64_t index, int head_count,
                                      const VariationRanges& ranges = {});

// Light key colour (linear-ish RGB multipliers) for a warmth in [0, 1].
Vec3d key_light_colour(double warmth);

}  // namespace palpebra::dataset
