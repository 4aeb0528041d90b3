// The AVX2 float filter of CollisionChecker::anyInCollision: its float sphere centres
// against the double ones (well within the margin it inflates its tests by), that it is
// the path taken on a CPU with AVX2, that states within the margin of a contact fall back
// to the scalar verdict (both sides of the contact), that bad coordinates do too, and
// that the old 4-double lanes, when forced, still agree. (LaneChecker_test.cpp compares
// anyInCollision and the rake with the scalar checker and FCL on 10,000 states and motions
// per robot, on whichever path is active.)
#include <gtest/gtest.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>

#include <cmath>
#include <iostream>
#include <limits>
#include <random>
#include <stdexcept>
#include <string>

#include "collision/FloatLanes.h"
#include "collision/LaneCases.h"
#include "collision/Primitives.h"
#include "collision/SphereRobot.h"
#include "hardening/Sanitizers.h"
#include "jitstar/BatchValidity.h"
#include "jitstar/CollisionChecker.h"
#include "jitstar/JITstar.h"
#include "jitstar/MotionRequest.h"
#include "jitstar/OmplCheckers.h"
#include "jitstar/Robot.h"
#include "jitstar/RobotProblem.h"
#include "jitstar/Scene.h"
#include "robot/RobotData.h"

namespace jitstar {
namespace {

using Case = testing::LaneCase;

std::vector<Case> cases() { return testing::laneCases(); }

#define REQUIRE_DATA() REQUIRE_LANE_DATA()

#define REQUIRE_AVX2()                                                               \
  do {                                                                               \
    if (!collision::avx2Supported()) GTEST_SKIP() << "this CPU has no AVX2 and FMA"; \
    if (!collision::avx2LanesActive())                                               \
      GTEST_SKIP() << "the AVX2 lanes are turned off "                               \
                      "(JITSTAR_AVX2_LANES=0)";                                      \
  } while (0)

Eigen::VectorXd uniform(const RobotModel& robot, std::mt19937& rng) {
  return testing::uniformState(robot, rng);
}

/** Restores the AVX2 lanes at the end of a test that turns them off. */
struct RestoreLanes {
  bool was{collision::avx2LanesActive()};
  ~RestoreLanes() { collision::setAvx2Lanes(was); }
};

TEST(Avx2Lanes, FloatSphereCentresStayWellWithinTheMargin) {
  // 100,000 random states per robot: the float world sphere centres against the double
  // ones of the scalar kinematics. The margin of a checker grows with the primitives its
  // slots can reach; this one (no scene) is the smallest any checker of the robot has.
  REQUIRE_DATA();
  if (!collision::avx2Supported()) GTEST_SKIP() << "this CPU has no AVX2 and FMA";
  constexpr std::size_t W = collision::kAvx2Lanes;
  for (const Case& c : cases()) {
    const RobotModel robot = c.robot();
    const collision::SphereRobot spheres(robot);
    const collision::Primitives prims{Scene{}};
    const std::vector<collision::Candidate> none;
    const std::vector<std::uint32_t> begin(spheres.slotLink.size() + 1, 0);
    const collision::FloatLanes lanes(robot, spheres, prims, none, begin,
                                      collision::buildSceneGroups(spheres, none, begin), false);
    const std::size_t n = robot.dof(), count = spheres.r.size();
    ASSERT_EQ(lanes.numSpheres(), count);
    std::vector<collision::Frame> frames(spheres.numFrames());
    frames[0] = {Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero()};
    std::vector<double> trig(2 * spheres.steps.size()), x(count), y(count), z(count);
    std::vector<float> fx(count * W), fy(count * W), fz(count * W);
    std::vector<double> q(n * W);
    std::mt19937 rng(21);
    double worst = 0.0;
    for (int group = 0; group < 100000 / static_cast<int>(W); ++group) {
      std::vector<Eigen::VectorXd> qs;
      for (std::size_t l = 0; l < W; ++l) {
        qs.push_back(uniform(robot, rng));
        for (std::size_t i = 0; i < n; ++i) q[i * W + l] = qs.back()[static_cast<Eigen::Index>(i)];
      }
      lanes.sphereCentres(q.data(), fx.data(), fy.data(), fz.data());
      for (std::size_t l = 0; l < W; ++l) {
        spheres.forward(qs[l].data(), frames.data(), trig.data());
        for (std::size_t s = 0; s < spheres.slotLink.size(); ++s) {
          spheres.placeSpheres(s, frames.data(), x.data(), y.data(), z.data());
        }
        for (std::size_t i = 0; i < count; ++i) {
          const double e =
              std::hypot(fx[i * W + l] - x[i], fy[i * W + l] - y[i], fz[i * W + l] - z[i]);
          worst = std::max(worst, e);
        }
      }
    }
    std::cout << "[ AVX2     ] " << c.name << ": margin " << lanes.margin()
              << " m, largest float sphere-centre error over 100000 states " << worst << " m\n";
    EXPECT_GT(worst, 0.0) << c.name;  // the centres are floats: not all exact
    EXPECT_LT(worst, 0.1 * lanes.margin()) << c.name;
    EXPECT_LT(lanes.margin(), 1e-4) << c.name;  // the filter stays useful
  }
}

TEST(Avx2Lanes, IsThePathTakenOnThisMachine) {
  // Free states are cleared by the filter (few rechecks), colliding ones always go to the
  // scalar checker; prints the fraction of free states the filter could not clear.
  REQUIRE_DATA();
  REQUIRE_AVX2();
  EXPECT_EQ(CollisionChecker::laneWidth(), collision::kAvx2Lanes);
  for (const Case& c : cases()) {
    const RobotModel robot = c.robot();
    const CollisionChecker checker(robot, loadScene(c.scene));
    std::mt19937 rng(22);
    collision::FloatLaneCounts& counts = collision::floatLaneCounts();
    std::uint64_t free = 0, freeRechecked = 0, colliding = 0;
    for (int k = 0; k < 10000; ++k) {
      const Eigen::VectorXd q = uniform(robot, rng);
      const bool scalar = checker.inCollision(q);
      const collision::FloatLaneCounts before = counts;
      ASSERT_EQ(checker.anyInCollision(q.data(), 1), scalar) << c.name << " state " << k;
      ASSERT_EQ(counts.groups, before.groups + 1);
      ASSERT_EQ(counts.states, before.states + 1);
      if (scalar) {
        ++colliding;
        ASSERT_EQ(counts.rechecked, before.rechecked + 1) << c.name << " state " << k;
      } else {
        ++free;
        freeRechecked += counts.rechecked - before.rechecked;
      }
    }
    ASSERT_GT(free, 500u) << c.name;
    ASSERT_GT(colliding, 500u) << c.name;
    const double rate = static_cast<double>(freeRechecked) / static_cast<double>(free);
    std::cout << "[ AVX2     ] " << c.name << ": " << free << " free states, " << 100.0 * rate
              << "% of them rechecked by the scalar checker\n";
    EXPECT_LT(rate, 0.02) << c.name;
  }
}

TEST(Avx2Lanes, StatesWithinTheMarginOfContactGetTheScalarVerdict) {
  // Bisection between a free and a colliding state to 2^-40 of their distance: both ends
  // lie far within the margin of the contact, so the filter cannot clear the free end and
  // the scalar checker decides it; alone, in groups with free states in every lane, and
  // with the colliding end in the group.
  REQUIRE_DATA();
  REQUIRE_AVX2();
  constexpr std::size_t W = collision::kAvx2Lanes;
  for (const Case& c : cases()) {
    const RobotModel robot = c.robot();
    const CollisionChecker checker(robot, loadScene(c.scene));
    const std::size_t n = robot.dof();
    std::mt19937 rng(23);
    collision::FloatLaneCounts& counts = collision::floatLaneCounts();
    std::vector<Eigen::VectorXd> clear;
    while (clear.size() < W) {
      const Eigen::VectorXd q = uniform(robot, rng);
      if (checker.inCollision(q)) continue;
      const std::uint64_t before = counts.rechecked;
      EXPECT_FALSE(checker.anyInCollision(q.data(), 1));
      if (counts.rechecked == before) clear.push_back(q);  // the filter clears it
    }
    int pairs = 0;
    const int wanted = testing::kUnderSanitizer ? 20 : 100;
    while (pairs < wanted) {
      Eigen::VectorXd free = uniform(robot, rng), hit = uniform(robot, rng);
      if (checker.inCollision(free) || !checker.inCollision(hit)) continue;
      for (int i = 0; i < 40; ++i) {
        const Eigen::VectorXd mid = 0.5 * (free + hit);
        (checker.inCollision(mid) ? hit : free) = mid;
      }
      ++pairs;
      std::uint64_t before = counts.rechecked;
      EXPECT_FALSE(checker.anyInCollision(free.data(), 1)) << c.name;
      EXPECT_EQ(counts.rechecked, before + 1) << c.name << ": the filter cleared a grazing state";
      EXPECT_TRUE(checker.anyInCollision(hit.data(), 1)) << c.name;
      // The grazing free state in each lane of a group of clear states, then the
      // colliding one in its place.
      for (std::size_t lane = 0; lane < W; ++lane) {
        std::vector<double> group;
        for (std::size_t l = 0; l < W; ++l) {
          const Eigen::VectorXd& q = l == lane ? free : clear[l];
          group.insert(group.end(), q.data(), q.data() + n);
        }
        before = counts.rechecked;
        EXPECT_FALSE(checker.anyInCollision(group.data(), W)) << c.name << " lane " << lane;
        EXPECT_GE(counts.rechecked, before + 1) << c.name << " lane " << lane;
        std::copy(hit.data(), hit.data() + n, group.begin() + static_cast<long>(lane * n));
        EXPECT_TRUE(checker.anyInCollision(group.data(), W)) << c.name << " lane " << lane;
      }
    }
  }
}

TEST(Avx2Lanes, CoordinatesBeyondTheFloatRangeGetTheScalarVerdict) {
  REQUIRE_DATA();
  REQUIRE_AVX2();
  const Case c = cases()[0];
  const RobotModel robot = c.robot();
  const CollisionChecker checker(robot, loadScene(c.scene));
  std::mt19937 rng(24);
  collision::FloatLaneCounts& counts = collision::floatLaneCounts();
  for (const double bad : {std::numeric_limits<double>::quiet_NaN(),
                           std::numeric_limits<double>::infinity(), 2e5, -3e7}) {
    for (Eigen::Index i = 0; i < static_cast<Eigen::Index>(robot.dof()); ++i) {
      Eigen::VectorXd q = uniform(robot, rng);
      q[i] = bad;
      const std::uint64_t before = counts.rechecked;
      EXPECT_EQ(checker.anyInCollision(q.data(), 1), checker.inCollision(q.data()))
          << bad << " in coordinate " << i;
      EXPECT_EQ(counts.rechecked, before + 1) << bad << " in coordinate " << i;
    }
  }
}

TEST(Avx2Lanes, TheForcedBaselineLanesAgreeWithTheScalarChecker) {
  REQUIRE_DATA();
  RestoreLanes restore;
  collision::setAvx2Lanes(false);
  EXPECT_FALSE(collision::avx2LanesActive());
  EXPECT_EQ(CollisionChecker::laneWidth(), 4u);
  for (const Case& c : cases()) {
    const RobotModel robot = c.robot();
    const CollisionChecker checker(robot, loadScene(c.scene));
    std::mt19937 rng(25);
    const std::uint64_t groups = collision::floatLaneCounts().groups;
    for (int k = 0; k < 2000; ++k) {
      const Eigen::VectorXd q = uniform(robot, rng);
      ASSERT_EQ(checker.anyInCollision(q.data(), 1), checker.inCollision(q)) << c.name;
    }
    EXPECT_EQ(collision::floatLaneCounts().groups, groups) << c.name;  // not the AVX2 path
  }
  collision::setAvx2Lanes(true);
  EXPECT_EQ(collision::avx2LanesActive(), collision::avx2Supported());
}

TEST(Avx2Lanes, TheEnvironmentVariableTakesOnlyZeroOrOne) {
  EXPECT_TRUE(collision::avx2LanesAllowedBy(nullptr));
  EXPECT_TRUE(collision::avx2LanesAllowedBy("1"));
  EXPECT_FALSE(collision::avx2LanesAllowedBy("0"));
  for (const char* bad : {"", "yes", "00", "2", " 1"}) {
    try {
      collision::avx2LanesAllowedBy(bad);
      ADD_FAILURE() << "accepted '" << bad << "'";
    } catch (const std::invalid_argument& e) {
      EXPECT_NE(std::string(e.what()).find("JITSTAR_AVX2_LANES must be 0 or 1"), std::string::npos);
    }
  }
}

TEST(Avx2Lanes, TheRakeIsTheDefaultMotionOrderWhereTheLanesAreAvx2) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  RestoreLanes restore;
  const RobotModel robot = RobotModel::panda();
  const RobotQuery q{0.5 * (robot.lowerLimits() + robot.upperLimits()),
                     0.4 * robot.lowerLimits() + 0.6 * robot.upperLimits()};
  for (const bool on : {true, false}) {
    collision::setAvx2Lanes(on);
    const MotionCheckOrder expected =
        on && collision::avx2Supported() ? MotionCheckOrder::Rake : MotionCheckOrder::Scalar;
    EXPECT_EQ(defaultMotionCheckOrder(), expected);
    const RobotProblem p = makeRobotProblem(robot, Scene{}, q);
    const auto* v = dynamic_cast<const RobotMotionValidator*>(p.si->getMotionValidator().get());
    ASSERT_NE(v, nullptr);
    EXPECT_EQ(v->order(), expected);
  }
}

TEST(Avx2Lanes, JitStarChecksEdgesInTheLanesAndFindsTheSamePaths) {
  // JIT*'s edge checks hand their points to the validity checker in groups of 8 on the
  // AVX2 path, one at a time off it: the verdicts are the scalar ones, so the seeded runs
  // find the same path point by point (Panda and Baxter problems of MotionBenchMaker).
  REQUIRE_DATA();
  REQUIRE_AVX2();
  RestoreLanes restore;
  struct Problem {
    RobotModel (*robot)();
    std::string dir;
    std::string number;
    unsigned int iterations;
  };
  // Problems (and budgets) that RobotPlanning_test solves with JIT* alone; under the
  // sanitizers (about 10x slower) the first one only.
  std::vector<Problem> problems = {
      {[] { return RobotModel::panda(); }, "mbm/panda/box/", "0001", 20000},
      {[] { return RobotModel::panda(); }, "mbm/panda/table_pick/", "0003", 20000},
      {[] { return RobotModel::baxter(); }, "mbm/baxter/bookshelf_tall_both_arms_easy/", "0003",
       30000}};
  if (testing::kUnderSanitizer) problems.resize(1);
  for (const Problem& pr : problems) {
    std::vector<std::vector<double>> paths[2];
    std::uint64_t checks[2] = {0, 0};
    for (const bool on : {false, true}) {
      collision::setAvx2Lanes(on);
      RobotModel robot = pr.robot();
      const Scene scene = loadScene(testing::sharedData(pr.dir + "scene" + pr.number + ".yaml"));
      const RobotQuery query = resolveRequest(
          robot, loadRequest(testing::sharedData(pr.dir + "request" + pr.number + ".yaml")));
      const RobotProblem p = makeRobotProblem(robot, scene, query);
      const auto* batch =
          dynamic_cast<const BatchValidityChecker*>(p.si->getStateValidityChecker().get());
      ASSERT_NE(batch, nullptr);
      EXPECT_EQ(batch->batchWidth(), on ? 8u : 1u);
      JITstar planner(p.si);
      planner.setSeed(5);
      planner.setShortcutAttempts(100);  // the lanes are tested, not the shortcut effort
      planner.setProblemDefinition(p.pdef);
      planner.setup();
      const auto status = planner.solve(ompl::base::IterationTerminationCondition(pr.iterations));
      ASSERT_EQ(status, ompl::base::PlannerStatus::EXACT_SOLUTION) << pr.dir;
      auto* path = p.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
      for (const auto* st : path->getStates()) {
        const double* v = st->as<ompl::base::RealVectorStateSpace::StateType>()->values;
        paths[on].emplace_back(v, v + robot.dof());
      }
      const RobotPathCheck check = validateRobotPath(*p.checker, query, paths[on], p.resolution);
      EXPECT_TRUE(check.valid) << pr.dir << ": " << check.reason;
      checks[on] = planner.statistics().stateCollisionChecks;
    }
    EXPECT_EQ(paths[1], paths[0]) << pr.dir;
    // A group counts all its states, also those after the first contact.
    EXPECT_GE(checks[1], checks[0]) << pr.dir;
  }
}

}  // namespace
}  // namespace jitstar
