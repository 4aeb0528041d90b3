// The SIMD-lane checker and the rake motion validator against the scalar checker, the
// scalar motion validator and FCL, on the Panda, two Pandas and Baxter in their scenes:
// lane kinematics equal to the scalar kinematics (to rounding), every state's verdict in
// any lane equal to the scalar verdict, and the same verdict as both references on random
// motions and on motions that touch an obstacle only between the points of the rake's
// first round (the collision must be found by refinement).
#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>

#include <algorithm>
#include <atomic>
#include <iostream>
#include <random>
#include <string>
#include <thread>

#include "collision/FclWorld.h"
#include "collision/LaneCases.h"
#include "collision/Lanes.h"
#include "collision/SphereRobot.h"
#include "hardening/Sanitizers.h"
#include "jitstar/CollisionChecker.h"
#include "jitstar/MotionRequest.h"
#include "jitstar/OmplCheckers.h"
#include "jitstar/Robot.h"
#include "jitstar/RobotProblem.h"
#include "jitstar/Scene.h"
#include "robot/RobotData.h"

namespace jitstar {
namespace {

using testing::FclWorld;
using testing::kBoundaryBand;

using Case = testing::LaneCase;

std::vector<Case> cases() { return testing::laneCases(); }

#define REQUIRE_DATA() REQUIRE_LANE_DATA()

Eigen::VectorXd uniform(const RobotModel& robot, std::mt19937& rng) {
  return testing::uniformState(robot, rng);
}

TEST(LaneChecker, LaneKinematicsEqualScalarKinematics) {
  REQUIRE_DATA();
  for (const Case& c : cases()) {
    const RobotModel robot = c.robot();
    const collision::SphereRobot spheres(robot);
    constexpr std::size_t W = collision::kLanes;
    std::vector<collision::Frame> frames(spheres.numFrames());
    std::vector<double> trig(2 * spheres.steps.size());
    std::vector<collision::LaneFrame> lanes(spheres.numFrames());
    frames[0] = {Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero()};
    for (int i = 0; i < 9; ++i) lanes[0].R[i] = collision::broadcast(i % 4 == 0 ? 1.0 : 0.0);
    for (int i = 0; i < 3; ++i) lanes[0].t[i] = collision::LaneDouble{};
    std::mt19937 rng(11);
    const std::size_t n = robot.dof();
    for (int round = 0; round < 250; ++round) {
      std::vector<Eigen::VectorXd> qs;
      std::vector<double> q(n * W);
      for (std::size_t l = 0; l < W; ++l) {
        qs.push_back(uniform(robot, rng));
        // Beyond sinCos's fast range in one lane now and then (its libm fallback).
        if (round % 50 == 7 && l == 1) qs.back()[0] = 2e5 + round;
        for (std::size_t i = 0; i < n; ++i) q[i * W + l] = qs.back()[static_cast<Eigen::Index>(i)];
      }
      spheres.forwardLanes(q.data(), lanes.data());
      for (std::size_t l = 0; l < W; ++l) {
        spheres.forward(qs[l].data(), frames.data(), trig.data());
        for (std::size_t f = 1; f < frames.size(); ++f) {
          for (int i = 0; i < 3; ++i) {
            ASSERT_NEAR(lanes[f].t[i][l], frames[f].t[i], 1e-12) << c.name << " frame " << f;
            for (int j = 0; j < 3; ++j) {
              ASSERT_NEAR(lanes[f].R[3 * i + j][l], frames[f].R(i, j), 1e-12)
                  << c.name << " frame " << f;
            }
          }
        }
      }
    }
  }
}

TEST(LaneChecker, AgreesWithTheScalarCheckerOnTenThousandStatesPerRobot) {
  REQUIRE_DATA();
  for (const Case& c : cases()) {
    const RobotModel robot = c.robot();
    const CollisionChecker checker(robot, loadScene(c.scene));
    std::mt19937 rng(12);
    std::vector<Eigen::VectorXd> free, colliding;
    for (int k = 0; k < 10000; ++k) {
      const Eigen::VectorXd q = uniform(robot, rng);
      const bool scalar = checker.inCollision(q);
      ASSERT_EQ(checker.anyInCollision(q.data(), 1), scalar) << c.name << " state " << k;
      (scalar ? colliding : free).push_back(q);
    }
    ASSERT_GT(free.size(), 500u) << c.name;
    ASSERT_GT(colliding.size(), 500u) << c.name;
    // Groups of free states, then the same with one colliding state in each lane in turn
    // (and groups of other sizes than the lane width).
    const std::size_t n = robot.dof();
    std::vector<double> group;
    for (std::size_t g = 0; g + 8 < free.size() && g < 2000; ++g) {
      const std::size_t count = 1 + g % (2 * CollisionChecker::laneWidth() + 1);
      group.clear();
      for (std::size_t l = 0; l < count; ++l) {
        group.insert(group.end(), free[g + l].data(), free[g + l].data() + n);
      }
      ASSERT_FALSE(checker.anyInCollision(group.data(), count)) << c.name << " group " << g;
      const std::size_t lane = g % count;
      std::copy(colliding[g % colliding.size()].data(), colliding[g % colliding.size()].data() + n,
                group.begin() + lane * n);
      ASSERT_TRUE(checker.anyInCollision(group.data(), count))
          << c.name << " group " << g << " lane " << lane;
    }
  }
}

/** A motion's points as the validators check them: a + (i / steps)(b - a), i = 1..steps,
 *  and b itself last. */
Eigen::VectorXd point(const Eigen::VectorXd& a, const Eigen::VectorXd& b, std::size_t i,
                      std::size_t steps) {
  if (i == steps) return b;
  const double t = static_cast<double>(i) / static_cast<double>(steps);
  Eigen::VectorXd q(a.size());
  for (Eigen::Index d = 0; d < a.size(); ++d) q[d] = a[d] + t * (b[d] - a[d]);
  return q;
}

/** Both validators of one problem, and an FCL-confirmed reference verdict. */
struct Motions {
  RobotModel robot;
  Scene scene;
  RobotProblem problem;
  std::shared_ptr<RobotMotionValidator> scalar, rake;
  FclWorld fcl;
  int fclBand{0};

  explicit Motions(const Case& c)
      : robot(c.robot()), scene(loadScene(c.scene)), problem(setup()), fcl(robot, scene) {
    scalar = std::make_shared<RobotMotionValidator>(problem.si, problem.checker, problem.resolution,
                                                    MotionCheckOrder::Scalar);
    rake = std::make_shared<RobotMotionValidator>(problem.si, problem.checker, problem.resolution,
                                                  MotionCheckOrder::Rake);
  }

  RobotProblem setup() {
    std::mt19937 rng(1);
    const CollisionChecker checker(robot, scene);
    RobotQuery q;
    do q.start = uniform(robot, rng);
    while (checker.inCollision(q.start));
    do q.goal = uniform(robot, rng);
    while (checker.inCollision(q.goal));
    return makeRobotProblem(robot, scene, q);
  }

  /** Our scalar verdict of one state, confirmed by FCL outside the boundary band. */
  bool collides(const Eigen::VectorXd& q) {
    const bool ours = problem.checker->inCollision(q);
    fcl.place(robot, q);
    const bool theirs = fcl.sceneCollision() || fcl.selfCollision(robot);
    if (ours != theirs) {
      const double d = fcl.closestScene();
      EXPECT_LE(d, kBoundaryBand) << "FCL disagrees at " << q.transpose();
      ++fclBand;
    }
    return ours;
  }

  /** The reference: b within the limits and no point of the motion in collision (each
   *  point's verdict confirmed by FCL when `withFcl`). */
  bool reference(const Eigen::VectorXd& a, const Eigen::VectorXd& b, bool withFcl = true) {
    if (!robot.withinLimits(b)) return false;
    const std::size_t steps = segmentSteps((b - a).norm(), problem.resolution);
    for (std::size_t i = 1; i <= steps; ++i) {
      const Eigen::VectorXd q = point(a, b, i, steps);
      if (withFcl ? collides(q) : problem.checker->inCollision(q)) return false;
    }
    return true;
  }

  bool check(const RobotMotionValidator& v, const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
    ompl::base::ScopedState<> sa(problem.si), sb(problem.si);
    for (Eigen::Index d = 0; d < a.size(); ++d) {
      sa[static_cast<unsigned>(d)] = a[d];
      sb[static_cast<unsigned>(d)] = b[d];
    }
    return v.checkMotion(sa.get(), sb.get());
  }
};

TEST(RakeMotionValidator, AgreesWithScalarValidatorAndFclOnTenThousandMotionsPerRobot) {
  // Every point of every motion against the scalar checker; every fifth motion's points
  // against FCL too (FCL's brute-force check dominates the test's time).
  REQUIRE_DATA();
  for (const Case& c : cases()) {
    Motions m(c);
    EXPECT_EQ(m.problem.si->getMotionValidator()->getCheckedMotionCount(), 0u);
    std::mt19937 rng(13);
    int valid = 0, outside = 0;
    // 10,000 motions per robot; a fifth of them under the sanitizers, where the FCL
    // reference makes this the suite's slowest test (the unsanitized builds run them all).
    const int n = testing::kUnderSanitizer ? 2000 : 10000;
    for (int k = 0; k < n; ++k) {
      Eigen::VectorXd a;
      do a = uniform(m.robot, rng);
      while (m.problem.checker->inCollision(a));
      const Eigen::VectorXd dir =
          Eigen::VectorXd::NullaryExpr(a.size(), [&] { return std::normal_distribution<>()(rng); });
      const double length = std::uniform_real_distribution<>(0.001, 1.5)(rng);
      Eigen::VectorXd b = a + length * dir.normalized();
      // Every tenth motion may leave the joint limits; the others are clamped.
      if (k % 10 != 0) b = b.cwiseMax(m.robot.lowerLimits()).cwiseMin(m.robot.upperLimits());
      outside += m.robot.withinLimits(b) ? 0 : 1;
      const bool expected = m.reference(a, b, k % 5 == 0);
      valid += expected ? 1 : 0;
      ASSERT_EQ(m.check(*m.scalar, a, b), expected) << c.name << " motion " << k;
      ASSERT_EQ(m.check(*m.rake, a, b), expected) << c.name << " motion " << k;
    }
    EXPECT_GT(valid, n / 10) << c.name;
    EXPECT_LT(valid, n * 9 / 10) << c.name;
    EXPECT_GT(outside, 0) << c.name;
    EXPECT_EQ(m.rake->getCheckedMotionCount(), static_cast<unsigned>(n));
    EXPECT_EQ(m.rake->getValidMotionCount(), static_cast<unsigned>(valid));
    std::cout << "[ RAKE     ] " << c.name << ": " << n << " motions, " << valid
              << " valid, FCL disagreements in the 1e-9 band " << m.fclBand << "\n";
  }
}

TEST(RakeMotionValidator, FindsContactsBetweenThePointsOfItsFirstRound) {
  // Motions whose collisions lie strictly between the block ends of the rake (its first
  // round, evenly spaced, finds nothing): a state just inside an obstacle (bisection
  // between a free and a colliding state) placed on an interior point of a block.
  REQUIRE_DATA();
  const std::size_t W = CollisionChecker::laneWidth();
  for (const Case& c : cases()) {
    Motions m(c);
    const CollisionChecker& checker = *m.problem.checker;
    std::mt19937 rng(14);
    int found = 0, single = 0, tries = 0;
    const int wanted = testing::kUnderSanitizer ? 50 : 150;
    while (found < wanted && tries < 100000) {
      ++tries;
      Eigen::VectorXd free = uniform(m.robot, rng), hit = uniform(m.robot, rng);
      if (checker.inCollision(free) || !checker.inCollision(hit)) continue;
      for (int i = 0; i < 25; ++i) {
        const Eigen::VectorXd mid = 0.5 * (free + hit);
        (checker.inCollision(mid) ? hit : free) = mid;
      }
      const std::size_t steps = std::uniform_int_distribution<std::size_t>(2 * W, 40)(rng);
      // The contact on point k of lane j's block (j * steps / W, (j + 1) * steps / W],
      // not its end.
      const std::size_t j = std::uniform_int_distribution<std::size_t>(0, W - 1)(rng);
      const std::size_t begin = j * steps / W, end = (j + 1) * steps / W;
      if (end - begin < 2) continue;
      const std::size_t k = std::uniform_int_distribution<std::size_t>(begin + 1, end - 1)(rng);
      const Eigen::VectorXd dir = Eigen::VectorXd::NullaryExpr(free.size(), [&] {
                                    return std::normal_distribution<>()(rng);
                                  }).normalized();
      const double length = (static_cast<double>(steps) - 0.5) * m.problem.resolution;
      const Eigen::VectorXd a =
          hit - (static_cast<double>(k) / static_cast<double>(steps)) * length * dir;
      const Eigen::VectorXd b = a + length * dir;
      if (segmentSteps((b - a).norm(), m.problem.resolution) != steps) continue;
      if (!m.robot.withinLimits(a) || !m.robot.withinLimits(b) || checker.inCollision(a)) continue;
      if (!checker.inCollision(point(a, b, k, steps))) continue;
      bool firstRoundFree = true;
      for (std::size_t l = 0; l < W && firstRoundFree; ++l) {
        const std::size_t e = (l + 1) * steps / W;
        if (e > 0) firstRoundFree = !checker.inCollision(point(a, b, e, steps));
      }
      if (!firstRoundFree) continue;
      int colliding = 0;
      for (std::size_t i = 1; i < steps; ++i)
        colliding += checker.inCollision(point(a, b, i, steps));
      ++found;
      single += colliding == 1 ? 1 : 0;
      EXPECT_FALSE(m.reference(a, b)) << c.name;  // FCL sees the contact too
      EXPECT_FALSE(m.check(*m.scalar, a, b)) << c.name;
      EXPECT_FALSE(m.check(*m.rake, a, b)) << c.name;
    }
    EXPECT_EQ(found, wanted) << c.name << " after " << tries << " tries";
    EXPECT_GT(single, 0) << c.name;
    std::cout << "[ RAKE     ] " << c.name << ": " << found << " grazing motions (" << single
              << " with a single colliding point)\n";
  }
}

TEST(RakeMotionValidator, CountsMotionsExactlyWhenSharedByThreads) {
  // OMPL's counters are plain integers: two threads incrementing them without atomics
  // lose counts.
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  const RobotModel robot = RobotModel::panda();
  const RobotQuery q{0.5 * (robot.lowerLimits() + robot.upperLimits()),
                     0.4 * robot.lowerLimits() + 0.6 * robot.upperLimits()};
  const RobotProblem p = makeRobotProblem(robot, Scene{}, q);
  for (const MotionCheckOrder order : {MotionCheckOrder::Scalar, MotionCheckOrder::Rake}) {
    const auto v = std::make_shared<RobotMotionValidator>(p.si, p.checker, p.resolution, order);
    ompl::base::ScopedState<> s(p.si);
    for (unsigned d = 0; d < robot.dof(); ++d) s[d] = q.start[d];
    constexpr unsigned kPerThread = 100000;
    std::atomic<bool> go{false};
    const auto work = [&] {
      while (!go) std::this_thread::yield();
      for (unsigned i = 0; i < kPerThread; ++i) v->checkMotion(s.get(), s.get());
    };
    std::thread t1(work), t2(work);
    go = true;
    t1.join();
    t2.join();
    EXPECT_EQ(v->getValidMotionCount(), 2 * kPerThread);
  }
}

}  // namespace
}  // namespace jitstar
