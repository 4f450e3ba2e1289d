// palpebra/auto_rig/auto_rig.hpp: rig any head mesh with separate eyeballs.
//
// Finds the eyeballs (separate near-spherical parts, nested shells merged) and
// measures each one's surface (a GlobeProfile about its centre of rotation and
// optical axis), each eye's lid opening (the skin boundary loop around it, split
// at the canthi into upper and lower margins), and binds attached parts (lashes; tear-line,
// occlusion and socket meshes near the lids) to the nearest lid margin vertex so
// that they follow the lids; those of kind canthal are listed in EyeRig::canthal
// (kept behind the lid skin). Skin that the margin loop cuts off from the face
// (an eye socket joined to it, classify_eye_sockets) is canthal tissue that
// moves as the lid skin does, and counts as skin below. Which part is what comes from the names when they
// give the skin, else from geometry (part_classification.hpp); with names,
// geometry still finds lash strips and lid attachments left in kind-other
// parts. Fails with a message that says what is missing (eyeball_detection.hpp,
// lid_opening_detection.hpp), e.g. "the left eye is not separate from the skin".
#pragma once

#include <array>
#include <string>
#include <vector>

#include "palpebra/error.hpp"
#include "palpebra/head/head_rig.hpp"

namespace palpebra {

// Confidences, each in [0, 1] (1: every check of a good rig holds). They are
// products of measured scores, so one failed check pulls the part down:
//   globe (per eye) = fit × front × pairing
//     fit      1 − posterior_rms / (5 % of the radius), clamped: how well the
//              sclera behind the centre (the shell of PartKind sclera, else the
//              whole eyeball) lies on the fitted sphere; 5 % is the shell test's
//              limit (eyeball_detection.hpp)
//     front    1 when an iris, cornea or pupil was found in front of the globe
//              (a part of those kinds, or a nested shell or round front piece),
//              0.5 when the line of sight had to be assumed
//     pairing  radii × mirror × spacing, shared by both eyes:
//              radii    1 − |r_left − r_right| / (5 % of their mean)
//              mirror   1 − d / (10 % of the eye distance), d = how far the
//                       eyes' midpoint lies off the skin's mid-plane (through the
//                       skin's vertex centroid, normal to the line between the
//                       eyes), times 1 − a / 20°, a = the angle between one
//                       eye's optical axis and the other's mirrored in that plane
//              spacing  1 while the eye distance is 3 to 7 globe radii (people:
//                       63 / 12 = 5.3; ICT-FaceKit 4.1), falling to 0 at 1.5
//                       radii beyond either end
//   lids (per eye) = clearance × closed × shape
//     clearance  1 − the opening's mean distance from the globe / 3 mm
//     closed     0.5 when the opening was found by the closed-skin fallback
//     shape      1 when the upper arc lies above the lower and the canthi are
//                1.2 to 4 globe radii apart, else 0
//   attached (per eye)  the share of the vertices of lash and lid-attachment
//                parts (by name or by geometry) within the eye's reach (12 mm
//                beyond its globe) that are bound to its margins; −1 when there
//                are none (nothing to bind)
//   part classes (skin, eyeballs, lashes, lid attachments, teeth, other):
//     skin       the lower of the two eyes' lid confidences (the skin holds both
//                openings)
//     eyeballs   the lower of the two globe confidences
//     lashes, lid attachments  the share of their vertices bound to a margin
//     teeth, other  the share of their vertices lying clear of both eyes (more
//                than 12 mm beyond each globe): parts the rig does not use
//   A class with no vertices has confidence −1.
struct RigReport {
  struct Eye {
    size_t eyeball_vertices = 0;
    float sphere_rms_mm = 0;         // how well the whole eyeball fits a sphere
    float posterior_rms_mm = 0;      // the posterior sclera about the fitted sphere (fit score)
    bool front_found = false;        // an iris / cornea / pupil in front of the globe
    // The measured globe profile (globe_profile_measurement.hpp): the corneal
    // apex's distance from the centre, the profile's range, and how far the
    // globe departs from being axisymmetric about its optical axis.
    float globe_apex_mm = 0, globe_min_radius_mm = 0, globe_max_radius_mm = 0;
    float globe_azimuthal_spread_mm = 0;
    size_t upper_margin_vertices = 0;
    size_t lower_margin_vertices = 0;
    float margin_clearance_mm = 0;   // mean distance of the lid opening from the globe
    bool lid_opening_closed_skin = false;  // found by the closed-skin fallback (lid_opening_detection.hpp)
    size_t attached_vertices = 0;    // lashes and other parts bound to the lids
    float globe_confidence = 0, lid_confidence = 0, attached_confidence = -1;
  };
  struct PartClass {
    std::string name;          // "skin", "eyeballs", "lashes", "lid attachments", "teeth", "other"
    size_t vertices = 0;
    bool by_geometry = false;  // classified by geometry (the file names no skin)
    float confidence = -1;
  };
  std::array<Eye, 2> eyes;
  float pairing_confidence = 0;
  std::vector<PartClass> parts;
  std::vector<std::string> notes;  // what was guessed and how
};

// Rigs `mesh` (millimetres). On success, `report` (if given) says what was found.
Result<HeadRig> auto_rig(const Mesh& mesh, RigReport* report = nullptr);

}  // namespace palpebra
