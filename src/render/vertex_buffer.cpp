// The renderer's interleaved vertex buffer (vertex_buffer.hpp).
#include "vertex_buffer.hpp"

namespace palpebra::render {

void describe_vertex_layout() {
  const GLsizei stride = kFloatsPerVertex * sizeof(float);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(0));
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(3 * sizeof(float)));
  glEnableVertexAttribArray(2);
  glVertexAttribPointer(2, 2, GL_FLOAT, GL_FALSE, stride, reinterpret_cast<void*>(6 * sizeof(float)));
}

std::vector<float> interleave_vertices(const Mesh& mesh) { return interleave_vertices(mesh, mesh.uvs); }

std::vector<float> interleave_vertices(const Mesh& mesh, const std::vector<Vec2>& uv) {
  const size_t n = mesh.vertex_count();
  std::vector<float> data(n * kFloatsPerVertex, 0.f);
  const bool uvs = uv.size() == n;
  for (size_t i = 0; i < n; ++i) {
    float* d = &data[i * kFloatsPerVertex];
    for (int k = 0; k < 3; ++k) d[k] = mesh.positions[i][k];
    for (int k = 0; k < 3; ++k) d[3 + k] = mesh.normals[i][k];
    if (uvs) { d[6] = uv[i].x(); d[7] = uv[i].y(); }
  }
  return data;
}

UploadStats upload_vertex_runs(const Mesh& mesh, std::span<const uint32_t> sorted,
                               const std::vector<Vec3>& rest_normals, const std::vector<Vec2>& uvs,
                               std::vector<float>& staging) {
  UploadStats stats;
  const bool normals = mesh.normals.size() == mesh.positions.size();
  const size_t stride = kFloatsPerVertex * sizeof(float);
  size_t i = 0;
  while (i < sorted.size()) {
    size_t j = i + 1;
    while (j < sorted.size() && sorted[j] == sorted[j - 1] + 1) ++j;
    const uint32_t first = sorted[i];
    const size_t n = j - i;
    // Positions and normals only: UVs never change after set_mesh, but they sit
    // inside the run, so the run re-sends them from the staging copy.
    staging.resize(n * kFloatsPerVertex);
    for (size_t k = 0; k < n; ++k) {
      const uint32_t v = first + static_cast<uint32_t>(k);
      float* d = &staging[k * kFloatsPerVertex];
      for (int c = 0; c < 3; ++c) d[c] = mesh.positions[v][c];
      const Vec3& nv = normals ? mesh.normals[v] : rest_normals[v];
      for (int c = 0; c < 3; ++c) d[3 + c] = nv[c];
      if (uvs.size() == mesh.positions.size()) { d[6] = uvs[v].x(); d[7] = uvs[v].y(); }
      else { d[6] = d[7] = 0; }
    }
    glBufferSubData(GL_ARRAY_BUFFER, GLintptr(first * stride), GLsizeiptr(n * stride), staging.data());
    stats.vertices += n;
    stats.runs += 1;
    stats.bytes += n * stride;
    i = j;
  }
  return stats;
}

}  // namespace palpebra::render
