#include "planner/geometry/UnitBall.h"

#include <cmath>
#include <limits>

namespace jitstar::planner::geometry {

namespace {
constexpr double kPi = 3.14159265358979323846;
/** tgamma(n/2 + 1) overflows beyond n ~ 341: above this the log form is used. */
constexpr std::size_t kDirectGammaUpToDimension = 300;
}  // namespace

double unitBallMeasure(std::size_t n) {
  const double half = 0.5 * static_cast<double>(n);
  if (n <= kDirectGammaUpToDimension) {
    return std::pow(kPi, half) / std::tgamma(half + 1.0);
  }
  // The log form keeps the (tiny) value representable.
  return std::exp(half * std::log(kPi) - std::lgamma(half + 1.0));
}

double ballMeasure(std::size_t n, double r) {
  if (std::isnan(r)) {
    return std::numeric_limits<double>::quiet_NaN();
  }
  if (!(r > 0.0)) {
    return n == 0 ? 1.0 : 0.0;
  }
  return unitBallMeasure(n) * std::pow(r, static_cast<double>(n));
}

void sampleUniformInUnitBall(ompl::RNG& rng, std::size_t n, double* out) {
  if (n == 0) {
    return;
  }
  double norm2 = 0.0;
  do {
    norm2 = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      out[i] = rng.gaussian01();
      norm2 += out[i] * out[i];
    }
  } while (!(norm2 > 0.0));  // a zero vector has no direction (probability zero)
  const double radius = std::pow(rng.uniform01(), 1.0 / static_cast<double>(n));
  const double scale = radius / std::sqrt(norm2);
  for (std::size_t i = 0; i < n; ++i) {
    out[i] *= scale;
  }
}

}  // namespace jitstar::planner::geometry
