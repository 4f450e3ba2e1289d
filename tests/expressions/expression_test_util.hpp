// Helpers of the expression tests: the built-in head's engines (shared with
// the lid tests) and measurements in the face frame.
#pragma once

#include "../lids/lid_test_util.hpp"
#include "palpebra/expressions/emotion.hpp"
#include "palpebra/expressions/expression_text.hpp"

namespace palpebra::test {

inline LidState expression_state(const Expression& x, double yaw = 0, double pitch = 0, double blink = 0) {
  LidState s = state_of(yaw, pitch, blink);
  s.expression = x;
  return s;
}

inline Expression au(ActionUnit a, double v) {
  Expression x;
  x.set(a, v);
  return x;
}

// Poses `state` onto a fresh copy of the rest mesh.
inline Mesh posed(const EyelidEngine& e, const LidState& state) {
  Mesh out = test_head().mesh;
  e.pose(state, out);
  return out;
}

// Displacement of vertex v from rest in the face frame (x toward the head's left
// eye, y up, z forward).
inline Vec3 face_displacement(const EyelidEngine& e, const Mesh& out, uint32_t v) {
  const FaceFrame& f = e.face_muscles().frame;
  return f.to_local(out.positions[v]) - f.to_local(e.head().mesh.positions[v]);
}

}  // namespace palpebra::test
