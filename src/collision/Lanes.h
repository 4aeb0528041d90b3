// Several robot states in SIMD lanes: GCC/Clang vector types of kLanes doubles (one AVX
// register, two SSE2 registers where AVX is not enabled; the type and its operations are
// in Vector.h), with the few helpers the lane checker needs. Doubles, not floats, and the same
// operations in the same order as the scalar checker, so that every lane's verdict equals the
// scalar verdict bit for bit.
#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>

#include "collision/SinCos.h"
#include "collision/Vector.h"

namespace jitstar::collision {

/** A LaneDouble in a struct, so that containers take it without dropping its alignment. */
struct alignas(sizeof(LaneDouble)) Lane {
  LaneDouble v;
};

inline LaneDouble broadcast(double x) { return VectorOps<LaneDouble>::broadcast(x); }
inline bool any(LaneMask m) { return VectorOps<LaneDouble>::any(m); }
inline LaneDouble abs(LaneDouble x) { return VectorOps<LaneDouble>::abs(x); }

/** sinCos (SinCos.h) of every lane: the same reduction and polynomials (sinCosReduced);
 *  lanes beyond its fast range go to the scalar function, which hands them to libm. */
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
  LaneDouble k, sr, cr;
  sinCosReduced(x, k, sr, cr);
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
