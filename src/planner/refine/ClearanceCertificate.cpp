#include "refine/ClearanceCertificate.h"

namespace jitstar::planner::refine {

Certificate certifyMotion(const ompl::base::SpaceInformation& si, const ClearanceFn& clearance,
                          const ompl::base::State* a, const ompl::base::State* b,
                          const CertificateLimits& limits, ompl::base::State* scratch) {
  Certificate c;
  const auto evaluate = [&](const ompl::base::State* s) {
    ++c.evaluations;
    return clearance(s);
  };
  const double ra = evaluate(a);
  if (!(ra >= limits.minClearance) || !(ra > 0.0)) return c;
  const double rb = evaluate(b);
  if (!(rb >= limits.minClearance) || !(rb > 0.0)) return c;
  const double length = si.distance(a, b);
  if (!(length >= 0.0)) return c;  // NaN
  // p: the point the balls have reached, at arc length s from a, with clearance r.
  const ompl::base::State* p = a;
  double s = 0.0, r = ra;
  while (!(si.distance(p, b) < r + rb)) {
    if (c.evaluations >= limits.maxEvaluations) return c;
    // The next point at distance r from p: its ball overlaps p's by its own clearance.
    s += r;
    if (!(s < length)) return c;  // cannot happen while p's ball misses b's (rounding guard)
    si.getStateSpace()->interpolate(a, b, s / length, scratch);
    r = evaluate(scratch);
    if (!(r >= limits.minClearance) || !(r > 0.0)) return c;
    p = scratch;
  }
  c.free = true;
  return c;
}

}  // namespace jitstar::planner::refine
