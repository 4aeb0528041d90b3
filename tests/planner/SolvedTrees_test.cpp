// The trees JIT* hands over (getPlannerData) are the ones that found its best path: a run
// that ends early in a batch, whose searches start over, hands over the trees of the last
// batch that improved the solution, not the new batch's unfinished (often empty) ones.
#include <gtest/gtest.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>

#include "jitstar/JITstar.h"
#include "jitstar/Problem.h"

namespace jitstar {
namespace {

namespace ob = ompl::base;

struct TreeCounts {
  std::size_t forward{0};
  std::size_t reverse{0};
};

TreeCounts treesAfter(const Problem& problem, unsigned int iterations, bool& solved) {
  auto setup = makeSetup(problem);
  JITstar planner(setup.si);
  planner.setSeed(3);
  planner.setProblemDefinition(setup.pdef);
  planner.setup();
  solved = planner.solve(ob::IterationTerminationCondition(iterations)) ==
           ob::PlannerStatus::EXACT_SOLUTION;
  ob::PlannerData data(setup.si);
  planner.getPlannerData(data);
  TreeCounts counts;
  std::vector<unsigned int> targets;
  for (unsigned int from = 0; from < data.numVertices(); ++from) {
    targets.clear();
    data.getEdges(from, targets);
    for (unsigned int to : targets) {
      const auto& edge = static_cast<const JITstar::TreeEdge&>(data.getEdge(from, to));
      if (edge.inForwardTree()) ++counts.forward;
      if (edge.inReverseTree()) ++counts.reverse;
    }
  }
  return counts;
}

TEST(SolvedTrees, BothTreesAreHandedOverOnceSolved) {
  // NP R^2: runs that stop at any of these iteration budgets after the first solution,
  // most of them in a batch that has not improved it. The trees of such a batch were
  // handed over: often no forward edge, or none at all.
  const Problem problem = makeNarrowPassage(2);
  unsigned int solvedRuns = 0;
  for (unsigned int iterations = 200; iterations <= 3000; iterations += 100) {
    bool solved = false;
    const TreeCounts c = treesAfter(problem, iterations, solved);
    if (!solved) continue;
    ++solvedRuns;
    EXPECT_GT(c.forward, 0u) << iterations << " iterations";
    EXPECT_GT(c.reverse, 0u) << iterations << " iterations";
  }
  EXPECT_GT(solvedRuns, 10u) << "too few solved runs: a weak test";
}

}  // namespace
}  // namespace jitstar
