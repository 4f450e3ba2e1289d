// palpebra/builtin_head/builtin_head.hpp: the embedded default head, generated procedurally.
//
// A whole, neutral, stylised human head in millimetres (head frame: +Y up, the
// face looks along +Z, +X is the head's own left; the origin is midway between
// the eye centres). Its eye region is anatomically sized (physiology.md): globe
// radius 12 mm, cornea 7.8 mm radius of curvature and 11.5 mm across, iris 12 mm,
// pupil 3.5 mm, interpupillary distance 63 mm, palpebral fissure about 30 mm wide
// and 10 mm tall, lids about 2 mm thick at the margin resting on the globe.
// Deterministic: the same options give the same mesh, bit for bit.
//
// Mesh parts: "skin" (PartKind::skin, one manifold piece, open only at the two
// conjunctival rims under the lids), and per eye "sclera_<side>", "iris_<side>",
// "pupil_<side>", "cornea_<side>" (<side> = left | right). Every vertex has a UV:
// skin cylindrical about the vertical axis; sclera spherical; iris, pupil and
// cornea a disk map centred on the pupil, uv = (0.5, 0.5) + (x, y)/12 mm, so the
// iris rim is at uv radius 0.5. Normals are computed; triangles are
// counter-clockwise seen from outside.
//
// Rig (ground truth), per eye:
//   eyeball       centre (±31.5, 0, 0), Side::left is the +X eye; primary gaze
//                 +Z, up +Y; vertices = every vertex of that eye's four parts.
//   upper_margin, lower_margin
//                 the POSTERIOR margin rows: the skin vertices where the lid's
//                 free edge meets its conjunctival (inner) surface, the row that
//                 rests on the globe (0.05 mm clear of sclera ∪ cornea within
//                 7 mm of the eye's mid-plane; toward the canthi the 30 mm
//                 fissure outgrows the 24 mm globe and the lids leave it). Ordered
//                 medial canthus (nasal) -> lateral canthus (temporal); both
//                 start at the same medial canthus vertex and end at the same
//                 lateral canthus vertex. The anterior margin is 2 mm further out
//                 along the same directions from the eye centre.
//   upper_crease  the row of the upper-lid crease (the bottom of the groove),
//                 medial -> lateral, over the part of the lid where the crease
//                 is formed (not into the canthi).
// The right eye is the exact mirror image (x -> −x) of the left.

#include "palpebra/head/head_rig.hpp"

namespace palpebra {

struct BuiltinHeadOptions {
  // Target edge length in the lid region (mm). Smaller is finer; the default
  // meets the 0.6 mm the eyelid engine needs. The bench varies it to show how
  // cost grows with the mesh.
  float lid_edge_mm = 0.5f;
};

// The head and its ground-truth rig (eyeballs, lid margins, crease rows).
// options.lid_edge_mm is clamped to [0.2, 3] mm.
Head make_builtin_head(const BuiltinHeadOptions& options = {});

}  // namespace palpebra
