// The polynomial sine and cosine the lid kernel turns vertices with
// (poly_sincos.hpp) against double-precision libm: its stated error bound over
// every angle a lid stage can produce, and exact identities at 0 (the kernel
// relies on sin 0 = 0, cos 0 = 1 to leave unweighted vertices unmoved).
#include <gtest/gtest.h>

#include <cmath>

#include "palpebra/geometry/poly_sincos.hpp"

using namespace palpebra;

TEST(PolySincos, AbsoluteErrorBelow3e7OnPlusMinus100Radians) {
  double worst_s = 0, worst_c = 0;
  for (int i = -2000000; i <= 2000000; ++i) {
    const float x = float(i) * 5e-5f;
    float s, c;
    sincos_poly(x, s, c);
    worst_s = std::max(worst_s, std::abs(double(s) - std::sin(double(x))));
    worst_c = std::max(worst_c, std::abs(double(c) - std::cos(double(x))));
  }
  EXPECT_LT(worst_s, 3e-7);
  EXPECT_LT(worst_c, 3e-7);
}

TEST(PolySincos, ZeroAngleIsAnExactIdentity) {
  for (float x : {0.0f, -0.0f}) {
    float s, c;
    sincos_poly(x, s, c);
    EXPECT_EQ(s, 0.0f);
    EXPECT_EQ(c, 1.0f);
  }
}

TEST(PolySincos, QuadrantsHaveTheRightSigns) {
  // sin and cos at the middle of each quadrant, both signs of x.
  for (int q = -8; q < 8; ++q) {
    const double x = (q + 0.5) * M_PI / 2;
    float s, c;
    sincos_poly(float(x), s, c);
    EXPECT_NEAR(s, std::sin(x), 3e-7) << "x = " << x;
    EXPECT_NEAR(c, std::cos(x), 3e-7) << "x = " << x;
  }
}
