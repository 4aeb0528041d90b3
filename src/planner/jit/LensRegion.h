// Geometry of the JIT Sample priority region (paper Def. 2, Eq. 10).
//
// For an edge (x_s, x_t) of cost c the priority region is the lens
//   X_R = B(x_s, c) ∩ B(x_t, c) (∩ X_f),
// two n-balls of radius c whose centres are c apart: two hyperspherical caps of radius c and
// height c/2 glued at the bisecting hyperplane. The lens measure computed here ignores the
// intersection with the informed set X_f, as the paper does; the sample count only needs a
// density that is consistent between batches, and samples outside X_f are rejected when drawn.
//
// Everything works on plain double arrays of length n (no OMPL state types). Ball measures
// and unit-ball draws are in geometry/UnitBall.h.
#pragma once

#include <ompl/util/RandomNumbers.h>

#include <cstddef>

namespace jitstar::planner::jit {

/** Measure of the n-dimensional hyperspherical cap of radius r and height h, via the regularised
 *  incomplete beta function:
 *    h <= r: 0.5 zeta_n r^n I_x((n+1)/2, 1/2),        x = (2rh - h^2) / r^2,
 *    h >  r: zeta_n r^n (1 - 0.5 I_x((n+1)/2, 1/2))  (ball minus the complementary cap).
 *  h is clamped to [0, 2r]; r <= 0 gives 0. Requires n >= 1 (n = 1: the cap is the segment of
 *  length h). NaN arguments give NaN. */
double capMeasure(std::size_t n, double r, double h);

/** The same cap through the paper's Eq. 10 with its typo corrected ((1-n)/2 instead of 1-n/2):
 *    zeta_n r^n (1/2 - t Gamma(1+n/2) / (sqrt(pi) Gamma((n+1)/2)) 2F1(1/2, (1-n)/2; 3/2; t^2)),
 *  t = (r - h) / r. Evaluated with boost::math::hypergeometric_pFq (a terminating series for odd
 *  n, convergent for t^2 <= 1 otherwise). The expression is odd in t, so it also holds for
 *  r < h <= 2r. Same clamping as capMeasure. A reference for tests; prefer capMeasure. */
double capMeasureHypergeometric(std::size_t n, double r, double h);

/** lambda(X_R) = 2 capMeasure(n, c, c/2): the intersection of two n-balls of radius c whose
 *  centres are c apart. 0 for c <= 0. */
double lensMeasure(std::size_t n, double c);

/** General lens: two n-balls of radius c whose centres are d apart (d = c gives
 *  lensMeasure(n, c)): 2 capMeasure(n, c, c - d/2), 0 if d >= 2c. */
double lensMeasure(std::size_t n, double c, double d);

/** Radius of the smallest ball about the midpoint of the centres that contains the lens of two
 *  balls of radius c whose centres are d apart: sqrt(c^2 - d^2/4) (c sqrt(3)/2 for d = c),
 *  0 if d >= 2c. */
double lensBoundingRadius(double c, double d);

/** lensMeasure(n, 1) / ballMeasure(n, sqrt(3)/2): the probability that a uniform draw from the
 *  lens's bounding ball lies in the lens (d = c). The expected number of drawInLens attempts
 *  per accepted sample is its reciprocal (about 1.9 for n = 2, 3.4 for n = 16, 6.1 for n = 64;
 *  sampling B(xs, c) instead needs about 2.6 for n = 2, 34 for n = 16, 6e4 for n = 64). */
double lensAcceptanceRatio(std::size_t n);

/** Number of JIT samples for a lens: m = ceil(rho * lensMeasure * graphSamples / informedMeasure)
 *  clamped to [1, maxSamples]. Degenerate inputs:
 *   - maxSamples == 0 returns 0 (JIT sampling disabled);
 *   - NaN in any argument, rho <= 0, lensMeasure <= 0, graphSamples == 0 return 1;
 *   - informedMeasure <= 0 (an empty/degenerate informed set, in which lens samples would be
 *     rejected anyway) returns 1;
 *   - informedMeasure = +inf (no bound on the informed set) returns 1 (the density is 0), unless
 *     lensMeasure is also +inf (undefined ratio), which also returns 1;
 *   - lensMeasure = +inf or rho = +inf with a finite informedMeasure, or any m above maxSamples
 *     (including overflow), returns maxSamples. */
std::size_t lensSampleCount(double rho, double lensMeasure, std::size_t graphSamples,
                            double informedMeasure, std::size_t maxSamples);

/** ||x - xs|| < c and ||x - xt|| < c (strict, as in the paper's definition). */
bool inLens(const double* x, const double* xs, const double* xt, double c, std::size_t n);

/** One rejection-sampling attempt for the lens B(xs, c) ∩ B(xt, c): draws out uniformly from the
 *  lens's bounding ball (radius lensBoundingRadius(c, |xs - xt|) about the midpoint of xs and xt,
 *  i.e. c sqrt(3)/2 when |xs - xt| = c) and returns inLens(out, xs, xt, c, n). Accepted draws are
 *  uniform in the lens. out is always written; it must not alias xs or xt. Precondition: c finite
 *  and > 0 (otherwise the draw is the midpoint and the result is false). No allocation. */
bool drawInLens(ompl::RNG& rng, const double* xs, const double* xt, double c, std::size_t n,
                double* out);

}  // namespace jitstar::planner::jit
