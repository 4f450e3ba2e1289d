// The ICT-FaceKit neutral head (MIT licence), as shipped in
// assets/heads/ict-facekit.glb (the default head), auto-rigged once per test
// process, for the tests that check palpebra on a scanned head. They skip,
// saying why, only when the shipped file is missing:
//   if (!std::filesystem::exists(kIctHead)) GTEST_SKIP() << ...;
#pragma once

#include <filesystem>
#include <memory>

#include "palpebra/auto_rig/auto_rig.hpp"
#include "palpebra/head/head_rig.hpp"
#include "palpebra/io/mesh_file.hpp"

namespace palpebra::test {

inline const std::filesystem::path kIctHead = std::filesystem::path(PALPEBRA_SOURCE_DIR) / "assets/heads/ict-facekit.glb";

// The rigged head, or null when it cannot be loaded or rigged.
inline const Head* rigged_ict_head() {
  static const std::unique_ptr<Head> head = []() -> std::unique_ptr<Head> {
    auto mesh = io::load_mesh(kIctHead);
    if (!mesh) return nullptr;
    auto h = std::make_unique<Head>();
    h->mesh = std::move(*mesh);
    auto rig = auto_rig(h->mesh);
    if (!rig) return nullptr;
    h->rig = *rig;
    return h;
  }();
  return head.get();
}

}  // namespace palpebra::test
