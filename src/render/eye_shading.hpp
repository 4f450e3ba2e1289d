// Internal: each eye's shading constants (eye_shading.cpp): where the globe is,
// where it looks, and the radii of its limbus, iris and pupil about its line of
// sight, measured on the mesh as set_mesh gets it (posed or at rest).
#pragma once

#include <array>

#include "palpebra/geometry/mesh.hpp"
#include "palpebra/head/head_rig.hpp"

namespace palpebra::render {

struct EyeShade {
  Vec3 centre = Vec3::Zero();
  float radius = 12;
  Vec3 axis = Vec3::UnitZ();
  Vec3 up = Vec3::UnitY();
  float limbus_radius = 5.75f, iris_radius = 6.0f, pupil_radius = 1.75f;
};

// The black disc that closes a whole-globe iris's own pupil hole (pupil_plug.hpp):
// eye-local, at `depth` along the axis; radius 0 when the eye needs none.
struct PupilPlug {
  float radius = 0, depth = 0;
};

struct EyeShading {
  EyeShade shade;
  PupilPlug plug;
};

// Per eye (index by Side): the shading constants from the rig, then the axis
// and radii measured on `mesh`'s iris and pupil vertices nearer that eye.
std::array<EyeShading, 2> measure_eye_shading(const Mesh& mesh, const HeadRig& rig);

}  // namespace palpebra::render
