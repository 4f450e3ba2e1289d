// Labels of the ID/mask pass.
#include "palpebra/render/mask_label.hpp"

#include <algorithm>

namespace palpebra::render {

MaskLabel mask_label_of(PartKind kind) {
  switch (kind) {
    case PartKind::skin: return MaskLabel::skin;
    case PartKind::sclera: return MaskLabel::sclera;
    case PartKind::iris: return MaskLabel::iris;
    case PartKind::pupil: return MaskLabel::pupil;
    case PartKind::cornea: return MaskLabel::background;  // see-through, never drawn in the mask
    case PartKind::lid_margin: return MaskLabel::lid_margin;
    case PartKind::lashes: return MaskLabel::lashes;
    case PartKind::canthal: return MaskLabel::canthal;
    case PartKind::teeth:
    case PartKind::other: return MaskLabel::other;
  }
  return MaskLabel::other;
}

const char* mask_label_name(MaskLabel label) {
  switch (label) {
    case MaskLabel::background: return "background";
    case MaskLabel::skin: return "skin";
    case MaskLabel::sclera: return "sclera";
    case MaskLabel::iris: return "iris";
    case MaskLabel::pupil: return "pupil";
    case MaskLabel::lid_margin: return "lid_margin";
    case MaskLabel::lashes: return "lashes";
    case MaskLabel::other: return "other";
    case MaskLabel::canthal: return "canthal";
  }
  return "?";
}

size_t count_label(const Image& mask, MaskLabel label) {
  if (mask.channels != 1) return 0;
  return size_t(std::count(mask.pixels.begin(), mask.pixels.end(), static_cast<uint8_t>(label)));
}

Image colourise_mask(const Image& mask) {
  static const uint8_t palette[9][3] = {{0, 0, 0},     {200, 150, 120}, {245, 245, 245}, {40, 90, 220},
                                        {220, 30, 30}, {250, 150, 30},  {40, 180, 60},   {128, 128, 128},
                                        {240, 110, 170}};
  Image out(mask.width, mask.height, 3);
  for (size_t i = 0; i < size_t(mask.width) * mask.height; ++i) {
    const uint8_t l = std::min<uint8_t>(mask.pixels[i * mask.channels], 8);
    for (int c = 0; c < 3; ++c) out.pixels[i * 3 + c] = palette[l][c];
  }
  return out;
}

}  // namespace palpebra::render
