// Order statistics as Planner Developer Tools computes them: percentiles without
// averaging, exact nonparametric confidence intervals of the median, Clopper-Pearson
// intervals of a success rate, and cost histories as functions of time.
#pragma once

#include <cstddef>
#include <optional>
#include <utility>
#include <vector>

namespace jitstar::stats {

/** Index of the p-th percentile in N sorted values: ceil(p (N - 1)). N must be > 0. */
std::size_t percentileIndex(double p, std::size_t n);

/** Indices (lo, hi) of the order statistics that bound the median of N values with
 *  at least the given confidence: widened symmetrically around percentileIndex(0.5, N)
 *  until BinomialCDF(hi) - BinomialCDF(lo) >= confidence, with B ~ Binomial(N, 1/2).
 *  N = 100, 0.99: (37, 63). Empty when no such interval exists (N too small). */
std::optional<std::pair<std::size_t, std::size_t>> medianInterval(std::size_t n, double confidence);

/** Clopper-Pearson (exact) interval of a success probability from k successes in n
 *  trials at the given confidence. n must be > 0 and k <= n. */
std::pair<double, double> clopperPearson(std::size_t k, std::size_t n, double confidence);

/** Median with its confidence interval, of values that may be infinite. */
struct MedianEstimate {
  double median{0.0};
  std::optional<double> lower, upper;  ///< empty: no interval (infinite median or N too small)
};
MedianEstimate medianWithInterval(std::vector<double> values, double confidence);

/** A run's best cost over time: improvements (time, cost), times increasing. The cost is
 *  infinite before the first point. Points were seen by a logger polling every `period`
 *  seconds, so between the tick before a point and the point itself the cost falls
 *  linearly, as PDT interpolates its fixed-rate log; elsewhere it is constant. */
class CostCurve {
 public:
  CostCurve(std::vector<std::pair<double, double>> points, double period);
  double at(double t) const;

 private:
  std::vector<std::pair<double, double>> points_;
  double period_;
};

}  // namespace jitstar::stats
