// palpebra/io/scanned_head.hpp: the scanned head palpebra ships, its default head.
//
// assets/heads/ict-facekit.glb is the ICT-FaceKit neutral head (MIT licence,
// ICT-VGL/ICT-FaceKit commit da5f95a, FaceXModel/; assets/heads/README.md) with
// its 14 eye shapes as sparse morph targets named as the kit names them
// (eyeBlink_L ... eyeWide_R; _L is the head's own left, +X). It keeps the kit's
// 26,719 vertices in their order, one part per material with the OBJ's names,
// and millimetre floats equal to the OBJ reader's (scripts/make-ict-asset.sh
// makes it from the kit with make_ict_asset()).
#pragma once

#include <array>
#include <filesystem>
#include <string_view>

#include "palpebra/error.hpp"
#include "palpebra/io/gltf.hpp"

namespace palpebra::io {

inline constexpr std::string_view kScannedHeadFile = "ict-facekit.glb";
inline constexpr size_t kIctVertexCount = 26719;

// The kit's 14 eye shapes, in the file's target order.
inline constexpr std::array<std::string_view, 14> kIctEyeShapes = {
    "eyeBlink_L",    "eyeBlink_R",  "eyeLookUp_L",  "eyeLookUp_R",  "eyeLookDown_L", "eyeLookDown_R", "eyeLookIn_L",
    "eyeLookIn_R",   "eyeLookOut_L", "eyeLookOut_R", "eyeSquint_L", "eyeSquint_R",   "eyeWide_L",     "eyeWide_R"};

// The kit's own OBJ files in `folder`: generic_neutral_mesh.obj (cm) and
// <shape>.obj for each eye shape. A shape's target is its mesh minus the
// neutral one, vertex by vertex (float mm), keeping the vertices that move at
// all. Errors name the file; a shape with another vertex count is refused.
Result<MeshWithTargets> load_ict_kit(const std::filesystem::path& folder);

// The shipped file's bytes for that head (deterministic: the same kit gives the
// same bytes).
Result<std::string> encode_ict_asset(const MeshWithTargets& kit);

// The full mesh of target `name`: the neutral mesh with that target's deltas
// added; an error names the target when the head has no target of that name.
Result<Mesh> target_mesh(const MeshWithTargets& head, std::string_view name);

// The shipped scanned head, found by find_shipped_head (palpebra/io/data_dir.hpp),
// with its 14 targets; checked to have the kit's vertex count and shapes.
Result<MeshWithTargets> load_scanned_head();

}  // namespace palpebra::io
