// sin and cos of one angle together, for forward kinematics in the collision checker:
// Cody-Waite reduction by pi/2 and Taylor polynomials on [-pi/4, pi/4] (the first
// omitted terms are below 1e-16 there). Joint angles are small, so this is several
// times cheaper than libm's sincos at the same accuracy; arguments beyond 1e5 in
// magnitude (and NaN) go to libm.
#pragma once

#include <cmath>

namespace jitstar::collision {

/** The reduction and polynomials of sinCos, for double and for LaneDouble (Lanes.h): the
 *  quadrant k (the integer nearest x 2/pi) and the sine and cosine of r = x - k pi/2. */
template <class T>
inline void sinCosReduced(T x, T& k, T& sr, T& cr) {
  // pi/2 in three parts (the first has 33 significant bits, so k * kPio2a is exact).
  constexpr double kPio2a = 1.57079632673412561417e+00;
  constexpr double kPio2b = 6.07710050630396597660e-11;
  constexpr double kPio2c = 2.02226624879595063154e-21;
  constexpr double kTwoOverPi = 6.36619772367581382433e-01;
  // Round to nearest by adding and subtracting 1.5 * 2^52 (exact for |x| < 2^51; plain
  // SSE2, no libm call; valid without -ffast-math, which this project never uses).
  constexpr double kRound = 6755399441055744.0;
  const T shifted = x * kTwoOverPi + kRound;
  k = shifted - kRound;
  const T r = ((x - k * kPio2a) - k * kPio2b) - k * kPio2c;
  const T r2 = r * r;
  sr = r + r * r2 *
               (-1.0 / 6 +
                r2 * (1.0 / 120 +
                      r2 * (-1.0 / 5040 +
                            r2 * (1.0 / 362880 +
                                  r2 * (-1.0 / 39916800 +
                                        r2 * (1.0 / 6227020800 + r2 * (-1.0 / 1307674368000)))))));
  cr = 1.0 - 0.5 * r2 +
       r2 * r2 *
           (1.0 / 24 +
            r2 * (-1.0 / 720 +
                  r2 * (1.0 / 40320 +
                        r2 * (-1.0 / 3628800 +
                              r2 * (1.0 / 479001600 +
                                    r2 * (-1.0 / 87178291200 + r2 * (1.0 / 20922789888000)))))));
}

inline void sinCos(double x, double& s, double& c) {
  if (!(std::abs(x) < 1e5)) {
    s = std::sin(x);
    c = std::cos(x);
    return;
  }
  double k = 0.0, sr = 0.0, cr = 0.0;
  sinCosReduced(x, k, sr, cr);
  switch (static_cast<long long>(k) & 3) {
    case 0:
      s = sr;
      c = cr;
      break;
    case 1:
      s = cr;
      c = -sr;
      break;
    case 2:
      s = -sr;
      c = -cr;
      break;
    default:
      s = -cr;
      c = sr;
      break;
  }
}

}  // namespace jitstar::collision
