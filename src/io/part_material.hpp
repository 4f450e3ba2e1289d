// Internal: the base colour and roughness a glTF material gets from its part's
// kind, so that a head without textures still reads in a viewer. Shared by the
// animation writer (gltf_animation.cpp) and the shapes writer (shapes_glb_writer.cpp).
#pragma once

#include <tiny_gltf.h>

#include "palpebra/geometry/mesh.hpp"

namespace palpebra::io::detail {

inline void set_part_colour(tinygltf::Material& m, PartKind kind) {
  auto colour = [&](double r, double g, double b, double a, double rough) {
    m.pbrMetallicRoughness.baseColorFactor = {r, g, b, a};
    m.pbrMetallicRoughness.roughnessFactor = rough;
  };
  m.pbrMetallicRoughness.metallicFactor = 0;
  switch (kind) {
    case PartKind::skin: colour(0.80, 0.58, 0.48, 1, 0.55); break;
    case PartKind::sclera: colour(0.93, 0.91, 0.87, 1, 0.3); break;
    case PartKind::iris: colour(0.28, 0.42, 0.55, 1, 0.4); break;
    case PartKind::pupil: colour(0.01, 0.01, 0.01, 1, 0.3); break;
    case PartKind::cornea:
      colour(1, 1, 1, 0.08, 0.02);
      m.alphaMode = "BLEND";
      break;
    case PartKind::lashes: colour(0.05, 0.04, 0.035, 1, 0.6); break;
    case PartKind::lid_margin: colour(0.75, 0.45, 0.42, 1, 0.3); break;
    case PartKind::teeth: colour(0.92, 0.89, 0.80, 1, 0.35); break;
    case PartKind::canthal:
    case PartKind::other: colour(0.7, 0.6, 0.55, 1, 0.6); break;
  }
}

}  // namespace palpebra::io::detail
