// palpebra/expressions/face_frame.hpp: the face's own frame, from the rig's eyes.
#pragma once

#include "palpebra/geometry/frame.hpp"

namespace palpebra {

// Origin midway between the eye centres; x toward the head's left eye, y the
// eyes' mean up made orthogonal to x, z = x × y (the face's forward). mm.
using FaceFrame = Frame;

}  // namespace palpebra
