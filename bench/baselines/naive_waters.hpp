// bench/baselines/naive_waters.hpp: BASELINE, not used by the eyelid engine
// (nor part of the installed library).
//
// The lid muscles of the waters-linear method evaluated the way Waters' own
// geoface code does it: for every muscle, every vertex of the mesh is tested
// against the muscle's zone of influence (thesis eqs. 3.1-3.3), with no
// precomputed influence set, and then every vertex normal of the mesh is
// recomputed. It exists so that `palpebra bench` can show what precomputing the
// influence sets buys, on the same head in the same run.
#pragma once

#include <array>

#include "palpebra/error.hpp"
#include "palpebra/head/head_rig.hpp"
#include "palpebra/lids/eyelid_engine.hpp"
#include "palpebra/muscles/linear_muscle.hpp"

namespace palpebra {

struct NaiveWaters {
  // Per eye (index by Side): the upper and lower lid muscle, placed exactly as
  // the waters-linear method places them.
  std::array<std::array<LinearMuscle, 2>, 2> muscles;
};

// Places the four lid muscles on `head` (same placement as LidMethod::waters_linear).
Result<NaiveWaters> make_naive_waters(const Head& head);
// The four lid muscles a waters-linear engine placed (EyelidEngine::placed_lid_muscles);
// an engine of another method is an error.
Result<NaiveWaters> make_naive_waters(const EyelidEngine& waters_linear);

// Writes rest + Σ_muscles displacement into out.positions for every vertex, then
// recomputes every normal. `k[eye][0|1]` are the upper/lower contractions (mm,
// positive lifts the lid, as EyelidEngine::contractions gives them for
// waters-linear). `out` must have the rest mesh's vertex count and triangles.
void apply_naive_waters(const NaiveWaters& w, const Mesh& rest, const std::array<std::array<double, 2>, 2>& k,
                        Mesh& out);

}  // namespace palpebra
