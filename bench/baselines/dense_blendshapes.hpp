// bench/baselines/dense_blendshapes.hpp: BASELINE, not used by the eyelid engine
// (nor part of the installed library).
//
// What ARKit, MetaHuman and ICT-FaceKit rigs do for the eyes: a set of dense
// blendshape deltas (eyeLookUp/Down/In/Out and eyeBlink, for both eyes), each a
// full-mesh array, combined every frame as
//
//   P = P0 + Σ_i w_i · D_i      over every vertex of the mesh.
//
// It exists so that `palpebra bench` can measure the eyelid engine against it
// on the same head in the same run. Only positions are evaluated (no normals):
// the baseline is given the benefit of the doubt.
#pragma once

#include <span>
#include <string>
#include <vector>

#include "palpebra/error.hpp"
#include "palpebra/geometry/mesh.hpp"

namespace palpebra {

struct DenseBlendshapes {
  size_t vertex_count = 0;
  std::vector<float> rest;                 // P0: x, y, z per vertex
  std::vector<std::vector<float>> deltas;  // D_i: x, y, z per vertex, one array per shape
  std::vector<std::string> names;          // one per shape
};

// D_i = target_i − neutral for each target (same vertex count as neutral).
// Errors name the target whose vertex count differs.
Result<DenseBlendshapes> make_dense_blendshapes(const Mesh& neutral, std::span<const Mesh> targets,
                                                std::span<const std::string> names);

// Writes P0 + Σ w_i · D_i into `out` (3 · vertex_count floats). `weights` has one
// entry per shape. Allocates nothing.
void evaluate_dense_blendshapes(const DenseBlendshapes& shapes, std::span<const float> weights, std::span<float> out);

}  // namespace palpebra
