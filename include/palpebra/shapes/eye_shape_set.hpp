// palpebra/shapes/eye_shape_set.hpp: the ARKit eye shapes (and the brow and
// cheek shapes around them) made for one head by its eyelid engine.
//
// Each shape is the engine's pose for one declared state minus the rest pose,
// per vertex, keeping only the vertices that move (sparse):
//
//   eyeBlink{Left,Right}      blink = 1 on that eye, gaze ahead
//   eyeLookUp{Left,Right}     that eye's pitch = +up_deg      (pitch + up)
//   eyeLookDown{Left,Right}   that eye's pitch = -down_deg
//   eyeLookIn{Left,Right}     that eye's yaw toward the nose: the left eye (+X)
//                             turns to -X (yaw = -in_deg), the right eye to +X
//   eyeLookOut{Left,Right}    that eye's yaw away from the nose (left +out_deg, right -out_deg)
//   eyeSquint{Left,Right}     FACS AU7 (lid tightener) at intensity 1 on that eye
//   eyeWide{Left,Right}       FACS AU5 (upper lid raiser) at intensity 1 on that eye
// with --set eyes+brows also
//   browInnerUp               AU1 (inner brow raiser) at 1, both sides
//   browDown{Left,Right}      AU4 (brow lowerer) at 1 on that side
//   browOuterUp{Left,Right}   AU2 (outer brow raiser) at 1 on that side
//   cheekSquint{Left,Right}   AU6 (cheek raiser) at 1 on that side
//
// ARKit's Left is the face's own left, palpebra's +X (Side::left).
//
// The eyes at rest: a look shape's delta leaves the eyeball vertices
// (EyeRig::eyeball.vertices) where they rest, because in the ARKit and VRM
// conventions the eye turns through its own transform (a bone or node), and the
// shape carries only what the lids and the skin do. The other vertices are the
// engine's pose at that angle, so rest + 1 · delta + the eye turned by the angle
// is the engine's pose exactly (within float rounding).
//
// The default angles are 30 degrees, the full scale of the eyeLook* curves in
// the Live Link export (io/livelink_csv.hpp). Angles beyond the eye's range
// (GazeLimits: ±45° horizontally, +35° up, −45° down) are clamped with a warning.
#pragma once

#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "palpebra/error.hpp"
#include "palpebra/lids/eyelid_engine.hpp"

namespace palpebra {

enum class ShapeSetKind { eyes, eyes_and_brows };
// "eyes" | "eyes+brows".
std::optional<ShapeSetKind> shape_set_kind_from_name(std::string_view s);
const char* shape_set_kind_name(ShapeSetKind k);

// The angle (degrees, each > 0) at which each look shape is made: the angle a
// weight of 1 stands for.
struct LookAngles {
  double up_deg = 30, down_deg = 30, in_deg = 30, out_deg = 30;
};

// Checks each angle is finite and > 0 (the error names the field, as
// "look_up_deg: expected an angle > 0 degrees, got -5") and clamps it to the
// eye's range, appending a warning per clamped angle ("look_up_deg 40 deg is
// beyond the eye's range; clamped to 35 deg (limit up_deg)"). Horizontal angles
// are bounded by limits.horizontal_deg.
Result<LookAngles> clamp_look_angles(const LookAngles& angles, const GazeLimits& limits,
                                     std::vector<std::string>* warnings);

// What a shape is: its ARKit name, the engine state it is the pose of, and,
// for a look shape, its eye and axis.
struct ShapeDefinition {
  enum class Kind {
    blink, look_up, look_down, look_in, look_out, squint, wide, brow_inner_up, brow_down, brow_outer_up, cheek_squint,
    in_between,   // a corrective at half its driver's weight (shapes/correctives.hpp)
    combination,  // a corrective for two drivers at once
  };
  std::string name;  // ARKit's name, as eyeLookUpLeft
  Kind kind = Kind::blink;
  std::optional<Side> side;  // none: both sides (browInnerUp)
  LidState state;            // the pose the shape is made of
  double angle_deg = 0;      // look shapes: the eye's declared angle (> 0); else 0
  // Correctives: the shapes whose weights drive this one (one for in_between,
  // two for combination), by name.
  std::vector<std::string> drivers;
};

// The shapes of a set, in ARKit's order: per kind, Left then Right.
std::vector<ShapeDefinition> shape_definitions(ShapeSetKind kind, const LookAngles& angles);

struct EyeShape {
  ShapeDefinition definition;
  std::vector<uint32_t> vertices;  // strictly increasing; the vertices that move (|delta| > kShapeDeltaEpsilonMm)
  std::vector<Vec3> deltas;        // mm, head frame, one per entry of vertices
};

// A vertex counts as moving when its displacement exceeds this (mm, 0.1 µm):
// the engine's own rest pose differs from a scanned mesh by about 1e-5 mm of
// float rounding on both sides, which a one-sided shape must not carry.
inline constexpr double kShapeDeltaEpsilonMm = 1e-4;

struct EyeShapeSet {
  ShapeSetKind kind = ShapeSetKind::eyes;
  LookAngles angles;
  std::vector<EyeShape> shapes;
  // The vertices that turn with each eye (index by Side), excluded from every delta.
  std::array<std::vector<uint32_t>, 2> eye_vertices;

  // The shape of this name, or nullptr.
  const EyeShape* find(std::string_view name) const;
};

// Poses the engine once per shape. Errors: angles not valid (see
// clamp_look_angles: they are expected clamped already), or eyes+brows on an
// engine whose skin action units are not available (the error says why, from
// EyelidEngine::expressions_available).
Result<EyeShapeSet> make_eye_shape_set(const EyelidEngine& engine, ShapeSetKind kind, const LookAngles& angles);

// The ARKit weights a runtime would give the set's shapes for one state of the
// eyes (gaze and blink; expressions ignored): per eye, pitch > 0 drives
// eyeLookUp (pitch / up_deg), pitch < 0 eyeLookDown, yaw toward the nose
// eyeLookIn and away eyeLookOut; blink drives eyeBlink; each clamped to [0, 1].
// One weight per shape of the set, in its order (the shapes no gaze drives get 0).
// Correctives follow their drivers: an in-between gets max(0, 1 − |2w − 1|) of
// its driver's weight w (1 at w = 1/2), a combination the product of its two.
std::vector<double> arkit_weights(const EyeShapeSet& set, const LidState& state);

// Adds sum_k w_k · delta_k to `out`'s positions: with `out` a copy of the rest
// mesh, the linear blend a glTF or VRM runtime computes (the eyes at rest).
void blend_shapes(const EyeShapeSet& set, const std::vector<double>& weights, Mesh& out);

}  // namespace palpebra
