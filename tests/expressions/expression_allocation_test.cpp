// pose() with an expression allocates nothing: the muscles' fields and the lid
// AUs' contractions are precomputed in create(). Counted by replacing the
// global allocation functions in this test binary while a pose runs.
#include <gtest/gtest.h>

#include <atomic>
#include <cstdlib>
#include <new>

#include "expression_test_util.hpp"

namespace {
std::atomic<bool> g_counting{false};
std::atomic<long> g_allocations{0};
}  // namespace

void* operator new(std::size_t n) {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(n ? n : 1)) return p;
  throw std::bad_alloc();
}
void* operator new[](std::size_t n) { return operator new(n); }
void operator delete(void* p) noexcept { std::free(p); }
void operator delete[](void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }
void operator delete[](void* p, std::size_t) noexcept { std::free(p); }
void* operator new(std::size_t n, const std::nothrow_t&) noexcept {
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
  return std::malloc(n ? n : 1);
}
void* operator new[](std::size_t n, const std::nothrow_t& t) noexcept { return operator new(n, t); }
void operator delete(void* p, const std::nothrow_t&) noexcept { std::free(p); }
void operator delete[](void* p, const std::nothrow_t&) noexcept { std::free(p); }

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
