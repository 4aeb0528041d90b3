// The self-collision pairs a robot can leave unchecked, found as MoveIt's Setup Assistant
// finds them (no SRDF needed), and an SRDF that records them.
//
// The pairs are judged on the robot's collision spheres, the model the planner checks:
// "never in collision" means that no sampled configuration brings two links' spheres into
// contact (|c1 - c2| <= r1 + r2), not their meshes. A pair found "Never" over N samples
// may still touch in a configuration no sample hit; more samples make that rarer.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "jitstar/Robot.h"

namespace jitstar {

/** Why a pair of links is not checked, in MoveIt's order of precedence: joined by a joint
 *  (also through links without collision geometry), in collision in the default
 *  configuration, in collision in (nearly) every sample, in collision in no sample. */
enum class DisableReason { Adjacent, Default, Always, Never };

/** "Adjacent", "Default", "Always", "Never" (the SRDF's reason attribute). */
const char* disableReasonName(DisableReason reason);

/** One pair of links with collision spheres that need not be checked. */
struct DisabledPair {
  std::string link1, link2;  ///< link1 comes before link2 in RobotModel::links()
  DisableReason reason{DisableReason::Never};
};

/** How the pairs are searched. */
struct SelfCollisionOptions {
  /** Random configurations (every movable joint of the robot uniform within its limits,
   *  mimic joints following their master). At least 1. MoveIt's Setup Assistant samples
   *  10,000 by default; that leaves Baxter's rare arm-arm contacts unseen (171 pairs
   *  "Never" at 10,000, 138 at 100,000, 137 at 10^6), so the default is 100,000 (0.3 s
   *  for the Panda, 0.7 s for Baxter on one core). */
  std::size_t samples{100000};
  std::uint64_t seed{1};
  /** A pair in collision in at least this fraction of the samples is "Always" (MoveIt:
   *  0.95). In (0, 1]. */
  double alwaysFraction{0.95};
};

/** The pairs found, each once, ordered by reason and then by link order. */
struct SelfCollisionPairs {
  std::vector<DisabledPair> pairs;
  std::size_t linkPairs{0};  ///< pairs of links with collision spheres, disabled or not
  std::size_t samples{0};
  std::uint64_t seed{0};
  std::size_t count(DisableReason reason) const;
};

/** MoveIt's algorithm on the robot's collision spheres: adjacent links; pairs in collision
 *  in the default configuration (every movable joint at 0, or at the middle of its limits
 *  when 0 is outside them); pairs in collision in at least alwaysFraction of the samples;
 *  pairs in collision in none. Only links with spheres are paired. The same options give
 *  the same pairs (the samples are drawn from the seed by a generator of its own).
 *  Throws std::invalid_argument for samples 0 or an alwaysFraction outside (0, 1]. */
SelfCollisionPairs computeSelfCollisionPairs(const RobotModel& robot,
                                             const SelfCollisionOptions& options = {});

/** The robot's default configuration as computeSelfCollisionPairs uses it, in the state
 *  coordinates (jointNames order). */
Eigen::VectorXd defaultConfiguration(const RobotModel& robot);

/** A MoveIt SRDF for the robot: one <group> per arm (a <chain> from its base to its tip,
 *  named after the tip link's prefix, "panda_arm", "left_arm", or "arm", "arm_2"; with
 *  several arms a group of them all), a fixed <virtual_joint> from frame "world" to the
 *  root link (unless the root link is itself named "world"), and a <disable_collisions>
 *  per pair with its reason. `comment` (optional) is written as an XML comment. */
std::string selfCollisionSrdf(const RobotModel& robot, const SelfCollisionPairs& pairs,
                              const std::string& comment = "");

}  // namespace jitstar
