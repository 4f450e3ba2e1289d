// palpebra/geometry/mesh.hpp: the triangle mesh every part of palpebra shares.
//
//   positions  #V list of vertex positions (mm, head frame)
//   normals    #V list of unit vertex normals (may be empty until computed)
//   uvs        #V list of texture coordinates (may be empty)
//   corner_uvs 3·#F texture coordinates, one per triangle corner, where a vertex
//              has different uvs in different triangles (a UV seam; empty otherwise)
//   triangles  #F list of vertex index triples, counter-clockwise seen from outside
//   triangle_part  #F list of indices into parts (empty: every triangle is part 0)
//   parts      named parts / material groups
//
// Vertices are shared between triangles (welded), so vertex indices stay those of
// the source file: a blendshape delta for vertex i of a scan applies to vertex i here.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "palpebra/error.hpp"
#include "palpebra/geometry/vec.hpp"

namespace palpebra {

// What a part is, anatomically. Loaders guess it from the part's name.
enum class PartKind : uint8_t {
  skin,
  sclera,
  iris,
  pupil,
  cornea,
  lid_margin,
  lashes,
  teeth,  // teeth, gums, tongue: the mouth's parts, never skin
  // Canthal tissue between the lids and the globe: caruncle, tear line
  // (lacrimal fluid), occlusion and blend shells, eye socket lining. A
  // separate such part is bound to the lid margins and kept behind the lid
  // skin; one joined to the skin moves as the lid skin does.
  canthal,
  other,  // keep last: readers map kind names over skin..other
};

const char* part_kind_name(PartKind k);
// Guess a kind from a group or material name ("M_ScleraLeft" -> sclera).
PartKind part_kind_from_name(const std::string& name);

struct Part {
  std::string name;  // group or material name as in the file
  PartKind kind = PartKind::other;
};

using Triangle = std::array<uint32_t, 3>;

struct Mesh {
  std::vector<Vec3> positions;
  std::vector<Vec3> normals;
  std::vector<Vec2> uvs;
  // Texture coordinates per triangle corner (corner c of triangle f at 3f + c),
  // kept when the file gives some vertex different uvs in different triangles
  // (a UV seam: OBJ indexes uvs apart from positions); empty otherwise. The
  // vertices stay welded (seams do not split them, so the lids deform across a
  // seam as one surface); `uvs` then holds each vertex's first uv. Writers
  // whose format has one uv per vertex (glTF) split vertices by (position, uv).
  std::vector<Vec2> corner_uvs;
  std::vector<Triangle> triangles;
  std::vector<uint16_t> triangle_part;
  std::vector<Part> parts;

  size_t vertex_count() const { return positions.size(); }
  size_t triangle_count() const { return triangles.size(); }
  uint16_t part_of(size_t triangle) const { return triangle_part.empty() ? 0 : triangle_part[triangle]; }
  // Index of the first part with this name, or -1.
  int find_part(const std::string& name) const;
  // Appends a part and returns its index.
  uint16_t add_part(std::string name, PartKind kind);
  // Vertices used by triangles of parts of this kind, sorted, unique.
  std::vector<uint32_t> vertices_of_kind(PartKind kind) const;
  // Vertices used by triangles of this part, sorted, unique.
  std::vector<uint32_t> vertices_of_part(uint16_t part) const;
};

// The uv of corner `c` of triangle `f`: corner_uvs when the mesh has them, else
// the vertex's uv (zero without uvs).
Vec2 corner_uv(const Mesh& mesh, size_t f, int c);

// Appends `other` to `mesh`, offsetting indices and merging parts by name.
// Returns the index of other's first vertex in mesh.
uint32_t append_mesh(Mesh& mesh, const Mesh& other);

// Area-weighted vertex normals for every vertex.
void compute_normals(Mesh& mesh);

// Precomputed data to refresh normals of a changed vertex subset only: the
// triangles touching the subset, and the subset's own one-ring.
struct NormalUpdate {
  std::vector<uint32_t> vertices;   // the vertices whose normals are refreshed
  std::vector<uint32_t> triangles;  // every triangle touching one of them
  std::vector<uint8_t> corner_mask; // per entry of triangles: bit i set if corner i is refreshed
  // The same work cut into blocks, each a small local problem: a block's
  // vertices (the refreshed ones it owns and every other corner of their
  // triangles) are copied into a local array of 4-float vectors, its triangles
  // name them by local index, and the sums stay in a local buffer, so the
  // per-triangle work is aligned 4-wide vector arithmetic in L1 instead of
  // scattered 12-byte accesses through the whole mesh. A refreshed vertex has
  // all its triangles in its block (a triangle on a block boundary is in both).
  // Filled by make_normal_update; when empty (a vertex with more than
  // kMaxBlockVertices neighbours), update_normals uses the three lists above.
  static constexpr uint32_t kMaxBlockVertices = 2048;
  struct Block {
    uint32_t first_vertex = 0, vertex_count = 0;      // entries of block_vertices (local vertices)
    uint32_t first_output = 0, output_count = 0;      // entries of block_outputs (refreshed vertices)
    uint32_t first_triangle = 0, triangle_count = 0;  // entries of block_triangles
  };
  struct Output {
    uint16_t local;   // entry of the block's vertices
    uint32_t vertex;  // mesh vertex whose normal it is
  };
  std::vector<Block> blocks;
  std::vector<uint32_t> block_vertices;                  // mesh vertex of each local vertex
  std::vector<Output> block_outputs;                     // the block's refreshed vertices
  std::vector<std::array<uint16_t, 3>> block_triangles;  // a triangle's corners as local vertices
};
// Builds the update for the vertices that move and their one-ring (whose normals
// also change when a neighbour moves).
NormalUpdate make_normal_update(const Mesh& mesh, std::span<const uint32_t> moving_vertices);
// Recomputes the normals of update.vertices from update.triangles.
void update_normals(Mesh& mesh, const NormalUpdate& update);

// Checks indices in range, finite positions, consistent array sizes; the error
// says what is wrong.
Result<void> validate_mesh(const Mesh& mesh);

}  // namespace palpebra
