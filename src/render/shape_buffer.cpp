// The renderer's eye-local shapes in one buffer (shape_buffer.hpp).
#include "shape_buffer.hpp"

#include "vertex_buffer.hpp"

namespace palpebra::render {

ShapeRange ShapeBuffer::start() const {
  return ShapeRange{GLsizei(indices.size()), 0, GLint(vertices.size() / kFloatsPerVertex)};
}

void ShapeBuffer::finish(ShapeRange& range) const { range.count = GLsizei(indices.size()) - range.first; }

void upload_shapes(const ShapeBuffer& shapes, GLuint vao, GLuint vbo, GLuint ebo) {
  glBindVertexArray(vao);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, GLsizeiptr(shapes.vertices.size() * sizeof(float)), shapes.vertices.data(),
               GL_STATIC_DRAW);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, GLsizeiptr(shapes.indices.size() * sizeof(uint32_t)), shapes.indices.data(),
               GL_STATIC_DRAW);
  describe_vertex_layout();
  glBindVertexArray(0);
}

}  // namespace palpebra::render
