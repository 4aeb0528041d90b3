// Exact clearance of the box validity checker against an independent brute-force
// reference: the nearest of a dense grid of points of every box and of the bounds' faces.
#include <gtest/gtest.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "jitstar/Problem.h"
#include "problems/BoxValidityChecker.h"

namespace jitstar {
namespace {

namespace ob = ompl::base;
using Point = std::vector<double>;

/** Grid points of the closed box [lo, hi] with `steps` intervals per side of positive
 *  width (every point of the box is within half a grid diagonal of one). */
std::vector<Point> gridOfBox(const Point& lo, const Point& hi, int steps) {
  const std::size_t n = lo.size();
  std::vector<Point> points;
  std::vector<int> index(n, 0), last(n);
  for (std::size_t d = 0; d < n; ++d) last[d] = hi[d] > lo[d] ? steps : 0;
  while (true) {
    Point x(n);
    for (std::size_t d = 0; d < n; ++d)
      x[d] = last[d] ? lo[d] + (hi[d] - lo[d]) * index[d] / last[d] : lo[d];
    points.push_back(x);
    std::size_t d = 0;
    while (d < n && ++index[d] > last[d]) index[d++] = 0;
    if (d == n) break;
  }
  return points;
}

double distance(const Point& a, const Point& b) {
  double s = 0.0;
  for (std::size_t d = 0; d < a.size(); ++d) s += (a[d] - b[d]) * (a[d] - b[d]);
  return std::sqrt(s);
}

/** A problem in [0, 1]^n with a few random boxes, start and goal outside them. */
Problem randomBoxWorld(std::size_t n, unsigned int seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  Problem p;
  p.bounds.assign(n, {0.0, 1.0});
  p.start.assign(n, 0.02);
  p.goal.assign(n, 0.98);
  while (p.boxes.size() < 4) {
    Box b;
    for (std::size_t d = 0; d < n; ++d) {
      b.center.push_back(0.15 + 0.7 * u(rng));
      b.widths.push_back(0.05 + 0.25 * u(rng));
    }
    p.boxes.push_back(b);
    if (!p.isValid(p.start.data()) || !p.isValid(p.goal.data())) p.boxes.pop_back();
  }
  p.validate();
  return p;
}

/** The reference: the nearest grid point of an obstacle (boxes, and the bounds' faces,
 *  across which every state is invalid), with its grid spacing (its error bound). */
struct Reference {
  std::vector<Point> obstaclePoints;
  double tolerance{0.0};
};

Reference reference(const Problem& p, int steps) {
  const std::size_t n = p.dimension();
  Reference r;
  double spacing = 0.0;
  for (const Box& b : p.boxes) {
    Point lo(n), hi(n);
    for (std::size_t d = 0; d < n; ++d) {
      lo[d] = b.center[d] - 0.5 * b.widths[d];
      hi[d] = b.center[d] + 0.5 * b.widths[d];
      spacing = std::max(spacing, b.widths[d] / steps);
    }
    const auto grid = gridOfBox(lo, hi, steps);
    r.obstaclePoints.insert(r.obstaclePoints.end(), grid.begin(), grid.end());
  }
  // Each face of the bounds: the bounds' box flattened to one of its sides.
  for (std::size_t face = 0; face < 2 * n; ++face) {
    Point lo(n), hi(n);
    for (std::size_t d = 0; d < n; ++d) {
      lo[d] = p.bounds[d].first;
      hi[d] = p.bounds[d].second;
      spacing = std::max(spacing, (hi[d] - lo[d]) / (4 * steps));
    }
    const std::size_t d = face / 2;
    (face % 2 ? lo[d] : hi[d]) = face % 2 ? p.bounds[d].second : p.bounds[d].first;
    const auto grid = gridOfBox(lo, hi, 4 * steps);
    r.obstaclePoints.insert(r.obstaclePoints.end(), grid.begin(), grid.end());
  }
  r.tolerance = 0.5 * spacing * std::sqrt(static_cast<double>(n)) + 1e-12;
  return r;
}

double referenceClearance(const Reference& r, const Point& x) {
  double best = std::numeric_limits<double>::infinity();
  for (const Point& q : r.obstaclePoints) best = std::min(best, distance(x, q));
  return best;
}

class ClearanceTest : public ::testing::TestWithParam<std::size_t> {};

TEST_P(ClearanceTest, MatchesTheBruteForceReference) {
  const std::size_t n = GetParam();
  const int steps = n == 2 ? 200 : 24;
  for (unsigned int seed : {1u, 2u, 3u}) {
    const Problem p = randomBoxWorld(n, seed);
    const ProblemSetup s = makeSetup(p);
    const BoxValidityChecker checker(s.si, p);
    const Reference ref = reference(p, steps);
    std::mt19937 rng(100 + seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    int valid = 0;
    for (int i = 0; i < 150; ++i) {
      Point x(n);
      for (auto& v : x) v = u(rng);
      const double c = checker.clearance(x.data());
      if (!p.isValid(x.data())) {
        EXPECT_EQ(c, 0.0) << "an invalid state has no clearance";
        continue;
      }
      ++valid;
      EXPECT_NEAR(c, referenceClearance(ref, x), ref.tolerance)
          << "seed " << seed << " point " << i;
    }
    EXPECT_GT(valid, 50);
  }
}

TEST_P(ClearanceTest, ItsBallHoldsValidStatesOnly) {
  // Soundness as the certificate uses it: every state closer than the clearance is valid
  // (Problem::isValid, independent of the checker), also just inside the ball's surface.
  const std::size_t n = GetParam();
  const Problem p = randomBoxWorld(n, 7);
  const ProblemSetup s = makeSetup(p);
  const BoxValidityChecker checker(s.si, p);
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::normal_distribution<double> g(0.0, 1.0);
  int checked = 0;
  for (int i = 0; i < 200; ++i) {
    Point x(n);
    for (auto& v : x) v = u(rng);
    if (!p.isValid(x.data())) continue;
    const double c = checker.clearance(x.data());
    ASSERT_GT(c, 0.0);
    for (int k = 0; k < 50; ++k) {
      // A random direction, a random radius below the clearance (often very close to it).
      Point dir(n);
      double norm = 0.0;
      for (auto& v : dir) {
        v = g(rng);
        norm += v * v;
      }
      norm = std::sqrt(norm);
      const double radius = c * (k % 2 ? u(rng) : 1.0 - 1e-9);
      Point y(n);
      for (std::size_t d = 0; d < n; ++d) y[d] = x[d] + radius * dir[d] / norm;
      EXPECT_TRUE(p.isValid(y.data())) << "point " << i << " at " << radius << " of " << c;
    }
    ++checked;
  }
  EXPECT_GT(checked, 50);
}

INSTANTIATE_TEST_SUITE_P(Dimensions, ClearanceTest, ::testing::Values(2, 3));

TEST(BoxValidityChecker, DeclaresExactClearance) {
  const Problem p = makeNarrowPassage(4);
  const ProblemSetup s = makeSetup(p);
  EXPECT_EQ(s.si->getStateValidityChecker()->getSpecs().clearanceComputationType,
            ob::StateValidityCheckerSpecs::EXACT);
  // In the passage (y in [0.05, 0.15], the walls x in [-0.1, 0.1]): 0.05 to both walls.
  const BoxValidityChecker checker(s.si, p);
  const double middle[] = {0.0, 0.1, 0.0, 0.0};
  EXPECT_NEAR(checker.clearance(middle), 0.05, 1e-15);
  // Beside a wall's corner (x = 0.1, y = 0.05) at (0.13, 0.09): 0.05 by 3-4-5.
  const double beside[] = {0.13, 0.09, 0.0, 0.0};
  EXPECT_NEAR(checker.clearance(beside), 0.05, 1e-15);
  // The start (-0.2, 0, 0, 0): 0.1 to the wall x = -0.1, 0.3 to the bounds.
  const double start[] = {-0.2, 0.0, 0.0, 0.0};
  EXPECT_NEAR(checker.clearance(start), 0.1, 1e-15);
  // Near a face of the bounds: its distance to it.
  const double nearFace[] = {-0.45, 0.0, 0.0, 0.49};
  EXPECT_NEAR(checker.clearance(nearFace), 0.01, 1e-15);
  const double inWall[] = {0.0, 0.0, 0.0, 0.0};
  EXPECT_EQ(checker.clearance(inWall), 0.0);
}

}  // namespace
}  // namespace jitstar
