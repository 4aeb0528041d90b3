// JIT* on MotionBenchMaker problems: seeded, with an iteration budget; every path is
// re-validated independently of the planner's motion checks.
#include <gtest/gtest.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>

#include <cmath>
#include <cstdio>

#include "hardening/Sanitizers.h"
#include "jitstar/JITstar.h"
#include "jitstar/MotionRequest.h"
#include "jitstar/Robot.h"
#include "jitstar/RobotProblem.h"
#include "jitstar/Scene.h"
#include "robot/RobotData.h"
#include "support/RobotPathAssertions.h"

namespace jitstar {
namespace {

struct Case {
  const char* robot;
  const char* dir;
  int problem;
  unsigned int iterations;
};

std::string file(const Case& c, const char* kind) {
  char name[32];
  std::snprintf(name, sizeof name, "%s%04d.yaml", kind, c.problem);
  return testing::sharedData(std::string("mbm/") + c.dir + "/" + name);
}

class RobotPlanning : public ::testing::TestWithParam<Case> {};

TEST_P(RobotPlanning, JitStarFindsAValidPath) {
  const Case c = GetParam();
  if (!testing::haveFile(file(c, "scene"))) GTEST_SKIP() << "shared data absent";
  RobotModel robot = std::string(c.robot) == "baxter" ? RobotModel::baxter() : RobotModel::panda();
  const Scene scene = loadScene(file(c, "scene"));
  const RobotQuery query = resolveRequest(robot, loadRequest(file(c, "request")));
  const RobotProblem p = makeRobotProblem(robot, scene, query);

  JITstar planner(p.si);
  planner.setSeed(11);
  // What is tested is a valid path within the budget: the default's 1000 shortcut
  // attempts per solution and batch would make each iteration several times dearer.
  planner.setShortcutAttempts(100);
  planner.setProblemDefinition(p.pdef);
  planner.setup();
  // Under the sanitizers (certified motions are several times dearer there) the run stops
  // at its first solution, whose path is shortened and certified as well; elsewhere it
  // runs the whole budget, so that the path checked is the converged, taut one.
  const JITstar* pl = &planner;
  const ompl::base::PlannerTerminationCondition solved(
      [pl] { return testing::kUnderSanitizer && std::isfinite(pl->bestCost()); });
  const auto status = planner.solve(ompl::base::plannerOrTerminationCondition(
      solved, ompl::base::IterationTerminationCondition(c.iterations)));
  ASSERT_EQ(status, ompl::base::PlannerStatus::EXACT_SOLUTION) << c.dir << " " << c.problem;

  auto* path = p.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>();
  std::vector<std::vector<double>> points;
  for (const auto* s : path->getStates()) {
    const double* v = s->as<ompl::base::RealVectorStateSpace::StateType>()->values;
    points.emplace_back(v, v + robot.dof());
  }
  double length = 0.0;
  EXPECT_TRUE(testing::robotPathIsFree(*p.checker, scene, query, points, &length));
  EXPECT_NEAR(length, planner.statistics().bestCost, 1e-6);
  EXPECT_GE(length, (query.goal - query.start).norm() - 1e-9);
}

INSTANTIATE_TEST_SUITE_P(
    Mbm, RobotPlanning,
    ::testing::Values(Case{"panda", "panda/box", 1, 20000},
                      Case{"panda", "panda/table_pick", 3, 20000},
                      Case{"panda", "panda/cage", 4, 20000},
                      Case{"panda", "panda/bookshelf_thin", 1, 20000},
                      Case{"panda", "panda/bookshelf_tall", 2, 50000},
                      // Both arms' goals lie between shelf boards: the reverse search needs
                      // expansion sampling to leave them.
                      Case{"baxter", "baxter/bookshelf_tall_both_arms_easy", 3, 30000},
                      Case{"baxter", "baxter/bookshelf_tall_both_arms_easy", 6, 30000},
                      Case{"baxter", "baxter/bookshelf_tall_both_arms_medium", 6, 30000},
                      Case{"baxter", "baxter/bookshelf_tall_both_arms_hard", 2, 30000},
                      Case{"baxter", "baxter/bookshelf_tall_both_arms_hard", 8, 30000}),
    [](const auto& info) {
      std::string name = std::string(info.param.dir) + "_" + std::to_string(info.param.problem);
      for (char& ch : name) {
        if (ch == '/') ch = '_';
      }
      return name;
    });

}  // namespace
}  // namespace jitstar
