// Measures of n-balls and uniform draws from the unit n-ball: the shared geometry of
// informed sampling (the prolate hyperspheroid, sampling/) and of JIT Sample's lens
// (jit/). Both build on these and on nothing of each other.
//
// Everything works on plain double arrays of length n (no OMPL state types).
#pragma once

#include <ompl/util/RandomNumbers.h>

#include <cstddef>

namespace jitstar::planner::geometry {

/** zeta_n = pi^(n/2) / Gamma(n/2 + 1), the measure of the unit n-ball (zeta_0 = 1). */
double unitBallMeasure(std::size_t n);

/** zeta_n r^n, the measure of an n-ball of radius r (0 for r <= 0). */
double ballMeasure(std::size_t n, double r);

/** Writes a point drawn uniformly from the closed unit n-ball to out[0..n): an isotropic normal
 *  direction scaled by U^(1/n). Uses rng.gaussian01() and rng.uniform01(); no allocation. */
void sampleUniformInUnitBall(ompl::RNG& rng, std::size_t n, double* out);

}  // namespace jitstar::planner::geometry
