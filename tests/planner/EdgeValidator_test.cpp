// Edge checks: nested sparse levels reuse their points, full checks reuse sparse ones,
// records make repeated checks free, and blocked edges are found at every level.
#include "graph/EdgeValidator.h"

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>

#include <numeric>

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
  // The full check visits OMPL's points i / segments and skips those that coincide with
  // the sparse points j / 8 (gcd(8, segments) - 1 of them).
  const std::uint64_t full = 7 + (segments - 1) - (std::gcd<std::uint64_t>(8, segments) - 1);
  EXPECT_EQ(f.states(), full);
  EXPECT_TRUE(f.validator->knownValid(a, b));
  EXPECT_DOUBLE_EQ(f.validator->effort(a, b), 0.0);
  EXPECT_TRUE(f.validator->fullValid(b, a));  // undirected record, no new checks
  EXPECT_EQ(f.states(), full);
}

TEST(EdgeValidator, FullChecksVisitExactlyOmplsDiscretisationPoints) {
  // A wall thinner than the resolution around one discretisation point i / n of the
  // edge: a checker of the same resolution (OMPL's, or the re-validator) rejects the
  // edge, so the full check must visit that point too, with or without sparse checks.
  Fixture probe({});
  const auto pa = probe.add(-0.5, 0.0), pb = probe.add(0.5, 0.0);
  const auto n = probe.setup.si->getStateSpace()->validSegmentCount(
      probe.graph->operator[](pa).state, probe.graph->operator[](pb).state);
  ASSERT_GT(n, 100u);
  const double spacing = 1.0 / static_cast<double>(n);
  for (const std::uint64_t i : {std::uint64_t{3}, std::uint64_t{n / 3}, std::uint64_t{n - 2}}) {
    const double x = -0.5 + static_cast<double>(i) * spacing;
    Fixture f({{{x, 0.0}, {0.2 * spacing, 0.5}}});
    const auto a = f.add(-0.5, 0.0), b = f.add(0.5, 0.0);
    EXPECT_FALSE(f.validator->fullValid(a, b)) << "point " << i << " of " << n;
    Fixture g({{{x, 0.0}, {0.2 * spacing, 0.5}}});
    const auto c = g.add(-0.5, 0.0), d = g.add(0.5, 0.0);
    g.validator->sparseValid(c, d, 7);
    EXPECT_FALSE(g.validator->fullValid(c, d)) << "after sparse checks, point " << i;
  }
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
