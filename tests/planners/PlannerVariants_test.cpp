// The registry's table of planner variants: each row is what the rest of the project asks
// about a planner, and the README's planner table lists exactly its rows.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include "jitstar/Bench.h"
#include "jitstar/JITstar.h"
#include "jitstar/Planners.h"
#include "jitstar/Problem.h"
#include "jitstar/RobotRun.h"

namespace jitstar {
namespace {

std::string readSourceFile(const std::string& relative) {
  std::ifstream in(std::string(JITSTAR_SOURCE_DIR) + "/" + relative);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/** The planner names in the first column of the README's "## Planners" table. */
std::set<std::string> readmePlannerNames() {
  const std::string readme = readSourceFile("README.md");
  const auto begin = readme.find("\n## Planners\n");
  EXPECT_NE(begin, std::string::npos) << "README.md has no '## Planners' section";
  if (begin == std::string::npos) return {};
  const auto end = readme.find("\n## ", begin + 1);
  std::istringstream section(readme.substr(begin, end - begin));
  std::set<std::string> names;
  for (std::string line; std::getline(section, line);) {
    if (line.rfind("| `", 0) != 0) continue;
    const std::string cell = line.substr(1, line.find('|', 1) - 1);
    for (auto a = cell.find('`'); a != std::string::npos; a = cell.find('`', a + 1)) {
      const auto b = cell.find('`', a + 1);
      names.insert(cell.substr(a + 1, b - a - 1));
      a = b;
    }
  }
  return names;
}

TEST(PlannerVariants, TheReadmeTableListsEveryRowAndNothingElse) {
  std::set<std::string> rows;
  for (const PlannerVariant& v : plannerVariants()) rows.insert(v.name);
  EXPECT_EQ(readmePlannerNames(), rows);
}

TEST(PlannerVariants, NamesAreUniqueAndTheAvailableOnesAreTheRegistrysNames) {
  std::set<std::string> seen;
  std::vector<std::string> available;
  for (const PlannerVariant& v : plannerVariants()) {
    EXPECT_TRUE(seen.insert(v.name).second) << v.name;
    EXPECT_FALSE(v.description.empty()) << v.name;
    EXPECT_FALSE(v.builtOn.empty()) << v.name;
    if (v.available) available.push_back(v.name);
    if (!v.available) {
      EXPECT_FALSE(v.needs.empty()) << v.name << " is unavailable without saying what it needs";
    }
    EXPECT_EQ(findPlannerVariant(v.name), &v);
    EXPECT_EQ(&plannerVariant(v.name), &v);
  }
  EXPECT_EQ(available, plannerNames());
  EXPECT_EQ(plannerNames().front(), kDefaultPlanner);
  EXPECT_EQ(findPlannerVariant("RRTstarstar"), nullptr);
  EXPECT_THROW(plannerVariant("RRTstarstar"), std::invalid_argument);
}

TEST(PlannerVariants, RowsAreConsistent) {
  for (const PlannerVariant& v : plannerVariants()) {
    if (v.goalOptimisation) {
      EXPECT_TRUE(v.motionPerformance) << v.name;
    }
    EXPECT_EQ(v.refinement == PathRefinementPolicy::None, !v.motionPerformance) << v.name;
    if (!v.ablationOf.empty()) {
      ASSERT_NE(findPlannerVariant(v.ablationOf), nullptr) << v.name << " -> " << v.ablationOf;
      EXPECT_FALSE(v.ablatedRule.empty()) << v.name;
    }
    if (!v.sameOnAbstractAs.empty()) {
      ASSERT_NE(findPlannerVariant(v.sameOnAbstractAs), nullptr) << v.name;
      // Identical on abstract problems: at most the motion-performance hooks' start differs
      // (no hooks there).
      std::vector<std::string> params = v.params;
      params.erase(std::remove(params.begin(), params.end(), "motion_performance_after_solution=0"),
                   params.end());
      EXPECT_EQ(params, plannerVariant(v.sameOnAbstractAs).params) << v.name;
    }
    ASSERT_NE(findPlannerVariant(v.traits.base), nullptr) << v.name << " -> " << v.traits.base;
    EXPECT_EQ(plannerTraits(v.name).base, v.traits.base) << v.name;
    if (!v.params.empty()) {
      EXPECT_EQ(v.builtOn, kDefaultPlanner) << v.name << ": only JIT* rows set parameters";
    }
  }
}

TEST(PlannerVariants, EveryJitRowSetsItsParametersOnThePlanner) {
  const auto si = makeSetup(makeNarrowPassage(4)).si;
  for (const PlannerVariant& v : plannerVariants()) {
    if (!v.available) continue;
    const auto planner = makePlanner(v.name, si, 5);
    if (v.builtOn != kDefaultPlanner) {
      EXPECT_EQ(dynamic_cast<JITstar*>(planner.get()), nullptr) << v.name;
      continue;
    }
    ASSERT_NE(dynamic_cast<JITstar*>(planner.get()), nullptr) << v.name;
    EXPECT_EQ(planner->getName(), v.name);
    for (const std::string& text : v.params) {
      const auto eq = text.find('=');
      ASSERT_NE(eq, std::string::npos) << v.name << ": " << text;
      const std::string name = text.substr(0, eq);
      ASSERT_TRUE(planner->params().hasParam(name)) << v.name << ": " << name;
      JITstar reference(si);
      ASSERT_TRUE(reference.params().setParam(name, text.substr(eq + 1))) << text;
      EXPECT_EQ(planner->params()[name].getValue(), reference.params()[name].getValue())
          << v.name << ": " << text;
    }
  }
}

TEST(PlannerVariants, ThePaperRowsFollowThePaper) {
  const auto si = makeSetup(makeNarrowPassage(4)).si;
  for (const PlannerVariant& v : plannerVariants()) {
    if (!v.paperFaithful) continue;
    const auto jit = std::dynamic_pointer_cast<JITstar>(makePlanner(v.name, si));
    ASSERT_TRUE(jit) << v.name;
    EXPECT_EQ(jit->getShortcutAttempts(), 0u) << v.name;
    EXPECT_EQ(jit->getInitialSparseChecks(), 1u) << v.name;
    EXPECT_FALSE(jit->getResumeReverseSearch()) << v.name;
    EXPECT_EQ(jit->getBatchSizeBeforeSolution(), 0u) << v.name;
    EXPECT_EQ(jit->getExpansionPatience(), 0u) << v.name;
    EXPECT_TRUE(jit->getJitEdgeForwardBeforeSolution()) << v.name;
    EXPECT_FALSE(jit->getMotionPerformanceAfterSolution()) << v.name;
  }
}

// What the robot pipeline asks of a planner is its row; these are the sets the pipeline
// used by name before the table.
TEST(PlannerVariants, TheRobotPipelineReadsTheRows) {
  const std::set<std::string> motionPerformance = {"JITstar",
                                                   "JITstar-paper",
                                                   "JITstar-noShortcut",
                                                   "JITstar-edge",
                                                   "JITstar-sample",
                                                   "JITstar-noGoalOpt",
                                                   "JITstar-mpFromStart",
                                                   "JITstar-reverseRestart",
                                                   "JITstar-fixedBatch",
                                                   "JITstar-refineAll",
                                                   "JITstar-noPartial",
                                                   "JITstar-impatient",
                                                   "JITstar-fewShortcuts"};
  for (const PlannerVariant& v : plannerVariants()) {
    EXPECT_EQ(bench::usesMotionPerformance(v.name), motionPerformance.count(v.name) == 1) << v.name;
    EXPECT_EQ(bench::usesMotionPerformance(v.name), v.motionPerformance) << v.name;
    EXPECT_EQ(bench::usesGoalOptimisation(v.name),
              motionPerformance.count(v.name) == 1 && v.name != "JITstar-noGoalOpt")
        << v.name;
    EXPECT_EQ(v.refinement == PathRefinementPolicy::AllInterior,
              v.name == "JITstar-paper" || v.name == "JITstar-refineAll")
        << v.name;
  }
  EXPECT_FALSE(bench::usesMotionPerformance("RRTstarstar"));
  EXPECT_FALSE(bench::usesGoalOptimisation("RRTstarstar"));
}

std::vector<std::string> withAvailable(std::vector<std::string> names,
                                       const std::vector<std::string>& optional) {
  const auto all = plannerNames();
  for (const auto& n : optional) {
    if (std::find(all.begin(), all.end(), n) != all.end()) names.push_back(n);
  }
  return names;
}

// The presets' planners, as the lists of names before the table gave them.
TEST(PlannerVariants, ThePresetsRunThePlannersTheyRan) {
  const auto abstract =
      withAvailable({"JITstar", "JITstar-paper", "JITstar-noShortcut", "JITstar-noJIT",
                     "JITstar-edge", "JITstar-sample", "RRTConnect", "RRTsharp", "InformedRRTstar",
                     "BITstar", "ABITstar", "AITstar"},
                    {"EITstar", "BLITstar", "AORRTC"});
  EXPECT_EQ(bench::preset("paper").planners, abstract);
  EXPECT_EQ(bench::preset("quick").planners, abstract);
  const auto robot = withAvailable(
      {"JITstar", "JITstar-noMP", "JITstar-noJIT", "ABITstar", "AITstar", "BITstar", "RRTConnect"},
      {"EITstar"});
  EXPECT_EQ(bench::preset("mbm-panda").planners, robot);
  EXPECT_EQ(bench::preset("mbm-baxter").planners, robot);
  auto tasks = robot;
  tasks.insert(tasks.begin() + 2, "JITstar-noGoalOpt");
  EXPECT_EQ(bench::preset("arm-tasks").planners, tasks);
}

}  // namespace
}  // namespace jitstar
