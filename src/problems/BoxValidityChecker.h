// A fast state validity checker for box worlds: bounds test plus axis-aligned boxes stored
// as flat lo/hi arrays (box-major), with early exit on the first separating coordinate.
// It also gives exact clearance (the Euclidean distance to the nearest invalid state), so
// that a straight motion can be certified free by the balls of its points' clearances
// (refine/ClearanceCertificate.h) instead of being checked at discrete points.
#pragma once

#include <ompl/base/StateValidityChecker.h>

#include <cstddef>
#include <vector>

#include "jitstar/Problem.h"

namespace jitstar {

class BoxValidityChecker : public ompl::base::StateValidityChecker {
 public:
  BoxValidityChecker(const ompl::base::SpaceInformationPtr& si, const Problem& problem);

  using ompl::base::StateValidityChecker::isValid;  // the overloads with distances
  bool isValid(const ompl::base::State* state) const override;

  /** The same test on raw coordinates (dimension() values). */
  bool isValid(const double* x) const {
    for (std::size_t d = 0; d < n_; ++d) {
      if (!(x[d] >= boundsLo_[d] && x[d] <= boundsHi_[d])) return false;
    }
    const double* lo = lo_.data();
    const double* hi = hi_.data();
    for (std::size_t k = 0; k < numBoxes_; ++k, lo += n_, hi += n_) {
      std::size_t d = 0;
      while (d < n_ && x[d] >= lo[d] && x[d] <= hi[d]) ++d;
      if (d == n_) return false;  // inside every slab: inside the (closed) box
    }
    return true;
  }

  /** Exact clearance (specs: CLEARANCE_EXACT): the Euclidean distance from the state to
   *  the nearest invalid state, that is to the nearest (closed) box or to the boundary of
   *  the bounds, whichever is closer; 0 for an invalid state (no penetration depth). */
  using ompl::base::StateValidityChecker::clearance;  // the overload with a valid state
  double clearance(const ompl::base::State* state) const override;

  /** The same on raw coordinates (dimension() values). */
  double clearance(const double* x) const;

  std::size_t dimension() const { return n_; }

 private:
  std::size_t n_;
  std::size_t numBoxes_;
  std::vector<double> boundsLo_, boundsHi_;
  std::vector<double> lo_, hi_;  ///< box k's corner coordinates at [k * n, (k + 1) * n)
};

}  // namespace jitstar
