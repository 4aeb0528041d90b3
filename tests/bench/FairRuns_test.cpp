// Fair runs: the planners that stop at their first path have it simplified within the
// budget (and re-validated), every planner's motion checks are counted, and the registry
// declares which planners are variants of which.
#include <gtest/gtest.h>
#include <ompl/base/MotionValidator.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "jitstar/Bench.h"
#include "jitstar/MotionCertification.h"
#include "jitstar/Planners.h"
#include "jitstar/Problem.h"
#include "jitstar/Robot.h"
#include "jitstar/Run.h"

namespace jitstar::bench {
namespace {

RunRequest request(const std::string& planner, std::uint32_t seed = 1) {
  RunRequest r;
  r.planner = planner;
  r.seed = seed;
  r.timeLimit = 5.0;  // RRT-Connect stops at its first path; the simplifier at convergence
  return r;
}

double length(const std::vector<std::vector<double>>& path) {
  double l = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    double d = 0.0;
    for (std::size_t k = 0; k < path[i].size(); ++k) {
      d += (path[i][k] - path[i - 1][k]) * (path[i][k] - path[i - 1][k]);
    }
    l += std::sqrt(d);
  }
  return l;
}

TEST(PlannerTraits, TheRegistryDeclaresVariantsAndSimplifiedPlanners) {
  for (const auto& name : plannerNames()) {
    const PlannerTraits t = plannerTraits(name);
    EXPECT_FALSE(t.base.empty()) << name;
    // The base is a planner of the registry, its own base.
    EXPECT_NE(std::find(plannerNames().begin(), plannerNames().end(), t.base), plannerNames().end())
        << name << " -> " << t.base;
    EXPECT_EQ(plannerTraits(t.base).base, t.base) << name;
    // Only non-optimising planners are simplified.
    if (t.simplified) {
      EXPECT_FALSE(t.optimizing) << name;
    }
    // A JIT* variant is a variant of JIT*, except our EIT*.
    if (name.rfind("JITstar-", 0) == 0 && name != "JITstar-noJIT") {
      EXPECT_EQ(t.base, "JITstar") << name;
    }
  }
  EXPECT_TRUE(plannerTraits("RRTConnect").simplified);
  EXPECT_FALSE(plannerTraits("RRTConnect").optimizing);
  EXPECT_FALSE(plannerTraits("RRTConnect-raw").simplified);
  EXPECT_EQ(plannerTraits("RRTConnect-raw").base, "RRTConnect");
  EXPECT_EQ(plannerTraits("JITstar-noMP").base, "JITstar");
  EXPECT_EQ(plannerTraits("JITstar-noJIT").base, "JITstar-noJIT");
  EXPECT_FALSE(plannerTraits("JITstar").simplified);
  EXPECT_FALSE(plannerTraits("BITstar").simplified);
  // A planner this OMPL lacks (a record of another build) is its own optimising planner.
  EXPECT_EQ(plannerTraits("SomeOtherPlanner").base, "SomeOtherPlanner");
  EXPECT_FALSE(plannerTraits("SomeOtherPlanner").simplified);
}

TEST(FairRuns, RrtConnectPathsAreSimplifiedAndRevalidated) {
  const Problem problem = makeProblem("rr", 4, 2);
  for (std::uint32_t seed = 1; seed <= 3; ++seed) {
    const RunRecord r = runPlanner(problem, request("RRTConnect", seed));
    ASSERT_TRUE(r.exact) << r.status;
    EXPECT_TRUE(r.simplified);
    ASSERT_TRUE(r.unsimplifiedCost);
    ASSERT_TRUE(r.finalCost);
    EXPECT_LT(*r.finalCost, *r.unsimplifiedCost) << "seed " << seed;
    // The reported path is the simplified one, valid, and its cost is the final cost.
    EXPECT_TRUE(validatePath(problem, r.path).valid);
    EXPECT_NEAR(length(r.path), *r.finalCost, 1e-9);
    // c_init is the path as found, c_final the simplified one.
    ASSERT_TRUE(r.initialCost);
    EXPECT_DOUBLE_EQ(*r.initialCost, *r.unsimplifiedCost);
    EXPECT_DOUBLE_EQ(r.costHistory.back().second, *r.finalCost);
    EXPECT_LE(r.elapsed, r.timeLimit + 1.0);
    // The raw variant keeps the path as found.
    const RunRecord raw = runPlanner(problem, request("RRTConnect-raw", seed));
    ASSERT_TRUE(raw.exact) << raw.status;
    EXPECT_FALSE(raw.simplified);
    EXPECT_FALSE(raw.unsimplifiedCost);
  }
  // An optimising planner is not simplified.
  RunRequest bit = request("BITstar");
  bit.maxIterations = 300;
  EXPECT_FALSE(runPlanner(problem, bit).simplified);
}

TEST(FairRuns, ASimplifiedPathThatFailsRevalidationFailsTheRun) {
  const Problem problem = makeProblem("rr", 4, 2);
  ProblemSetup setup = makeSetup(problem);
  int calls = 0;
  // Accepts the path as found, rejects the simplified one.
  const PathValidator validate = [&calls](const std::vector<std::vector<double>>&) {
    return ++calls == 1 ? std::string() : std::string("rejected");
  };
  const RunRecord r = runPlanner(setup.si, setup.pdef, request("RRTConnect"), validate);
  EXPECT_EQ(calls, 2);
  EXPECT_FALSE(r.exact);
  EXPECT_EQ(r.status, "invalid path after simplification: rejected");
  EXPECT_TRUE(pathRejected(r));
  EXPECT_FALSE(r.finalCost);
}

TEST(FairRuns, MotionChecksAreCountedForEveryPlanner) {
  const Problem problem = makeProblem("rr", 4, 2);
  ProblemSetup setup = makeSetup(problem);
  const auto original = setup.si->getMotionValidator();
  const RunRecord r = runPlanner(setup.si, setup.pdef, request("RRTConnect-raw"),
                                 [](const std::vector<std::vector<double>>&) { return ""; });
  ASSERT_TRUE(r.exact) << r.status;
  ASSERT_TRUE(r.edgeChecks);
  EXPECT_GT(*r.edgeChecks, 0u);
  ASSERT_TRUE(r.stateChecks);
  EXPECT_GT(*r.stateChecks, *r.edgeChecks);  // a discrete motion check checks its states
  // The run puts the space information's own motion validator back.
  EXPECT_EQ(setup.si->getMotionValidator(), original);
  // The simplifier's checks are counted too.
  const RunRecord simplified = runPlanner(problem, request("RRTConnect"));
  ASSERT_TRUE(simplified.edgeChecks);
  EXPECT_GT(*simplified.edgeChecks, *r.edgeChecks);
}

bool haveMbm() {
  return std::filesystem::exists(RobotModel::dataDirectory() + "/mbm/panda/box/scene0001.yaml");
}

TEST(FairRuns, OnRobotsRrtConnectsMotionsAreCertifiedCountedAndSimplified) {
  if (!haveMbm()) GTEST_SKIP() << "shared MotionBenchMaker data not found";
  BenchConfig c;
  c.problems = {"mbm:panda/box"};
  c.planners = {"RRTConnect"};
  c.runs = 1;
  const auto problems = resolveProblems(c);
  ASSERT_EQ(problems.size(), 1u);
  const Instance instance = problems[0].make(0);
  RunRequest run = request("RRTConnect");
  bool certified = false;
  run.configure = [&certified](ompl::base::Planner& planner) {
    const auto* mv = dynamic_cast<const CertifyingMotionValidator*>(
        planner.getSpaceInformation()->getMotionValidator().get());
    certified = mv != nullptr && mv->certifiesMotions();
  };
  const RunRecord r = runPlanner(instance, run);
  EXPECT_TRUE(certified) << "the counted motion validator certifies as the robot's does";
  ASSERT_TRUE(r.exact) << r.status;
  EXPECT_TRUE(r.simplified);
  ASSERT_TRUE(r.unsimplifiedCost);
  EXPECT_LE(*r.finalCost, *r.unsimplifiedCost);
  ASSERT_TRUE(r.edgeChecks);
  EXPECT_GT(*r.edgeChecks, 0u);
  // Re-validated with the certified check.
  EXPECT_EQ(instance.validate(r.path), "");
}

}  // namespace
}  // namespace jitstar::bench
