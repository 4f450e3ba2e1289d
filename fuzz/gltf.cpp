// libFuzzer target: glTF 2.0, JSON and GLB, with morph targets and sparse
// accessors (palpebra/io/gltf.hpp parse_gltf_with_targets).
// External buffer uris resolve in a per-process folder holding buffer.bin, the
// 104-byte buffer of the seeds' triangle (positions, normals, uvs, uint16
// indices), so the external-file path is reached too.
#include <unistd.h>

#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>

#include "fuzz_support.hpp"
#include "palpebra/io/gltf.hpp"

namespace {
// Made on first use, removed at exit (never destroyed, so the exit handler can use it).
const std::filesystem::path& buffer_dir() {
  static const std::filesystem::path* dir = [] {
    auto* d = new std::filesystem::path(std::filesystem::temp_directory_path() /
                                        ("palpebra_fuzz_gltf_" + std::to_string(::getpid())));
    std::filesystem::create_directories(*d);
    const float floats[] = {0, 0, 0, 1, 0, 0, 0, 1, 0,   // POSITION
                            0, 0, 1, 0, 0, 1, 0, 0, 1,   // NORMAL
                            0, 0, 1, 0, 0, 1};           // TEXCOORD_0
    const uint16_t indices[] = {0, 1, 2, 0};             // and 2 bytes of padding
    std::ofstream bin(*d / "buffer.bin", std::ios::binary);
    bin.write(reinterpret_cast<const char*>(floats), sizeof floats);
    bin.write(reinterpret_cast<const char*>(indices), sizeof indices);
    std::atexit([] {
      std::error_code ec;
      std::filesystem::remove_all(buffer_dir(), ec);
    });
    return d;
  }();
  return *dir;
}
}  // namespace

PALPEBRA_FUZZ_TARGET(gltf) {
  using namespace palpebra;
  const std::string_view bytes(reinterpret_cast<const char*>(data), size);
  io::MeshLoadOptions o;
  o.limits = fuzz::limits();
  Result<io::MeshWithTargets> r = io::parse_gltf_with_targets(bytes, "fuzz.gltf", buffer_dir(), o);
  if (fuzz::failed_properly(r, "fuzz.gltf")) return false;
  fuzz::check_mesh(r->mesh);
  // Morph targets: strictly increasing vertices in range, one finite delta each.
  for (const io::MorphTarget& t : r->targets) {
    if (t.vertices.size() != t.deltas.size()) std::abort();
    for (size_t i = 0; i < t.vertices.size(); ++i)
      if (t.vertices[i] >= r->mesh.positions.size() || (i > 0 && t.vertices[i] <= t.vertices[i - 1]) ||
          !t.deltas[i].allFinite())
        std::abort();
  }
  return true;
}
