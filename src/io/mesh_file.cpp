// load_mesh / save_mesh: dispatch by file extension, and units.
#include "palpebra/io/mesh_file.hpp"

#include <cctype>

#include "palpebra/io/gltf.hpp"
#include "palpebra/io/obj.hpp"

namespace palpebra::io {

namespace {

constexpr const char* kSupported = "expected one of .obj, .gltf, .glb";

std::string lower_extension(const std::filesystem::path& path) {
  std::string ext = path.extension().string();
  for (char& c : ext) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return ext;
}

}  // namespace

std::optional<Units> units_from_name(std::string_view s) {
  if (s == "mm") return Units::mm;
  if (s == "cm") return Units::cm;
  if (s == "m") return Units::m;
  return std::nullopt;
}

double millimetres_per(Units u) {
  switch (u) {
    case Units::mm: return 1.0;
    case Units::cm: return 10.0;
    case Units::m: return 1000.0;
  }
  return 1.0;
}

Result<Mesh> load_mesh(const std::filesystem::path& path, const MeshLoadOptions& options) {
  const std::string ext = lower_extension(path);
  if (ext == ".obj") return load_obj(path, options);
  if (ext == ".gltf" || ext == ".glb") return load_gltf(path, options);
  return Error{path.string() + ": unknown mesh file extension '" + path.extension().string() + "', " + kSupported};
}

Result<void> save_mesh(const Mesh& mesh, const std::filesystem::path& path) {
  const std::string ext = lower_extension(path);
  if (ext == ".obj") return save_obj(mesh, path, Units::mm);
  if (ext == ".gltf" || ext == ".glb") return save_gltf(mesh, path);
  return Error{path.string() + ": unknown mesh file extension '" + path.extension().string() + "', " + kSupported};
}

}  // namespace palpebra::io
