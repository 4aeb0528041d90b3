// The window of centre candidates against a brute-force nearest point in double precision.
#include "planner/sampling/CentreWindow.h"

#include <gtest/gtest.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <cstddef>
#include <limits>
#include <vector>

namespace jitstar::planner::sampling {
namespace {

using Point = std::vector<double>;

double squaredDistance(const Point& a, const Point& b) {
  double d = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) d += (a[i] - b[i]) * (a[i] - b[i]);
  return d;
}

CentreWindow windowOf(const std::vector<Point>& points) {
  CentreWindow w;
  w.reset(points.size(), points.front().size());
  for (std::size_t r = 0; r < points.size(); ++r) w.setRow(r, points[r].data());
  return w;
}

TEST(CentreWindow, FindsTheNearestRowOfEveryWindowIncludingThoseThatWrapAround) {
  ompl::RNG rng(7);
  for (const std::size_t n : {2u, 7u, 14u}) {
    std::vector<Point> points(150, Point(n));
    for (auto& p : points)
      for (double& x : p) x = rng.uniformReal(-3.0, 3.0);
    const CentreWindow w = windowOf(points);
    ASSERT_EQ(w.rows(), points.size());
    for (int trial = 0; trial < 2000; ++trial) {
      Point x(n);
      for (double& c : x) c = rng.uniformReal(-3.5, 3.5);
      const auto first = static_cast<std::size_t>(rng.uniformInt(0, 149));
      const auto count = static_cast<std::size_t>(rng.uniformInt(1, 150));
      // The reference: every row of the window, in double precision.
      double best = std::numeric_limits<double>::infinity();
      std::vector<std::size_t> window;
      for (std::size_t k = 0; k < count; ++k) {
        const std::size_t r = (first + k) % points.size();
        window.push_back(r);
        best = std::min(best, squaredDistance(x, points[r]));
      }
      const std::size_t got = w.nearest(x.data(), first, count);
      ASSERT_NE(std::find(window.begin(), window.end(), got), window.end())
          << "n " << n << " first " << first << " count " << count << " gave row " << got;
      // Single precision ranks: the chosen row is the nearest up to its rounding.
      EXPECT_LE(squaredDistance(x, points[got]), best * (1.0 + 1e-5) + 1e-9)
          << "n " << n << " first " << first << " count " << count;
    }
  }
}

TEST(CentreWindow, WrapsAroundAfterTheLastRowAndTakesTheFirstOfEquals) {
  // Rows 0..9 on a line at x = 10 r; the target at 2: row 0 is 2 away, row 1 8 away.
  std::vector<Point> points;
  for (int r = 0; r < 10; ++r) points.push_back({10.0 * r, 0.0});
  CentreWindow w = windowOf(points);
  const Point x{2.0, 0.0};
  EXPECT_EQ(w.nearest(x.data(), 8, 4), 0u);  // rows 8, 9, 0, 1
  EXPECT_EQ(w.nearest(x.data(), 8, 2), 8u);  // rows 8, 9 only
  EXPECT_EQ(w.nearest(x.data(), 1, 3), 1u);  // rows 1, 2, 3
  EXPECT_EQ(w.nearest(x.data(), 0, 10), 0u);
  // Two equal rows, at the target: the first in window order wins (row 9 before row 1
  // from 8 on).
  points[9] = points[1] = {2.0, 0.0};
  w = windowOf(points);
  EXPECT_EQ(w.nearest(x.data(), 8, 4), 9u);
  EXPECT_EQ(w.nearest(x.data(), 1, 9), 1u);
}

TEST(CentreWindow, ResetTakesANewSetOfPoints) {
  CentreWindow w = windowOf({{0.0}, {1.0}, {2.0}});
  w.reset(2, 3);
  const Point a{5.0, 5.0, 5.0}, b{-1.0, 0.0, 0.0};
  w.setRow(0, a.data());
  w.setRow(1, b.data());
  const Point x{0.0, 0.0, 0.0};
  EXPECT_EQ(w.rows(), 2u);
  EXPECT_EQ(w.nearest(x.data(), 0, 2), 1u);
  EXPECT_EQ(w.nearest(x.data(), 0, 1), 0u);
}

}  // namespace
}  // namespace jitstar::planner::sampling
