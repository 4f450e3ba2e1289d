// palpebra/io/gltf_animation.hpp: animated glTF 2.0 (.glb) export and read-back.
//
// Layout of the file:
//   node "head"       the skin and everything that is not an eyeball, one
//                     primitive per part, carrying the lid deformation as named
//                     morph targets (sparse accessors) with animated weights;
//                     target names in mesh.extras.targetNames
//   node "eye_left"   the left eyeball (+X), a separate node whose translation is
//   node "eye_right"  the eye's centre and whose rotation is animated (Listing)
//   node "pupil_left"   children of the eye nodes (no mesh) at the pupil, on the
//   node "pupil_right"  eye's optical axis, whose uniform scale is animated: the
//                     pupil's diameter / 4 mm (extras.pupil_reference_mm = 4),
//                     when the clip has pupil diameters
// Units are metres (glTF's own); palpebra's millimetres are scaled by 0.001.
// One animation, "palpebra", with one keyframe per frame, LINEAR interpolation.
#pragma once

#include <array>
#include <filesystem>
#include <string>
#include <vector>

#include "palpebra/error.hpp"
#include "palpebra/head/head_rig.hpp"
#include "palpebra/lids/morph_basis.hpp"

namespace palpebra::io {

struct AnimationClip {
  double fps = 30;
  std::vector<std::array<Quat, 2>> eye_rotations;  // per frame, left then right
  MorphBasis basis;                                // lid morph targets (mm)
  std::vector<std::vector<float>> weights;         // per frame, one per target
  std::vector<std::array<float, 2>> pupil_mm;      // per frame, left then right; empty: no pupil nodes
};

// The pupil nodes' scale 1 is a pupil of this diameter.
constexpr float kPupilReferenceMm = 4.0f;

// Writes `clip` for `head` (rest pose) as a binary glTF, atomically.
Result<void> write_animated_glb(const std::filesystem::path& path, const Head& head, const AnimationClip& clip);

// What read_animated_gltf finds in a palpebra animation.
struct LoadedAnimation {
  size_t frame_count = 0;
  double duration_s = 0;
  std::vector<double> times_s;  // the keyframe times (s) of the longest channel
  std::array<std::vector<Quat>, 2> eye_rotations;  // per keyframe
  std::vector<std::string> target_names;
  std::vector<std::vector<float>> weights;  // per keyframe
  std::array<std::vector<float>, 2> pupil_mm;  // per keyframe, from the pupil nodes' scale (empty without them)
};

Result<LoadedAnimation> read_animated_gltf(const std::filesystem::path& path);

}  // namespace palpebra::io
