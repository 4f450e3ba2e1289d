// palpebra/shapes/clearance_lift.hpp: base shapes that a linear blend cannot
// push into the eye.
//
// The engine's shapes are exact at weight 1, but a runtime blends linearly:
// a vertex of eyeBlink goes from rest to the closed pose on a straight line,
// while the engine carries it over the globe on an arc. On a convex globe the
// chord of an arc lies inside it (a half blink of the built-in head, blended
// linearly, takes the upper lid 1.6 mm into the cornea), and blink + look-down
// closes the lid twice. The lift moves the skin vertices of the clearance set
// (lid_measurements.hpp) outward, along the ray from the eye's centre through
// their deepest unlifted blend, in the eyeBlink and eyeLookDown deltas of that eye, by
// the least amount that makes every blend of the grid of blend_clearance.hpp
// (blink b, look-down d in 0, 0.1, ..., 1, the globe turned to −d · down_deg)
// clear the globe, measured as measure_eye measures it:
//
//   per vertex, with need(b, d) = −clearance(b, d) of the unlifted blend,
//   δ = max over b = 0, d > 0 of need / d           (the look-down shape's lift)
//   β = max over b > 0 of (need − d · δ) / b        (the blink shape's lift)
//
// then measured again (the cornea's distance grows slower than the radial
// push), adding what is still missing, up to 6 rounds. A radial push of s mm
// raises the sclera's and a measured profile's signed distance by exactly s.
// The cost is accuracy at weight 1: the lifted shapes' lids stand off the
// engine's pose by the lift (reported; the error report measures it too).
#pragma once

#include <string>
#include <vector>

#include "palpebra/shapes/blend_clearance.hpp"

namespace palpebra {

struct ClearanceLift {
  // Per shape lifted (eyeBlink*, eyeLookDown*): its name, the vertices lifted,
  // and the largest and RMS (over its lifted vertices) lift, mm.
  struct Lifted {
    std::string name;
    size_t vertices = 0;
    double max_mm = 0, rms_mm = 0;
  };
  std::vector<Lifted> shapes;
  int rounds = 0;
};

// Lifts `set` (made on `head`) in place.
ClearanceLift lift_for_clearance(const Head& head, EyeShapeSet& set);

}  // namespace palpebra
