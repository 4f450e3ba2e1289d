// palpebra/io/gltf.hpp: glTF 2.0, JSON (.gltf) and binary (.glb), through tinygltf.
//
// Reading: every mesh primitive of every node of the default scene (or of all root
// nodes when the file has no scene), with the node transforms (matrix or TRS,
// through the hierarchy) applied. Only mode TRIANGLES; indexed or not; POSITION,
// NORMAL, TEXCOORD_0. Each primitive's triangles go to the part named by its
// material (or its mesh); the kind is the material's
//   "extras": {"palpebra_part_kind": "<kind>"}
// when present, else guessed from the name. Positions are in the file's metres and
// converted to mm unless options.units says otherwise.
//
// Welding: vertices are shared exactly where the file shares them. Primitives of
// one node that use the same POSITION / NORMAL / TEXCOORD_0 accessors share one
// block of mesh vertices (that is how palpebra writes a welded mesh, so
// load(save(mesh)) keeps vertex indices); other primitives get their own vertices.
//
// Morph targets: each primitive's POSITION targets (NORMAL and TANGENT deltas are
// ignored; palpebra computes normals), named by the mesh's extras.targetNames
// (the de-facto convention; "target<k>" without it), transformed like the
// positions (in mm), keeping only the vertices that move. Targets of one name in
// several primitives or nodes are one target. Primitives that share a vertex
// block must have the same targets.
//
// Sparse accessors are read anywhere but in indices: the base (buffer view or
// zeros) with sparse.count substitutions, whose indices must increase strictly
// and stay below the accessor's count; errors name the accessor
// ("accessor 7 sparse.indices element 3 is 12, expected > 14 (strictly increasing)").
//
// Every accessor is checked before it is read (type, component type, count, byte
// ranges within its buffer view and buffer, index ranges, finite values). Errors
// name the JSON field: "<file>: meshes[2].primitives[0].attributes.POSITION:
// accessor 5 ..., expected ...". Buffers and images whose uri points outside the
// file's folder (absolute paths, '..', other schemes) are refused.
//
// Writing: one mesh, one node, one primitive per part that has triangles, with a
// material named after the part (and its kind in extras). All primitives share one
// POSITION (with min/max), NORMAL and TEXCOORD_0 accessor and have their own
// uint32 index accessor. Metres (mm x 0.001). The buffer is embedded (base64 data
// URI in .gltf, the BIN chunk in .glb). The output passes the Khronos validator.
// GltfWriteOptions adds morph targets (sparse POSITION accessors shared by every
// primitive, names in the mesh's extras.targetNames), 16-bit indices where they
// fit, and millimetre POSITION floats under a node scale of 0.001 (so the file's
// floats are the mesh's own, bit for bit, and still metres to every viewer).
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "palpebra/error.hpp"
#include "palpebra/geometry/mesh.hpp"
#include "palpebra/io/mesh_file.hpp"

namespace palpebra::io {

// A morph target: position deltas (mm) of the vertices it moves; the others stay.
struct MorphTarget {
  std::string name;
  std::vector<uint32_t> vertices;  // strictly increasing mesh vertex indices
  std::vector<Vec3> deltas;        // mm, one per entry of vertices
};

struct MeshWithTargets {
  Mesh mesh;
  std::vector<MorphTarget> targets;  // in the file's order of first appearance
};

// Parses glTF from memory: `bytes` is a .gltf JSON document or a .glb (detected by
// its 'glTF' magic). `name` is used in messages; external buffer uris are resolved
// in `base_dir` and must stay inside it.
Result<Mesh> parse_gltf(std::string_view bytes, const std::string& name, const std::filesystem::path& base_dir,
                        const MeshLoadOptions& options = {});
// Reads a .gltf or .glb file. A .glb without the magic: "not a GLB file (bad magic)".
Result<Mesh> load_gltf(const std::filesystem::path& path, const MeshLoadOptions& options = {});
// The same, with the morph targets (see "Morph targets" above).
Result<MeshWithTargets> parse_gltf_with_targets(std::string_view bytes, const std::string& name,
                                                const std::filesystem::path& base_dir, const MeshLoadOptions& options = {});
Result<MeshWithTargets> load_gltf_with_targets(const std::filesystem::path& path, const MeshLoadOptions& options = {});

enum class GltfContainer { json, binary };  // .gltf with an embedded buffer, or .glb
struct GltfWriteOptions {
  std::vector<MorphTarget> targets;  // sparse POSITION morph targets, checked against the mesh
  bool compact_indices = false;      // uint16 indices (and sparse indices) when the mesh has < 65536 vertices
  bool millimetre_node = false;      // POSITION and deltas in mm, the node scaled by 0.001
  std::string name = "palpebra";     // the mesh's and the node's name
};
// The file's bytes (see "Writing" above). Fails on an invalid or empty mesh, or a
// target whose vertices are out of range, not increasing, or not one per delta.
Result<std::string> encode_gltf(const Mesh& mesh, GltfContainer container, const GltfWriteOptions& options = {});
// encode_gltf, written atomically; .glb gives binary, anything else JSON.
Result<void> save_gltf(const Mesh& mesh, const std::filesystem::path& path);

}  // namespace palpebra::io
