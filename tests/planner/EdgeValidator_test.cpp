// Edge checks: nested sparse levels reuse their points, full checks reuse sparse ones,
// records make repeated checks free, and blocked edges are found at every level.
#include "graph/EdgeValidator.h"

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>

#include "graph/Graph.h"
#include "jitstar/Problem.h"

namespace jitstar {
namespace {

using planner::EdgeValidator;
using planner::Graph;

struct Fixture {
  explicit Fixture(std::vector<Box> boxes) {
    problem.bounds = {{-1.0, 1.0}, {-1.0, 1.0}};
    problem.start = {-0.9, -0.9};
    problem.goal = {0.9, 0.9};
    problem.boxes = std::move(boxes);
    problem.resolution = 1e-3;  // step 1e-3 * sqrt(8)
    setup = makeSetup(problem);
    graph = std::make_unique<Graph>(setup.si);
    validator = std::make_unique<EdgeValidator>(setup.si, *graph);
  }
  planner::VertexId add(double x, double y) {
    ompl::base::ScopedState<> s(setup.si);
    s[0] = x;
    s[1] = y;
    return graph->add(s.get());
  }
  std::uint64_t states() const { return validator->counters().stateChecks; }
  Problem problem;
  ProblemSetup setup;
  std::unique_ptr<Graph> graph;
  std::unique_ptr<EdgeValidator> validator;
};

TEST(EdgeValidator, SparseLevelsAreNestedAndFullCheckReusesThem) {
  Fixture f({});
  const auto a = f.add(-0.5, 0.0), b = f.add(0.5, 0.0);
  const auto segments = f.setup.si->getStateSpace()->validSegmentCount(
      f.graph->operator[](a).state, f.graph->operator[](b).state);
  ASSERT_GT(segments, 100u);
  EXPECT_TRUE(f.validator->sparseValid(a, b, 1));
  EXPECT_EQ(f.states(), 1u);  // the midpoint
  EXPECT_TRUE(f.validator->sparseValid(a, b, 3));
  EXPECT_EQ(f.states(), 3u);  // plus 1/4 and 3/4
  EXPECT_TRUE(f.validator->sparseValid(a, b, 7));
  EXPECT_EQ(f.states(), 7u);
  EXPECT_TRUE(f.validator->sparseValid(a, b, 3));  // a lower level costs nothing
  EXPECT_EQ(f.states(), 7u);
  EXPECT_DOUBLE_EQ(f.validator->effort(a, b), static_cast<double>(segments - 1) - 7.0);
  EXPECT_TRUE(f.validator->fullValid(a, b));
  // The full check rounds the segments up to a multiple of 8 and skips the 7 done.
  const std::uint64_t rounded = (segments + 7) / 8 * 8;
  EXPECT_EQ(f.states(), rounded - 1);
  EXPECT_TRUE(f.validator->knownValid(a, b));
  EXPECT_DOUBLE_EQ(f.validator->effort(a, b), 0.0);
  EXPECT_TRUE(f.validator->fullValid(b, a));  // undirected record, no new checks
  EXPECT_EQ(f.states(), rounded - 1);
}

TEST(EdgeValidator, FindsThinObstaclesThatSparseChecksMiss) {
  // A thin wall off the sparse points: sparse levels 1 and 3 pass, the full check fails.
  Fixture f({{{0.1, 0.0}, {0.01, 0.5}}});
  const auto a = f.add(-0.5, 0.0), b = f.add(0.5, 0.0);
  EXPECT_TRUE(f.validator->sparseValid(a, b, 1));
  EXPECT_TRUE(f.validator->sparseValid(a, b, 3));
  EXPECT_FALSE(f.validator->fullValid(a, b));
  EXPECT_TRUE(f.validator->knownInvalid(a, b));
  EXPECT_FALSE(f.validator->sparseValid(a, b, 1));  // known invalid from now on
  EXPECT_TRUE(std::isinf(f.validator->effort(a, b)));
}

TEST(EdgeValidator, VeryHighSparseLevelsFallBackToFullChecks) {
  Fixture f({{{0.1, 0.0}, {0.01, 0.5}}});
  const auto a = f.add(-0.5, 0.0), b = f.add(0.5, 0.0);
  EXPECT_FALSE(f.validator->sparseValid(a, b, (1u << 30) - 1));
  const auto c = f.add(-0.5, 0.6), d = f.add(0.5, 0.6);
  EXPECT_TRUE(f.validator->sparseValid(c, d, std::numeric_limits<std::uint32_t>::max()));
  EXPECT_TRUE(f.validator->knownValid(c, d));
}

}  // namespace
}  // namespace jitstar
