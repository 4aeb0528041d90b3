// Direct informed sampling for the path-length objective (Gammell et al. 2018).
//
// The informed set of a shortest-path problem with start a, goal b and a best solution cost
// c_best is the prolate hyperspheroid (PHS) {x : |x - a| + |x - b| <= c_best}. Its transverse
// (major) semi-axis is c_best / 2 and its conjugate (minor) semi-axes are
// sqrt(c_best^2 - c_min^2) / 2 with c_min = |b - a|.
//
// Everything here works on plain double arrays of length n (no OMPL state types), so it can be
// used on the hot path of a sampler.
#pragma once

#include <ompl/util/RandomNumbers.h>

#include <cstddef>
#include <vector>

namespace jitstar::planner::sampling {

/** Lebesgue measure of the prolate hyperspheroid with focal distance cmin and transverse
 *  diameter cbest in R^n: zeta_n * (cbest / 2) * (sqrt(cbest^2 - cmin^2) / 2)^(n - 1).
 *  Returns +inf for cbest = +inf, 0 for cbest <= cmin (the set is the focal segment or empty),
 *  and NaN if either argument is NaN. */
double prolateHyperspheroidMeasure(std::size_t n, double cmin, double cbest);

/** Uniform sampler of the prolate hyperspheroid {x : |x - a| + |x - b| <= cbest} in R^n.
 *
 *  A draw from the unit n-ball is scaled by the semi-axes (cbest/2 along e1, the conjugate
 *  semi-axis along e2..en), reflected by a Householder reflection that maps e1 onto the focal
 *  axis (b - a) / |b - a| (up to sign, which the symmetric PHS does not see) and translated to
 *  the centre (a + b) / 2. Cost per sample O(n), no allocation. If a == b the PHS is the ball of
 *  radius cbest / 2 about a and no reflection is applied. */
class PhsSampler {
 public:
  /** Throws std::invalid_argument if the foci are empty, of different sizes or not finite. */
  PhsSampler(const std::vector<double>& focusA, const std::vector<double>& focusB);

  /** Writes one uniform draw from the PHS of transverse diameter cbest to out[0..dimension()).
   *
   *  Precondition: minCost() < cbest < inf. If cbest <= minCost() (the set degenerates to the
   *  focal segment or is empty) the centre is written and no random numbers are consumed.
   *  Throws std::invalid_argument if cbest is infinite or NaN (the set is unbounded). */
  void sample(ompl::RNG& rng, double cbest, double* out) const;

  /** |x - a| + |x - b|: x lies in the PHS of diameter cbest iff focalSum(x) <= cbest. */
  double focalSum(const double* x) const;

  /** c_min = |b - a|, the cost of the straight line between the foci. */
  double minCost() const { return minCost_; }
  std::size_t dimension() const { return centre_.size(); }
  const std::vector<double>& centre() const { return centre_; }
  /** Unit vector along b - a (zero vector if a == b). */
  const std::vector<double>& axis() const { return axis_; }
  /** Measure of the PHS of diameter cbest (see prolateHyperspheroidMeasure). */
  double measure(double cbest) const;

 private:
  std::vector<double> focusA_;
  std::vector<double> focusB_;
  std::vector<double> centre_;
  std::vector<double> axis_;
  // Householder vector w with |w| = sqrt(2): the reflection is H y = y - w (w . y) and
  // H e1 = +-axis_. Empty when no reflection is needed (a == b).
  std::vector<double> householder_;
  double minCost_{0.0};
};

}  // namespace jitstar::planner::sampling
