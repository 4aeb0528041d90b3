// The manipulation tasks of data/tasks (GPIT, DOPOT, PWT): every scene and request loads,
// start and goal are valid (a pose goal's first IK sample for the grasp and place
// stages), the straight joint-space line between them is blocked, and
// JIT* (seeded, iteration budget, stopped at its first solution) finds a path that
// re-validates independently of the planner's motion checks.
#include <gtest/gtest.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>

#include <cmath>
#include <ostream>
#include <string>

#include "jitstar/CollisionChecker.h"
#include "jitstar/JITstar.h"
#include "jitstar/MotionRequest.h"
#include "jitstar/OmplCheckers.h"
#include "jitstar/PoseGoal.h"
#include "jitstar/Robot.h"
#include "jitstar/RobotProblem.h"
#include "jitstar/Scene.h"
#include "robot/RobotData.h"
#include "support/RobotPathAssertions.h"

namespace jitstar {
namespace {

struct Stage {
  const char* task;
  const char* request;  ///< file in data/tasks/<task>/
  unsigned budget;      ///< JIT* iterations allowed (measured need: see data/tasks/README.md)
};
// Readable parameters in ctest's listing (not gtest's byte dump).
void PrintTo(const Stage& s, std::ostream* os) {
  *os << s.task << '/' << s.request << " (" << s.budget << " iterations)";
}

RobotModel taskRobot(const std::string& task) {
  return task == "gpit" ? RobotModel::panda() : RobotModel::twoPandas(0.8);
}
std::string taskFile(const std::string& task, const std::string& file) {
  return testing::repoData("tasks/" + task + "/" + file);
}

class TaskStage : public ::testing::TestWithParam<Stage> {};

TEST_P(TaskStage, StartAndGoalAreValidAndTheStraightLineIsBlocked) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  const Stage s = GetParam();
  RobotModel robot = taskRobot(s.task);
  const Scene scene = loadScene(taskFile(s.task, "scene.yaml"));
  EXPECT_GE(scene.primitives.size(), 3u);
  const RobotQuery q = resolveRequest(robot, loadRequest(taskFile(s.task, s.request)));
  const CollisionChecker checker(robot, scene);
  EXPECT_TRUE(robot.withinLimits(q.start));
  EXPECT_TRUE(checker.isValid(q.start)) << checker.describeCollision(q.start);
  // A pose goal (the grasp and place stages): the goal region's first sample, an IK
  // solution improved by x*_goal, stands in for the goal configuration; the start is not
  // in the region.
  Eigen::VectorXd goal = q.goal;
  if (q.hasPoseGoal()) {
    ASSERT_EQ(q.poseGoal.size(), robot.numArms());
    const RobotProblem p = makeRobotProblem(robot, scene, q);
    ompl::base::State* st = p.si->allocState();
    p.poseGoal->sampleGoal(st);
    goal = Eigen::Map<const Eigen::VectorXd>(
        st->as<ompl::base::RealVectorStateSpace::StateType>()->values,
        static_cast<Eigen::Index>(robot.dof()));
    EXPECT_TRUE(p.poseGoal->isSatisfied(st));
    p.si->freeState(st);
    bool startReaches = true;
    for (std::size_t i = 0; i < q.poseGoal.size(); ++i) {
      startReaches = startReaches && poseError(robot, q.poseArms[i], q.poseGoal[i], q.start).within;
    }
    EXPECT_FALSE(startReaches) << "the start is in the goal region already";
  }
  EXPECT_TRUE(robot.withinLimits(goal));
  EXPECT_TRUE(checker.isValid(goal)) << checker.describeCollision(goal);
  EXPECT_GT((goal - q.start).norm(), 0.5);

  const std::size_t steps = segmentSteps((goal - q.start).norm(), kDefaultJointResolution);
  std::size_t blocked = 0;
  for (std::size_t i = 1; i < steps; ++i) {
    const Eigen::VectorXd x =
        q.start + (goal - q.start) * (static_cast<double>(i) / static_cast<double>(steps));
    if (!checker.isValid(x)) ++blocked;
  }
  EXPECT_GT(blocked, 0u) << "the straight line from start to goal is collision-free";
}

TEST_P(TaskStage, JitStarFindsAPathThatRevalidates) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  const Stage s = GetParam();
  RobotModel robot = taskRobot(s.task);
  const Scene scene = loadScene(taskFile(s.task, "scene.yaml"));
  const RobotQuery query = resolveRequest(robot, loadRequest(taskFile(s.task, s.request)));
  const RobotProblem p = makeRobotProblem(robot, scene, query);

  JITstar planner(p.si);
  planner.setSeed(1);
  planner.setProblemDefinition(p.pdef);
  planner.setup();
  // Stop at the first solution: the tests check feasibility, not convergence.
  const JITstar* pl = &planner;
  const ompl::base::PlannerTerminationCondition solved(
      [pl] { return std::isfinite(pl->bestCost()); });
  const auto status = planner.solve(ompl::base::plannerOrTerminationCondition(
      solved, ompl::base::IterationTerminationCondition(s.budget)));
  ASSERT_EQ(status, ompl::base::PlannerStatus::EXACT_SOLUTION)
      << s.task << " " << s.request << " after " << planner.statistics().iterations
      << " iterations";

  auto* path = p.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
  std::vector<std::vector<double>> points;
  for (const auto* st : path->getStates()) {
    const double* v = st->as<ompl::base::RealVectorStateSpace::StateType>()->values;
    points.emplace_back(v, v + robot.dof());
  }
  double length = 0.0;
  EXPECT_TRUE(testing::robotPathIsFree(*p.checker, scene, query, points, &length));
  EXPECT_NEAR(length, planner.statistics().bestCost, 1e-6);
  // The straight line is blocked, so the path is strictly longer.
  const Eigen::VectorXd end = Eigen::Map<const Eigen::VectorXd>(
      points.back().data(), static_cast<Eigen::Index>(robot.dof()));
  EXPECT_GT(length, (end - query.start).norm() + 1e-6);
  if (query.hasPoseGoal()) {
    EXPECT_TRUE(p.poseGoal->isSatisfied(path->getStates().back()));
  }
  EXPECT_GE(points.size(), 3u);
}

INSTANTIATE_TEST_SUITE_P(
    Tasks, TaskStage,
    ::testing::Values(Stage{"gpit", "request.yaml", 600}, Stage{"dopot", "request1.yaml", 400},
                      Stage{"dopot", "request2.yaml", 1500}, Stage{"pwt", "request1.yaml", 400},
                      Stage{"pwt", "request2.yaml", 400}, Stage{"pwt", "request3.yaml", 400},
                      Stage{"pwt", "request4.yaml", 400}, Stage{"pwt", "request5.yaml", 600}),
    [](const auto& info) {
      std::string name = std::string(info.param.task) + "_" + info.param.request;
      return name.substr(0, name.find('.'));
    });

/** Consecutive stages of a task chain: each starts where the previous one ended (at its
 *  joint goal, or at a configuration within its pose goal). */
void expectChained(const std::string& task, int stages) {
  RobotModel robot = taskRobot(task);
  RobotQuery previous;
  for (int k = 1; k <= stages; ++k) {
    SCOPED_TRACE(task + " stage " + std::to_string(k));
    const RobotQuery q =
        resolveRequest(robot, loadRequest(taskFile(task, "request" + std::to_string(k) + ".yaml")));
    if (k > 1 && previous.hasPoseGoal()) {
      for (std::size_t i = 0; i < previous.poseGoal.size(); ++i) {
        const PoseError e = poseError(robot, previous.poseArms[i], previous.poseGoal[i], q.start);
        EXPECT_TRUE(e.within) << previous.poseGoal[i].link << ": " << e.position << " m, "
                              << e.orientation << " rad";
      }
    } else if (k > 1) {
      EXPECT_LT((q.start - previous.goal).norm(), 1e-9);
    }
    previous = q;
  }
}

TEST(Tasks, StagesAreChained) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  expectChained("dopot", 2);
  expectChained("pwt", 5);
}

}  // namespace
}  // namespace jitstar
