// `palpebra evaluate`'s section 3c: the shapes `palpebra shapes` exports for
// the ICT-FaceKit neutral head, against the kit's own 14 eye shapes (issue #19
// item 7), per part.
#pragma once

#include <filesystem>

#include <nlohmann/json.hpp>

#include "palpebra/error.hpp"
#include "palpebra/io/gltf.hpp"

namespace palpebra::cli {

// Makes the ARKit eye set on `kit`'s neutral head as `palpebra shapes` does
// (palpebra method, thesis calibration, 30 degree angles, the clearance lift,
// no correctives), writes it to `stage`/shapes-ict.glb, and compares each
// exported shape (rest + delta, the eyes at rest) with the kit's shape of the
// same meaning (eyeBlinkLeft with eyeBlink_L, ...) over that shape's region:
// the vertices the scan moves by more than 0.1 mm, eyeballs excluded (as
// section 3). Also the engine's exact shapes (no lift), for the lift's cost.
Result<nlohmann::json> exported_shapes_section(const io::MeshWithTargets& kit, const std::filesystem::path& stage);

}  // namespace palpebra::cli
