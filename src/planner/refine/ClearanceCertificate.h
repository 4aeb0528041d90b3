// An exact certificate that a straight motion is free, from the clearance of its points
// (beyond the paper).
//
// A state's clearance r is the distance, in the space's metric, to the nearest invalid
// state: the open ball of radius r about it holds valid states only. Two points p and q of
// a straight motion with d(p, q) < r_p + r_q cover the piece between them (a point of it
// farther than r_p from p and than r_q from q would make d(p, q) >= r_p + r_q). The
// certificate starts at one end and steps along the motion by the clearance of the point it
// leaves, so consecutive balls overlap by the next point's clearance, until a point's ball
// and the other end's overlap. Unlike checks at discrete points it cannot miss an
// obstacle's corner between two points: a shortcut that hugs obstacles is free when it is
// certified. It needs the motion to be a geodesic of the metric (d(a, x) + d(x, b) =
// d(a, b) for every x on it), as in real vector spaces, and clearance that is exact (an
// estimate that can exceed the true distance certifies nothing).
#pragma once

#include <ompl/base/SpaceInformation.h>

#include <cstdint>
#include <functional>

namespace jitstar::planner::refine {

/** Exact clearance of a state: the distance to the nearest invalid state (0 or less for an
 *  invalid state). */
using ClearanceFn = std::function<double(const ompl::base::State*)>;

/** Limits of one certificate. */
struct CertificateLimits {
  /** Not certified when a point's clearance is below this: a motion that grazes an
   *  obstacle (rounding, not a margin, decides whether it touches). */
  double minClearance{0.0};
  /** Not certified when the certificate needs more clearance evaluations than this (a
   *  motion that runs along an obstacle at a tiny distance). */
  std::uint64_t maxEvaluations{0};
};

/** What one certificate found. */
struct Certificate {
  bool free{false};              ///< certified free, end states included
  std::uint64_t evaluations{0};  ///< clearance evaluations made
};

/** Certifies the straight motion from a to b (si's interpolation and distance), end states
 *  included; scratch is a state of si's space the function overwrites. */
Certificate certifyMotion(const ompl::base::SpaceInformation& si, const ClearanceFn& clearance,
                          const ompl::base::State* a, const ompl::base::State* b,
                          const CertificateLimits& limits, ompl::base::State* scratch);

}  // namespace jitstar::planner::refine
