// palpebra/eyes/eye_pose.hpp: rotate the eyeballs rigidly to a gaze.
#pragma once

#include <array>

#include "palpebra/eyes/gaze.hpp"
#include "palpebra/geometry/mesh.hpp"

namespace palpebra {

// One eye's turn for its angles: its line of sight (eye_gaze_direction) and the
// Listing rotation (no torsion) from its primary direction to it. Computed once
// per eye and frame; the globe's pose and its surface (eyeball_surface) read it.
struct EyeTurn {
  Vec3 gaze = Vec3::UnitZ();
  Quat rotation = Quat::Identity();
};
EyeTurn eye_turn(const Eyeball& eye, const EyeAngles& angles);
// The rotation alone: eye_turn(eye, angles).rotation.
Quat eye_rotation(const Eyeball& eye, const EyeAngles& angles);

// Writes the rigidly rotated eyeball vertices (positions and, when present,
// normals) of both eyes into `out`, from the rest mesh `rest`. Only the eyes'
// vertices are written.
void pose_eyeballs(const Mesh& rest, const std::array<Eyeball, 2>& eyes, const Gaze& gaze, Mesh& out);
// The same for the eyes' turns, already computed (eye_turn).
void pose_eyeballs(const Mesh& rest, const std::array<Eyeball, 2>& eyes, const std::array<EyeTurn, 2>& turns,
                   Mesh& out);

}  // namespace palpebra
