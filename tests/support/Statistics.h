// Tolerances for Monte Carlo checks in tests.
#pragma once

#include <cmath>
#include <cstddef>

namespace jitstar::testing {

/** k sigma of an estimated proportion with expected value p from the given draws. */
inline double binomialTolerance(double p, std::size_t samples, double k = 5.0) {
  return k * std::sqrt(p * (1.0 - p) / static_cast<double>(samples));
}

}  // namespace jitstar::testing
