// Edge checks: nested sparse levels reuse their points, full checks reuse sparse ones,
// records make repeated checks free, and blocked edges are found at every level.
#include "graph/EdgeValidator.h"

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>

#include <cmath>
#include <numeric>
#include <random>

#include "PlannerHarness.h"
#include "graph/Graph.h"
#include "jitstar/BatchValidity.h"
#include "jitstar/MotionCertification.h"
#include "jitstar/Problem.h"

namespace jitstar {
namespace {

using planner::graph::EdgeValidator;
using planner::graph::Graph;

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
  planner::graph::VertexId add(double x, double y) {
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

/** The box checker as a BatchValidityChecker of a given width: each group's verdict from
 *  isValid of its states, every group and every state recorded. */
class RecordingBatchChecker : public ompl::base::StateValidityChecker, public BatchValidityChecker {
 public:
  RecordingBatchChecker(const ompl::base::SpaceInformationPtr& si,
                        ompl::base::StateValidityCheckerPtr inner, std::size_t width)
      : ompl::base::StateValidityChecker(si), inner_(std::move(inner)), width_(width) {}
  bool isValid(const ompl::base::State* s) const override {
    ++singles;
    return inner_->isValid(s);
  }
  std::size_t batchWidth() const override { return width_; }
  bool allValid(const ompl::base::State* const* states, std::size_t count) const override {
    EXPECT_GE(count, 1u);
    EXPECT_LE(count, width_);
    ++groups;
    grouped += count;
    bool all = true;
    for (std::size_t i = 0; i < count; ++i) all = all && inner_->isValid(states[i]);
    return all;
  }
  mutable std::uint64_t singles{0}, groups{0}, grouped{0};

 private:
  ompl::base::StateValidityCheckerPtr inner_;
  std::size_t width_;
};

TEST(EdgeValidator, ChecksEdgesInGroupsOfTheCheckersBatchWidthWithTheSameVerdicts) {
  // The same edges through the box checker one state at a time and through a batch
  // checker of width 8: the same verdicts, the same points counted, and the batch
  // checker saw only groups.
  const std::vector<Box> boxes = {{{0.0, -0.35}, {0.2, 1.3}}, {{0.31, 0.49}, {0.02, 1.02}}};
  Fixture plain(boxes), batched(boxes);
  auto recorder = std::make_shared<RecordingBatchChecker>(
      batched.setup.si, batched.setup.si->getStateValidityChecker(), 8);
  batched.setup.si->setStateValidityChecker(recorder);
  std::mt19937 rng(5);
  std::uniform_real_distribution<> u(-0.95, 0.95);
  int valid = 0;
  for (int k = 0; k < 300; ++k) {
    const double x0 = u(rng), y0 = u(rng), x1 = u(rng), y1 = u(rng);
    const auto a = plain.add(x0, y0), b = plain.add(x1, y1);
    const auto c = batched.add(x0, y0), d = batched.add(x1, y1);
    const std::uint32_t level = static_cast<std::uint32_t>(k % 4) * 5;
    if (level > 0) {
      ASSERT_EQ(plain.validator->sparseValid(a, b, level),
                batched.validator->sparseValid(c, d, level))
          << k;
    }
    const bool full = plain.validator->fullValid(a, b);
    ASSERT_EQ(batched.validator->fullValid(c, d), full) << k;
    valid += full ? 1 : 0;
    const auto* sa = plain.graph->operator[](a).state;
    const auto* sb = plain.graph->operator[](b).state;
    ASSERT_EQ(batched.validator->motionValid(sa, sb), plain.validator->motionValid(sa, sb)) << k;
  }
  EXPECT_GT(valid, 30);
  EXPECT_LT(valid, 270);
  EXPECT_EQ(recorder->singles, 0u);
  EXPECT_GT(recorder->groups, 300u);
  EXPECT_EQ(recorder->grouped, batched.states());
  // Groups stop at the first invalid one: never more points than one at a time checks,
  // plus at most a group's width less one per edge check.
  EXPECT_GE(batched.states(), plain.states());
  EXPECT_LE(batched.states(), plain.states() + 7 * batched.validator->counters().edgeChecks);
}

TEST(EdgeValidator, APlannerWithABatchCheckerFindsTheSamePaths) {
  // JIT* on RR R^8 through a width-4 batch checker and through the plain box checker:
  // the same path, point by point, after the same iterations.
  const Problem problem = makeRandomRectangles(8, 1);
  // Without shortcutting: its motions are certified by the box checker's clearance, which
  // the recording checker does not pass on.
  const auto plain = testing::solve(problem, 3000, 3, [](JITstar& p) { p.setShortcutAttempts(0); });
  auto setup = makeSetup(problem);
  auto recorder =
      std::make_shared<RecordingBatchChecker>(setup.si, setup.si->getStateValidityChecker(), 4);
  setup.si->setStateValidityChecker(recorder);
  JITstar planner(setup.si);
  planner.setSeed(3);
  planner.setShortcutAttempts(0);
  planner.setProblemDefinition(setup.pdef);
  planner.setup();
  const auto status = planner.solve(ompl::base::IterationTerminationCondition(3000));
  const auto batched = testing::collect(planner, setup, status, problem.dimension());
  ASSERT_EQ(plain.status, ompl::base::PlannerStatus::EXACT_SOLUTION);
  ASSERT_EQ(batched.status, ompl::base::PlannerStatus::EXACT_SOLUTION);
  EXPECT_EQ(batched.path, plain.path);
  EXPECT_EQ(batched.cost, plain.cost);
  EXPECT_GT(recorder->groups, 0u);
}

/** A motion validator that knows a wall the state checker does not: x = 0 for y < 0.5,
 *  infinitely thin, so that no state lies in it and only motions can cross it. It
 *  certifies motions (or claims not to, for the counter-test). */
class HiddenWallValidator : public ompl::base::MotionValidator, public CertifyingMotionValidator {
 public:
  HiddenWallValidator(const ompl::base::SpaceInformationPtr& si, bool certifies)
      : ompl::base::MotionValidator(si), certifies_(certifies) {}
  static bool crosses(const double* a, const double* b) {
    if ((a[0] < 0.0) == (b[0] < 0.0)) return false;
    const double t = a[0] / (a[0] - b[0]);
    return a[1] + t * (b[1] - a[1]) < 0.5;
  }
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2) const override {
    ++calls;
    const double* a = s1->as<ompl::base::RealVectorStateSpace::StateType>()->values;
    const double* b = s2->as<ompl::base::RealVectorStateSpace::StateType>()->values;
    return si_->isValid(s2) && !crosses(a, b);
  }
  bool checkMotion(const ompl::base::State* s1, const ompl::base::State* s2,
                   std::pair<ompl::base::State*, double>& last) const override {
    last.second = 0.0;
    return checkMotion(s1, s2);
  }
  bool certifiesMotions() const override { return certifies_; }
  mutable std::uint64_t calls{0};

 private:
  bool certifies_;
};

TEST(EdgeValidator, JitStarAcceptsEveryMotionThroughACertifyingMotionValidator) {
  // JIT* (with shortcutting, whose box-problem motions the clearance certificate would
  // otherwise accept) on an empty square (the reverse search's sparse state checks never
  // see the wall, so the forward search's refusals must lead it round: 20,000 iterations): with a
  // certifying validator every segment of its path avoids the wall only that validator knows; with
  // one that does not certify, JIT* checks states itself and goes straight through it.
  Problem problem;
  problem.bounds = {{-1.0, 1.0}, {-1.0, 1.0}};
  problem.start = {-0.9, -0.9};
  problem.goal = {0.9, -0.9};
  problem.resolution = 1e-3;
  for (const bool certifies : {true, false}) {
    auto setup = makeSetup(problem);
    auto wall = std::make_shared<HiddenWallValidator>(setup.si, certifies);
    setup.si->setMotionValidator(wall);
    JITstar planner(setup.si);
    planner.setSeed(2);
    planner.setProblemDefinition(setup.pdef);
    planner.setup();
    const auto status = planner.solve(ompl::base::IterationTerminationCondition(20000));
    const auto run = testing::collect(planner, setup, status, 2);
    ASSERT_EQ(run.status, ompl::base::PlannerStatus::EXACT_SOLUTION) << certifies;
    std::size_t crossings = 0;
    for (std::size_t i = 0; i + 1 < run.path.size(); ++i) {
      crossings += HiddenWallValidator::crosses(run.path[i].data(), run.path[i + 1].data());
    }
    if (certifies) {
      EXPECT_EQ(crossings, 0u);
      EXPECT_GT(wall->calls, 0u);
      EXPECT_GT(run.cost, 2.0 * std::hypot(0.9, 1.4) - 1e-9);  // around the wall's end
    } else {
      EXPECT_EQ(crossings, 1u);
      EXPECT_NEAR(run.cost, 1.8, 1e-6);
    }
  }
}

}  // namespace
}  // namespace jitstar
