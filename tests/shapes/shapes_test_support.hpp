// The shapes tests' fixtures: the built-in head, its palpebra engine and the
// eye shape set at the default look angles, each made once per process.
#pragma once

#include "palpebra/builtin_head/builtin_head.hpp"
#include "palpebra/lids/eyelid_engine.hpp"
#include "palpebra/shapes/eye_shape_set.hpp"

namespace palpebra::shapes_test {

inline const Head& head() {
  static const Head h = make_builtin_head();
  return h;
}

inline const EyelidEngine& engine() {
  static const EyelidEngine e = *EyelidEngine::create(head(), LidMethod::palpebra);
  return e;
}

inline const EyeShapeSet& eyes_set() {
  static const EyeShapeSet s = *make_eye_shape_set(engine(), ShapeSetKind::eyes, LookAngles{});
  return s;
}

}  // namespace palpebra::shapes_test
