// Sphere-based collision checking of a robot against a scene and itself.
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <memory>
#include <string>

#include "jitstar/Robot.h"
#include "jitstar/Scene.h"

namespace jitstar {

/** Where a motion certificate (CollisionChecker::motionCertified) gives up and refuses
 *  the motion. */
struct MotionCertificateOptions {
  /** Joint-space length (L2, rad) below which an interval that is not proven refuses the
   *  motion: a motion that grazes a contact this closely is not certified. */
  double minStep{1e-4};
  /** Configurations evaluated per motion at most (the breadth-first proof keeps each
   *  one's kinematics and clearances until it ends). */
  std::size_t maxEvaluations{4096};
};

/** What one certificate did. */
struct MotionCertificateStats {
  std::size_t evaluations{0};  ///< configurations whose kinematics were computed
  std::size_t intervals{0};    ///< intervals tested
};

/** Sphere-based collision checking of a robot against a scene and itself.
 *  A robot sphere collides with a primitive when their distance is <= 0 (touching counts
 *  as collision); two robot spheres when |c1 - c2| <= r1 + r2. Self checks cover link
 *  pairs that are not disabled (adjacent, rigidly joined or SRDF pairs). Thread-safe. */
class CollisionChecker {
 public:
  CollisionChecker(const RobotModel& robot, const Scene& scene);
  ~CollisionChecker();
  CollisionChecker(const CollisionChecker&) = delete;
  CollisionChecker& operator=(const CollisionChecker&) = delete;

  const RobotModel& robot() const;
  /** Scene or self collision of state q (robot().dof() values). */
  bool inCollision(const double* q) const;
  bool inCollision(const Eigen::VectorXd& q) const;
  /** True when any of `count` states (count * robot().dof() values, state after state)
   *  is in collision: inCollision of each, checked laneWidth() states at a time in SIMD
   *  lanes, in the given order, stopping at the first group with a contact. Where the CPU
   *  has AVX2 and FMA: 8 float lanes as a conservative filter, every state it cannot
   *  clear decided by inCollision (JITSTAR_AVX2_LANES=0 turns this off); otherwise 4
   *  double lanes. Either way each state's verdict is inCollision's. */
  bool anyInCollision(const double* states, std::size_t count) const;
  /** Each state's verdict: out[i] = isValid(states + i * robot().dof()) for `count` states
   *  (state after state). Where anyInCollision uses its AVX2 lanes, 8 states at a time
   *  through its float filter (states outside the joint limits left out), each state it
   *  cannot clear decided by inCollision (some 0.4 us per Panda state against 0.6 us for
   *  isValid one by one); otherwise state by state (the 4 double lanes, which answer only
   *  per group, are slower than that). */
  void validMany(const double* states, std::size_t count, bool* out) const;
  /** The states anyInCollision checks together (8 on the AVX2 path, else 4). */
  static std::size_t laneWidth();
  bool sceneCollision(const Eigen::VectorXd& q) const;
  bool selfCollision(const Eigen::VectorXd& q) const;
  /** Within joint limits (and finite) and collision-free. */
  bool isValid(const double* q) const;
  bool isValid(const Eigen::VectorXd& q) const;
  /** A description of the first contact found ("panda_link5 and object 'shelf'"), or an
   *  empty string when q is collision-free. For messages; slower than inCollision. */
  std::string describeCollision(const Eigen::VectorXd& q) const;
  /** A proof that the straight motion a -> b (robot().dof() values each) is free: no
   *  sphere touches a primitive and no self pair touches for any point of it, ends
   *  included, and both ends are within the joint limits (collision/MotionCertificate.h:
   *  two clearance balls per sphere against a bound on its travel, intervals halved where
   *  that does not prove it). False when it collides or cannot be proven within the
   *  options (a motion that grazes a contact). Thread-safe. */
  bool motionCertified(const double* a, const double* b,
                       const MotionCertificateOptions& options = {},
                       MotionCertificateStats* stats = nullptr) const;
  /** Number of link pairs the self check covers. */
  std::size_t selfPairCount() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace jitstar
