// Expansion sampling: a goal at the closed end of a narrow corridor has no valid edge to
// uniform samples; the reverse search stalls at the goal until expansion samples lead it
// out along the corridor.
#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>

#include <cmath>
#include <functional>
#include <limits>
#include <queue>
#include <stdexcept>

#include "PlannerHarness.h"
#include "PlannerInternals.h"
#include "jitstar/Problem.h"
#include "support/PathAssertions.h"

namespace jitstar {
namespace {

using planner::graph::VertexId;

/** R^n, bounds [-1, 1]^n, the goal at the closed end of a straight corridor along x0
 *  (interior x0 in [-half, length], |x_i| < half for the other axes, walls `wall` thick,
 *  open at x0 = length); the start outside, near a corner. */
Problem corridorProblem(std::size_t n, double half = 0.05, double length = 0.4,
                        double wall = 0.05) {
  Problem p;
  p.bounds.assign(n, {-1.0, 1.0});
  p.start.assign(n, -0.8);
  p.goal.assign(n, 0.0);
  p.resolution = 1e-3;
  const double outer = half + wall;
  Box cap;  // behind the goal
  cap.center.assign(n, 0.0);
  cap.widths.assign(n, 2.0 * outer);
  cap.center[0] = -half - 0.5 * wall;
  cap.widths[0] = wall;
  p.boxes.push_back(cap);
  for (std::size_t axis = 1; axis < n; ++axis) {
    for (const double sign : {-1.0, 1.0}) {
      Box side;
      side.center.assign(n, 0.0);
      side.widths.assign(n, 2.0 * outer);
      side.center[0] = 0.5 * (length - outer);
      side.widths[0] = length + outer;
      side.center[axis] = sign * (half + 0.5 * wall);
      side.widths[axis] = wall;
      p.boxes.push_back(side);
    }
  }
  p.validate();
  return p;
}

TEST(ExpansionSampling, TheCorridorIsClosedButAtItsMouth) {
  const Problem p = corridorProblem(6);
  std::vector<double> x(6, 0.0);
  x[0] = 0.3;  // inside
  EXPECT_TRUE(p.isValid(x.data()));
  x[1] = 0.07;  // in a side wall
  EXPECT_FALSE(p.isValid(x.data()));
  x[1] = 0.0;
  x[0] = -0.07;  // in the cap
  EXPECT_FALSE(p.isValid(x.data()));
  x[0] = 0.45;  // beyond the mouth
  x[2] = 0.5;
  EXPECT_TRUE(p.isValid(x.data()));
}

TEST(ExpansionSampling, LeadsTheReverseSearchOutOfAGoalPocket) {
  const Problem problem = corridorProblem(6);
  constexpr unsigned int kIterations = 150000;
  for (const std::uint32_t seed : {1u, 2u, 3u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    // The pocket is what is tested; 100 shortcut attempts keep the iterations after the
    // first solution cheap.
    const auto with =
        testing::solve(problem, kIterations, seed, [](JITstar& p) { p.setShortcutAttempts(100); });
    ASSERT_EQ(with.status, ompl::base::PlannerStatus::EXACT_SOLUTION)
        << with.stats.batches << " batches " << with.stats.stalledBatches << " stalled "
        << with.stats.expansionSamples << " expansion samples " << with.stats.vertices
        << " vertices " << with.stats.edgeCollisionChecks << " edges";
    // The path leaves the corridor at its mouth, next to the walls' end faces: it may
    // clip a corner between two check points, which the exact re-validation rejects.
    EXPECT_TRUE(testing::validAtResolution(problem, with.path));
    double length = 0.0;
    for (std::size_t i = 1; i < with.path.size(); ++i) {
      double d2 = 0.0;
      for (std::size_t k = 0; k < with.path[i].size(); ++k)
        d2 += (with.path[i][k] - with.path[i - 1][k]) * (with.path[i][k] - with.path[i - 1][k]);
      length += std::sqrt(d2);
    }
    EXPECT_NEAR(length, with.cost, 1e-9);
    EXPECT_GT(with.stats.stalledBatches, 0u);
    EXPECT_GT(with.stats.expansionSamples, 0u);

    // Without it, as many samples end at the goal: uniform samples never see into the
    // corridor.
    auto setup = makeSetup(problem);
    JITstar without(setup.si);
    without.setSeed(seed);
    without.setExpansionFraction(0.0);
    without.setProblemDefinition(setup.pdef);
    without.setup();
    const auto status = without.solve(ompl::base::PlannerTerminationCondition(
        [&] { return without.statistics().samples >= with.stats.samples; }));
    EXPECT_NE(status, ompl::base::PlannerStatus::EXACT_SOLUTION);
    EXPECT_GE(without.statistics().samples, with.stats.samples);
    EXPECT_EQ(without.statistics().stalledBatches, 0u);
    EXPECT_EQ(without.statistics().expansionSamples, 0u);
  }
}

/** R^n that counts the states it has handed out and not yet taken back. */
class CountingSpace : public ompl::base::RealVectorStateSpace {
 public:
  using RealVectorStateSpace::RealVectorStateSpace;
  ompl::base::State* allocState() const override {
    ++live;
    return RealVectorStateSpace::allocState();
  }
  void freeState(ompl::base::State* s) const override {
    --live;
    RealVectorStateSpace::freeState(s);
  }
  mutable long live{0};
};

TEST(ExpansionSampling, AThrowingValidityCheckerLeaksNoState) {
  const Problem problem = corridorProblem(3);
  auto space = std::make_shared<CountingSpace>(3);
  ompl::base::RealVectorBounds bounds(3);
  bounds.setLow(-1.0);
  bounds.setHigh(1.0);
  space->setBounds(bounds);
  auto si = std::make_shared<ompl::base::SpaceInformation>(space);
  bool armed = false;
  si->setStateValidityChecker([&](const ompl::base::State* s) {
    if (armed) throw std::runtime_error("validity checker failed");
    return problem.isValid(s->as<ompl::base::RealVectorStateSpace::StateType>()->values);
  });
  si->setStateValidityCheckingResolution(problem.resolution);
  si->setup();
  auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
  {
    ompl::base::ScopedState<> start(si), goal(si);
    for (unsigned int d = 0; d < 3; ++d) {
      start[d] = problem.start[d];
      goal[d] = problem.goal[d];
    }
    pdef->setStartAndGoalStates(start, goal);
  }
  pdef->setOptimizationObjective(std::make_shared<ompl::base::PathLengthOptimizationObjective>(si));
  const long before = space->live;
  {
    JITstar planner(si);
    planner.setSeed(1);
    planner.setProblemDefinition(pdef);
    planner.setup();
    JITstar::Impl::TestAccess impl(planner);
    ASSERT_TRUE(impl.started());
    impl.graph().startBatch(impl.informedMeasure());
    impl.restartReverseSearch();
    // The first expansion sample's collision check throws.
    armed = true;
    EXPECT_THROW(impl.sampleExpansion(10), std::runtime_error);
    armed = false;
  }
  EXPECT_EQ(space->live, before);
}

TEST(ExpansionSampling, AnOpenProblemNeverStalls) {
  // Straight line from start to goal: the first batch's reverse search reaches the start.
  Problem p;
  p.bounds.assign(4, {0.0, 1.0});
  p.start.assign(4, 0.1);
  p.goal.assign(4, 0.9);
  const auto run = testing::solve(p, 2000, 5);
  ASSERT_EQ(run.status, ompl::base::PlannerStatus::EXACT_SOLUTION);
  EXPECT_EQ(run.stats.expansionSamples, 0u);
}

TEST(ExpansionSampling, PatientBatchesGiveTheReverseTreeItsShare) {
  // In the corridor nearly every step from the reverse tree collides. With a few draws
  // per sample, the steps from the start (which rarely collide) fill most of a batch;
  // patient batches draw until the tree has its share, and at most a tenth of their
  // expansion samples (rounded up) come from the start.
  const Problem problem = corridorProblem(6);
  for (const std::uint32_t seed : {1u, 2u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const auto impatient =
        testing::solve(problem, 3000, seed, [](JITstar& p) { p.setExpansionPatience(0); });
    const auto patient =
        testing::solve(problem, 3000, seed, [](JITstar& p) { p.setExpansionPatience(1); });
    ASSERT_GT(impatient.stats.stalledBatches, 10u);
    ASSERT_GT(patient.stats.stalledBatches, 10u);
    const auto fromTree = [](const testing::PlanRun& r) {
      return static_cast<double>(r.stats.expansionSamples - r.stats.startExpansionSamples) /
             static_cast<double>(r.stats.stalledBatches);
    };
    // Impatient: most expansion samples are the start's.
    EXPECT_GT(2 * impatient.stats.startExpansionSamples, impatient.stats.expansionSamples);
    // Patient from the second stalled batch on: a tenth (plus one per batch for the
    // rounding, plus the 18 expansion samples of the first, impatient, batch of 35).
    EXPECT_LE(static_cast<double>(patient.stats.startExpansionSamples),
              0.1 * static_cast<double>(patient.stats.expansionSamples) +
                  static_cast<double>(patient.stats.stalledBatches) + 18.0);
    // The reverse tree gets more samples per batch: 1.9x on both seeds (more than 2x while
    // every centre candidate was drawn on its own, which grew the tree of an impatient
    // batch more slowly).
    EXPECT_GT(fromTree(patient), 1.5 * fromTree(impatient));
  }
}

TEST(ExpansionSampling, TheFractionIsAParameterInZeroToOne) {
  const Problem problem = corridorProblem(3);
  auto setup = makeSetup(problem);
  JITstar planner(setup.si);
  EXPECT_DOUBLE_EQ(planner.getExpansionFraction(), 0.5);
  EXPECT_TRUE(planner.params().setParam("expansion_fraction", "0.25"));
  EXPECT_DOUBLE_EQ(planner.getExpansionFraction(), 0.25);
  EXPECT_THROW(planner.setExpansionFraction(-0.1), ompl::Exception);
  EXPECT_THROW(planner.setExpansionFraction(1.5), ompl::Exception);
  EXPECT_DOUBLE_EQ(planner.getExpansionFraction(), 0.25);
}

/** The costs-to-go of a finished reverse search, found independently: Dijkstra from the
 *  goals over the graph's directed neighbourhood edges (v -> n for n in N(v), as the
 *  reverse search expands them) that pass the sparse check at `level`, each costing the
 *  straight-line heuristic, as the lazy reverse search prices them. */
std::vector<double> referenceCostsToGo(JITstar::Impl::TestAccess& impl, std::uint32_t level) {
  auto& graph = impl.graph();
  std::size_t size = 0;
  for (VertexId id : graph.ids()) size = std::max<std::size_t>(size, id + 1);
  std::vector<double> dist(size, std::numeric_limits<double>::infinity());
  using Entry = std::pair<double, VertexId>;
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
  for (VertexId goal : impl.goals()) {
    dist[goal] = 0.0;
    open.emplace(0.0, goal);
  }
  while (!open.empty()) {
    const auto [d, v] = open.top();
    open.pop();
    if (d > dist[v]) continue;
    const std::vector<VertexId> around = graph.neighbours(v);
    for (VertexId n : around) {
      if (graph[n].isGoal) continue;
      const double through = d + impl.costHeuristic(v, n);
      if (through >= dist[n] || !impl.validator().sparseValid(v, n, level)) continue;
      dist[n] = through;
      open.emplace(through, n);
    }
  }
  return dist;
}

TEST(StalledBatches, AResumedReverseSearchFindsEveryPathOfAFreshOne) {
  // While the reverse search cannot leave the pocket, every batch goes on with the tree
  // of the last one. Each finished search must hold, for every vertex, a cost-to-go no
  // dearer than a restart over the batch's graph would find (the reference), and no
  // cheaper than the vertex's path of reverse parents, every edge of which passes the
  // sparse check: a k-nearest graph can lose an edge when vertices are added, and the
  // tree keeps the path it found (the forward search may use tree edges too).
  const Problem problem = corridorProblem(6);
  auto setup = makeSetup(problem);
  for (const std::uint32_t seed : {1u, 2u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    JITstar planner(setup.si);
    planner.setSeed(seed);
    planner.setProblemDefinition(setup.pdef);
    planner.setup();
    JITstar::Impl::TestAccess impl(planner);
    ASSERT_TRUE(impl.started());
    std::size_t compared = 0, cheaper = 0;
    for (std::uint64_t batch = 1; batch <= 12 && !impl.hasExactSolution(); ++batch) {
      while (impl.statistics().batches < batch || impl.continueReverseSearch()) impl.iterate();
      if (impl.hasExactSolution() || impl.reverseValid(impl.start())) break;
      const std::uint32_t level = impl.sparseLevel();
      const auto reference = referenceCostsToGo(impl, level);
      for (VertexId id : impl.graph().ids()) {
        const double h = impl.h(id);
        const double tolerance = 1e-9 * (1.0 + (std::isinf(h) ? 0.0 : h));
        if (!std::isinf(reference[id])) {
          EXPECT_LE(h, reference[id] + tolerance) << "vertex " << id << ", batch " << batch;
          ++compared;
          if (h < reference[id] - tolerance) ++cheaper;
        }
        if (std::isinf(h)) continue;
        double along = 0.0;
        std::size_t steps = 0;
        VertexId v = id;
        while (!impl.graph()[v].isGoal && steps++ < impl.graph().size()) {
          const VertexId parent = impl.graph()[v].reverseParent;
          ASSERT_TRUE(impl.reverseValid(parent)) << "vertex " << id << ", batch " << batch;
          EXPECT_TRUE(impl.validator().sparseValid(parent, v, level));
          along += impl.costHeuristic(parent, v);
          v = parent;
        }
        ASSERT_TRUE(impl.graph()[v].isGoal) << "vertex " << id << ", batch " << batch;
        EXPECT_GE(h, along - tolerance) << "vertex " << id << ", batch " << batch;
      }
    }
    const auto stats = impl.statistics();
    EXPECT_GT(stats.reverseResumes, 2u) << stats.batches << " batches";
    EXPECT_GT(compared, 100u);
    // Lost edges are the exception: most vertices have exactly a restart's cost-to-go.
    EXPECT_LT(cheaper * 2, compared);
  }
}

TEST(StalledBatches, ResumingAndRestartingBothLeaveThePocket) {
  const Problem problem = corridorProblem(6);
  for (const std::uint32_t seed : {1u, 2u, 3u}) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    // The pocket is what is tested; 100 shortcut attempts keep the 150,000 iterations
    // after the first solution cheap.
    const auto resumed =
        testing::solve(problem, 150000, seed, [](JITstar& p) { p.setShortcutAttempts(100); });
    const auto restarted = testing::solve(problem, 150000, seed, [](JITstar& p) {
      p.setResumeReverseSearch(false);
      p.setShortcutAttempts(100);
    });
    for (const auto* run : {&resumed, &restarted}) {
      ASSERT_EQ(run->status, ompl::base::PlannerStatus::EXACT_SOLUTION);
      EXPECT_TRUE(testing::validAtResolution(problem, run->path));
    }
    EXPECT_GT(resumed.stats.reverseResumes, 0u);
    EXPECT_LT(resumed.stats.reverseRestarts, resumed.stats.batches);
    EXPECT_EQ(restarted.stats.reverseResumes, 0u);
    EXPECT_GE(restarted.stats.reverseRestarts, restarted.stats.batches);
  }
}

/** The samples of each batch (all new ones but JIT Edge's and JIT Sample's) until a
 *  solution or `count` batches, and whether each was stalled. */
std::vector<std::pair<std::uint64_t, bool>> batchSizes(JITstar& planner, std::size_t count) {
  JITstar::Impl::TestAccess impl(planner);
  std::vector<std::pair<std::uint64_t, bool>> sizes;
  if (!impl.started()) return sizes;
  auto before = impl.statistics();
  while (sizes.size() < count && !impl.hasExactSolution()) {
    impl.iterate();
    const auto now = impl.statistics();
    if (now.batches == before.batches) continue;
    const std::uint64_t jit =
        (now.jitSamples - before.jitSamples) + (now.jitEdgeSurrogates - before.jitEdgeSurrogates);
    sizes.emplace_back(now.samples - before.samples - jit,
                       now.stalledBatches > before.stalledBatches);
    before = now;
  }
  return sizes;
}

/** The batch sizes on the corridor problem of a planner with batches of 100 and a growth
 *  of 4 before the first solution, after `configure`. */
std::vector<std::pair<std::uint64_t, bool>> corridorBatchSizes(
    const std::function<void(JITstar&)>& configure, std::size_t count) {
  const Problem problem = corridorProblem(6);
  auto setup = makeSetup(problem);
  JITstar planner(setup.si);
  planner.setSeed(1);
  planner.setBatchSize(100);
  planner.setBatchGrowthBeforeSolution(4.0);
  configure(planner);
  planner.setProblemDefinition(setup.pdef);
  planner.setup();
  return batchSizes(planner, count);
}

TEST(StalledBatches, BatchesBeforeTheFirstSolutionGrowFromTheirOwnSize) {
  // The first batch is never stalled (batch_size); stalled ones take 10, 40 and then
  // batch_size samples (the cap), for good: 4^16 stalled batches later the size would
  // leave any integer's range if it kept growing.
  const auto sizes = corridorBatchSizes([](JITstar& p) { p.setBatchSizeBeforeSolution(10); }, 24);
  std::vector<std::pair<std::uint64_t, bool>> expected = {{100, false}, {10, true}, {40, true}};
  expected.resize(24, {100, true});
  ASSERT_EQ(sizes.size(), expected.size()) << "solved after " << sizes.size() << " batches";
  EXPECT_EQ(sizes, expected);
}

TEST(FirstBatches, TheFirstBatchAndLaterOnesBeforeASolutionGrowFromFirstBatchSize) {
  // Without expansion sampling no batch is stalled: 10, 40, then batch_size.
  const auto sizes = corridorBatchSizes(
      [](JITstar& p) {
        p.setFirstBatchSize(10);
        p.setExpansionFraction(0.0);
      },
      6);
  ASSERT_EQ(sizes.size(), 6u) << "solved after " << sizes.size() << " batches";
  const std::vector<std::pair<std::uint64_t, bool>> expected = {
      {10, false}, {40, false}, {100, false}, {100, false}, {100, false}, {100, false}};
  EXPECT_EQ(sizes, expected);
}

TEST(FirstBatches, StalledBatchesKeepTheirOwnSchedule) {
  // The first batch is never stalled (first_batch_size); the stalled ones that follow
  // take 20, 80, then batch_size, as without first_batch_size.
  const auto sizes = corridorBatchSizes(
      [](JITstar& p) {
        p.setFirstBatchSize(10);
        p.setBatchSizeBeforeSolution(20);
      },
      5);
  ASSERT_EQ(sizes.size(), 5u) << "solved after " << sizes.size() << " batches";
  const std::vector<std::pair<std::uint64_t, bool>> expected = {
      {10, false}, {20, true}, {80, true}, {100, true}, {100, true}};
  EXPECT_EQ(sizes, expected);
}

TEST(FirstBatches, ZeroIsBatchSizeAndTheParameterIsDeclared) {
  const Problem problem = corridorProblem(6);
  auto setup = makeSetup(problem);
  JITstar planner(setup.si);
  EXPECT_EQ(planner.getFirstBatchSize(), 0u);
  planner.params().setParam("first_batch_size", "25");
  EXPECT_EQ(planner.getFirstBatchSize(), 25u);
  planner.params().setParam("first_batch_size", "0");
  planner.setSeed(1);
  planner.setBatchSize(60);
  planner.setProblemDefinition(setup.pdef);
  planner.setup();
  const auto sizes = batchSizes(planner, 1);
  ASSERT_EQ(sizes.size(), 1u);
  EXPECT_EQ(sizes.front().first, 60u);
}

TEST(StalledBatches, TheGrowthIsAtLeastOne) {
  const Problem problem = corridorProblem(3);
  auto setup = makeSetup(problem);
  JITstar planner(setup.si);
  EXPECT_THROW(planner.setBatchGrowthBeforeSolution(0.9), ompl::Exception);
  EXPECT_THROW(planner.setBatchGrowthBeforeSolution(std::nan("")), ompl::Exception);
  planner.params().setParam("batch_growth_before_solution", "1.5");
  EXPECT_EQ(planner.getBatchGrowthBeforeSolution(), 1.5);
  planner.params().setParam("batch_size_before_solution", "40");
  EXPECT_EQ(planner.getBatchSizeBeforeSolution(), 40u);
  planner.params().setParam("resume_reverse_search", "0");
  EXPECT_FALSE(planner.getResumeReverseSearch());
}

}  // namespace
}  // namespace jitstar
