#include "planner/jit/LensRegion.h"

// Boost 1.74's hypergeometric_pFq.hpp uses lgamma and expm1 without including them.
#include <boost/math/special_functions/beta.hpp>
#include <boost/math/special_functions/expm1.hpp>
#include <boost/math/special_functions/gamma.hpp>
#include <boost/math/special_functions/hypergeometric_pFq.hpp>
#include <cmath>
#include <limits>

#include "planner/geometry/UnitBall.h"

namespace jitstar::planner::jit {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// I_x((n+1)/2, 1/2) with x = (2rh - h^2) / r^2 = u (2 - u), u = h / r in [0, 1].
double capBeta(std::size_t n, double u) {
  const double x = u * (2.0 - u);
  if (!(x > 0.0)) {
    return 0.0;
  }
  if (!(x < 1.0)) {
    return 1.0;
  }
  return boost::math::ibeta(0.5 * (static_cast<double>(n) + 1.0), 0.5, x);
}

}  // namespace

double capMeasure(std::size_t n, double r, double h) {
  if (n == 0 || std::isnan(r) || std::isnan(h)) {
    return kNaN;
  }
  if (!(r > 0.0) || !(h > 0.0)) {
    return 0.0;
  }
  const double ball = planner::geometry::ballMeasure(n, r);
  if (h >= 2.0 * r) {
    return ball;
  }
  if (h <= r) {
    return 0.5 * ball * capBeta(n, h / r);
  }
  // The complementary cap has height 2r - h and the same x.
  return ball * (1.0 - 0.5 * capBeta(n, (2.0 * r - h) / r));
}

double capMeasureHypergeometric(std::size_t n, double r, double h) {
  if (n == 0 || std::isnan(r) || std::isnan(h)) {
    return kNaN;
  }
  if (!(r > 0.0) || !(h > 0.0)) {
    return 0.0;
  }
  const double ball = planner::geometry::ballMeasure(n, r);
  if (h >= 2.0 * r) {
    return ball;
  }
  const double nd = static_cast<double>(n);
  const double t = (r - h) / r;
  // Gamma(1 + n/2) / Gamma((n + 1)/2) without overflow for large n.
  const double gammaRatio = boost::math::tgamma_ratio(1.0 + 0.5 * nd, 0.5 * (nd + 1.0));
  const double f = boost::math::hypergeometric_pFq({0.5, 0.5 * (1.0 - nd)}, {1.5}, t * t);
  return ball * (0.5 - t * gammaRatio / std::sqrt(kPi) * f);
}

double lensMeasure(std::size_t n, double c) { return 2.0 * capMeasure(n, c, 0.5 * c); }

double lensMeasure(std::size_t n, double c, double d) {
  if (std::isnan(c) || std::isnan(d)) {
    return kNaN;
  }
  d = std::fabs(d);
  if (!(c > 0.0) || d >= 2.0 * c) {
    return 0.0;
  }
  return 2.0 * capMeasure(n, c, c - 0.5 * d);
}

double lensBoundingRadius(double c, double d) {
  if (!(c > 0.0)) {
    return 0.0;
  }
  const double half = 0.5 * std::fabs(d);
  if (!(half < c)) {
    return 0.0;
  }
  return std::sqrt((c - half) * (c + half));
}

double lensAcceptanceRatio(std::size_t n) {
  if (n == 0) {
    return kNaN;
  }
  // lensMeasure(n, 1) = zeta_n I_{3/4}((n+1)/2, 1/2) and the bounding ball is zeta_n (3/4)^(n/2).
  return capBeta(n, 0.5) / std::pow(0.75, 0.5 * static_cast<double>(n));
}

std::size_t lensSampleCount(double rho, double lensMeasure, std::size_t graphSamples,
                            double informedMeasure, std::size_t maxSamples) {
  if (maxSamples == 0) {
    return 0;
  }
  if (std::isnan(rho) || std::isnan(lensMeasure) || std::isnan(informedMeasure)) {
    return 1;
  }
  if (!(rho > 0.0) || !(lensMeasure > 0.0) || graphSamples == 0 || !(informedMeasure > 0.0) ||
      std::isinf(informedMeasure)) {
    return 1;
  }
  const double m = rho * (lensMeasure / informedMeasure) * static_cast<double>(graphSamples);
  const double cap = static_cast<double>(maxSamples);
  if (!(m < cap)) {
    return maxSamples;  // includes +inf
  }
  const double count = std::ceil(m);
  if (count >= cap) {
    return maxSamples;
  }
  return count < 1.0 ? 1 : static_cast<std::size_t>(count);
}

bool inLens(const double* x, const double* xs, const double* xt, double c, std::size_t n) {
  if (!(c > 0.0)) {
    return false;
  }
  double ds = 0.0;
  double dt = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double es = x[i] - xs[i];
    const double et = x[i] - xt[i];
    ds += es * es;
    dt += et * et;
  }
  const double c2 = c * c;
  return ds < c2 && dt < c2;
}

bool drawInLens(ompl::RNG& rng, const double* xs, const double* xt, double c, std::size_t n,
                double* out) {
  double d2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double e = xt[i] - xs[i];
    d2 += e * e;
  }
  const double radius = lensBoundingRadius(c, std::sqrt(d2));
  planner::geometry::sampleUniformInUnitBall(rng, n, out);
  for (std::size_t i = 0; i < n; ++i) {
    out[i] = 0.5 * (xs[i] + xt[i]) + radius * out[i];
  }
  return inLens(out, xs, xt, c, n);
}

}  // namespace jitstar::planner::jit
