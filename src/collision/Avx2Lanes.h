// The AVX2 + FMA collision filter of 8 robot states at once in float lanes, on plain
// structure-of-arrays data (FloatLanes.h builds it from a SphereRobot and the scene's
// Primitives). Avx2Lanes.cpp is the only file compiled with -mavx2 -mfma; it includes this
// header, <immintrin.h> and nothing else (no Eigen, no standard containers), so that no
// inline function is compiled twice with different target flags. Call it only where
// avx2Supported() (FloatLanes.h) holds.
//
// The filter is conservative: every test is inflated by FloatModel::margin (a bound of the
// float error, derived in FloatLanes.cpp). A lane it does not report is certainly free of
// contacts (the scalar double checker says so too); a lane it reports may or may not
// collide and must be decided by the scalar checker.
#pragma once

#include <cstddef>
#include <cstdint>

namespace jitstar::collision {

constexpr std::size_t kAvx2Lanes = 8;

/** One moving joint (SphereRobot's KinematicStep in float). */
struct FloatStep {
  std::int32_t parent;      ///< frame index; 0 is the world
  std::int32_t coordinate;  ///< index into q
  std::int32_t prismatic;   ///< else revolute about the frame's z axis
  float R0[9];              ///< row-major
  float t0[3];
  float axis[3];
};

/** A primitive a slot can reach, with its world bounding box grown by the slot's bounding
 *  radius and the margin (half extents ex, ey, ez). */
struct FloatCandidate {
  float px, py, pz, ex, ey, ez;
  std::uint32_t type, k;
};

/** Primitives of one type (PrimitiveSet in float): inverse rotation (row-major), centre,
 *  and a, b, c as in PrimitiveSet. */
struct FloatPrimitives {
  const float *r00, *r01, *r02, *r10, *r11, *r12, *r20, *r21, *r22;
  const float *px, *py, *pz, *a, *b, *c;
};

/** Borrowed arrays; FloatLanes owns them. Radii include the margin: a scene test of
 *  sphere i is "certainly free" when its distance exceeds sceneRadius[i] (= r + margin),
 *  a self test of spheres i, j when their centre distance exceeds selfRadius[i] +
 *  selfRadius[j] (each r + margin). Bounding radii likewise. */
struct FloatModel {
  const FloatStep* steps;
  std::uint32_t numSteps;
  std::uint32_t numSlots;
  const std::int32_t* slotFrame;
  const std::uint32_t *slotBegin, *slotEnd;
  const float *slotCx, *slotCy, *slotCz;  ///< bounding sphere centre in the slot's frame
  const float* slotSceneRadius;           ///< bounding radius + margin
  const float* slotSelfRadius;            ///< bounding radius + margin
  const float *cx, *cy, *cz;              ///< sphere centres in their slot's frame
  const float *sceneRadius, *selfRadius;
  const FloatCandidate* candidates;
  const std::uint32_t* candidateBegin;  ///< numSlots + 1 entries
  FloatPrimitives sets[3];              ///< by PrimitiveType
  const std::uint32_t* selfPairs;       ///< 2 * numSelfPairs slot indices
  std::uint32_t numSelfPairs;
  /** SphereRobot::selfGroups, 6 values each: frame A, frame B, first and end pair, first
   *  and end run; SphereRobot::selfRuns, 3 values each: slot, first and end pair. */
  const std::uint32_t* selfGroups;
  std::uint32_t numSelfGroups;
  const std::uint32_t* selfRuns;
  /** Per frame (numSteps + 1): SphereRobot's frame sphere, radius + margin (0: none). */
  const float *frameCx, *frameCy, *frameCz, *frameSelfRadius;
  /** SceneGroups (SceneGroups.h): per slot its group or -1; per group 5 values (frame,
   *  first and end candidate, first and end slot); the groups' candidates with their
   *  boxes grown by the frame's radius + margin, and per candidate and slot of its group
   *  the box grown by the slot's bounding radius + margin (3 values, candidate-major). */
  const std::int32_t* slotGroup;
  /** The slots fixed in the world (frame 0) touch the scene: every lane is uncertain.
   *  Otherwise their scene tests are left out (they hold in every state). */
  std::uint32_t fixedCollides;
  const std::uint32_t* sceneGroups;
  const std::uint32_t* groupSlots;
  const FloatCandidate* groupCandidates;
  const float* groupSlotExtents;
  const std::uint32_t* groupExtentBegin;  ///< per group, its first value in groupSlotExtents
  std::uint32_t numSpheres;
};

/** Floats of scratch the kernels need (any alignment; they align it themselves). */
std::size_t avx2ScratchFloats(const FloatModel& m);

/** The lanes among `active` (bit l for lane l) that are not certainly free. q is
 *  coordinate-major: q[i * kAvx2Lanes + l]. Stops at the first test that leaves any
 *  active lane uncertain, so a lane not reported is certainly free only when the result
 *  is 0; otherwise lanes not reported are undecided (decide the reported ones and call
 *  again without them). Lanes with a coordinate that is not finite or beyond 1e5 in
 *  magnitude are reported. */
unsigned avx2UncertainLanes(const FloatModel& m, const double* q, unsigned active, float* scratch);

/** The world sphere centres of all 8 lanes in float, as the filter computes them:
 *  x[i * kAvx2Lanes + l] (and y, z) for sphere i (for tests of the error bound). */
void avx2SphereCentres(const FloatModel& m, const double* q, float* scratch, float* x, float* y,
                       float* z);

}  // namespace jitstar::collision
