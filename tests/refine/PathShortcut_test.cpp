// The solution shortcutter against an independent reference: exact segment-box tests and
// the analytic shortest path around a box in the plane.
#include "refine/PathShortcut.h"

#include <gtest/gtest.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/objectives/StateCostIntegralObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <vector>

#include "refine/ClearanceCertificate.h"

namespace ob = ompl::base;

namespace {

using Point = std::vector<double>;

/** The open box (lo, hi) in the plane. */
struct Box {
  Point lo, hi;
};

/** Exact test of the segment a-b against an open box (slab method): true when they meet. */
bool segmentHitsBox(const Point& a, const Point& b, const Box& box) {
  double t0 = 0.0, t1 = 1.0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    const double d = b[i] - a[i];
    if (std::abs(d) < 1e-15) {
      if (a[i] <= box.lo[i] || a[i] >= box.hi[i]) return false;
      continue;
    }
    double u = (box.lo[i] - a[i]) / d, v = (box.hi[i] - a[i]) / d;
    if (u > v) std::swap(u, v);
    t0 = std::max(t0, u);
    t1 = std::min(t1, v);
    if (!(t0 < t1)) return false;
  }
  return true;
}

/** R^n in [-20, 20]^n, every state valid (the tests' motion checks hold the obstacles). */
ob::SpaceInformationPtr freeSpace(unsigned int n) {
  auto space = std::make_shared<ob::RealVectorStateSpace>(n);
  space->setBounds(-20.0, 20.0);
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([](const ob::State*) { return true; });
  si->setup();
  return si;
}

class PathShortcutTest : public ::testing::Test {
 protected:
  void SetUp() override { si_ = freeSpace(2); }
  Point point(const ob::State* s) const {
    const auto* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
    return {v[0], v[1]};
  }
  std::vector<ob::State*> makePath(const std::vector<Point>& points) const {
    std::vector<ob::State*> path;
    for (const auto& p : points) {
      ob::State* s = si_->allocState();
      auto* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
      v[0] = p[0];
      v[1] = p[1];
      path.push_back(s);
    }
    return path;
  }
  void freePath(std::vector<ob::State*>& path) const {
    for (auto* s : path) si_->freeState(s);
    path.clear();
  }
  jitstar::planner::refine::PathShortcut shortcutter(const ob::OptimizationObjectivePtr& objective,
                                                     const Box& box) {
    return jitstar::planner::refine::PathShortcut(
        si_, objective,
        [this, box](const ob::State* a, const ob::State* b) {
          ++checks_;
          return !segmentHitsBox(point(a), point(b), box);
        },
        [](const ob::State*) { return true; });
  }
  ob::SpaceInformationPtr si_;
  unsigned int checks_{0};
};

TEST_F(PathShortcutTest, ConvergesToTheShortestPathAroundABox) {
  const Box box{{4.0, -1.0}, {6.0, 1.0}};
  // A zig-zag path over the box, as a random geometric graph would give.
  auto path = makePath(
      {{0, 0}, {1, 2}, {2, -0.5}, {3, 3}, {5, 1.5}, {5.5, 4}, {7, 1.2}, {8, -1}, {9, 2}, {10, 0}});
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si_);
  auto shortcut = shortcutter(objective, box);
  const double before = shortcut.cost(path);
  ompl::RNG rng(7);
  const unsigned int kept = shortcut.shorten(path, 3000, rng);
  EXPECT_GT(kept, 0u);
  const double after = shortcut.cost(path);
  // Over the box's upper corners: 2 sqrt(17) + 2.
  const double optimum = 2.0 * std::sqrt(17.0) + 2.0;
  EXPECT_LT(after, before);
  EXPECT_GE(after, optimum - 1e-9);
  EXPECT_LT(after, optimum * 1.01);
  // Endpoints fixed, every segment free (checked independently of the shortcutter).
  EXPECT_EQ(point(path.front()), (Point{0, 0}));
  EXPECT_EQ(point(path.back()), (Point{10, 0}));
  for (std::size_t i = 1; i < path.size(); ++i)
    EXPECT_FALSE(segmentHitsBox(point(path[i - 1]), point(path[i]), box)) << "segment " << i;
  freePath(path);
}

TEST_F(PathShortcutTest, IsRepeatableForASeed) {
  const Box box{{4.0, -1.0}, {6.0, 1.0}};
  const std::vector<Point> points = {{0, 0}, {2, 3}, {5, 2}, {8, 3}, {10, 0}};
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si_);
  auto shortcut = shortcutter(objective, box);
  std::vector<std::vector<Point>> results;
  for (int run = 0; run < 2; ++run) {
    auto path = makePath(points);
    ompl::RNG rng(3);
    shortcut.shorten(path, 200, rng);
    std::vector<Point> out;
    for (auto* s : path) out.push_back(point(s));
    results.push_back(out);
    freePath(path);
  }
  EXPECT_EQ(results[0], results[1]);
}

TEST_F(PathShortcutTest, NeverRaisesTheCostOfAnotherObjective) {
  // Cost of a state: high near the x axis, so the straight line is not the cheapest path.
  class Penalty : public ob::StateCostIntegralObjective {
   public:
    explicit Penalty(const ob::SpaceInformationPtr& si)
        : ob::StateCostIntegralObjective(si, true) {}
    ob::Cost stateCost(const ob::State* s) const override {
      const double y = s->as<ob::RealVectorStateSpace::StateType>()->values[1];
      return ob::Cost(1.0 + 10.0 * std::exp(-y * y));
    }
  };
  // The integral is evaluated at the space's resolution, so a segment costs a little
  // more or less than its two pieces: a shortcut that splits segments must count the
  // whole segments it replaces. One attempt at a time, every kept one checked.
  auto objective = std::make_shared<Penalty>(si_);
  si_->setStateValidityCheckingResolution(0.05);
  si_->setup();
  for (const double partialShare : {0.0, 0.5}) {
    jitstar::planner::refine::PathShortcut shortcut(
        si_, objective, [](const ob::State*, const ob::State*) { return true; },
        [](const ob::State*) { return true; }, partialShare);
    auto path = makePath({{0, 0}, {0, 3}, {5, 3.5}, {10, 3}, {10, 0}});
    double cost = shortcut.cost(path);
    const double start = cost;
    ompl::RNG rng(11);
    for (int round = 0; round < 400; ++round) {
      if (shortcut.shorten(path, 1, rng) == 0) continue;
      const double next = shortcut.cost(path);
      EXPECT_LT(next, cost) << "share " << partialShare << " round " << round;
      cost = next;
    }
    EXPECT_LT(cost, start);
    freePath(path);
  }
}

TEST_F(PathShortcutTest, LeavesAStraightOrBlockedPathAlone) {
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si_);
  const Box nothing{{100, 100}, {101, 101}};
  auto unblocked = shortcutter(objective, nothing);
  // A straight line with a waypoint in the middle cannot get shorter.
  auto straight = makePath({{0, 0}, {1, 0}, {2, 0}});
  ompl::RNG rng(5);
  EXPECT_EQ(unblocked.shorten(straight, 100, rng), 0u);
  EXPECT_EQ(straight.size(), 3u);
  freePath(straight);
  // Every motion blocked: shortcuts are tried, none is kept.
  unsigned int tried = 0;
  jitstar::planner::refine::PathShortcut blocked(
      si_, objective,
      [&tried](const ob::State*, const ob::State*) {
        ++tried;
        return false;
      },
      [](const ob::State*) { return true; });
  auto path = makePath({{0, 0}, {5, 11}, {10, 0}});
  EXPECT_EQ(blocked.shorten(path, 100, rng), 0u);
  EXPECT_GT(tried, 0u);
  ASSERT_EQ(path.size(), 3u);
  EXPECT_EQ(point(path[1]), (Point{5, 11}));
  freePath(path);
}

/** The Euclidean distance from a point to the closed box (0 inside it). */
double boxDistance(const Point& x, const Box& box) {
  double s = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double e = std::max({box.lo[i] - x[i], 0.0, x[i] - box.hi[i]});
    s += e * e;
  }
  return std::sqrt(s);
}

TEST_F(PathShortcutTest, CertifiedShortcutsNeverCutACornerThatDiscreteChecksMiss) {
  // Checks at discrete points (OMPL's motion validator at a coarse resolution) let a taut
  // shortcut cut the box's corner between two points; the clearance certificate does not.
  const Box box{{4.0, -1.0}, {6.0, 1.0}};
  si_->setStateValidityChecker([this, box](const ob::State* s) {
    const Point x = point(s);
    return !(x[0] >= box.lo[0] && x[0] <= box.hi[0] && x[1] >= box.lo[1] && x[1] <= box.hi[1]);
  });
  si_->setStateValidityCheckingResolution(0.01);
  si_->setup();
  auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si_);
  const auto stateValid = [this](const ob::State* s) { return si_->isValid(s); };
  jitstar::planner::refine::PathShortcut discrete(
      si_, objective,
      [this](const ob::State* a, const ob::State* b) { return si_->checkMotion(a, b); },
      stateValid);
  ob::State* scratch = si_->allocState();
  jitstar::planner::refine::CertificateLimits limits;
  limits.minClearance = 1e-9;
  limits.maxEvaluations = 100000;
  jitstar::planner::refine::PathShortcut certified(
      si_, objective,
      [&](const ob::State* a, const ob::State* b) {
        return jitstar::planner::refine::certifyMotion(
                   *si_, [&](const ob::State* s) { return boxDistance(point(s), box); }, a, b,
                   limits, scratch)
            .free;
      },
      stateValid);
  const std::vector<Point> zigzag = {{0, 0},   {1, 2},   {2, -0.5}, {3, 3}, {5, 1.5},
                                     {5.5, 4}, {7, 1.2}, {8, -1},   {9, 2}, {10, 0}};
  const double optimum = 2.0 * std::sqrt(17.0) + 2.0;  // over the box's upper corners
  const auto cutsTheBox = [&](const std::vector<ob::State*>& path) {
    for (std::size_t i = 1; i < path.size(); ++i)
      if (segmentHitsBox(point(path[i - 1]), point(path[i]), box)) return true;
    return false;
  };
  int cutByDiscrete = 0, cutByCertified = 0;
  for (unsigned int seed = 1; seed <= 5; ++seed) {
    auto a = makePath(zigzag), b = makePath(zigzag);
    ompl::RNG rngA(seed), rngB(seed);
    discrete.shorten(a, 3000, rngA);
    certified.shorten(b, 3000, rngB);
    if (cutsTheBox(a)) ++cutByDiscrete;
    if (cutsTheBox(b)) ++cutByCertified;
    // Valid paths: at least the optimum, and close to it.
    const double cost = certified.cost(b);
    EXPECT_GE(cost, optimum - 1e-9) << "seed " << seed;
    EXPECT_LT(cost, optimum * 1.01) << "seed " << seed;
    freePath(a);
    freePath(b);
  }
  si_->freeState(scratch);
  EXPECT_GT(cutByDiscrete, 0) << "the discrete checks no longer miss a corner: a weak test";
  EXPECT_EQ(cutByCertified, 0);
}

/** Shortcuts in R^3 around a box that spans every height: the path must go around it in
 *  the (x, y) plane, whatever its z. */
class PartialShortcutTest : public ::testing::Test {
 protected:
  void SetUp() override { si_ = freeSpace(3); }
  static Point point(const ob::State* s) {
    const auto* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
    return {v[0], v[1], v[2]};
  }
  std::vector<ob::State*> makePath(const std::vector<Point>& points) const {
    std::vector<ob::State*> path;
    for (const auto& p : points) {
      ob::State* s = si_->allocState();
      std::copy(p.begin(), p.end(), s->as<ob::RealVectorStateSpace::StateType>()->values);
      path.push_back(s);
    }
    return path;
  }
  jitstar::planner::refine::PathShortcut shortcutter(double partialShare) const {
    return jitstar::planner::refine::PathShortcut(
        si_, std::make_shared<ob::PathLengthOptimizationObjective>(si_),
        [this](const ob::State* a, const ob::State* b) {
          return !segmentHitsBox(point(a), point(b), box_);
        },
        [](const ob::State*) { return true; }, partialShare);
  }
  bool cutsTheBox(const std::vector<ob::State*>& path) const {
    for (std::size_t i = 1; i < path.size(); ++i)
      if (segmentHitsBox(point(path[i - 1]), point(path[i]), box_)) return true;
    return false;
  }
  ob::SpaceInformationPtr si_;
  const Box box_{{4.0, -1.0, -30.0}, {6.0, 1.0, 30.0}};
};

TEST_F(PartialShortcutTest, StraightenACoordinateThatNoFullShortcutCanReach) {
  // Taut around the box's upper corners in (x, y), but swinging up and down in z: every
  // full shortcut and every pull of a waypoint cuts the box in (x, y), so only a change of
  // z alone shortens it. The shortest path keeps the (x, y) course at z = 0.
  const std::vector<Point> swinging = {{0, 0, 0}, {4, 1, -3}, {6, 1, 3}, {10, 0, 0}};
  const double optimum = 2.0 * std::sqrt(17.0) + 2.0;
  for (unsigned int seed = 1; seed <= 5; ++seed) {
    auto full = makePath(swinging), partial = makePath(swinging);
    ompl::RNG rngFull(seed), rngPartial(seed);
    const auto withoutPartial = shortcutter(0.0);
    const auto withPartial = shortcutter(0.25);
    const double before = withoutPartial.cost(full);
    withoutPartial.shorten(full, 2000, rngFull);
    withPartial.shorten(partial, 2000, rngPartial);
    EXPECT_NEAR(withoutPartial.cost(full), before, 1e-9 * before) << "seed " << seed;
    const double cost = withPartial.cost(partial);
    EXPECT_GE(cost, optimum - 1e-9) << "seed " << seed;
    EXPECT_LT(cost, optimum * 1.01) << "seed " << seed;
    EXPECT_FALSE(cutsTheBox(partial)) << "seed " << seed;
    EXPECT_EQ(point(partial.front()), swinging.front());
    EXPECT_EQ(point(partial.back()), swinging.back());
    for (auto* s : full) si_->freeState(s);
    for (auto* s : partial) si_->freeState(s);
  }
}

TEST_F(PartialShortcutTest, AreRepeatableForASeed) {
  const std::vector<Point> swinging = {{0, 0, 0}, {4, 1, -3}, {6, 1, 3}, {10, 0, 0}};
  std::vector<std::vector<Point>> results;
  for (int run = 0; run < 2; ++run) {
    auto path = makePath(swinging);
    ompl::RNG rng(11);
    shortcutter(0.5).shorten(path, 300, rng);
    std::vector<Point> out;
    for (auto* s : path) out.push_back(point(s));
    results.push_back(out);
    for (auto* s : path) si_->freeState(s);
  }
  EXPECT_EQ(results[0], results[1]);
  EXPECT_NE(results[0], swinging);
}

}  // namespace
