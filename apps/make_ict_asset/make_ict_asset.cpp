// palpebra-make-ict-asset KIT_FOLDER OUT.glb: the shipped scanned head
// (assets/heads/ict-facekit.glb) from the ICT-FaceKit's OBJ files, through
// palpebra/io/scanned_head.hpp. Run by scripts/make-ict-asset.sh; the same kit
// gives the same bytes. Written atomically: no partial file on an error.
#include <cstdio>

#include "palpebra/io/atomic_file.hpp"
#include "palpebra/io/scanned_head.hpp"

int main(int argc, char** argv) {
  using namespace palpebra;
  if (argc != 3) {
    std::fprintf(stderr, "usage: palpebra-make-ict-asset KIT_FOLDER OUT.glb\n");
    return 2;
  }
  Result<io::MeshWithTargets> kit = io::load_ict_kit(argv[1]);
  if (!kit) {
    std::fprintf(stderr, "palpebra-make-ict-asset: error: %s\n", kit.error().message.c_str());
    return 1;
  }
  Result<std::string> bytes = io::encode_ict_asset(*kit);
  if (!bytes) {
    std::fprintf(stderr, "palpebra-make-ict-asset: error: %s\n", bytes.error().message.c_str());
    return 1;
  }
  if (Result<void> w = io::write_bytes_atomically(argv[2], *bytes); !w) {
    std::fprintf(stderr, "palpebra-make-ict-asset: error: %s\n", w.error().message.c_str());
    return 1;
  }
  size_t moving = 0;
  for (const io::MorphTarget& t : kit->targets) moving += t.vertices.size();
  std::fprintf(stderr, "palpebra-make-ict-asset: wrote %s: %zu vertices, %zu triangles, %zu parts, %zu targets (%zu moving vertices), %zu bytes\n",
               argv[2], kit->mesh.positions.size(), kit->mesh.triangles.size(), kit->mesh.parts.size(),
               kit->targets.size(), moving, bytes->size());
  return 0;
}
