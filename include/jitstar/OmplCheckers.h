// OMPL state validity checking and motion validation of a robot through a
// CollisionChecker: motions certified free, or checked at a joint-space resolution.
#pragma once

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>

#include <cstddef>
#include <memory>
#include <string>
#include <utility>

#include "jitstar/BatchValidity.h"
#include "jitstar/CollisionChecker.h"
#include "jitstar/MotionCertification.h"

namespace jitstar {

/** OMPL state validity: joint limits and collision. As a BatchValidityChecker it checks
 *  groups of states in the collision checker's SIMD lanes (anyInCollision) where they pay,
 *  i.e. where defaultMotionCheckOrder() is Rake; its batch width is 1 elsewhere. */
class RobotValidityChecker : public ompl::base::StateValidityChecker, public BatchValidityChecker {
 public:
  RobotValidityChecker(const ompl::base::SpaceInformationPtr& si,
                       std::shared_ptr<const CollisionChecker> checker);
  bool isValid(const ompl::base::State* state) const override;
  std::size_t batchWidth() const override { return batchWidth_; }
  bool allValid(const ompl::base::State* const* states, std::size_t count) const override;

 private:
  std::shared_ptr<const CollisionChecker> checker_;
  std::size_t batchWidth_;
};

/** How RobotMotionValidator orders and batches the points of a segment. Both check the
 *  same points with the same verdicts. */
enum class MotionCheckOrder {
  /** One state at a time: q2, then the interior points coarse to fine (midpoints). */
  Scalar,
  /** CollisionChecker::laneWidth() states at a time in SIMD lanes, as a rake: the segment
   *  cut into one block per lane, first the block ends (evenly spaced, q2 among them),
   *  then each block refined coarse to fine, all blocks together. The default where
   *  CollisionChecker::anyInCollision uses its AVX2 lanes (3-4x faster than Scalar per
   *  motion there); with the 4 double lanes of the SSE2 baseline it is slower than Scalar
   *  (docs/results/manipulation.md, "SIMD-lane motion validation"). */
  Rake,
};

/** The faster order on this machine: Rake where the collision checker's AVX2 lanes are in
 *  use (the CPU has AVX2 and FMA and JITSTAR_AVX2_LANES is not 0), Scalar otherwise. */
MotionCheckOrder defaultMotionCheckOrder();

/** How a robot motion is accepted. */
enum class MotionCheckMode {
  /** Proven free between its states too (CollisionChecker::motionCertified). */
  Certified,
  /** Its states checked `resolution` apart (ceil(|q2 - q1| / resolution) steps), as
   *  OMPL's DiscreteMotionValidator, MoveIt and VAMP check motions: what lies between
   *  two checked states is not seen. */
  Resolution,
};
/** "certified" or "resolution". */
const char* motionCheckName(MotionCheckMode mode);
/** The mode of that name; throws std::invalid_argument naming the two otherwise. */
MotionCheckMode parseMotionCheck(const std::string& name);

/** A robot problem's rule for motions: the mode, the resolution (steps of the resolution
 *  mode; in certified mode the steps of OMPL's checkMotion with a last valid state and the
 *  spacing of the planners' sparse checks) and the certificate's limits. */
struct MotionCheck {
  MotionCheckMode mode{MotionCheckMode::Certified};
  double resolution{0.03};
  MotionCertificateOptions certificate;
  /** Certified mode: the motion validator checks the states at the resolution first (in
   *  SIMD lanes where they pay) and certifies only motions that pass them: a fast
   *  rejection of most colliding motions. Acceptance is the certificate's either way. */
  bool prefilter{false};
};

/** The straight motion a -> b under the rule: certified, or every one of its
 *  segmentSteps(|b - a|, resolution) points after a free (b within the joint limits too).
 *  a itself is checked in certified mode only (the resolution mode assumes it valid, as
 *  OMPL does). */
bool robotMotionValid(const CollisionChecker& checker, const MotionCheck& check, const double* a,
                      const double* b);

/** OMPL motion validation of straight joint-space segments under a MotionCheck.
 *  Resolution mode: ceil(|q2 - q1| / resolution) steps (like OMPL's discretisation); q2
 *  and the interior points are checked coarse to fine, q1 is assumed valid (as in OMPL's
 *  DiscreteMotionValidator). Certified mode: CollisionChecker::motionCertified; with a
 *  last valid state, the motion is certified step by step at the resolution and the last
 *  valid state is the end of the last certified step. The motion counters are
 *  incremented atomically (the validator may be shared by threads). */
class RobotMotionValidator : public ompl::base::MotionValidator, public CertifyingMotionValidator {
 public:
  /** Resolution mode at that resolution. */
  RobotMotionValidator(const ompl::base::SpaceInformationPtr& si,
                       std::shared_ptr<const CollisionChecker> checker, double resolution,
                       MotionCheckOrder order = defaultMotionCheckOrder());
  RobotMotionValidator(const ompl::base::SpaceInformationPtr& si,
                       std::shared_ptr<const CollisionChecker> checker, const MotionCheck& check,
                       MotionCheckOrder order = defaultMotionCheckOrder());
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override;
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& lastValid) const override;
  double resolution() const { return check_.resolution; }
  MotionCheckOrder order() const { return order_; }
  const MotionCheck& motionCheck() const { return check_; }
  bool certifiesMotions() const override { return check_.mode == MotionCheckMode::Certified; }

 private:
  bool checkScalar(const double* a, const double* b, std::size_t steps) const;
  bool checkRake(const double* a, const double* b, std::size_t steps) const;
  void count(bool valid) const;

  std::shared_ptr<const CollisionChecker> checker_;
  MotionCheck check_;
  MotionCheckOrder order_;
};

/** Steps of a straight segment at a joint-space resolution: max(1, ceil(dist / res)). */
std::size_t segmentSteps(double distance, double resolution);

}  // namespace jitstar
