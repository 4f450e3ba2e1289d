// pose() with an expression allocates nothing: the muscles' fields and the lid
// AUs' contractions are precomputed in create(). Counted by replacing the
// global allocation functions in this test binary while a pose runs.
#include <gtest/gtest.h>

#include "counting_allocator.hpp"
#include "expression_test_util.hpp"

using namespace palpebra;
using namespace palpebra::test;

TEST(ExpressionAllocation, PoseWithExpressionAllocatesNothing) {
  for (LidMethod m : kAllMethods) {
    const EyelidEngine& e = engine_for(m);
    Mesh out = test_head().mesh;
    const LidState states[] = {expression_state(*emotion_expression(Emotion::fear, 1.0), 10, -20, 0.3),
                               expression_state(*emotion_expression(Emotion::disgust, 0.5), -30, 20, 1.0),
                               state_of(0, 0, 0)};
    g_allocations = 0;
    g_counting = true;
    for (const LidState& s : states) e.pose(s, out);
    g_counting = false;
    EXPECT_EQ(g_allocations.load(), 0) << lid_method_name(m);
  }
}
