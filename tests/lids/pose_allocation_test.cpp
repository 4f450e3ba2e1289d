// pose() allocates nothing: every influence set and weight is precomputed in
// create(). Counted by replacing the global allocation functions in this test
// binary while a pose runs.
#include <gtest/gtest.h>

#include "counting_allocator.hpp"
#include "lid_test_util.hpp"

using namespace palpebra;
using namespace palpebra::test;

TEST(PoseAllocation, PoseAllocatesNothingForAnyMethod) {
  for (LidMethod m : kAllMethods) {
    const EyelidEngine& e = engine_for(m);
    Mesh out = test_head().mesh;
    const LidState states[] = {state_of(0, 0, 0), state_of(25, -30, 0.4), state_of(-40, 35, 1.0)};
    g_allocations = 0;
    g_counting = true;
    for (const LidState& s : states) e.pose(s, out);
    g_counting = false;
    EXPECT_EQ(g_allocations.load(), 0) << lid_method_name(m);
  }
}
