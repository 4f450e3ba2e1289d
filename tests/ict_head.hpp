// The ICT-FaceKit neutral head (../shared, MIT licence), loaded in cm and
// auto-rigged once per test process, for the tests that check palpebra on a
// scanned head. They skip, saying why, when ../shared is absent:
//   if (!std::filesystem::exists(kIctHead)) GTEST_SKIP() << ...;
#pragma once

#include <filesystem>
#include <memory>

#include "palpebra/head/auto_rig.hpp"
#include "palpebra/head/head_rig.hpp"
#include "palpebra/io/mesh_file.hpp"

namespace palpebra::test {

inline const std::filesystem::path kIctHead =
    std::filesystem::path(PALPEBRA_SHARED_DIR) / "assets/ict-facekit/generic_neutral_mesh.obj";

// The rigged head, or null when it cannot be loaded or rigged.
inline const Head* rigged_ict_head() {
  static const std::unique_ptr<Head> head = []() -> std::unique_ptr<Head> {
    io::MeshLoadOptions o;
    o.units = io::Units::cm;
    auto mesh = io::load_mesh(kIctHead, o);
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
