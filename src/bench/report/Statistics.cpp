// Order statistics for benchmark reports (see include/jitstar/Statistics.h).
#include "jitstar/Statistics.h"

#include <algorithm>
#include <boost/math/distributions/beta.hpp>
#include <boost/math/distributions/binomial.hpp>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace jitstar::stats {

std::size_t percentileIndex(double p, std::size_t n) {
  if (n == 0) throw std::invalid_argument("percentileIndex: no values");
  if (!(p >= 0.0 && p <= 1.0)) throw std::invalid_argument("percentileIndex: p outside [0, 1]");
  const auto index = static_cast<std::size_t>(std::ceil(p * static_cast<double>(n - 1)));
  return std::min(index, n - 1);
}

std::optional<std::pair<std::size_t, std::size_t>> medianInterval(std::size_t n,
                                                                  double confidence) {
  if (n == 0) return std::nullopt;
  const boost::math::binomial_distribution<double> binomial(static_cast<double>(n), 0.5);
  const std::size_t m = percentileIndex(0.5, n);
  for (std::size_t w = 0; w <= m && m + w < n; ++w) {
    const std::size_t lo = m - w;
    const std::size_t hi = m + w;
    const double coverage = boost::math::cdf(binomial, static_cast<double>(hi)) -
                            boost::math::cdf(binomial, static_cast<double>(lo));
    if (coverage >= confidence) return std::make_pair(lo, hi);
  }
  return std::nullopt;
}

std::pair<double, double> clopperPearson(std::size_t k, std::size_t n, double confidence) {
  if (n == 0 || k > n) throw std::invalid_argument("clopperPearson: need 0 <= k <= n, n > 0");
  const double alpha = 1.0 - confidence;
  const auto kd = static_cast<double>(k);
  const auto nd = static_cast<double>(n);
  double lower = 0.0;
  double upper = 1.0;
  if (k > 0) {
    lower = boost::math::quantile(boost::math::beta_distribution<double>(kd, nd - kd + 1.0),
                                  alpha / 2.0);
  }
  if (k < n) {
    upper = boost::math::quantile(boost::math::beta_distribution<double>(kd + 1.0, nd - kd),
                                  1.0 - alpha / 2.0);
  }
  return {lower, upper};
}

MedianEstimate medianWithInterval(std::vector<double> values, double confidence) {
  if (values.empty()) throw std::invalid_argument("medianWithInterval: no values");
  std::sort(values.begin(), values.end());
  MedianEstimate e;
  e.median = values[percentileIndex(0.5, values.size())];
  if (!std::isfinite(e.median)) return e;
  if (const auto interval = medianInterval(values.size(), confidence)) {
    e.lower = values[interval->first];
    e.upper = values[interval->second];
  }
  return e;
}

CostCurve::CostCurve(std::vector<std::pair<double, double>> points, double period)
    : points_(std::move(points)), period_(period) {
  for (std::size_t i = 1; i < points_.size(); ++i) {
    if (points_[i].first < points_[i - 1].first) {
      throw std::invalid_argument("CostCurve: times must not decrease");
    }
  }
}

double CostCurve::at(double t) const {
  const auto next = std::upper_bound(
      points_.begin(), points_.end(), t,
      [](double time, const std::pair<double, double>& p) { return time < p.first; });
  if (next == points_.begin()) return std::numeric_limits<double>::infinity();
  const auto& [t0, c0] = *(next - 1);
  if (next == points_.end() || period_ <= 0.0) return c0;
  const auto& [t1, c1] = *next;
  // The logger's previous tick, but never before the previous point.
  const double rampStart = std::max(t1 - period_, t0);
  if (t <= rampStart || t1 <= rampStart) return c0;
  return c0 + (c1 - c0) * (t - rampStart) / (t1 - rampStart);
}

}  // namespace jitstar::stats
