// Per-sample variation drawn from (seed, index) (sample_variation.hpp).
#include "palpebra/dataset/sample_variation.hpp"

#include <algorithm>
#include <cmath>

#include "palpebra/dataset/sample_seed.hpp"

namespace palpebra::dataset {
namespace {

Vec3d lerp(const Vec3d& a, const Vec3d& b, double t) { return a + t * (b - a); }

// The iris tones (sRGB mid tones): dark brown, brown, hazel, green, grey, blue.
constexpr std::array<std::array<double, 3>, 6> kIrisTones = {{{0.22, 0.13, 0.07},
                                                              {0.36, 0.22, 0.11},
                                                              {0.45, 0.36, 0.18},
                                                              {0.35, 0.45, 0.27},
                                                              {0.45, 0.50, 0.52},
                                                              {0.33, 0.47, 0.60}}};

}  // namespace

Vec3d key_light_colour(double warmth) {
  const double w = std::clamp(warmth, 0.0, 1.0);
  return lerp(Vec3d(0.88, 0.95, 1.08), Vec3d(1.10, 0.94, 0.76), w);
}

SampleVariation draw_sample_variation(uint64_t seed, uint64_t index, int head_count, const VariationRanges& r) {
  SampleVariation v;
  v.seed = seed;
  v.index = index;
  {
    Pcg32 g = sample_stream(seed, index, SamplePurpose::head);
    const int n = std::max(1, head_count);
    v.head = std::min(n - 1, int(g.uniform01() * n));
  }
  {
    // Direction from the point between the eyes: yaw + toward the head's left,
    // pitch + up, uniform over the fraction of the range.
    Pcg32 g = sample_stream(seed, index, SamplePurpose::gaze);
    const double f = r.gaze_range_fraction;
    v.gaze_yaw_deg = g.uniform(-f * r.limits.horizontal_deg, f * r.limits.horizontal_deg);
    v.gaze_pitch_deg = g.uniform(-f * r.limits.down_deg, f * r.limits.up_deg);
    v.fixation_distance_mm = std::exp(g.uniform(std::log(r.fixation_near_mm), std::log(r.fixation_far_mm)));
    const double y = deg_to_rad(v.gaze_yaw_deg), p = deg_to_rad(v.gaze_pitch_deg);
    v.fixation_mm = v.fixation_distance_mm * Vec3d(std::sin(y) * std::cos(p), std::sin(p), std::cos(y) * std::cos(p));
  }
  {
    Pcg32 g = sample_stream(seed, index, SamplePurpose::camera);
    CameraVariation& c = v.camera;
    c.yaw_deg = g.uniform(-r.camera_yaw_deg, r.camera_yaw_deg);
    c.pitch_deg = g.uniform(-r.camera_pitch_deg, r.camera_pitch_deg);
    c.roll_deg = g.uniform(-r.camera_roll_deg, r.camera_roll_deg);
    c.distance_factor = g.uniform(r.camera_distance_min, r.camera_distance_max);
    c.fov_factor = g.uniform(r.camera_fov_min, r.camera_fov_max);
    for (int k = 0; k < 3; ++k) c.target_offset_mm[k] = g.uniform(-r.camera_target_mm, r.camera_target_mm);
  }
  {
    Pcg32 g = sample_stream(seed, index, SamplePurpose::lighting);
    LightingVariation& l = v.lighting;
    l.key_azimuth_deg = g.uniform(-70, 70);
    l.key_elevation_deg = g.uniform(-15, 65);
    l.key_intensity = g.uniform(0.55, 1.35);
    l.key_warmth = g.uniform01();
    l.fill_intensity = g.uniform(0.05, 0.6);
    l.rim_intensity = g.uniform(0.0, 0.6);
    // The environment: a hue drawn once, a brighter top and a darker bottom.
    const Vec3d hue = lerp(Vec3d(0.8, 0.9, 1.1), Vec3d(1.1, 0.95, 0.8), g.uniform01());
    const double top = g.uniform(0.03, 0.65), bottom = top * g.uniform(0.2, 0.9);
    l.background_top = (top * hue).cwiseMin(1.0);
    l.background_bottom = (bottom * hue).cwiseMin(1.0);
  }
  {
    Pcg32 g = sample_stream(seed, index, SamplePurpose::appearance);
    const size_t tone = std::min(kIrisTones.size() - 1, size_t(g.uniform01() * double(kIrisTones.size())));
    const auto& t = kIrisTones[tone];
    const double bright = g.uniform(0.8, 1.2);
    for (int k = 0; k < 3; ++k) v.iris_colour[k] = std::clamp(t[size_t(k)] * bright + g.uniform(-0.03, 0.03), 0.0, 1.0);
    // Skin: light to dark along a measured-looking ramp, with a little redness jitter.
    const double s = g.uniform01();
    const Vec3d light(0.94, 0.78, 0.69), mid(0.76, 0.55, 0.42), dark(0.36, 0.23, 0.16);
    Vec3d skin = s < 0.5 ? lerp(light, mid, 2 * s) : lerp(mid, dark, 2 * s - 1);
    const double red = g.uniform(-0.03, 0.03);
    skin += Vec3d(red, -0.5 * red, -red);
    v.skin_colour = skin.cwiseMax(0.0).cwiseMin(1.0);
    v.pupil_diameter_mm = g.uniform(r.pupil_min_mm, r.pupil_max_mm);
  }
  {
    Pcg32 g = sample_stream(seed, index, SamplePurpose::lids);
    const double band = g.uniform01();
    if (band < 0.7) v.blink = g.uniform(0.0, 0.3);
    else if (band < 0.9) v.blink = g.uniform(0.3, 0.85);
    else v.blink = g.uniform(0.95, 1.0);
    for (ActionUnit au : {ActionUnit::au1, ActionUnit::au2, ActionUnit::au4, ActionUnit::au5, ActionUnit::au6,
                          ActionUnit::au7, ActionUnit::au9}) {
      const double p = au == ActionUnit::au9 ? 0.1 : 0.3;
      const bool on = g.bernoulli(p);
      const double base = g.uniform(0.0, 0.7);
      const double dl = g.uniform(-0.1, 0.1), dr = g.uniform(-0.1, 0.1);
      if (!on) continue;
      v.expression.at(au, Side::left) = std::clamp(base + dl, 0.0, 1.0);
      v.expression.at(au, Side::right) = std::clamp(base + dr, 0.0, 1.0);
    }
  }
  return v;
}

}  // namespace palpebra::dataset
