// Campaign limits and one-run hygiene: config fields are checked like the CLI's options
// (type errors name the field, seeds and iteration limits within what OMPL and 32-bit
// seeds hold, a bounded run list), and a run leaves the space information as it found it.
#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/StateValidityChecker.h>

#include <limits>
#include <nlohmann/json.hpp>
#include <string>

#include "jitstar/Bench.h"
#include "jitstar/JITstar.h"
#include "jitstar/Problem.h"

namespace jitstar::bench {
namespace {

using nlohmann::json;

std::string configError(const std::string& text) {
  try {
    configFromJson(json::parse(text));
  } catch (const BenchError& e) {
    return e.what();
  }
  return "accepted";
}

bool contains(const std::string& text, const std::string& needle) {
  return text.find(needle) != std::string::npos;
}

TEST(BenchConfigLimits, TypeErrorsNameTheField) {
  const std::string e = configError(R"({"problems": "np4"})");
  EXPECT_TRUE(contains(e, "'problems' must be an array of problem names (got string \"np4\")"))
      << e;
  EXPECT_TRUE(contains(configError(R"({"planners": [1]})"), "'planners'"));
  EXPECT_TRUE(contains(configError(R"({"time": "1s"})"), "'time' must be a number of seconds"));
  EXPECT_TRUE(contains(configError(R"({"warmup_time": true})"), "'warmup_time'"));
}

TEST(BenchConfigLimits, MaxIterationsBeyondOmplsCounterIsRefused) {
  // Cast to unsigned int, 4294967296 became 0 iterations.
  const std::string e = configError(R"({"max_iterations": 4294967296})");
  EXPECT_TRUE(contains(e, "'max_iterations' must be an integer between 1 and 4294967295")) << e;
  EXPECT_EQ(*configFromJson(json::parse(R"({"max_iterations": 4294967295})")).maxIterations,
            4294967295u);
}

TEST(BenchConfigLimits, SeedsAreValidatedLikeTheCli) {
  // Seed 0 made runs 0 and 1 both use seed 1 (identical runs).
  EXPECT_TRUE(contains(configError(R"({"seed": 0})"), "'seed' must be an integer between 1"));
  EXPECT_TRUE(contains(configError(R"({"seed": 4294967295})"), "4000000000"));
  BenchConfig c;
  c.seed = 4294967295u;
  EXPECT_EQ(runSeed(c, 0), 4294967295u);
  EXPECT_THROW(runSeed(c, 1), BenchError);  // computed in 32 bits it wrapped to 0
  c.seed = 7;
  EXPECT_EQ(runSeed(c, 3), 10u);
}

TEST(BenchConfigLimits, RunListIsBoundedBeforeItIsBuilt) {
  // 10^9 runs grew the run list to 0.5 GB before the first run.
  EXPECT_TRUE(contains(configError(R"({"runs": 1000000000})"), "between 1 and 100000"));
  BenchConfig c;
  c.problems = {"np4",   "np8",   "np16",   "rr4",   "rr8",  "rr16",
                "rr4@2", "rr8@2", "rr16@2", "rr4@3", "rr8@3"};
  c.planners = {"JITstar"};
  c.runs = kMaxRuns;
  try {
    resolveProblems(c);
    ADD_FAILURE() << "accepted 1.1e6 runs";
  } catch (const BenchError& e) {
    EXPECT_TRUE(contains(e.what(), "more than the limit of 1000000 runs")) << e.what();
  }
  c.runs = kMaxRuns + 1;
  EXPECT_THROW(resolveProblems(c), BenchError);
}

/** A validity checker that is not the counting wrapper of a run. */
class AlwaysValid : public ompl::base::StateValidityChecker {
 public:
  using ompl::base::StateValidityChecker::StateValidityChecker;
  bool isValid(const ompl::base::State*) const override { return true; }
};

TEST(RunPlanner, RestoresTheValidityCheckerAfterEachRun) {
  Problem p = makeNarrowPassage(2);
  p.boxes.clear();
  p.optimalCost.reset();
  const ProblemSetup setup = makeSetup(p);
  const auto original = std::make_shared<AlwaysValid>(setup.si);
  setup.si->setStateValidityChecker(original);
  RunRequest request;
  request.planner = "RRTConnect";
  request.timeLimit = 10.0;
  request.maxIterations = 200;
  const PathValidator none;
  const RunRecord first = runPlanner(setup.si, setup.pdef, request, none);
  EXPECT_EQ(setup.si->getStateValidityChecker(), original);  // was the counter of the run
  setup.pdef->clearSolutionPaths();
  const RunRecord second = runPlanner(setup.si, setup.pdef, request, none);
  EXPECT_EQ(setup.si->getStateValidityChecker(), original);
  ASSERT_TRUE(first.stateChecks && second.stateChecks);
  EXPECT_GT(*second.stateChecks, 0u);
}

TEST(RunPlanner, PassesTheCheckersExactClearanceOnSoThatShortcutsAreCertified) {
  // The run counts checks through a wrapper of the space's validity checker: it must keep
  // the box checker's exact clearance, or JIT*'s shortcuts fall back to checks at the
  // resolution and (RR R^16, seed 1, 10^4 iterations) return a path the exact
  // re-validation rejects.
  const Problem problem = makeRandomRectangles(16, 1);
  RunRequest request;
  request.planner = "JITstar";
  request.seed = 1;
  request.timeLimit = 1e6;
  request.maxIterations = 10000;
  std::uint64_t certified = 0;
  double clearance = -1.0;
  request.inspect = [&](const ompl::base::Planner& planner) {
    certified = dynamic_cast<const JITstar&>(planner).statistics().certifiedMotions;
    const auto& checker = planner.getSpaceInformation()->getStateValidityChecker();
    EXPECT_EQ(checker->getSpecs().clearanceComputationType,
              ompl::base::StateValidityCheckerSpecs::EXACT);
    ompl::base::ScopedState<> start(planner.getSpaceInformation());
    for (std::size_t d = 0; d < problem.dimension(); ++d) start[d] = problem.start[d];
    clearance = checker->clearance(start.get());
  };
  const RunRecord r = runPlanner(problem, request);
  EXPECT_TRUE(r.exact) << r.status;
  EXPECT_GT(certified, 0u);
  const ProblemSetup reference = makeSetup(problem);
  ompl::base::ScopedState<> start(reference.si);
  for (std::size_t d = 0; d < problem.dimension(); ++d) start[d] = problem.start[d];
  EXPECT_GT(clearance, 0.0);
  EXPECT_EQ(clearance, reference.si->getStateValidityChecker()->clearance(start.get()));
}

TEST(RunPlanner, RefusesAnIterationLimitBeyondOmplsCounter) {
  const ProblemSetup setup = makeSetup(makeNarrowPassage(2));
  RunRequest request;
  request.planner = "RRTConnect";
  request.maxIterations = std::uint64_t{1} << 32;
  EXPECT_THROW(runPlanner(setup.si, setup.pdef, request, PathValidator()), BenchError);
}

}  // namespace
}  // namespace jitstar::bench
