// palpebra/io/mesh_materials.hpp: the materials and textures of a head file,
// read beside the mesh (Mesh keeps parts, not their appearance), for writers
// that carry the user's head through as it was loaded (`palpebra shapes`).
//
// glTF (.gltf, .glb): every material's name, PBR base colour, metallic and
// roughness factors, alpha mode and cutoff, double-sidedness, and its base
// colour and normal textures as their encoded image bytes (PNG or JPEG, from a
// buffer view, a data uri or a file beside the glTF) with their mime type.
// OBJ: the `mtllib` files beside it (paths relative to the OBJ, never
// absolute nor going up with '..'), `newmtl` name, `Kd` (base colour), `d` or
// `Tr` (opacity: alpha BLEND below 1), `map_Kd` (base colour texture) and
// `norm` / `map_Bump` / `bump` (normal texture), the last word of a map line
// being its file. A missing mtllib or texture file is an error naming it.
// A name matches a Part by Part::name (usemtl / the glTF material name).
#pragma once

#include <array>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "palpebra/error.hpp"

namespace palpebra::io {

struct EncodedImage {
  std::string mime_type;  // "image/png" or "image/jpeg"
  std::string bytes;      // the file's bytes, as stored
};

struct SourceMaterial {
  std::string name;
  std::array<double, 4> base_color{1, 1, 1, 1};
  double metallic = 0, roughness = 1;
  std::string alpha_mode = "OPAQUE";  // OPAQUE | MASK | BLEND
  double alpha_cutoff = 0.5;
  bool double_sided = false;
  std::optional<EncodedImage> base_color_texture, normal_texture;
};

// The materials of a head file (.obj, .gltf, .glb): see above. An OBJ without
// mtllib has none.
Result<std::vector<SourceMaterial>> load_mesh_materials(const std::filesystem::path& path);

}  // namespace palpebra::io
