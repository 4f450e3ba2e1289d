// The heads the lid tests run on: the built-in head (the contract checks), and
// the synthetic eye region (tests of details that need a known geometry).
#pragma once

#include "palpebra/builtin_head/builtin_head.hpp"
#include "synthetic_eye.hpp"

namespace palpebra::test {

inline const Head& test_head() {
  static const Head head = make_builtin_head();
  return head;
}

inline const Head& synthetic_head() {
  static const Head head = make_synthetic_head();
  return head;
}

}  // namespace palpebra::test
