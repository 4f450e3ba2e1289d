// tests/render/test_scene.hpp: a stand-in head for the renderer's tests.
//
// A face-like skin height field with two almond eye openings whose lids rest on
// the globes, and two eyeballs (sclera sphere, iris annulus, pupil disk, corneal
// cap: eyeball.hpp), with a complete rig (eyeballs, upper and lower margins).
// Head frame and millimetres; the origin is midway between the eye centres;
// interpupillary distance 63 mm. Deterministic. The built-in head
// (head/builtin_head.hpp) replaces it wherever a real head is wanted.
#pragma once

#include "palpebra/head/head_rig.hpp"

namespace palpebra::render {

Head make_test_scene();

}  // namespace palpebra::render
