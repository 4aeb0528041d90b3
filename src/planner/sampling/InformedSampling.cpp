#include "planner/sampling/InformedSampling.h"

#include <cmath>
#include <limits>
#include <stdexcept>

#include "planner/geometry/UnitBall.h"

namespace jitstar::planner::sampling {

double prolateHyperspheroidMeasure(std::size_t n, double cmin, double cbest) {
  if (std::isnan(cmin) || std::isnan(cbest)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  if (cbest <= cmin) {
    return 0.0;
  }
  if (std::isinf(cbest)) {
    return std::numeric_limits<double>::infinity();
  }
  // (cbest - cmin) * (cbest + cmin) avoids the cancellation in cbest^2 - cmin^2.
  const double conjugate = 0.5 * std::sqrt((cbest - cmin) * (cbest + cmin));
  return planner::geometry::unitBallMeasure(n) * (0.5 * cbest) *
         std::pow(conjugate, static_cast<double>(n) - 1.0);
}

PhsSampler::PhsSampler(const std::vector<double>& focusA, const std::vector<double>& focusB)
    : focusA_(focusA), focusB_(focusB) {
  const std::size_t n = focusA_.size();
  if (n == 0 || focusB_.size() != n) {
    throw std::invalid_argument("PhsSampler: foci must be non-empty and of equal dimension");
  }
  centre_.resize(n);
  axis_.assign(n, 0.0);
  double d2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(focusA_[i]) || !std::isfinite(focusB_[i])) {
      throw std::invalid_argument("PhsSampler: foci must be finite");
    }
    centre_[i] = 0.5 * (focusA_[i] + focusB_[i]);
    const double d = focusB_[i] - focusA_[i];
    d2 += d * d;
  }
  minCost_ = std::sqrt(d2);
  if (!(minCost_ > 0.0)) {
    return;  // a == b: the PHS is a ball, no rotation needed
  }
  for (std::size_t i = 0; i < n; ++i) {
    axis_[i] = (focusB_[i] - focusA_[i]) / minCost_;
  }
  if (n == 1) {
    return;  // e1 = +-axis already; the symmetric PHS does not see the sign
  }
  // Householder reflection H = I - 2 v v^T / (v^T v). With v = e1 - s * axis and s = -sign(axis_0)
  // (the numerically stable choice, v^T v = 2 (1 + |axis_0|) >= 2), H e1 = s * axis. The PHS is
  // symmetric about its centre, so mapping e1 onto -axis is as good as onto +axis.
  const double s = axis_[0] > 0.0 ? -1.0 : 1.0;
  householder_.resize(n);
  double v2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    householder_[i] = (i == 0 ? 1.0 : 0.0) - s * axis_[i];
    v2 += householder_[i] * householder_[i];
  }
  const double scale = std::sqrt(2.0 / v2);
  for (double& w : householder_) {
    w *= scale;
  }
}

void PhsSampler::sample(ompl::RNG& rng, double cbest, double* out) const {
  if (std::isnan(cbest) || std::isinf(cbest)) {
    throw std::invalid_argument("PhsSampler::sample: cbest must be finite");
  }
  const std::size_t n = centre_.size();
  if (cbest <= minCost_) {
    for (std::size_t i = 0; i < n; ++i) {
      out[i] = centre_[i];
    }
    return;
  }
  planner::geometry::sampleUniformInUnitBall(rng, n, out);
  const double transverse = 0.5 * cbest;
  const double conjugate = 0.5 * std::sqrt((cbest - minCost_) * (cbest + minCost_));
  out[0] *= transverse;
  for (std::size_t i = 1; i < n; ++i) {
    out[i] *= conjugate;
  }
  if (!householder_.empty()) {
    double dot = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      dot += householder_[i] * out[i];
    }
    for (std::size_t i = 0; i < n; ++i) {
      out[i] -= householder_[i] * dot;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    out[i] += centre_[i];
  }
}

double PhsSampler::focalSum(const double* x) const {
  double da = 0.0;
  double db = 0.0;
  for (std::size_t i = 0; i < centre_.size(); ++i) {
    const double ea = x[i] - focusA_[i];
    const double eb = x[i] - focusB_[i];
    da += ea * ea;
    db += eb * eb;
  }
  return std::sqrt(da) + std::sqrt(db);
}

double PhsSampler::measure(double cbest) const {
  return prolateHyperspheroidMeasure(centre_.size(), minCost_, cbest);
}

}  // namespace jitstar::planner::sampling
