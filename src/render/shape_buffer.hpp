// Internal: the renderer's eye-local shapes in one vertex and element buffer
// (shape_buffer.cpp): the synthetic corneal caps, the dark globe interiors and
// the pupil plugs, each a range drawn with glDrawElementsBaseVertex under a
// per-eye model matrix.
#pragma once

#define GL_GLEXT_PROTOTYPES 1
#include <GL/glcorearb.h>

#include <cstdint>
#include <vector>

namespace palpebra::render {

// One shape's range: `count` indices from index `first`, offset by vertex `base`.
struct ShapeRange {
  GLsizei first = 0, count = 0;
  GLint base = 0;
};

struct ShapeBuffer {
  std::vector<float> vertices;    // interleaved as the mesh's (vertex_buffer.hpp)
  std::vector<uint32_t> indices;  // relative to each shape's base vertex
  // An empty range starting at the current end (a shape's indices are then appended).
  ShapeRange start() const;
  // Closes `range` at the current end.
  void finish(ShapeRange& range) const;
};

// Sends `shapes` to `vbo` and `ebo` and describes them in `vao`.
void upload_shapes(const ShapeBuffer& shapes, GLuint vao, GLuint vbo, GLuint ebo);

}  // namespace palpebra::render
