// palpebra/render/mask_label.hpp: the labels of the ID/mask pass.
//
// The mask pass writes, per pixel, what is seen there: background or the kind
// of the nearest visible part. The cornea is see-through (the mask shows the
// iris, pupil or sclera behind it); hidden parts (occlusion shells) are skipped.
#pragma once

#include <array>
#include <cstdint>

#include "palpebra/geometry/mesh.hpp"
#include "palpebra/render/image.hpp"

namespace palpebra::render {

enum class MaskLabel : uint8_t {
  background = 0,
  skin = 1,
  sclera = 2,
  iris = 3,
  pupil = 4,
  lid_margin = 5,
  lashes = 6,
  other = 7,
  canthal = 8,  // canthal tissue: caruncle, tear line, socket lining (PartKind::canthal)
};

// The label a part kind writes (cornea: none, it is see-through).
MaskLabel mask_label_of(PartKind kind);
const char* mask_label_name(MaskLabel label);

// Number of pixels of a 1-channel mask with this label.
size_t count_label(const Image& mask, MaskLabel label);
// A false-colour RGB picture of a mask, for people (background black, skin tan,
// sclera white, iris blue, pupil red, lid margin orange, lashes green, other grey,
// canthal pink).
Image colourise_mask(const Image& mask);

}  // namespace palpebra::render
