// Internal: the renderer's interleaved vertex buffer (vertex_buffer.cpp): the
// layout (position, normal, uv), the whole-mesh upload of set_mesh, and the
// partial uploads of update_vertices in contiguous runs.
#pragma once

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

#include <cstdint>
#include <span>
#include <vector>

#include "palpebra/geometry/mesh.hpp"
#include "palpebra/render/renderer.hpp"

namespace palpebra::render {

constexpr int kFloatsPerVertex = 8;  // position, normal, uv

// Points attributes 0, 1, 2 (position, normal, uv) of the bound vertex array
// at the bound GL_ARRAY_BUFFER, interleaved as kFloatsPerVertex floats.
void describe_vertex_layout();

// Every vertex of `mesh` (which has normals) interleaved; UVs 0 when the mesh has none.
std::vector<float> interleave_vertices(const Mesh& mesh);
// The same with `uvs` (one per vertex) in place of the mesh's.
std::vector<float> interleave_vertices(const Mesh& mesh, const std::vector<Vec2>& uvs);

// Sends the positions and normals of the `sorted` vertices (ascending, no
// repeats, all in range) to the bound GL_ARRAY_BUFFER, one glBufferSubData per
// contiguous run. `rest_normals` stand in when `mesh` has no normals. `staging`
// is reused scratch.
// `uvs` (one per vertex, as set_mesh uploaded them) re-send each run's UVs.
UploadStats upload_vertex_runs(const Mesh& mesh, std::span<const uint32_t> sorted,
                               const std::vector<Vec3>& rest_normals, const std::vector<Vec2>& uvs,
                               std::vector<float>& staging);

}  // namespace palpebra::render
