// D_tanh (paper Eq. 3) and its parameters.
#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "jitstar/MotionPerformance.h"

namespace jitstar {

void ManipulabilityParams::validate() const {
  if (!(eta > 0.0) || !std::isfinite(eta))
    throw std::invalid_argument("manipulability: eta must be positive and finite, got " +
                                std::to_string(eta));
  if (!(eps > 0.0) || !std::isfinite(eps))
    throw std::invalid_argument("manipulability: eps must be positive and finite, got " +
                                std::to_string(eps));
}

double manipulabilityPenalty(double sigmaMin, double eta, double eps) {
  const double s = std::max(0.0, sigmaMin) + eps;
  return std::tanh(eta / s) / s;
}

}  // namespace jitstar
