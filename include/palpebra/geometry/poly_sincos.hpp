// palpebra/geometry/poly_sincos.hpp: sine and cosine as plain float
// arithmetic, so that per-vertex loops that turn vertices on arcs vectorise
// (libm's sincosf is an opaque call per lane). The lid kernel uses it.
//
// Range reduction by quadrant (x = n·π/2 + r, |r| <= π/4, π/2 split in three
// parts, Cody–Waite), then Taylor polynomials to r⁹ (sine) and r⁸ (cosine),
// whose truncation error on |r| <= π/4 is below 2.5e-8. Tested against the
// double-precision sine and cosine (tests/geometry/poly_sincos_test.cpp): absolute
// error below 3e-7 for |x| <= 100, which bounds every angle the lid stages use
// (lid turns are below π; a 30 mm arm then moves less than 1e-5 mm).
#pragma once

namespace palpebra {

// sin x and cos x, absolute error below 3e-7 for |x| <= 100 (the reduction
// stays exact to |x| of about 1e5; beyond that the result is unspecified).
inline void sincos_poly(float x, float& s, float& c) {
  constexpr float kTwoOverPi = 0.636619772367581343f;
  // Adding and subtracting 1.5·2²³ rounds to the nearest integer (|n| < 2²²);
  // the compiler may not fold it (no -ffast-math anywhere in palpebra).
  constexpr float kRound = 12582912.0f;
  constexpr float kPio2Hi = 1.5703125f, kPio2Mid = 4.837512969970703125e-4f, kPio2Lo = 7.54978995489188216e-8f;
  const float n = (x * kTwoOverPi + kRound) - kRound;
  const float r = ((x - n * kPio2Hi) - n * kPio2Mid) - n * kPio2Lo;
  const float r2 = r * r;
  const float sp = r + r * r2 * (-1.f / 6 + r2 * (1.f / 120 + r2 * (-1.f / 5040 + r2 * (1.f / 362880))));
  const float cp = 1 + r2 * (-0.5f + r2 * (1.f / 24 + r2 * (-1.f / 720 + r2 * (1.f / 40320))));
  const int q = int(n);
  const bool odd = (q & 1) != 0;
  const float s0 = odd ? cp : sp;
  const float c0 = odd ? sp : cp;
  s = (q & 2) ? -s0 : s0;
  c = ((q + 1) & 2) ? -c0 : c0;
}

}  // namespace palpebra
