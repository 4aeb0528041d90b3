// JIT Edge on hand-made forward trees: the ancestor walk finds the straight shortcut in
// free space, places a valid surrogate on the tree edge when the ancestor is blocked, and
// never spends more than tau edge checks.
#include <gtest/gtest.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "PlannerInternals.h"
#include "jitstar/Problem.h"

namespace jitstar {
namespace {

using planner::graph::VertexId;

/** A 2-D problem whose forward tree is laid out by hand along a zig-zag chain. */
class JitEdgeTest : public ::testing::Test {
 protected:
  void build(const std::vector<Box>& boxes, const std::vector<std::vector<double>>& chain) {
    problem_.type = "custom";
    problem_.bounds = {{-1.0, 1.0}, {-1.0, 1.0}};
    problem_.start = chain.front();
    problem_.goal = chain.back();
    problem_.boxes = boxes;
    problem_.resolution = 1e-3;
    setup_ = makeSetup(problem_);
    planner_ = std::make_unique<JITstar>(setup_.si);
    planner_->setAncestorThreshold(tau_);
    planner_->setProblemDefinition(setup_.pdef);
    planner_->setup();
    impl_ = std::make_unique<JITstar::Impl::TestAccess>(*planner_);
    ASSERT_TRUE(impl_->started());
    impl_->restartForwardSearch();
    impl_->restartReverseSearch();
    // Lay the chain into the forward tree: start -> c1 -> ... -> c_{n-2}; the goal last.
    ids_ = {impl_->start()};
    ompl::base::ScopedState<> s(setup_.si);
    for (std::size_t i = 1; i + 1 < chain.size(); ++i) {
      for (std::size_t d = 0; d < 2; ++d) s[d] = chain[i][d];
      ids_.push_back(impl_->addVertex(s.get(), true));
      impl_->connectForward(ids_.back(), ids_[ids_.size() - 2],
                            impl_->cost(ids_[ids_.size() - 2], ids_.back()));
    }
    ids_.push_back(impl_->goal());
  }

  /** Connects the goal below the chain's last vertex and runs the walk. */
  std::uint64_t connectGoalAndWalk() {
    const VertexId s = ids_[ids_.size() - 2];
    const VertexId t = ids_.back();
    impl_->connectForward(t, s, impl_->cost(s, t));
    const auto before = impl_->validator().counters().edgeChecks;
    impl_->jitEdgeForward(s, t);
    return impl_->validator().counters().edgeChecks - before;
  }

  /** Runs the forward search until its queue is exhausted. */
  void drainForward() {
    for (int i = 0; i < 100000 && !impl_->forwardQueue().empty(); ++i)
      impl_->iterateForwardSearch();
  }

  unsigned int tau_{4};
  Problem problem_;
  ProblemSetup setup_;
  std::unique_ptr<JITstar> planner_;
  std::unique_ptr<JITstar::Impl::TestAccess> impl_;
  std::vector<VertexId> ids_;
};

TEST_F(JitEdgeTest, FreeChainYieldsTheStraightShortcut) {
  build({}, {{-0.8, 0.0}, {-0.4, 0.3}, {0.0, -0.3}, {0.4, 0.3}, {0.8, 0.0}});
  const VertexId goal = ids_.back();
  connectGoalAndWalk();
  // Every ancestor sees the goal; the start's edge is the best candidate.
  EXPECT_TRUE(impl_->forwardQueue().contains(ids_.front(), goal));
  EXPECT_TRUE(impl_->validator().knownValid(ids_.front(), goal));
  drainForward();
  EXPECT_EQ(impl_->graph()[goal].forwardParent, ids_.front());
  EXPECT_NEAR(impl_->g(goal), 1.6, 1e-12);
  EXPECT_DOUBLE_EQ(impl_->bestCost(), impl_->g(goal));
}

TEST_F(JitEdgeTest, BlockedAncestorGetsAValidSurrogateOnTheTreeEdge) {
  // The box hides the goal from the start, but not from points along (start, c1).
  build({{{-0.15, -0.45}, {0.3, 0.5}}}, {{-0.8, -0.6}, {-0.4, 0.3}, {0.8, 0.0}});
  const VertexId start = ids_[0], c1 = ids_[1], goal = ids_[2];
  ASSERT_FALSE(impl_->validator().fullValid(start, goal));
  const std::size_t before = impl_->graph().size();
  connectGoalAndWalk();
  ASSERT_EQ(impl_->graph().size(), before + 1);
  // Find the surrogate: the one new vertex, a child of the start on the edge (start, c1).
  VertexId surrogate = planner::graph::kNoVertex;
  for (VertexId id : impl_->graph().ids())
    if (impl_->graph()[id].isSurrogate) surrogate = id;
  ASSERT_NE(surrogate, planner::graph::kNoVertex);
  const auto& v = impl_->graph()[surrogate];
  EXPECT_EQ(v.forwardParent, start);
  const double along =
      impl_->graph().distance(start, surrogate) + impl_->graph().distance(surrogate, c1);
  EXPECT_NEAR(along, impl_->graph().distance(start, c1), 1e-12);  // on the tree edge
  EXPECT_TRUE(setup_.si->isValid(v.state));
  EXPECT_TRUE(impl_->forwardQueue().contains(surrogate, goal));
  // Independently of the planner's records: the surrogate sees the goal.
  const auto* a = v.state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
  const std::vector<std::vector<double>> bent{problem_.start, {a[0], a[1]}, problem_.goal};
  const PathCheck check = validatePath(problem_, bent);
  EXPECT_TRUE(check.valid) << check.reason;
  drainForward();
  EXPECT_EQ(impl_->graph()[goal].forwardParent, surrogate);
  EXPECT_LT(impl_->g(goal), impl_->graph().distance(start, c1) + impl_->graph().distance(c1, goal));
}

TEST_F(JitEdgeTest, NeverMoreThanTauChecksPerWalk) {
  tau_ = 2;
  std::vector<std::vector<double>> chain;
  for (int i = 0; i <= 10; ++i) chain.push_back({-0.9 + 0.18 * i, (i % 2 == 0) ? -0.2 : 0.2});
  build({}, chain);
  EXPECT_LE(connectGoalAndWalk(), tau_);
  tau_ = 0;
  build({}, chain);
  EXPECT_EQ(connectGoalAndWalk(), 0u);
}

TEST_F(JitEdgeTest, BlockedWalkSpendsAtMostTauChecks) {
  tau_ = 3;
  // A box blocks every ancestor; surrogate attempts count toward the budget too.
  build(
      {{{0.3, -0.3}, {0.1, 1.2}}},
      {{-0.8, -0.8}, {-0.6, 0.8}, {-0.4, -0.8}, {-0.2, 0.8}, {0.1, 0.75}, {0.5, 0.8}, {0.8, 0.0}});
  EXPECT_LE(connectGoalAndWalk(), tau_);
}

TEST_F(JitEdgeTest, AReverseSurrogateClaimsNoChecksOfItsOwnEdgeItDidNotMake) {
  // Reverse tree by hand: goal <- s <- t. The edge (goal, t) is blocked at its midpoint,
  // so the walk tries a surrogate p at the midpoint of the tree edge (goal, s), which sees
  // t. A sliver thinner than one checking step sits at the midpoint of (goal, p): only
  // that point of (goal, p)'s discretisation touches it. The sparse check of (goal, s)
  // never looked there; a record saying (goal, p) was sparse-checked would let the full
  // check skip exactly that point, and a path through p would collide.
  build({{{0.4, 0.3}, {0.1, 0.1}}, {{0.6, 0.0}, {0.0005, 0.02}}}, {{0.0, 0.6}, {0.8, 0.0}});
  const VertexId goal = impl_->goal();
  ompl::base::ScopedState<> x(setup_.si);
  x[0] = 0.0;
  x[1] = 0.0;
  const VertexId s = impl_->addVertex(x.get(), true);
  x[1] = 0.6;
  const VertexId t = impl_->addVertex(x.get(), true);
  impl_->setReverseParent(s, goal, impl_->costHeuristic(goal, s));
  impl_->setReverseParent(t, s, impl_->h(s) + impl_->costHeuristic(s, t));
  impl_->jitEdgeReverse(s, t);
  std::size_t surrogates = 0;
  for (VertexId id : impl_->graph().ids()) {
    if (!impl_->graph()[id].isSurrogate) continue;
    ++surrogates;
    const auto* v = impl_->graph()[id].state->as<ompl::base::RealVectorStateSpace::StateType>();
    const PathCheck independent =
        validatePath(problem_, {problem_.goal, {v->values[0], v->values[1]}}, 1e-9);
    EXPECT_FALSE(independent.valid);  // the sliver
    EXPECT_FALSE(impl_->reverseValid(id) && impl_->graph()[id].reverseParent == goal);
    EXPECT_FALSE(impl_->validator().fullValid(goal, id));
  }
  EXPECT_EQ(surrogates, 1u);
}

}  // namespace
}  // namespace jitstar
