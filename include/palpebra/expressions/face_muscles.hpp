// palpebra/expressions/face_muscles.hpp: the expression muscles of the upper
// face, placed on any rigged head from its rig's landmarks.
//
// Landmarks (all from the rig, so the built-in head, whose rig is the
// generator's ground truth, and any auto-rigged head are handled alike):
//   face frame   origin midway between the eye centres; x toward the head's
//                left eye, y the eyes' mean up made orthogonal to x, z = x × y
//                (the face's forward);
//   per side     eye centre C, globe radius R, half the inter-eye distance h,
//                the medial and lateral canthi and the upper margin midpoint.
//   brow line    y_b = C.y + 1.55·R (the eyebrow over the supraorbital rim:
//                18.6 mm above the eye centre for R = 12 mm); its medial head at
//                0.45·h from the midline, its middle over the eye centre, its
//                tail at 1.35·h; each is the front-most skin vertex there.
// Muscles per side (Waters linear muscles, thesis eqs. 3.1-3.3, pulling skin
// toward their fixed end V1; V1 lies under the skin on bone or galea):
//   frontalis, medial part     V1 on the galea 48 mm above the medial brow,
//                              V2 the medial brow                       (AU1)
//   frontalis, lateral part    V1 44 mm above the brow tail, V2 the tail (AU2)
//   corrugator supercilii      V1 the medial superciliary arch (deep), V2 the
//                              skin over the middle of the brow         (AU4)
//   procerus                   V1 the nasal bone below the nasion, V2 the
//                              glabella between the brows               (AU4, AU9)
//   depressor supercilii       V1 the frontal process of the maxilla above
//                              the medial canthus, V2 the medial brow   (AU4)
//   levator labii superioris alaeque nasi
//                              V1 the frontal process of the maxilla beside
//                              the medial canthus, V2 the skin over the ala (AU9)
//   orbicularis oculi, orbital part: Waters' sphincter about the orbit
//                              (centre in front of the eye centre, semi-axes
//                              1.9·R by 1.7·R)                          (AU6)
// Each muscle's contraction at AU intensity 1 moves its insertion by a set
// distance (thesis eq. 3.4: k = d / (a·r)); the distances and their sources
// are the constants below (docs/expressions.md).
#pragma once

#include <array>
#include <cstdint>

#include "palpebra/error.hpp"
#include "palpebra/head/head_rig.hpp"
#include "palpebra/muscles/linear_muscle.hpp"
#include "palpebra/muscles/sphincter_muscle.hpp"

namespace palpebra {

// Insertion displacement at intensity 1 (mm).
// Brow raise by frontalis: 7.6-9.0 mm at the middle of the brow on maximal
// contraction (Cruz & Cruz 2004, Arq Bras Oftalmol 67(2), 81 subjects);
// 6.0-13.1 mm, mean 10.6 (Vicon markers, 12 subjects, Braz J Otorhinolaryngol).
inline constexpr double kFrontalisMedialMm = 8.5;
// The lateral brow moves least (Arch Plast Surg 2017;44(1):65: the smallest
// vertical movement is at the brow's lateral end).
inline constexpr double kFrontalisLateralMm = 7.0;
// Brow lowering (AU4). OUR CHOICE (no measured series at hand): about half the
// frontalis excursion, split over the three depressors.
inline constexpr double kCorrugatorMm = 4.0;
inline constexpr double kProcerusMm = 3.0;
inline constexpr double kDepressorSuperciliiMm = 2.5;
// Nose wrinkle (AU9): the skin over the ala rises; OUR CHOICE.
inline constexpr double kLevatorAlaeNasiMm = 3.0;
// Cheek raise (AU6): the infraorbital skin 1.5·R below the eye centre rises; OUR CHOICE.
inline constexpr double kOrbicularisOrbitalMm = 3.0;
// AU9 brings the procerus in at this fraction (FACS: AU9 lowers the medial brow).
inline constexpr double kAu9ProcerusShare = 0.5;

struct FaceFrame {
  Vec3 origin = Vec3::Zero();
  Vec3 x = Vec3::UnitX(), y = Vec3::UnitY(), z = Vec3::UnitZ();
  Vec3 to_local(const Vec3& p) const {
    const Vec3 q = p - origin;
    return {q.dot(x), q.dot(y), q.dot(z)};
  }
  Vec3 to_world(const Vec3& l) const { return origin + l.x() * x + l.y() * y + l.z() * z; }
};

struct SideMuscles {
  LinearMuscle frontalis_medial, frontalis_lateral, corrugator, procerus, depressor_supercilii, levator_alaeque_nasi;
  SphincterMuscle orbicularis_orbital;
  // Contractions at intensity 1 (mm for the linear muscles, the sphincter's k).
  double k_frontalis_medial = 0, k_frontalis_lateral = 0, k_corrugator = 0, k_procerus = 0, k_depressor = 0,
         k_levator_alaeque_nasi = 0, k_orbicularis_orbital = 0;
  // Landmark skin vertices (for measurement): the medial brow head, the middle
  // of the brow, its tail, the cheek point, the skin over the ala.
  uint32_t brow_medial = 0, brow_middle = 0, brow_lateral = 0, cheek = 0, ala = 0;
};

struct FaceMuscles {
  FaceFrame frame;
  std::array<SideMuscles, 2> sides;  // index by Side
  // Width of the strip about the midline that both sides share (mm): a side's
  // muscles act with weight smoothstep over [-w/2, +w/2] of the face-frame x,
  // so a left-side AU never moves skin more than w/2 right of the midline.
  float midline_mm = 4.0f;
  // The weight side `s` has at face-frame x (0 on the far side, 1 on its own).
  float side_weight(Side s, float x) const;
};

// Places the muscles on `head` (see above). Errors when the rig's eyes are
// degenerate (coincident centres, zero radius) or no skin lies where a
// landmark should be.
Result<FaceMuscles> place_face_muscles(const Head& head);

}  // namespace palpebra
