// The float data of the AVX2 filter (Avx2Lanes.h), built once per CollisionChecker from its
// SphereRobot, Primitives and candidate lists, with the margin that bounds the filter's
// float error (derived in FloatLanes.cpp); and the runtime dispatch: whether this CPU has
// AVX2 and FMA, and whether the filter is in use.
#pragma once

#include <cstdint>
#include <vector>

#include "collision/Avx2Lanes.h"
#include "collision/Primitives.h"
#include "collision/SceneGroups.h"
#include "collision/SphereRobot.h"

namespace jitstar::collision {

/** The CPU has AVX2 and FMA (__builtin_cpu_supports). */
bool avx2Supported();
/** CollisionChecker::anyInCollision (and so laneWidth() and the rake) use the AVX2 filter:
 *  avx2Supported(), unless the environment variable JITSTAR_AVX2_LANES is "0" (read once;
 *  "1" or unset: use it where supported; any other value throws std::invalid_argument)
 *  or setAvx2Lanes(false) was called. */
bool avx2LanesActive();
/** What a value of JITSTAR_AVX2_LANES (nullptr: unset) says: "0" false, "1" or unset true;
 *  anything else throws std::invalid_argument. */
bool avx2LanesAllowedBy(const char* value);
/** Turn the filter on (only where supported) or off, for every thread (for tests and
 *  benchmarks that compare the paths). */
void setAvx2Lanes(bool on);

/** What anyInCollision did on the AVX2 path in this thread: groups of up to 8 states,
 *  the states in them, and the states the filter could not clear and the scalar checker
 *  decided. */
struct FloatLaneCounts {
  std::uint64_t groups{0}, states{0}, rechecked{0};
};
FloatLaneCounts& floatLaneCounts();

class FloatLanes {
 public:
  /** The checker's data, copied to float (nothing borrowed). `robot` gives the prismatic
   *  joints' travel for the margin; fixedCollides: the slots fixed in the world touch the
   *  scene (then every lane is uncertain), else the filter leaves them out. */
  FloatLanes(const RobotModel& robot, const SphereRobot& spheres, const Primitives& prims,
             const std::vector<Candidate>& candidates,
             const std::vector<std::uint32_t>& candidateBegin, const SceneGroups& groups,
             bool fixedCollides);
  FloatLanes(const FloatLanes&) = delete;
  FloatLanes& operator=(const FloatLanes&) = delete;

  /** The margin (m) every float test is inflated by. */
  double margin() const { return margin_; }
  /** avx2UncertainLanes of this model (call only where avx2Supported()). */
  unsigned uncertainLanes(const double* q, unsigned active) const;
  /** avx2SphereCentres of this model (call only where avx2Supported()). */
  void sphereCentres(const double* q, float* x, float* y, float* z) const;
  std::size_t numSpheres() const { return cx_.size(); }

 private:
  float* scratch() const;

  double margin_{0.0};
  std::vector<FloatStep> steps_;
  std::vector<std::int32_t> slotFrame_;
  std::vector<std::uint32_t> slotBegin_, slotEnd_;
  std::vector<float> slotCx_, slotCy_, slotCz_, slotSceneRadius_, slotSelfRadius_;
  std::vector<float> cx_, cy_, cz_, sceneRadius_, selfRadius_;
  std::vector<FloatCandidate> candidates_;
  std::vector<std::uint32_t> candidateBegin_;
  struct Set {
    std::vector<float> r[9], px, py, pz, a, b, c;
  };
  Set sets_[kPrimitiveTypes];
  std::vector<std::uint32_t> selfPairs_, selfGroups_, selfRuns_;
  std::vector<float> frameCx_, frameCy_, frameCz_, frameSelfRadius_;
  std::vector<std::int32_t> slotGroup_;
  std::vector<std::uint32_t> sceneGroups_, groupSlots_, groupExtentBegin_;
  std::vector<FloatCandidate> groupCandidates_;
  std::vector<float> groupSlotExtents_;
  FloatModel model_{};
};

}  // namespace jitstar::collision
