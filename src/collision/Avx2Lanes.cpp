// The AVX2 + FMA float filter of 8 robot states (Avx2Lanes.h). Compiled with -mavx2 -mfma
// (src/CMakeLists.txt); includes nothing but its own header, the generic kernels
// (Kernels.h, run here on LaneFloat through Vector.h; no libm, no containers) and the
// intrinsics, and all its helpers have internal linkage, so no code built for AVX2 can be
// picked by the linker for a caller on a CPU without it.
#include "collision/Avx2Lanes.h"

#include <immintrin.h>

#include "collision/Kernels.h"

namespace jitstar::collision {

namespace {

using V = LaneFloat;

inline V set1(float x) { return _mm256_set1_ps(x); }
inline V mul(V a, V b) { return _mm256_mul_ps(a, b); }
/** a * b + c. */
inline V fma(V a, V b, V c) { return _mm256_fmadd_ps(a, b, c); }
inline V andv(V a, V b) { return _mm256_and_ps(a, b); }
inline V orv(V a, V b) { return _mm256_or_ps(a, b); }
inline unsigned bits(V mask) { return static_cast<unsigned>(_mm256_movemask_ps(mask)); }

/** The lanes of a bit set as a mask. */
inline V laneMask(unsigned lanes) {
  const __m256i bit = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
  const __m256i set = _mm256_and_si256(_mm256_set1_epi32(static_cast<int>(lanes)), bit);
  return _mm256_castsi256_ps(_mm256_cmpeq_epi32(set, bit));
}

struct Frame {
  V R[9];  ///< row-major
  V t[3];

  using Value = V;
  V& rot(int i, int j) { return R[3 * i + j]; }
  V rot(int i, int j) const { return R[3 * i + j]; }
  V& pos(int i) { return t[i]; }
  V pos(int i) const { return t[i]; }
};

/** The scratch, aligned: frames, bounding sphere centres, sphere centres, the masks of
 *  the self check's sphere filter, and per slot whether its spheres are placed. */
struct Scratch {
  Frame* frames;
  V* bound;       ///< 3 per slot
  V* sphere;      ///< 3 per sphere
  V* mask;        ///< 1 per sphere
  V* frameBound;  ///< 3 per frame
  float* placed;
};

Scratch layout(const FloatModel& m, float* raw) {
  auto base = reinterpret_cast<std::uintptr_t>(raw);
  base = (base + 31u) & ~static_cast<std::uintptr_t>(31u);
  V* v = reinterpret_cast<V*>(base);
  Scratch s;
  s.frames = reinterpret_cast<Frame*>(v);
  v += 12 * (m.numSteps + 1);
  s.bound = v;
  v += 3 * m.numSlots;
  s.sphere = v;
  v += 3 * m.numSpheres;
  s.mask = v;
  v += m.numSpheres;
  s.frameBound = v;
  v += 3 * (m.numSteps + 1);
  s.placed = reinterpret_cast<float*>(v);
  return s;
}

/** 8 doubles' sines and cosines in float: the reduction by pi/2 in double (as SinCos.h
 *  does it: three-part pi/2, so |r| <= pi/4 with an error far below float's), then float
 *  Taylor polynomials on [-pi/4, pi/4] (degree 9 and 10: truncation below 2e-9). Sets the
 *  bits of lanes beyond 1e5 in magnitude or NaN in `bad`. */
inline void sinCos(const double* q, V& s, V& c, unsigned& bad) {
  const __m256d q0 = _mm256_loadu_pd(q), q1 = _mm256_loadu_pd(q + 4);
  const __m256d absMask = _mm256_castsi256_pd(_mm256_set1_epi64x(0x7fffffffffffffffLL));
  const __m256d limit = _mm256_set1_pd(1e5);
  bad |= static_cast<unsigned>(
      _mm256_movemask_pd(_mm256_cmp_pd(_mm256_and_pd(q0, absMask), limit, _CMP_NLT_UQ)));
  bad |= static_cast<unsigned>(
             _mm256_movemask_pd(_mm256_cmp_pd(_mm256_and_pd(q1, absMask), limit, _CMP_NLT_UQ)))
         << 4;
  const __m256d twoOverPi = _mm256_set1_pd(6.36619772367581382433e-01);
  const __m256d pa = _mm256_set1_pd(1.57079632673412561417e+00);
  const __m256d pb = _mm256_set1_pd(6.07710050630396597660e-11);
  const __m256d pc = _mm256_set1_pd(2.02226624879595063154e-21);
  constexpr int kNearest = _MM_FROUND_TO_NEAREST_INT | _MM_FROUND_NO_EXC;
  const __m256d k0 = _mm256_round_pd(_mm256_mul_pd(q0, twoOverPi), kNearest);
  const __m256d k1 = _mm256_round_pd(_mm256_mul_pd(q1, twoOverPi), kNearest);
  const auto reduce = [&](__m256d x, __m256d k) {
    x = _mm256_sub_pd(x, _mm256_mul_pd(k, pa));
    x = _mm256_sub_pd(x, _mm256_mul_pd(k, pb));
    return _mm256_sub_pd(x, _mm256_mul_pd(k, pc));
  };
  const V r = _mm256_set_m128(_mm256_cvtpd_ps(reduce(q1, k1)), _mm256_cvtpd_ps(reduce(q0, k0)));
  const __m256i k = _mm256_set_m128i(_mm256_cvtpd_epi32(k1), _mm256_cvtpd_epi32(k0));
  const V r2 = mul(r, r);
  V ps = fma(r2, set1(1.0f / 362880), set1(-1.0f / 5040));
  ps = fma(ps, r2, set1(1.0f / 120));
  ps = fma(ps, r2, set1(-1.0f / 6));
  const V sr = fma(mul(ps, r2), r, r);
  V pcos = fma(r2, set1(-1.0f / 3628800), set1(1.0f / 40320));
  pcos = fma(pcos, r2, set1(-1.0f / 720));
  pcos = fma(pcos, r2, set1(1.0f / 24));
  pcos = fma(pcos, r2, set1(-0.5f));
  const V cr = fma(pcos, r2, set1(1.0f));
  // Quadrant k mod 4: 1 and 3 swap the functions, 2 and 3 negate the sine, 1 and 2 the
  // cosine.
  const __m256i one = _mm256_set1_epi32(1), two = _mm256_set1_epi32(2);
  const V swap = _mm256_castsi256_ps(_mm256_cmpeq_epi32(_mm256_and_si256(k, one), one));
  const V negS = _mm256_castsi256_ps(_mm256_cmpeq_epi32(_mm256_and_si256(k, two), two));
  const V negC =
      _mm256_castsi256_ps(_mm256_cmpeq_epi32(_mm256_and_si256(_mm256_add_epi32(k, one), two), two));
  const V s0 = _mm256_blendv_ps(sr, cr, swap);
  const V c0 = _mm256_blendv_ps(cr, sr, swap);
  s = _mm256_xor_ps(s0, andv(negS, set1(-0.0f)));
  c = _mm256_xor_ps(c0, andv(negC, set1(-0.0f)));
}

inline V toFloat(const double* q) {
  return _mm256_set_m128(_mm256_cvtpd_ps(_mm256_loadu_pd(q + 4)),
                         _mm256_cvtpd_ps(_mm256_loadu_pd(q)));
}

/** The lanes of 8 doubles beyond 1e5 in magnitude or NaN. */
inline unsigned beyondRange(const double* q) {
  const __m256d absMask = _mm256_castsi256_pd(_mm256_set1_epi64x(0x7fffffffffffffffLL));
  const __m256d limit = _mm256_set1_pd(1e5);
  return static_cast<unsigned>(_mm256_movemask_pd(
             _mm256_cmp_pd(_mm256_and_pd(_mm256_loadu_pd(q), absMask), limit, _CMP_NLT_UQ))) |
         static_cast<unsigned>(_mm256_movemask_pd(
             _mm256_cmp_pd(_mm256_and_pd(_mm256_loadu_pd(q + 4), absMask), limit, _CMP_NLT_UQ)))
             << 4;
}

/** The joint values of 8 states for forwardChain (Kernels.h), with the lanes whose
 *  coordinates are out of range. */
struct FloatJoints {
  const FloatModel& m;
  const double* q;
  unsigned bad;
  static const float* rotation(const FloatStep& s) { return s.R0; }
  static const float* offset(const FloatStep& s) { return s.t0; }
  static const float* axis(const FloatStep& s) { return s.axis; }
  const double* coordinate(std::size_t k) const {
    return q + static_cast<std::size_t>(m.steps[k].coordinate) * kAvx2Lanes;
  }
  V value(std::size_t k) {
    bad |= beyondRange(coordinate(k));
    return toFloat(coordinate(k));
  }
  void sinCos(std::size_t k, V& s, V& c) { collision::sinCos(coordinate(k), s, c, bad); }
};

/** Forward kinematics of all frames; returns the lanes with a coordinate that is not
 *  finite or beyond 1e5 in magnitude. */
unsigned forward(const FloatModel& m, const double* q, Frame* frames) {
  Frame& world = frames[0];
  for (int i = 0; i < 9; ++i) world.R[i] = set1(i % 4 == 0 ? 1.0f : 0.0f);
  for (int i = 0; i < 3; ++i) world.t[i] = _mm256_setzero_ps();
  FloatJoints joints{m, q, 0};
  forwardChain(m.steps, m.numSteps, frames, joints);
  return joints.bad;
}

inline void transform(const Frame& f, float lx, float ly, float lz, V* out) {
  placePoint(f, lx, ly, lz, out[0], out[1], out[2]);
}

void place(const FloatModel& m, std::uint32_t slot, Scratch& s) {
  if (s.placed[slot] != 0.0f) return;
  const Frame& f = s.frames[m.slotFrame[slot]];
  for (std::uint32_t i = m.slotBegin[slot]; i < m.slotEnd[slot]; ++i) {
    transform(f, m.cx[i], m.cy[i], m.cz[i], s.sphere + 3 * i);
  }
  s.placed[slot] = 1.0f;
}

/** Slot against one primitive in the lanes `lanes`: its bounding sphere first, then its
 *  spheres; the lanes that are not certainly free. */
template <std::uint32_t Type>
unsigned slotNear(const FloatModel& m, std::uint32_t slot, std::uint32_t k, Scratch& s,
                  unsigned lanes) {
  const FloatPrimitives& p = m.sets[Type];
  const V* b = s.bound + 3 * slot;
  lanes &= bits(touches<Type>(p, k, b[0], b[1], b[2], set1(m.slotSceneRadius[slot])));
  if (lanes == 0) return 0;
  place(m, slot, s);
  V near = _mm256_setzero_ps();
  for (std::uint32_t i = m.slotBegin[slot]; i < m.slotEnd[slot]; ++i) {
    const V* c = s.sphere + 3 * i;
    near = orv(near, touches<Type>(p, k, c[0], c[1], c[2], set1(m.sceneRadius[i])));
  }
  return bits(near) & lanes;
}

/** Outside a candidate's box grown by (ex, ey, ez) on some axis: certainly free. */
inline unsigned outsideBox(const V* b, const FloatCandidate& c, float ex, float ey, float ez) {
  return bits(collision::outsideBox(b[0], b[1], b[2], set1(c.px), set1(c.py), set1(c.pz), set1(ex),
                                    set1(ey), set1(ez)));
}

unsigned sceneUncertain(const FloatModel& m, std::uint32_t slot, Scratch& s, unsigned active) {
  const V* b = s.bound + 3 * slot;
  const FloatCandidate* c = m.candidates + m.candidateBegin[slot];
  const FloatCandidate* end = m.candidates + m.candidateBegin[slot + 1];
  for (; c != end; ++c) {
    // Outside the bounding box grown by the bounding radius on some axis: certainly free.
    const unsigned lanes = ~outsideBox(b, *c, c->ex, c->ey, c->ez) & active;
    if (lanes == 0) continue;
    unsigned u = 0;
    switch (c->type) {
      case 0:
        u = slotNear<0>(m, slot, c->k, s, lanes);
        break;
      case 1:
        u = slotNear<1>(m, slot, c->k, s, lanes);
        break;
      default:
        u = slotNear<2>(m, slot, c->k, s, lanes);
        break;
    }
    if (u != 0) return u;
  }
  return 0;
}

unsigned slotNearCandidate(const FloatModel& m, std::uint32_t slot, const FloatCandidate& c,
                           Scratch& s, unsigned lanes) {
  switch (c.type) {
    case 0:
      return slotNear<0>(m, slot, c.k, s, lanes);
    case 1:
      return slotNear<1>(m, slot, c.k, s, lanes);
    default:
      return slotNear<2>(m, slot, c.k, s, lanes);
  }
}

/** The slots of scene group g: each candidate against the frame's bounding sphere, then
 *  against each slot's. */
unsigned groupSceneUncertain(const FloatModel& m, std::uint32_t g, Scratch& s, unsigned active) {
  const std::uint32_t* group = m.sceneGroups + 5 * g;
  const V* f = s.frameBound + 3 * group[0];
  const std::uint32_t slots = group[4] - group[3];
  const float* extent = m.groupSlotExtents + m.groupExtentBegin[g];
  for (std::uint32_t i = group[1]; i < group[2]; ++i, extent += 3 * slots) {
    const FloatCandidate& c = m.groupCandidates[i];
    const unsigned lanes = ~outsideBox(f, c, c.ex, c.ey, c.ez) & active;
    if (lanes == 0) continue;
    for (std::uint32_t j = 0; j < slots; ++j) {
      const std::uint32_t slot = m.groupSlots[group[3] + j];
      const float* e = extent + 3 * j;
      const unsigned near = ~outsideBox(s.bound + 3 * slot, c, e[0], e[1], e[2]) & lanes;
      if (near == 0) continue;
      const unsigned u = slotNearCandidate(m, slot, c, s, near);
      if (u != 0) return u;
    }
  }
  return 0;
}

/** Spheres of `slot` not certainly clear of the bounding sphere of `other` (masks into
 *  s.mask, restricted to `lanes`); whether any are. */
bool nearOther(const FloatModel& m, std::uint32_t slot, std::uint32_t other, Scratch& s, V lanes) {
  const V* b = s.bound + 3 * other;
  const float rb = m.slotSelfRadius[other];
  V any = _mm256_setzero_ps();
  for (std::uint32_t i = m.slotBegin[slot]; i < m.slotEnd[slot]; ++i) {
    const V* c = s.sphere + 3 * i;
    const V r = set1(m.selfRadius[i] + rb);
    s.mask[i] = andv(spheresTouch(c[0], c[1], c[2], b[0], b[1], b[2], r), lanes);
    any = orv(any, s.mask[i]);
  }
  return bits(any) != 0;
}

unsigned selfUncertain(const FloatModel& m, std::uint32_t a, std::uint32_t b, Scratch& s,
                       unsigned active) {
  const V* ba = s.bound + 3 * a;
  const V* bb = s.bound + 3 * b;
  const V rr = set1(m.slotSelfRadius[a] + m.slotSelfRadius[b]);
  const unsigned lanes = bits(spheresTouch(ba[0], ba[1], ba[2], bb[0], bb[1], bb[2], rr)) & active;
  if (lanes == 0) return 0;
  place(m, a, s);
  place(m, b, s);
  const V lanesV = laneMask(lanes);
  if (!nearOther(m, a, b, s, lanesV) || !nearOther(m, b, a, s, lanesV)) return 0;
  V hit = _mm256_setzero_ps();
  for (std::uint32_t i = m.slotBegin[a]; i < m.slotEnd[a]; ++i) {
    const V mi = s.mask[i];
    if (bits(mi) == 0) continue;
    const V* ci = s.sphere + 3 * i;
    const float ri = m.selfRadius[i];
    for (std::uint32_t j = m.slotBegin[b]; j < m.slotEnd[b]; ++j) {
      const V* cj = s.sphere + 3 * j;
      const V r = set1(ri + m.selfRadius[j]);
      hit = orv(hit, andv(andv(spheresTouch(ci[0], ci[1], ci[2], cj[0], cj[1], cj[2], r), mi),
                          s.mask[j]));
    }
  }
  return bits(hit);
}

/** Forward kinematics and the bounding sphere centres; the lanes with bad coordinates. */
unsigned prepare(const FloatModel& m, const double* q, Scratch& s) {
  const unsigned bad = forward(m, q, s.frames);
  for (std::uint32_t k = 0; k < m.numSlots; ++k) {
    transform(s.frames[m.slotFrame[k]], m.slotCx[k], m.slotCy[k], m.slotCz[k], s.bound + 3 * k);
    s.placed[k] = 0.0f;
  }
  return bad;
}

}  // namespace

std::size_t avx2ScratchFloats(const FloatModel& m) {
  return 8 * (15 * (m.numSteps + 1) + 3 * m.numSlots + 4 * m.numSpheres) + m.numSlots + 8;
}

unsigned avx2UncertainLanes(const FloatModel& m, const double* q, unsigned active, float* scratch) {
  Scratch s = layout(m, scratch);
  const unsigned bad = prepare(m, q, s) & active;
  if (bad != 0) return bad;
  // The frames' bounding spheres, for the scene groups and the self groups.
  for (std::uint32_t f = 0; f <= m.numSteps; ++f) {
    if (m.frameSelfRadius[f] > 0.0f)
      transform(s.frames[f], m.frameCx[f], m.frameCy[f], m.frameCz[f], s.frameBound + 3 * f);
  }
  // Slot by slot; the slots of a frame with several as one group, in the place of its
  // first slot.
  if (m.fixedCollides != 0) return active;
  for (std::uint32_t k = 0; k < m.numSlots; ++k) {
    if (m.slotFrame[k] == 0) continue;  // fixed in the world: clear of the scene
    const std::int32_t g = m.slotGroup[k];
    unsigned u = 0;
    if (g < 0) {
      u = sceneUncertain(m, k, s, active);
    } else if (m.groupSlots[m.sceneGroups[5 * static_cast<std::uint32_t>(g) + 3]] == k) {
      u = groupSceneUncertain(m, static_cast<std::uint32_t>(g), s, active);
    }
    if (u != 0) return u;
  }
  // A group of several pairs first as a whole: its two frames' bounding spheres.
  // Then a run of several pairs of one slot as a whole: the slot's bounding sphere
  // against the other frame's.
  const auto near = [](const V* a, const V* b, float r) {
    return bits(spheresTouch(a[0], a[1], a[2], b[0], b[1], b[2], set1(r)));
  };
  for (std::uint32_t g = 0; g < m.numSelfGroups; ++g) {
    const std::uint32_t* group = m.selfGroups + 6 * g;
    const V* fb = s.frameBound + 3 * group[1];
    const float rb = m.frameSelfRadius[group[1]];
    unsigned lanes = active;
    if (group[3] - group[2] > 1) {
      lanes &= near(s.frameBound + 3 * group[0], fb, m.frameSelfRadius[group[0]] + rb);
      if (lanes == 0) continue;
    }
    for (std::uint32_t r = group[4]; r < group[5]; ++r) {
      const std::uint32_t* run = m.selfRuns + 3 * r;
      unsigned runLanes = lanes;
      if (run[2] - run[1] > 1) {
        runLanes &= near(s.bound + 3 * run[0], fb, m.slotSelfRadius[run[0]] + rb);
        if (runLanes == 0) continue;
      }
      for (std::uint32_t p = run[1]; p < run[2]; ++p) {
        const unsigned u =
            selfUncertain(m, m.selfPairs[2 * p], m.selfPairs[2 * p + 1], s, runLanes);
        if (u != 0) return u;
      }
    }
  }
  return 0;
}

void avx2SphereCentres(const FloatModel& m, const double* q, float* scratch, float* x, float* y,
                       float* z) {
  Scratch s = layout(m, scratch);
  prepare(m, q, s);
  for (std::uint32_t k = 0; k < m.numSlots; ++k) place(m, k, s);
  for (std::uint32_t i = 0; i < m.numSpheres; ++i) {
    _mm256_storeu_ps(x + kAvx2Lanes * i, s.sphere[3 * i]);
    _mm256_storeu_ps(y + kAvx2Lanes * i, s.sphere[3 * i + 1]);
    _mm256_storeu_ps(z + kAvx2Lanes * i, s.sphere[3 * i + 2]);
  }
}

}  // namespace jitstar::collision
