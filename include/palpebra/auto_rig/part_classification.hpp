// palpebra/auto_rig/part_classification.hpp: which piece of a head mesh is what, by geometry.
//
// Names say what a part is when the file has them (part_kind_from_name). A head
// whose parts give no skin (no part of kind skin: unnamed, or named generically
// like "default") is classified by geometry instead, one connected component
// (shared vertices) at a time. A component whose triangles are mostly in parts
// of a named kind other than `other` keeps that kind. The rest:
//   eyeball pieces  the components of the detected eyeballs (eyeball_detection.hpp):
//                   the outermost whole shell is the sclera, other whole shells
//                   are the iris (a scan's inner iris/cornea globe), a round front
//                   piece reaching beyond the sclera sphere is the cornea, one
//                   narrower than 12° about its axis the pupil, any other the iris
//   skin            the large surfaces: area at least kSkinAreaShare of the
//                   largest non-eyeball component's
//   lashes          small pieces (less area than kSkinAreaShare of the skin's)
//                   rooted at an eye (a vertex within kRootedMm of its globe's
//                   sphere) that stand out from it (a vertex more than
//                   kLashReachMm off the sphere): strips growing from the lid margin
//   lid attachment  small pieces rooted at an eye that stay within kLashReachMm of
//                   its sphere: tear line, occlusion and caruncle meshes lying
//                   between the lid margin and the globe. Kind canthal, part name
//                   kLidAttachmentPartName; they are bound to the lids but are never
//                   skin, so the lid opening is searched for on the skin alone
//   other           everything else (teeth, tongue, hair pieces)
#pragma once

#include <array>
#include <string>
#include <vector>

#include "palpebra/eyes/eyeball.hpp"
#include "palpebra/geometry/mesh.hpp"

namespace palpebra {

inline constexpr float kSkinAreaShare = 0.2f;
inline constexpr float kRootedMm = 3.0f;
inline constexpr float kLashReachMm = 5.5f;
inline constexpr const char* kLidAttachmentPartName = "lid attachment (by geometry)";
inline constexpr const char* kEyeSocketPartName = "eye socket (by geometry)";

// True when some part of `mesh` is of kind skin: its names are used as they are.
bool has_named_skin(const Mesh& mesh);

// A copy of `mesh` whose parts say, per component, what the rules above find
// (parts named "<kind> (by geometry)", and kLidAttachmentPartName). Vertices and
// triangles are those of `mesh`. `eyes` are the detected eyeballs. When `notes`
// is given, a line says how many components each class holds.
// attachments_only (for a head whose names give the skin): every component
// keeps its named parts except those of kind other that the rules find to be
// lashes or lid attachments (an unnamed lash strip next to a named face).
Mesh classify_parts_by_geometry(const Mesh& mesh, const std::array<Eyeball, 2>& eyes,
                                std::vector<std::string>* notes = nullptr, bool attachments_only = false);

// Eye sockets, once the lid openings are known (src/auto_rig/eye_socket_classification.cpp):
// the skin (kind skin or lid_margin) that each eye's margin loop cuts off from
// the rest of the face, lying within 12 mm beyond the globe, gets part
// kEyeSocketPartName, kind canthal: the socket lining of a head whose skin
// closes over the eye behind the lids (ICT-FaceKit: the eye sockets of its
// M_BackHead part). Found by flooding the skin across every edge but the
// margins' from the skin farther than that from both eyes. A head whose lid
// opening is a boundary loop of the skin (the built-in head) has none. Being
// joined to the skin, the socket moves as the lid skin does (it is not bound
// to the margins). `triangles`, when given, receives how many were found.
Mesh classify_eye_sockets(const Mesh& mesh, const std::array<Eyeball, 2>& eyes,
                          const std::array<std::array<const std::vector<uint32_t>*, 2>, 2>& margins,
                          size_t* triangles = nullptr);

}  // namespace palpebra
