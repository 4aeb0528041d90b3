// The robots and scenes the SIMD-lane tests run on (LaneChecker_test, Avx2Lanes_test), and
// uniform states within the joint limits.
#pragma once

#include <Eigen/Core>
#include <random>
#include <string>
#include <vector>

#include "jitstar/Robot.h"
#include "robot/RobotData.h"

namespace jitstar::testing {

struct LaneCase {
  const char* name;
  RobotModel (*robot)();
  std::string scene;  ///< absolute path
};

/** The Panda (cage), two Pandas (the PWT scene) and Baxter (bookshelf, medium). */
inline std::vector<LaneCase> laneCases() {
  return {
      {"panda", [] { return RobotModel::panda(); }, sharedData("mbm/panda/cage/scene0001.yaml")},
      {"two-pandas", [] { return RobotModel::twoPandas(0.8); }, repoData("tasks/pwt/scene.yaml")},
      {"baxter", [] { return RobotModel::baxter(); },
       sharedData("mbm/baxter/bookshelf_tall_both_arms_medium/scene0001.yaml")},
  };
}

inline Eigen::VectorXd uniformState(const RobotModel& robot, std::mt19937& rng) {
  Eigen::VectorXd q(static_cast<Eigen::Index>(robot.dof()));
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    q[i] = std::uniform_real_distribution<>(robot.lowerLimits()[i], robot.upperLimits()[i])(rng);
  }
  return q;
}

}  // namespace jitstar::testing

/** Skips the test when the shared MotionBenchMaker scenes of laneCases() are absent. */
#define REQUIRE_LANE_DATA()                                                              \
  do {                                                                                   \
    JITSTAR_REQUIRE_SHARED("mbm/panda/cage/scene0001.yaml");                             \
    JITSTAR_REQUIRE_SHARED("mbm/baxter/bookshelf_tall_both_arms_medium/scene0001.yaml"); \
  } while (0)
