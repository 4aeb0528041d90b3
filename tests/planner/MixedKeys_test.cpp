// The stop rules of both searches under the motion-performance keys
// alpha C + (1 - alpha) D (alpha < 1): the queues are not ordered by cost bound, so a
// search may stop only when no queued edge can improve the solution, not when the top
// cannot. The hand-made graphs put an improving edge into a badly conditioned state behind
// a non-improving one; a search that stops by its top drops it.
#include <gtest/gtest.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

#include "PlannerInternals.h"
#include "jitstar/Problem.h"

namespace jitstar {
namespace {

using planner::graph::kInf;
using planner::graph::VertexId;
using planner::search::EdgeKey;
using planner::search::EdgeQueue;

// ---- EdgeQueue::minCostBound against a scan of every queued edge ----

TEST(EdgeQueueCostBound, TracksTheSmallestBoundThroughPushUpdatePopAndRekey) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0.0, 10.0);
  std::uniform_int_distribution<VertexId> vertex(0, 30);
  EdgeQueue queue;
  queue.trackCostBound(true);
  std::map<std::pair<VertexId, VertexId>, EdgeKey> reference;
  const auto keyOf = [&](double primary, double bound) {
    EdgeKey k;
    k.primary = primary;
    k.secondary = 0.0;
    k.tertiary = 0.0;
    k.costBound = bound;
    return k;
  };
  for (int step = 0; step < 20000; ++step) {
    const int op = step % 7;
    if (op < 4 || reference.empty()) {  // push or update
      const VertexId s = vertex(rng), t = vertex(rng);
      const auto k = keyOf(u(rng), u(rng));
      queue.pushOrUpdate(s, t, k);
      reference[{s, t}] = k;
    } else if (op < 6) {  // pop: the top by key, whatever its bound
      const auto e = queue.pop();
      const auto it = reference.find({e.source, e.target});
      ASSERT_NE(it, reference.end());
      for (const auto& [edge, k] : reference) ASSERT_FALSE(k < it->second);
      reference.erase(it);
    } else if (step % 500 == 6) {  // re-key everything with new bounds
      std::map<std::pair<VertexId, VertexId>, EdgeKey> next;
      queue.rekeyAll([&](VertexId s, VertexId t) {
        const auto k = keyOf(u(rng), u(rng));
        next[{s, t}] = k;
        return k;
      });
      reference = next;
    }
    double smallest = kInf;
    for (const auto& [edge, k] : reference) smallest = std::min(smallest, k.costBound);
    ASSERT_EQ(queue.minCostBound(), smallest) << "step " << step;
    ASSERT_EQ(queue.size(), reference.size());
  }
  queue.clear();
  EXPECT_EQ(queue.minCostBound(), kInf);
}

TEST(EdgeQueueCostBound, WithoutTrackingTheTopsBound) {
  EdgeQueue queue;
  EdgeKey a;
  a.primary = 1.0;
  a.costBound = 5.0;
  EdgeKey b;
  b.primary = 2.0;
  b.costBound = 3.0;
  queue.pushOrUpdate(0, 1, a);
  queue.pushOrUpdate(0, 2, b);
  EXPECT_EQ(queue.minCostBound(), 5.0);
  queue.trackCostBound(true);
  EXPECT_EQ(queue.minCostBound(), 3.0);
}

// ---- The searches on a hand-made graph ----
//
// start S (-0.8, 0), goal G (0.8, 0), a wall on the straight line. A (0, 0.3) passes just
// above the wall (S-A-G about 1.71) but its penalty is 100; B (0, 0.8) is free of
// penalty and dearer (S-B-G about 2.26). With alpha = 0.5 the edge into A has the key
// 0.5 * 1.71 + 50, behind every edge into B.
class MixedKeysTest : public ::testing::Test {
 protected:
  void SetUp() override { build(true); }

  void build(bool admissibleStop) {
    problem_.type = "custom";
    problem_.bounds = {{-1.0, 1.0}, {-1.0, 1.0}};
    problem_.start = {-0.8, 0.0};
    problem_.goal = {0.8, 0.0};
    problem_.boxes = {Box{{0.0, -0.4}, {0.2, 1.2}}};  // x in [-0.1, 0.1], y in [-1, 0.2]
    problem_.resolution = 1e-3;
    setup_ = makeSetup(problem_);
    planner_ = std::make_unique<JITstar>(setup_.si);
    planner_->setAlpha(0.5);
    // The stop rules alone: no JIT Edge shortcuts or surrogates, no JIT samples, no
    // solution shortcuts.
    planner_->setUseJitEdge(false);
    planner_->setUseJitSample(false);
    planner_->setShortcutAttempts(0);
    planner_->setAdmissibleStop(admissibleStop);
    // The mixed keys from the start: these tests set a best cost by hand, without the
    // batch after a solution that would switch the hooks on.
    planner_->setMotionPerformanceAfterSolution(false);
    planner_->setStatePenalty([](const ompl::base::State* s) {
      const auto* v = s->as<ompl::base::RealVectorStateSpace::StateType>()->values;
      return std::hypot(v[0] - 0.0, v[1] - 0.3) < 0.05 ? 100.0 : 0.0;
    });
    planner_->setProblemDefinition(setup_.pdef);
    planner_->setup();
    impl_ = std::make_unique<JITstar::Impl::TestAccess>(*planner_);
    ASSERT_TRUE(impl_->started());
    ompl::base::ScopedState<> x(setup_.si);
    x[0] = 0.0;
    x[1] = 0.3;
    a_ = impl_->addVertex(x.get(), true);
    x[1] = 0.8;
    b_ = impl_->addVertex(x.get(), true);
    viaA_ = impl_->cost(impl_->start(), a_) + impl_->cost(a_, impl_->goal());
    viaB_ = impl_->cost(impl_->start(), b_) + impl_->cost(b_, impl_->goal());
  }

  /** Runs the reverse search to exhaustion (exact cost-to-go of every vertex). */
  void drainReverse() {
    impl_->restartReverseSearch();
    for (int i = 0; i < 10000 && !impl_->reverseQueue().empty(); ++i) impl_->iterateReverseSearch();
  }

  Problem problem_;
  ProblemSetup setup_;
  std::unique_ptr<JITstar> planner_;
  std::unique_ptr<JITstar::Impl::TestAccess> impl_;
  VertexId a_{}, b_{};
  double viaA_{}, viaB_{};
};

TEST_F(MixedKeysTest, ForwardSearchFindsTheImprovingEdgeBehindTheTop) {
  ASSERT_LT(viaA_, viaB_);
  drainReverse();
  ASSERT_TRUE(impl_->reverseValid(a_));
  ASSERT_NEAR(impl_->h(impl_->start()), viaA_, 1e-12);
  // A solution through B is known; only the edges through A can improve it.
  impl_->setBestCost(viaB_);
  impl_->restartForwardSearch();
  impl_->setCostOrdered(true);
  ASSERT_FALSE(impl_->forwardQueue().empty());
  // The top is an edge into B, which cannot improve the solution.
  EXPECT_GE(impl_->forwardQueue().top().key.costBound, viaB_);
  EXPECT_LT(impl_->forwardQueue().minCostBound(), viaB_);
  EXPECT_TRUE(impl_->continueForwardSearch());
  for (int i = 0; i < 10000 && impl_->continueForwardSearch(); ++i) impl_->iterateForwardSearch();
  EXPECT_NEAR(impl_->bestCost(), viaA_, 1e-12);
  EXPECT_NEAR(impl_->g(impl_->goal()), viaA_, 1e-12);
}

TEST_F(MixedKeysTest, ThePapersRuleEndsTheForwardSearchAtTheTop) {
  build(false);
  drainReverse();
  impl_->setBestCost(viaB_);
  impl_->restartForwardSearch();
  impl_->setCostOrdered(true);
  ASSERT_FALSE(impl_->forwardQueue().empty());
  EXPECT_GE(impl_->forwardQueue().top().key.costBound, viaB_);
  EXPECT_FALSE(impl_->continueForwardSearch());
  EXPECT_EQ(impl_->bestCost(), viaB_);
}

TEST_F(MixedKeysTest, ReverseSearchReachesTheStartThroughThePenalisedState) {
  impl_->setBestCost(viaB_);
  impl_->restartReverseSearch();
  // The goal's edges: into the start (blocked by the wall), into B (cannot improve), into
  // A (can, with the largest key).
  for (int i = 0; i < 10000 && impl_->continueReverseSearch(); ++i) impl_->iterateReverseSearch();
  EXPECT_TRUE(impl_->reverseValid(a_));
  ASSERT_TRUE(impl_->reverseValid(impl_->start()));
  EXPECT_NEAR(impl_->h(impl_->start()), viaA_, 1e-12);
}

}  // namespace
}  // namespace jitstar
