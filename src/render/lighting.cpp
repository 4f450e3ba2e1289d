// The renderer's lights per image (lighting.hpp).
#include "palpebra/render/lighting.hpp"

#include <cmath>

namespace palpebra::render {

Lighting key_fill_rim(float key_azimuth_deg, float key_elevation_deg, const Vec3& key_colour, float fill_intensity,
                      float rim_intensity) {
  const float a = float(deg_to_rad(key_azimuth_deg)), e = float(deg_to_rad(key_elevation_deg));
  Lighting l;
  l.direction[0] = Vec3(std::sin(a) * std::cos(e), std::sin(e), std::cos(a) * std::cos(e));
  l.direction[1] = Vec3(-std::sin(a) * 0.9f, 0.1f, 1.0f);
  l.direction[2] = Vec3(0.3f, 0.6f, -0.9f);
  l.colour[0] = key_colour;
  l.colour[1] = fill_intensity * Vec3(0.92f, 1.0f, 1.15f);
  l.colour[2] = rim_intensity * Vec3(1.0f, 1.0f, 1.05f);
  return l;
}

}  // namespace palpebra::render
