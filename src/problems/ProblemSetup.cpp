// OMPL setup for a box-world problem, and independent path re-validation.
#include <ompl/base/ScopedState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <sstream>
#include <string>

#include "jitstar/Problem.h"
#include "problems/BoxValidityChecker.h"

namespace ob = ompl::base;

namespace jitstar {

BoxValidityChecker::BoxValidityChecker(const ob::SpaceInformationPtr& si, const Problem& problem)
    : ob::StateValidityChecker(si), n_(problem.dimension()), numBoxes_(problem.boxes.size()) {
  boundsLo_.reserve(n_);
  boundsHi_.reserve(n_);
  for (const auto& [lo, hi] : problem.bounds) {
    boundsLo_.push_back(lo);
    boundsHi_.push_back(hi);
  }
  lo_.reserve(n_ * numBoxes_);
  hi_.reserve(n_ * numBoxes_);
  for (const Box& b : problem.boxes) {
    for (std::size_t d = 0; d < n_; ++d) {
      // Same expressions as Problem::isValid, so both tests agree bit for bit.
      const double half = 0.5 * b.widths[d];
      lo_.push_back(b.center[d] - half);
      hi_.push_back(b.center[d] + half);
    }
  }
  specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::EXACT;
}

bool BoxValidityChecker::isValid(const ob::State* state) const {
  return isValid(state->as<ob::RealVectorStateSpace::StateType>()->values);
}

double BoxValidityChecker::clearance(const ob::State* state) const {
  return clearance(state->as<ob::RealVectorStateSpace::StateType>()->values);
}

double BoxValidityChecker::clearance(const double* x) const {
  if (!isValid(x)) return 0.0;
  // Outside the bounds is invalid: the nearest such state is across the nearest face.
  double nearest = std::numeric_limits<double>::infinity();
  for (std::size_t d = 0; d < n_; ++d)
    nearest = std::min({nearest, x[d] - boundsLo_[d], boundsHi_[d] - x[d]});
  // The distance to a closed box: its coordinates' distances to their slabs. Squared, with
  // an early exit once a box is farther than the nearest so far.
  double best = nearest * nearest;
  const double* lo = lo_.data();
  const double* hi = hi_.data();
  for (std::size_t k = 0; k < numBoxes_; ++k, lo += n_, hi += n_) {
    double s = 0.0;
    for (std::size_t d = 0; d < n_ && s < best; ++d) {
      const double e = x[d] < lo[d] ? lo[d] - x[d] : (x[d] > hi[d] ? x[d] - hi[d] : 0.0);
      s += e * e;
    }
    best = std::min(best, s);
  }
  return std::sqrt(best);
}

ProblemSetup makeSetup(const Problem& p) {
  p.validate();
  const auto n = static_cast<unsigned int>(p.dimension());
  auto space = std::make_shared<ob::RealVectorStateSpace>(n);
  ob::RealVectorBounds bounds(n);
  for (unsigned int d = 0; d < n; ++d) {
    bounds.setLow(d, p.bounds[d].first);
    bounds.setHigh(d, p.bounds[d].second);
  }
  space->setBounds(bounds);

  ProblemSetup setup;
  setup.si = std::make_shared<ob::SpaceInformation>(space);
  setup.si->setStateValidityChecker(std::make_shared<BoxValidityChecker>(setup.si, p));
  setup.si->setStateValidityCheckingResolution(p.resolution);
  setup.si->setup();

  ob::ScopedState<ob::RealVectorStateSpace> start(space), goal(space);
  for (unsigned int d = 0; d < n; ++d) {
    start[d] = p.start[d];
    goal[d] = p.goal[d];
  }
  setup.pdef = std::make_shared<ob::ProblemDefinition>(setup.si);
  setup.pdef->setStartAndGoalStates(start, goal);
  setup.pdef->setOptimizationObjective(
      std::make_shared<ob::PathLengthOptimizationObjective>(setup.si));
  return setup;
}

namespace {

std::string pointString(const std::vector<double>& x) {
  std::ostringstream os;
  os.precision(9);
  os << '[';
  for (std::size_t d = 0; d < x.size(); ++d) os << (d ? ", " : "") << x[d];
  os << ']';
  return os.str();
}

double distance(const std::vector<double>& a, const std::vector<double>& b) {
  double s = 0.0;
  for (std::size_t d = 0; d < a.size(); ++d) s += (a[d] - b[d]) * (a[d] - b[d]);
  return std::sqrt(s);
}

/** Relative slack below a known optimum for rounding (a path of the optimum's length,
 *  summed over its segments, may come out a few ulps shorter). */
constexpr double kOptimumTolerance = 1e-9;

/** The smallest t in [0, 1] at which a + t (b - a) lies in the closed box, if any: the
 *  intersection of the segment's parameter intervals inside each slab (exact up to
 *  rounding, whatever the segment's length or the problem's resolution). */
std::optional<double> segmentHitsBox(const std::vector<double>& a, const std::vector<double>& b,
                                     const Box& box) {
  double t0 = 0.0, t1 = 1.0;
  for (std::size_t d = 0; d < a.size(); ++d) {
    // Same expressions as Problem::isValid, so both tests agree on the box's faces.
    const double half = 0.5 * box.widths[d];
    const double lo = box.center[d] - half, hi = box.center[d] + half;
    const double delta = b[d] - a[d];
    if (delta == 0.0) {
      if (a[d] < lo || a[d] > hi) return std::nullopt;  // parallel to the slab, outside it
      continue;
    }
    double enter = (lo - a[d]) / delta, leave = (hi - a[d]) / delta;
    if (enter > leave) std::swap(enter, leave);
    t0 = std::max(t0, enter);
    t1 = std::min(t1, leave);
    if (t0 > t1) return std::nullopt;
  }
  return t0;
}

PathCheck fail(std::string reason) {
  PathCheck c;
  c.valid = false;
  c.reason = std::move(reason);
  return c;
}

}  // namespace

PathCheck validatePath(const Problem& p, const std::vector<std::vector<double>>& path, double tol) {
  const std::size_t n = p.dimension();
  if (path.empty()) return fail("the path is empty");
  for (std::size_t i = 0; i < path.size(); ++i) {
    const std::string name = "waypoint " + std::to_string(i);
    if (path[i].size() != n) {
      return fail(name + " has " + std::to_string(path[i].size()) + " coordinates, expected " +
                  std::to_string(n));
    }
    for (std::size_t d = 0; d < n; ++d) {
      if (!std::isfinite(path[i][d])) return fail(name + " has a non-finite coordinate");
      if (path[i][d] < p.bounds[d].first || path[i][d] > p.bounds[d].second) {
        return fail(name + " " + pointString(path[i]) + " is out of bounds in coordinate " +
                    std::to_string(d));
      }
    }
  }
  if (const double e = distance(path.front(), p.start); !(e <= tol)) {
    return fail("the path starts at " + pointString(path.front()) + ", not at the start " +
                pointString(p.start) + " (distance " + std::to_string(e) + ")");
  }
  if (const double e = distance(path.back(), p.goal); !(e <= tol)) {
    return fail("the path ends at " + pointString(path.back()) + ", not at the goal " +
                pointString(p.goal) + " (distance " + std::to_string(e) + ")");
  }

  PathCheck result;
  if (!p.isValid(path.front().data())) {
    return fail("waypoint 0 " + pointString(path.front()) + " is in collision");
  }
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const auto& a = path[i];
    const auto& b = path[i + 1];
    result.length += distance(a, b);
    // Bounds are convex and both waypoints are inside them: only the boxes can be hit.
    for (std::size_t k = 0; k < p.boxes.size(); ++k) {
      if (const auto t = segmentHitsBox(a, b, p.boxes[k])) {
        std::vector<double> x(n);
        for (std::size_t d = 0; d < n; ++d) x[d] = a[d] + *t * (b[d] - a[d]);
        std::ostringstream os;
        os << "segment " << i << " (waypoint " << i << " to " << i + 1
           << ") is in collision: it enters boxes[" << k << "] at " << pointString(x)
           << " (fraction " << *t << " of the segment)";
        return fail(os.str());
      }
    }
  }
  // A relative tolerance for the rounding of a sum of segment lengths.
  if (p.optimalCost && result.length < *p.optimalCost * (1.0 - kOptimumTolerance)) {
    std::ostringstream os;
    os.precision(9);
    os << "the path's length " << result.length << " is below the problem's known optimum "
       << *p.optimalCost << ": no valid path is that short";
    return fail(os.str());
  }
  result.valid = true;
  return result;
}

}  // namespace jitstar
