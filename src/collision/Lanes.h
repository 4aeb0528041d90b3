// Several robot states in SIMD lanes: GCC/Clang vector types of kLanes doubles (one AVX
// register, two SSE2 registers where AVX is not enabled), with the few helpers the lane
// checker needs. Doubles, not floats, and the same operations in the same order as the
// scalar checker, so that every lane's verdict equals the scalar verdict bit for bit.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "collision/SinCos.h"

// GCC notes that 32-byte vectors passed by value change the calling convention between
// builds with and without AVX. Lane values never cross the library's boundary (lane
// functions are inline or internal, and the library is compiled with one set of flags),
// so the note is silenced for the files that include this header (GCC reports it where
// such a function is emitted, which is after any pop at the header's end).
#if defined(__GNUC__) && !defined(__clang__)
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

namespace jitstar::collision {

constexpr std::size_t kLanes = 4;

typedef double LaneDouble __attribute__((vector_size(kLanes * sizeof(double))));
/** The result of comparing two LaneDoubles: all bits set in a lane where it holds. */
typedef std::int64_t LaneMask __attribute__((vector_size(kLanes * sizeof(double))));

/** A LaneDouble in a struct, so that containers take it without dropping its alignment. */
struct alignas(sizeof(LaneDouble)) Lane {
  LaneDouble v;
};

inline LaneDouble broadcast(double x) { return LaneDouble{} + x; }

inline bool any(LaneMask m) {
  std::int64_t bits = 0;
  for (std::size_t i = 0; i < kLanes; ++i) bits |= m[i];
  return bits != 0;
}

/** |x| (the sign bit cleared; -0 becomes +0 as with std::abs). */
inline LaneDouble abs(LaneDouble x) {
  return (LaneDouble)((LaneMask)x & ~(LaneMask{} + INT64_MIN));
}

/** std::max(a, b) lane by lane: (a < b) ? b : a, NaN in a kept as std::max keeps it. */
inline LaneDouble max(LaneDouble a, LaneDouble b) { return a < b ? b : a; }

inline LaneDouble sqrt(LaneDouble x) {
  LaneDouble out{};
  for (std::size_t i = 0; i < kLanes; ++i) out[i] = std::sqrt(x[i]);
  return out;
}

/** sinCos (SinCos.h) of every lane: the same reduction and polynomials; lanes beyond its
 *  fast range go to the scalar function, which hands them to libm. */
inline void sinCos(LaneDouble x, LaneDouble& s, LaneDouble& c) {
  if (any((abs(x) < 1e5) == 0)) {
    for (std::size_t i = 0; i < kLanes; ++i) {
      double si = 0.0, ci = 0.0;
      sinCos(x[i], si, ci);
      s[i] = si;
      c[i] = ci;
    }
    return;
  }
  constexpr double kPio2a = 1.57079632673412561417e+00;
  constexpr double kPio2b = 6.07710050630396597660e-11;
  constexpr double kPio2c = 2.02226624879595063154e-21;
  constexpr double kTwoOverPi = 6.36619772367581382433e-01;
  constexpr double kRound = 6755399441055744.0;
  const LaneDouble shifted = x * kTwoOverPi + kRound;
  const LaneDouble k = shifted - kRound;
  const LaneDouble r = ((x - k * kPio2a) - k * kPio2b) - k * kPio2c;
  const LaneDouble r2 = r * r;
  const LaneDouble sr =
      r + r * r2 *
              (-1.0 / 6 +
               r2 * (1.0 / 120 +
                     r2 * (-1.0 / 5040 +
                           r2 * (1.0 / 362880 +
                                 r2 * (-1.0 / 39916800 +
                                       r2 * (1.0 / 6227020800 + r2 * (-1.0 / 1307674368000)))))));
  const LaneDouble cr =
      1.0 - 0.5 * r2 +
      r2 * r2 *
          (1.0 / 24 + r2 * (-1.0 / 720 +
                            r2 * (1.0 / 40320 + r2 * (-1.0 / 3628800 +
                                                      r2 * (1.0 / 479001600 +
                                                            r2 * (-1.0 / 87178291200 +
                                                                  r2 * (1.0 / 20922789888000)))))));
  // The quadrant k mod 4 picks sign and function, as the scalar switch does.
  const LaneMask quadrant = __builtin_convertvector(k, LaneMask) & 3;
  const LaneMask swap = (quadrant & 1) != 0;
  const LaneMask negS = (quadrant & 2) != 0;
  const LaneMask negC = (quadrant == 1) | (quadrant == 2);
  const LaneDouble s0 = swap ? cr : sr;
  const LaneDouble c0 = swap ? sr : cr;
  s = negS ? -s0 : s0;
  c = negC ? -c0 : c0;
}

}  // namespace jitstar::collision
