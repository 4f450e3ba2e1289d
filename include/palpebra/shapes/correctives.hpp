// palpebra/shapes/correctives.hpp: in-between and combination correctives,
// where the linear blend of the base shapes misses the engine by more than a
// threshold (0.2 mm), as production rigs add them.
//
// Per eye (Left, Right), for each base shape B of eyeBlink and the four eyeLook*:
//   B_50              in-between: the engine at half B's state (half the blink,
//                     half the angle) minus the linear blend there (B at 1/2);
//                     driven by max(0, 1 − |2·w_B − 1|), 1 at w_B = 1/2, 0 at 0 and 1
// and for each look shape L of that eye:
//   eyeBlinkX_L       combination: the engine with the eye closed and turned
//                     to L's angle minus the blend of eyeBlinkX + L (both at 1);
//                     driven by w_blink · w_L
// (eyeBlinkLeft_eyeLookDownLeft, eyeLookUpRight_50, ...). Each is added only
// when its case's max error over the compared vertices (the eyeballs
// excluded) exceeds the threshold; its delta is the residual there, so the
// blend with it is the engine's pose at that case. Made after the clearance
// lift (clearance_lift.hpp), against the lifted base shapes; the clearance
// contract (blend_clearance.hpp) is on the base shapes alone, which glTF and
// VRM runtimes blend: they drive no correctives.
#pragma once

#include <string>
#include <vector>

#include "palpebra/shapes/eye_shape_set.hpp"

namespace palpebra {

inline constexpr double kCorrectiveThresholdMm = 0.2;

// Appends the correctives to `set` (made from `engine`) and returns their names.
std::vector<std::string> add_correctives(const EyelidEngine& engine, EyeShapeSet& set,
                                         double threshold_mm = kCorrectiveThresholdMm);

}  // namespace palpebra
