// The vector interface of the collision kernels (Kernels.h): VectorOps<T> gives the few
// operations the kernels need on each data type they run on, so that every test and the
// forward kinematics are written once:
//   double      the scalar checker (CollisionChecker.cpp, MotionCertificate.cpp);
//   LaneDouble  kLanes doubles in a GCC/Clang vector type (the lane checker, Lanes.h);
//   LaneFloat   8 floats, one AVX2 register (the float filter, Avx2Lanes.cpp; its operations
//               are declared only where the unit is compiled with -mavx2 -mfma).
// Sums of products are operations of their own (dot2, diff2, dot3, dot3Add), so that each
// type keeps its order of rounding: the double types evaluate them left to right with
// separate multiplications and additions (the order of Eigen's fixed-size products, so
// that every lane equals the scalar result bit for bit; no fma there), the float filter
// fuses them right-nested into fma (its error bound, FloatLanes.cpp, counts one rounding
// per fma). Comparisons give a Mask (bool, LaneMask, a float mask); atMost(a, b) is a <= b
// for the double types and "not certainly above" (NaN included) for the float filter,
// whose tests must never clear a lane they cannot decide.
//
// This header includes nothing but <cstddef>, <cstdint> and, for the AVX2 unit, the
// intrinsics (no libm, no containers): its functions are all inline, and the ones for
// double types are never used by the AVX2 unit, so no code compiled for AVX2 can be
// picked by the linker for a caller on a CPU without it.
#pragma once

#include <cstddef>
#include <cstdint>

#if defined(__AVX2__) && defined(__FMA__)
#include <immintrin.h>
#endif

// GCC and clang note that 32-byte vectors passed by value change the calling convention between
// builds with and without AVX. Lane values never cross the library's boundary (lane
// functions are inline or internal, and the library is compiled with one set of flags),
// so the note is silenced for the files that include this header (GCC reports it where
// such a function is emitted, which is after any pop at the header's end).
#if defined(__clang__)
#pragma clang diagnostic ignored "-Wpsabi"
#elif defined(__GNUC__)
#pragma GCC diagnostic ignored "-Wpsabi"
#endif

namespace jitstar::collision {

constexpr std::size_t kLanes = 4;

typedef double LaneDouble __attribute__((vector_size(kLanes * sizeof(double))));
/** The result of comparing two LaneDoubles: all bits set in a lane where it holds. */
typedef std::int64_t LaneMask __attribute__((vector_size(kLanes * sizeof(double))));

/** 8 floats: the AVX2 filter's lanes (__m256 without its may-alias attribute, so that it
 *  can be a template argument). */
typedef float LaneFloat __attribute__((vector_size(8 * sizeof(float))));

/** The operations on T (specialised below); Scalar is the element type, Mask the result
 *  of a comparison. */
template <class T>
struct VectorOps;

template <>
struct VectorOps<double> {
  using Scalar = double;
  using Mask = bool;
  static double broadcast(double x) { return x; }
  static double zero() { return 0.0; }
  /** std::abs. */
  static double abs(double x) { return __builtin_fabs(x); }
  /** std::max(a, b): a < b ? b : a (a NaN in a is kept). */
  static double max(double a, double b) { return a < b ? b : a; }
  static double sqrt(double x) { return __builtin_sqrt(x); }
  /** a0 b0 + a1 b1, left to right (and so on below). */
  static double dot2(double a0, double b0, double a1, double b1) { return a0 * b0 + a1 * b1; }
  /** a0 b0 - a1 b1. */
  static double diff2(double a0, double b0, double a1, double b1) { return a0 * b0 - a1 * b1; }
  static double dot3(double a0, double b0, double a1, double b1, double a2, double b2) {
    return a0 * b0 + a1 * b1 + a2 * b2;
  }
  /** dot3 + c. */
  static double dot3Add(double a0, double b0, double a1, double b1, double a2, double b2,
                        double c) {
    return a0 * b0 + a1 * b1 + a2 * b2 + c;
  }
  static bool atMost(double a, double b) { return a <= b; }
  static bool above(double a, double b) { return a > b; }
  static bool both(bool a, bool b) { return a && b; }
  static bool either(bool a, bool b) { return a || b; }
  static double select(bool m, double a, double b) { return m ? a : b; }
  static bool any(bool m) { return m; }
};

template <>
struct VectorOps<LaneDouble> {
  using Scalar = double;
  using Mask = LaneMask;
  /** x in every lane (a splat: the sign of a zero is kept). */
  static LaneDouble broadcast(double x) { return LaneDouble{x, x, x, x}; }
  static LaneDouble zero() { return LaneDouble{}; }
  /** |x| (the sign bit cleared; -0 becomes +0 as with std::abs). */
  static LaneDouble abs(LaneDouble x) {
    return (LaneDouble)((LaneMask)x & ~(LaneMask{} + INT64_MIN));
  }
  /** std::max(a, b) lane by lane: (a < b) ? b : a, NaN in a kept as std::max keeps it. */
  static LaneDouble max(LaneDouble a, LaneDouble b) { return a < b ? b : a; }
  static LaneDouble sqrt(LaneDouble x) {
    LaneDouble out{};
    for (std::size_t i = 0; i < kLanes; ++i) out[i] = __builtin_sqrt(x[i]);
    return out;
  }
  static LaneDouble dot2(LaneDouble a0, LaneDouble b0, LaneDouble a1, LaneDouble b1) {
    return a0 * b0 + a1 * b1;
  }
  static LaneDouble diff2(LaneDouble a0, LaneDouble b0, LaneDouble a1, LaneDouble b1) {
    return a0 * b0 - a1 * b1;
  }
  static LaneDouble dot3(LaneDouble a0, LaneDouble b0, LaneDouble a1, LaneDouble b1, LaneDouble a2,
                         LaneDouble b2) {
    return a0 * b0 + a1 * b1 + a2 * b2;
  }
  static LaneDouble dot3Add(LaneDouble a0, LaneDouble b0, LaneDouble a1, LaneDouble b1,
                            LaneDouble a2, LaneDouble b2, LaneDouble c) {
    return a0 * b0 + a1 * b1 + a2 * b2 + c;
  }
  static LaneMask atMost(LaneDouble a, LaneDouble b) { return a <= b; }
  static LaneMask above(LaneDouble a, LaneDouble b) { return a > b; }
  static LaneMask both(LaneMask a, LaneMask b) { return a & b; }
  static LaneMask either(LaneMask a, LaneMask b) { return a | b; }
  static LaneDouble select(LaneMask m, LaneDouble a, LaneDouble b) { return m ? a : b; }
  static bool any(LaneMask m) {
    std::int64_t bits = 0;
    for (std::size_t i = 0; i < kLanes; ++i) bits |= m[i];
    return bits != 0;
  }
};

#if defined(__AVX2__) && defined(__FMA__)
template <>
struct VectorOps<LaneFloat> {
  using Scalar = float;
  using Mask = LaneFloat;
  static LaneFloat broadcast(float x) { return _mm256_set1_ps(x); }
  static LaneFloat zero() { return _mm256_setzero_ps(); }
  static LaneFloat abs(LaneFloat x) { return _mm256_andnot_ps(_mm256_set1_ps(-0.0f), x); }
  /** std::max(a, b): maxps returns its second operand when either is NaN, so a NaN in a
   *  is kept. */
  static LaneFloat max(LaneFloat a, LaneFloat b) { return _mm256_max_ps(b, a); }
  static LaneFloat sqrt(LaneFloat x) { return _mm256_sqrt_ps(x); }
  static LaneFloat dot2(LaneFloat a0, LaneFloat b0, LaneFloat a1, LaneFloat b1) {
    return _mm256_fmadd_ps(a0, b0, _mm256_mul_ps(a1, b1));
  }
  static LaneFloat diff2(LaneFloat a0, LaneFloat b0, LaneFloat a1, LaneFloat b1) {
    return _mm256_fmsub_ps(a0, b0, _mm256_mul_ps(a1, b1));
  }
  static LaneFloat dot3(LaneFloat a0, LaneFloat b0, LaneFloat a1, LaneFloat b1, LaneFloat a2,
                        LaneFloat b2) {
    return _mm256_fmadd_ps(a0, b0, _mm256_fmadd_ps(a1, b1, _mm256_mul_ps(a2, b2)));
  }
  static LaneFloat dot3Add(LaneFloat a0, LaneFloat b0, LaneFloat a1, LaneFloat b1, LaneFloat a2,
                           LaneFloat b2, LaneFloat c) {
    return _mm256_fmadd_ps(a0, b0, _mm256_fmadd_ps(a1, b1, _mm256_fmadd_ps(a2, b2, c)));
  }
  /** Not certainly above: all bits set where !(a > b), NaN included. */
  static LaneFloat atMost(LaneFloat a, LaneFloat b) { return _mm256_cmp_ps(a, b, _CMP_NGT_UQ); }
  /** Certainly above (NaN excluded). */
  static LaneFloat above(LaneFloat a, LaneFloat b) { return _mm256_cmp_ps(a, b, _CMP_GT_OQ); }
  static LaneFloat both(LaneFloat a, LaneFloat b) { return _mm256_and_ps(a, b); }
  static LaneFloat either(LaneFloat a, LaneFloat b) { return _mm256_or_ps(a, b); }
  static LaneFloat select(LaneFloat m, LaneFloat a, LaneFloat b) {
    return _mm256_blendv_ps(b, a, m);
  }
  static bool any(LaneFloat m) { return _mm256_movemask_ps(m) != 0; }
};
#endif

}  // namespace jitstar::collision
