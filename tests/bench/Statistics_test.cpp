// Order statistics of the benchmark reports, against values computed independently.
#include "jitstar/Statistics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace jitstar::stats {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(Statistics, PercentileIndexIsCeilOfPTimesNMinusOne) {
  EXPECT_EQ(percentileIndex(0.5, 100), 50u);  // ceil(49.5)
  EXPECT_EQ(percentileIndex(0.5, 101), 50u);
  EXPECT_EQ(percentileIndex(0.5, 1), 0u);
  EXPECT_EQ(percentileIndex(0.5, 2), 1u);  // ceil(0.5): no averaging
  EXPECT_EQ(percentileIndex(0.0, 7), 0u);
  EXPECT_EQ(percentileIndex(1.0, 7), 6u);
  EXPECT_EQ(percentileIndex(0.25, 10), 3u);  // ceil(2.25)
  EXPECT_THROW(percentileIndex(0.5, 0), std::invalid_argument);
  EXPECT_THROW(percentileIndex(1.5, 3), std::invalid_argument);
}

TEST(Statistics, MedianIntervalOfHundredRunsIs37To63) {
  const auto interval = medianInterval(100, 0.99);
  ASSERT_TRUE(interval);
  EXPECT_EQ(interval->first, 37u);
  EXPECT_EQ(interval->second, 63u);
  // 30 runs: (7, 23) covers 0.99667 >= 0.99, (8, 22) only 0.98933 (exact binomial sums).
  const auto thirty = medianInterval(30, 0.99);
  ASSERT_TRUE(thirty);
  EXPECT_EQ(thirty->first, 7u);
  EXPECT_EQ(thirty->second, 23u);
  // Ten runs cannot bound the median with 99 % confidence.
  EXPECT_FALSE(medianInterval(10, 0.99));
  EXPECT_FALSE(medianInterval(0, 0.99));
}

TEST(Statistics, ClopperPearsonMatchesKnownValues) {
  // 95 %: 5 of 10 -> [0.187086, 0.812914]; 0 of 10 -> [0, 1 - 0.025^(1/10)].
  auto [lo, hi] = clopperPearson(5, 10, 0.95);
  EXPECT_NEAR(lo, 0.187086, 1e-6);
  EXPECT_NEAR(hi, 0.812914, 1e-6);
  std::tie(lo, hi) = clopperPearson(0, 10, 0.95);
  EXPECT_EQ(lo, 0.0);
  EXPECT_NEAR(hi, 1.0 - std::pow(0.025, 0.1), 1e-9);
  std::tie(lo, hi) = clopperPearson(10, 10, 0.95);
  EXPECT_NEAR(lo, std::pow(0.025, 0.1), 1e-9);
  EXPECT_EQ(hi, 1.0);
  // 99 %, all of 100: lower bound 0.005^(1/100).
  std::tie(lo, hi) = clopperPearson(100, 100, 0.99);
  EXPECT_NEAR(lo, std::pow(0.005, 0.01), 1e-9);
  EXPECT_THROW(clopperPearson(3, 2, 0.99), std::invalid_argument);
  EXPECT_THROW(clopperPearson(0, 0, 0.99), std::invalid_argument);
}

TEST(Statistics, MedianWithIntervalHandlesInfiniteCosts) {
  std::vector<double> values;
  for (int i = 0; i < 100; ++i) values.push_back(i);  // 0..99, shuffled order is irrelevant
  std::swap(values[3], values[90]);
  auto e = medianWithInterval(values, 0.99);
  EXPECT_EQ(e.median, 50.0);
  ASSERT_TRUE(e.lower && e.upper);
  EXPECT_EQ(*e.lower, 37.0);
  EXPECT_EQ(*e.upper, 63.0);
  // 40 failed runs (infinite cost): the median stays finite, its upper bound is infinite.
  for (int i = 60; i < 100; ++i) values[i] = kInf;
  e = medianWithInterval(values, 0.99);
  EXPECT_TRUE(std::isfinite(e.median));
  ASSERT_TRUE(e.upper);
  EXPECT_TRUE(std::isinf(*e.upper));
  // More than half failed: an infinite median has no interval.
  for (int i = 40; i < 100; ++i) values[i] = kInf;
  e = medianWithInterval(values, 0.99);
  EXPECT_TRUE(std::isinf(e.median));
  EXPECT_FALSE(e.lower);
  EXPECT_FALSE(e.upper);
}

TEST(Statistics, CostCurveIsInfiniteBeforeTheFirstSolutionAndInterpolatesTheLog) {
  // Improvements seen at 1 s (cost 5) and 3 s (cost 2) by a logger ticking every 0.5 s.
  const CostCurve curve({{1.0, 5.0}, {3.0, 2.0}}, 0.5);
  EXPECT_TRUE(std::isinf(curve.at(0.0)));
  EXPECT_TRUE(std::isinf(curve.at(0.999)));
  EXPECT_EQ(curve.at(1.0), 5.0);
  EXPECT_EQ(curve.at(2.5), 5.0);          // the tick before the improvement
  EXPECT_DOUBLE_EQ(curve.at(2.75), 3.5);  // halfway between ticks
  EXPECT_EQ(curve.at(3.0), 2.0);
  EXPECT_EQ(curve.at(100.0), 2.0);
  // Points closer than a tick: the ramp starts at the previous point, never before it.
  const CostCurve close({{1.0, 4.0}, {1.2, 2.0}}, 0.5);
  EXPECT_EQ(close.at(1.0), 4.0);
  EXPECT_DOUBLE_EQ(close.at(1.1), 3.0);
  // No solution at all: infinite everywhere.
  const CostCurve none({}, 0.001);
  EXPECT_TRUE(std::isinf(none.at(1.0)));
  EXPECT_THROW(CostCurve({{2.0, 1.0}, {1.0, 0.5}}, 0.1), std::invalid_argument);
}

}  // namespace
}  // namespace jitstar::stats
