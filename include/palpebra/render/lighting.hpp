// palpebra/render/lighting.hpp: the renderer's three lights, set per image.
//
// The lights sit in the camera's frame, so a view is lit alike however the
// camera moves: x toward the image's right, y toward its up, z from the scene
// toward the camera. By default (no Lighting set) the renderer uses its own
// rig: a warm key from above-left of the camera, a cool fill from the right,
// a rim from behind (renderer.cpp). A Lighting replaces the three
// directions and colours (linear RGB multipliers); the environment is the
// background gradient (Look::background_top/bottom). The shaders' hemisphere
// ambient stays as it is.
#pragma once

#include <array>

#include "palpebra/geometry/vec.hpp"

namespace palpebra::render {

struct Lighting {
  // [0] key, [1] fill, [2] rim: towards the light (need not be unit), camera frame.
  std::array<Vec3, 3> direction = {Vec3(-0.55f, 0.75f, 1.0f), Vec3(0.9f, 0.1f, 1.0f), Vec3(0.3f, 0.6f, -0.9f)};
  std::array<Vec3, 3> colour = {Vec3(1.05f, 0.98f, 0.90f), Vec3(0.30f, 0.33f, 0.38f), Vec3(0.35f, 0.35f, 0.38f)};
};

// A key light from azimuth (deg, + toward the image's right) and elevation
// (deg, + above the line of sight) as seen from the camera, its colour times
// intensity; a fill from the opposite side and a rim from behind-above, grey
// times their intensities.
Lighting key_fill_rim(float key_azimuth_deg, float key_elevation_deg, const Vec3& key_colour, float fill_intensity,
                      float rim_intensity);

}  // namespace palpebra::render
