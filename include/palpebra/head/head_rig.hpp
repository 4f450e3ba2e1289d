// palpebra/head/head_rig.hpp: what palpebra knows about a head's eye region.
//
// A rig names, for each eye, the globe and the lid opening: the upper and lower
// lid margins (the rows of skin vertices at the lids' free edges, where the
// posterior margin touches the globe), ordered from the medial canthus (nasal
// corner) to the lateral canthus (temporal corner). Both margins start at the
// medial canthus vertex and end at the lateral canthus vertex.
// The eyelid engine derives its lid regions and falloff bands from these.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <vector>

#include "palpebra/eyes/eyeball.hpp"
#include "palpebra/geometry/mesh.hpp"

namespace palpebra {

struct EyeRig {
  Eyeball eyeball;
  std::vector<uint32_t> upper_margin;  // medial canthus ... lateral canthus
  std::vector<uint32_t> lower_margin;  // medial canthus ... lateral canthus
  // Skin vertices rigidly bound to a lid (lashes): vertex, and the margin
  // vertex it follows. Filled by rigs of heads with separate lash meshes.
  std::vector<std::array<uint32_t, 2>> attached;
  // The attached vertices that are canthal tissue (PartKind::canthal: caruncle,
  // tear line, occlusion and blend shells), sorted: as they follow the lids they
  // are kept behind the lid skin (no farther out from the eye's centre, relative
  // to their margin root, than they rest). Attached vertices not listed are lashes.
  std::vector<uint32_t> canthal;
  // Optional ground truth from a generator: the vertices of the upper-lid crease
  // row, ordered medial to lateral (empty when unknown).
  std::vector<uint32_t> upper_crease;
  // The visible lid edge, when it is not the margin rows above: the lash line
  // (where the lashes root, or, on a head without lashes, where the rim turns
  // to face forward), medial canthus ... lateral canthus, both rows sharing
  // their canthi. A scan whose skin runs on past that edge, over the margin's
  // face and into the socket (ICT-FaceKit), has its boundary loop behind it;
  // the measurements and the blink closure use this edge. Empty: the margin
  // rows are the visible edge (the built-in head).
  std::vector<uint32_t> visible_upper, visible_lower;

  uint32_t medial_canthus() const { return upper_margin.front(); }
  uint32_t lateral_canthus() const { return upper_margin.back(); }
  bool has_visible_margin() const { return visible_upper.size() >= 3 && visible_lower.size() >= 3; }
  // The visible edge's row: visible_upper / visible_lower, or the margin row.
  const std::vector<uint32_t>& visible_margin(bool upper) const {
    if (has_visible_margin()) return upper ? visible_upper : visible_lower;
    return upper ? upper_margin : lower_margin;
  }
  // "visible" when the visible edge is a loop of its own, else "boundary".
  const char* visible_margin_loop() const { return has_visible_margin() ? "visible" : "boundary"; }
};

struct HeadRig {
  std::array<EyeRig, 2> eyes;  // index by Side: 0 = left (+X), 1 = right
  EyeRig& operator[](Side s) { return eyes[static_cast<int>(s)]; }
  const EyeRig& operator[](Side s) const { return eyes[static_cast<int>(s)]; }
  std::array<Eyeball, 2> eyeballs() const { return {eyes[0].eyeball, eyes[1].eyeball}; }
};

// A head: the mesh and its rig.
struct Head {
  Mesh mesh;
  HeadRig rig;
};

// A point on a lid margin between two consecutive margin vertices a and b:
// (1 - t)·P[a] + t·P[b].
struct MarginPoint {
  uint32_t a = 0, b = 0;
  float t = 0;
  Vec3 at(std::span<const Vec3> positions) const { return (1 - t) * positions[a] + t * positions[b]; }
};

// The point of a lid margin that, at rest, lies in the eye's vertical mid-plane
// (x = eye centre x): the point the thesis tracks (the lid margin at the pupil's
// vertical line). Found on the rest mesh, then followed through deformation.
MarginPoint margin_midpoint(const Mesh& rest, const EyeRig& eye, bool upper);
// The same on the visible edge (EyeRig::visible_margin): what the measurements
// and the calibration track.
MarginPoint visible_margin_midpoint(const Mesh& rest, const EyeRig& eye, bool upper);

}  // namespace palpebra
