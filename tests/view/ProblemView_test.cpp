// The view of abstract problems: the planners' final trees from getPlannerData (JIT*'s
// tree-tagged edges, RRTConnect's vertex tags) and the page's data for R^2 and R^3.
#include <gtest/gtest.h>
#include <ompl/base/PlannerDataStorage.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "jitstar/JITstar.h"
#include "jitstar/Planners.h"
#include "jitstar/View.h"
#include "support/CliRunner.h"
#include "view/ViewTesting.h"

namespace jitstar {
namespace {

namespace ob = ompl::base;
using Point = std::vector<double>;

/** Every child has one parent and every edge leads back to the root. */
void expectTree(const std::vector<PlannerTrees::Edge>& edges, const Point& root, const char* what) {
  std::map<Point, Point> parent;
  for (const auto& e : edges) {
    EXPECT_TRUE(parent.emplace(e[1], e[0]).second) << what << ": a vertex with two parents";
  }
  for (const auto& e : edges) {
    Point at = e[1];
    std::size_t steps = 0;
    while (parent.count(at) && steps++ <= edges.size()) at = parent.at(at);
    EXPECT_EQ(at, root) << what << ": an edge not connected to the root";
  }
}

PlannerTrees::Edge edge(const Point& a, const Point& b) { return {a, b}; }

/** JIT*'s graph after `iterations`, or, with untilSolved, when it finds its first
 *  solution (within `iterations`). */
void jitstarData(const ProblemSetup& setup, unsigned iterations, ob::PlannerData& data,
                 bool untilSolved = false) {
  JITstar planner(setup.si);
  planner.setSeed(3);
  // The paper's JIT*: the default's shortcuts prune the graph, and restart both searches,
  // at almost every batch, and its 31 initial sparse checks make the reverse search take
  // more iterations to reach the start again, so that the trees at one moment can be empty.
  planner.setShortcutAttempts(0);
  planner.setInitialSparseChecks(1);
  planner.setJitEdgeForwardBeforeSolution(true);
  planner.setProblemDefinition(setup.pdef);
  planner.setup();
  ob::IterationTerminationCondition cap(iterations);
  const ob::PlannerTerminationCondition solved(
      [&planner, untilSolved] { return untilSolved && std::isfinite(planner.bestCost()); });
  EXPECT_EQ(planner.solve(ob::plannerOrTerminationCondition(cap, solved)),
            ob::PlannerStatus::EXACT_SOLUTION);
  planner.getPlannerData(data);
  data.decoupleFromPlanner();  // the data's states outlive the planner
}

/** Both trees are trees rooted at the start and the goal, and every edge of the graph is
 *  in one of them (the counts match the tagged edges). JIT*'s graph can hold two vertices
 *  at one point, joined by an edge of length zero. */
PlannerTrees checkedTrees(const Problem& problem, const ob::PlannerData& data) {
  const PlannerTrees trees = plannerTrees(data);
  EXPECT_TRUE(trees.other.empty());
  expectTree(trees.forward, problem.start, "forward tree");
  expectTree(trees.reverse, problem.goal, "reverse tree");
  std::size_t forward = 0, reverse = 0;
  for (unsigned i = 0; i < data.numVertices(); ++i) {
    std::vector<unsigned> to;
    data.getEdges(i, to);
    for (const unsigned j : to) {
      const auto& e = dynamic_cast<const JITstar::TreeEdge&>(data.getEdge(i, j));
      EXPECT_NE(e.trees, 0u);
      // An edge between two copies of one state draws nothing and is left out.
      if (data.getSpaceInformation()->equalStates(data.getVertex(i).getState(),
                                                  data.getVertex(j).getState())) {
        continue;
      }
      forward += e.inForwardTree();
      reverse += e.inReverseTree();
    }
  }
  EXPECT_EQ(forward, trees.forward.size());
  EXPECT_EQ(reverse, trees.reverse.size());
  return trees;
}

TEST(PlannerTrees, JitstarTagsItsForwardAndReverseTrees) {
  const Problem problem = makeNarrowPassage(2);
  const ProblemSetup setup = makeSetup(problem);
  // At its first solution the forward tree reaches the goal (through the passage: not in
  // one edge); JIT*'s forward search follows the reverse tree, so both are small then.
  ob::PlannerData first(setup.si);
  jitstarData(setup, 3000, first, true);
  const PlannerTrees atSolution = checkedTrees(problem, first);
  EXPECT_GE(atSolution.forward.size(), 2u);
  EXPECT_GT(atSolution.reverse.size(), 0u);
  EXPECT_TRUE(std::any_of(atSolution.forward.begin(), atSolution.forward.end(),
                          [&](const PlannerTrees::Edge& e) { return e[1] == problem.goal; }))
      << "the forward tree does not reach the goal";
  // Later batches grow the reverse tree over the graph (and restart the forward search
  // from the start).
  ob::PlannerData later(setup.si);
  jitstarData(setup, 3000, later);
  const PlannerTrees trees = checkedTrees(problem, later);
  EXPECT_GT(trees.forward.size(), 0u);
  EXPECT_GT(trees.reverse.size(), 10u);
}

TEST(PlannerTrees, TagsSurvivePlannerDataStorage) {
  const ProblemSetup setup = makeSetup(makeNarrowPassage(2));
  ob::PlannerData data(setup.si);
  jitstarData(setup, 1500, data);
  testing::TempDir dir;
  const std::string file = dir.file("graph.data");
  ob::PlannerDataStorage storage;
  storage.store(data, file.c_str());
  ob::PlannerData loaded(setup.si);
  storage.load(file.c_str(), loaded);
  ASSERT_EQ(loaded.numVertices(), data.numVertices());
  ASSERT_EQ(loaded.numEdges(), data.numEdges());
  const PlannerTrees a = plannerTrees(data), b = plannerTrees(loaded);
  EXPECT_GT(b.forward.size(), 0u);
  EXPECT_GT(b.reverse.size(), 0u);
  EXPECT_EQ(a.forward.size(), b.forward.size());
  EXPECT_EQ(a.reverse.size(), b.reverse.size());
  EXPECT_TRUE(b.other.empty());
}

TEST(PlannerTrees, RrtConnectsStartAndGoalTreesComeFromItsVertexTags) {
  const Problem problem = makeNarrowPassage(2);
  const ProblemSetup setup = makeSetup(problem);
  const ob::PlannerPtr planner = makePlanner("RRTConnect", setup.si, 2);
  planner->setProblemDefinition(setup.pdef);
  planner->setup();
  ASSERT_EQ(planner->solve(ob::IterationTerminationCondition(2000)),
            ob::PlannerStatus::EXACT_SOLUTION);
  ob::PlannerData data(setup.si);
  planner->getPlannerData(data);
  const PlannerTrees trees = plannerTrees(data);
  EXPECT_GT(trees.forward.size(), 0u);
  EXPECT_GT(trees.reverse.size(), 0u);
  EXPECT_TRUE(trees.other.empty());
  // Every edge but the one joining the two trees is in one of them.
  EXPECT_EQ(data.numEdges(), trees.forward.size() + trees.reverse.size() + 1);
  expectTree(trees.forward, problem.start, "start tree");
  expectTree(trees.reverse, problem.goal, "goal tree");
}

TEST(ProblemView, DataHoldsTheBoxesPathAndTrees) {
  JITSTAR_REQUIRE_THREE();
  const Problem problem = makeNarrowPassage(2);
  PlannerTrees trees;
  trees.forward = {edge(problem.start, {0.1, 0.1}), edge({0.1, 0.1}, {0.2, 0.0})};
  trees.reverse = {edge(problem.goal, {0.2, 0.0})};
  const std::vector<Point> path = {problem.start, {0.2, 0.0}, problem.goal};
  ProblemViewOptions options;
  options.maxFrames = 5;
  const std::string html = problemViewHtml(problem, path, trees, options);
  const auto data = testing::viewData(html);
  ASSERT_TRUE(data.is_object());
  EXPECT_EQ(data["kind"], "problem");
  EXPECT_EQ(data["dimension"], 2);
  EXPECT_EQ(data["boxes"].size(), problem.boxes.size());
  EXPECT_EQ(data["path"].size(), 3u);
  EXPECT_EQ(data["forward"].size(), 2u * 4u);
  EXPECT_EQ(data["reverse"].size(), 4u);
  EXPECT_EQ(data["forward"][4], 0.1);
  EXPECT_GE(data["frames"].size(), 5u);  // evenly spaced, plus the waypoints
  EXPECT_EQ(data["frames"].back(), nlohmann::json(problem.goal));
  EXPECT_NE(html.find("2 forward, 1 reverse"), std::string::npos);
  // R^3 too, and without a path.
  const Problem rr = makeRandomRectangles(3, 4);
  const auto data3 = testing::viewData(problemViewHtml(rr, {}, {}));
  EXPECT_EQ(data3["dimension"], 3);
  EXPECT_EQ(data3["boxes"].size(), rr.boxes.size());
  EXPECT_TRUE(data3["frames"].empty());
}

TEST(ProblemView, OnlyR2AndR3WithMatchingPoints) {
  EXPECT_TRUE(problemViewSupports(2));
  EXPECT_TRUE(problemViewSupports(3));
  EXPECT_FALSE(problemViewSupports(4));
  try {
    problemViewHtml(makeNarrowPassage(7), {}, {});
    ADD_FAILURE() << "no error";
  } catch (const ViewError& e) {
    EXPECT_NE(std::string(e.what()).find("R^7"), std::string::npos) << e.what();
  }
  const Problem problem = makeNarrowPassage(2);
  EXPECT_THROW(problemViewHtml(problem, {{0.0, 0.0, 0.0}}, {}), ViewError);
  PlannerTrees bad;
  bad.reverse = {edge({0.0, 0.0}, {std::nan(""), 0.0})};
  EXPECT_THROW(problemViewHtml(problem, {}, bad), ViewError);
  testing::TempDir dir;
  EXPECT_THROW(writeProblemView(makeNarrowPassage(7), {}, {}, dir.file("v.html")), ViewError);
  EXPECT_FALSE(std::filesystem::exists(dir.file("v.html")));
}

}  // namespace
}  // namespace jitstar
