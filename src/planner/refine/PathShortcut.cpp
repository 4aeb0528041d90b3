#include "refine/PathShortcut.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <cstddef>
#include <tuple>
#include <utility>

namespace jitstar::planner::refine {
namespace {

/** A shortcut must save this share of the replaced cost: rounding noise is no shortcut. */
constexpr double kMinRelativeSaving = 1e-9;
/** Share of attempts that join two waypoints (removing the ones between). */
constexpr double kWaypointShare = 0.3;
/** Share of attempts that pull one waypoint toward the midpoint of its neighbours (a
 *  random part of the way): this moves a waypoint that no shortcut can remove, such as
 *  one in a narrow passage, toward where the shorter path crosses it. The rest join two
 *  points inside segments. */
constexpr double kPullShare = 0.3;

/** A point on the path: segment index and parameter along it. */
struct PathPoint {
  std::size_t segment{0};
  double t{0.0};
};

/** The point at cost `s` along a path of these segment costs. */
PathPoint locate(const std::vector<double>& segmentCost, double s) {
  const std::size_t segments = segmentCost.size();
  std::size_t i = 0;
  while (i + 1 < segments && s > segmentCost[i]) s -= segmentCost[i++];
  const double t = segmentCost[i] > 0.0 ? std::clamp(s / segmentCost[i], 0.0, 1.0) : 0.0;
  return PathPoint{i, t};
}

/** Two points drawn uniformly by cost along the path, the first no later. */
std::pair<PathPoint, PathPoint> drawPoints(const std::vector<double>& segmentCost, double total,
                                           ompl::RNG& rng) {
  double u = rng.uniformReal(0.0, total), v = rng.uniformReal(0.0, total);
  if (u > v) std::swap(u, v);
  return {locate(segmentCost, u), locate(segmentCost, v)};
}

double* coordinates(ompl::base::State* s) {
  return s->as<ompl::base::RealVectorStateSpace::StateType>()->values;
}

}  // namespace

PathShortcut::PathShortcut(ompl::base::SpaceInformationPtr si,
                           ompl::base::OptimizationObjectivePtr objective, MotionCheck motionValid,
                           StateCheck stateValid, double partialShare)
    : si_(std::move(si)),
      objective_(std::move(objective)),
      motionValid_(std::move(motionValid)),
      stateValid_(std::move(stateValid)) {
  if (si_->getStateSpace()->getType() == ompl::base::STATE_SPACE_REAL_VECTOR &&
      partialShare > 0.0) {
    partialShare_ = std::min(partialShare, 1.0);
    dimension_ = si_->getStateDimension();
  }
}

double PathShortcut::motionCost(const ompl::base::State* a, const ompl::base::State* b) const {
  return objective_->motionCost(a, b).value();
}

double PathShortcut::cost(const std::vector<ompl::base::State*>& path) const {
  double c = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) c += motionCost(path[i - 1], path[i]);
  return c;
}

bool PathShortcut::pull(std::vector<ompl::base::State*>& path, ompl::RNG& rng,
                        ompl::base::State* midpoint, ompl::base::State* moved) const {
  const auto i = static_cast<std::size_t>(rng.uniformInt(1, static_cast<int>(path.size()) - 2));
  const auto& space = *si_->getStateSpace();
  space.interpolate(path[i - 1], path[i + 1], 0.5, midpoint);
  space.interpolate(path[i], midpoint, rng.uniformReal(0.0, 1.0), moved);
  const double before = motionCost(path[i - 1], path[i]) + motionCost(path[i], path[i + 1]);
  const double after = motionCost(path[i - 1], moved) + motionCost(moved, path[i + 1]);
  if (!(after < before * (1.0 - kMinRelativeSaving))) return false;
  if (!stateValid_(moved) || !motionValid_(path[i - 1], moved) || !motionValid_(moved, path[i + 1]))
    return false;
  si_->copyState(path[i], moved);
  return true;
}

bool PathShortcut::partial(std::vector<ompl::base::State*>& path,
                           const std::vector<double>& segmentCost, double total, ompl::RNG& rng,
                           ompl::base::State* a, ompl::base::State* b,
                           const StopCheck& stop) const {
  const auto [p, q] = drawPoints(segmentCost, total, rng);
  // At least one waypoint between the two points: else one straight piece.
  if (q.segment == p.segment) return false;
  const auto& space = *si_->getStateSpace();
  space.interpolate(path[p.segment], path[p.segment + 1], p.t, a);
  space.interpolate(path[q.segment], path[q.segment + 1], q.t, b);
  const auto j = static_cast<unsigned int>(rng.uniformInt(0, static_cast<int>(dimension_) - 1));

  // The waypoints between the two points, coordinate j moved onto the line from a to b at
  // their share of the arc length from a.
  std::vector<ompl::base::State*> moved;
  moved.reserve(q.segment - p.segment);
  for (std::size_t i = p.segment + 1; i <= q.segment; ++i)
    moved.push_back(si_->cloneState(path[i]));
  const auto release = [&] {
    for (ompl::base::State* s : moved) si_->freeState(s);
  };
  std::vector<double> arc(moved.size());
  double length = si_->distance(a, path[p.segment + 1]);
  for (std::size_t k = 0; k < moved.size(); ++k) {
    arc[k] = length;
    length +=
        si_->distance(path[p.segment + 1 + k], k + 1 < moved.size() ? path[p.segment + 2 + k] : b);
  }
  const double aj = coordinates(a)[j], bj = coordinates(b)[j];
  bool changed = false;
  for (std::size_t k = 0; k < moved.size(); ++k) {
    double& x = coordinates(moved[k])[j];
    const double line = aj + (bj - aj) * (length > 0.0 ? arc[k] / length : 0.0);
    changed = changed || line != x;
    x = line;
  }
  if (!changed) {
    release();
    return false;
  }
  // The old segments from p's to q's, and the new ones (the end segments split at a and
  // b: a segment's cost need not be the sum of its pieces').
  double before = 0.0;
  for (std::size_t i = p.segment; i <= q.segment; ++i) before += segmentCost[i];
  double after = (p.t > 0.0 ? motionCost(path[p.segment], a) : 0.0) + motionCost(a, moved.front()) +
                 motionCost(moved.back(), b) +
                 (q.t < 1.0 ? motionCost(b, path[q.segment + 1]) : 0.0);
  for (std::size_t k = 0; k + 1 < moved.size(); ++k) after += motionCost(moved[k], moved[k + 1]);
  bool keep = after < before * (1.0 - kMinRelativeSaving);
  // A long partial shortcut checks many motions: the termination condition is asked
  // before each.
  for (std::size_t k = 0; keep && k < moved.size(); ++k)
    keep = !(stop && stop()) && stateValid_(moved[k]) &&
           motionValid_(k == 0 ? a : moved[k - 1], moved[k]);
  keep = keep && motionValid_(moved.back(), b);
  if (keep && p.t > 0.0) keep = stateValid_(a) && motionValid_(path[p.segment], a);
  if (keep && q.t < 1.0) keep = stateValid_(b) && motionValid_(b, path[q.segment + 1]);
  if (!keep) {
    release();
    return false;
  }
  // path[0..p.segment], a, moved, b, path[q.segment + 1..] (a and b only where they are
  // not waypoints already).
  std::vector<ompl::base::State*> next;
  next.reserve(path.size() + 2);
  for (std::size_t i = 0; i <= p.segment; ++i) next.push_back(path[i]);
  if (p.t > 0.0) next.push_back(si_->cloneState(a));
  next.insert(next.end(), moved.begin(), moved.end());
  if (q.t < 1.0) next.push_back(si_->cloneState(b));
  for (std::size_t i = q.segment + 1; i < path.size(); ++i) next.push_back(path[i]);
  for (std::size_t i = p.segment + 1; i <= q.segment; ++i) si_->freeState(path[i]);
  path = std::move(next);
  return true;
}

unsigned int PathShortcut::shorten(std::vector<ompl::base::State*>& path, unsigned int attempts,
                                   ompl::RNG& rng, const StopCheck& stop) const {
  unsigned int kept = 0;
  std::vector<double> segmentCost;
  ompl::base::State* a = si_->allocState();
  ompl::base::State* b = si_->allocState();
  for (unsigned int attempt = 0; attempt < attempts && path.size() >= 3; ++attempt) {
    // Each attempt can cost several motion checks: the time budget holds between them.
    if (stop && stop()) break;
    const std::size_t segments = path.size() - 1;
    segmentCost.resize(segments);
    double total = 0.0;
    for (std::size_t i = 0; i < segments; ++i) {
      segmentCost[i] = motionCost(path[i], path[i + 1]);
      total += segmentCost[i];
    }
    if (!(total > 0.0)) break;

    double move = rng.uniform01();
    if (partialShare_ > 0.0) {
      if (move < partialShare_) {
        if (partial(path, segmentCost, total, rng, a, b, stop)) ++kept;
        continue;
      }
      // The rest of the draw keeps the other moves' shares among themselves.
      move = (move - partialShare_) / (1.0 - partialShare_);
    }
    if (move >= 1.0 - kPullShare) {
      if (pull(path, rng, a, b)) ++kept;
      continue;
    }
    PathPoint p, q;
    if (move < kWaypointShare) {
      // Two waypoints at least two apart: the waypoints between them are dropped.
      std::size_t i = static_cast<std::size_t>(rng.uniformInt(0, static_cast<int>(segments) - 2));
      std::size_t j = static_cast<std::size_t>(
          rng.uniformInt(static_cast<int>(i) + 2, static_cast<int>(segments)));
      p = {i, 0.0};
      q = {j - 1, 1.0};
    } else {
      // Two points drawn uniformly by cost along the path.
      std::tie(p, q) = drawPoints(segmentCost, total, rng);
      if (p.segment == q.segment) continue;  // one straight segment: nothing to shorten
    }

    si_->getStateSpace()->interpolate(path[p.segment], path[p.segment + 1], p.t, a);
    si_->getStateSpace()->interpolate(path[q.segment], path[q.segment + 1], q.t, b);
    // The old segments from p's to q's, and what replaces them: the pieces of the two
    // end segments left and the straight motion (a segment's cost need not be the sum
    // of its pieces', e.g. an integral evaluated at a resolution).
    double replaced = 0.0;
    for (std::size_t i = p.segment; i <= q.segment; ++i) replaced += segmentCost[i];
    const double direct = (p.t > 0.0 ? motionCost(path[p.segment], a) : 0.0) + motionCost(a, b) +
                          (q.t < 1.0 ? motionCost(b, path[q.segment + 1]) : 0.0);
    if (!(direct < replaced * (1.0 - kMinRelativeSaving))) continue;
    // The shortcut first (it is what usually fails), then its end states and the two
    // pieces left of the old segments.
    if (!motionValid_(a, b)) continue;
    if (p.t > 0.0 && !(stateValid_(a) && motionValid_(path[p.segment], a))) continue;
    if (q.t < 1.0 && !(stateValid_(b) && motionValid_(b, path[q.segment + 1]))) continue;

    // path[0..p.segment], a, b, path[q.segment + 1..]: a and b replace the waypoints
    // p.segment + 1 .. q.segment; a point at a waypoint (t = 0 or 1) is not duplicated.
    std::vector<ompl::base::State*> next;
    next.reserve(path.size() + 2);
    for (std::size_t i = 0; i <= p.segment; ++i) next.push_back(path[i]);
    if (p.t > 0.0) next.push_back(si_->cloneState(a));
    if (q.t < 1.0) {
      next.push_back(si_->cloneState(b));
    } else {
      next.push_back(path[q.segment + 1]);
    }
    const std::size_t resume = q.segment + (q.t < 1.0 ? 1 : 2);
    for (std::size_t i = resume; i < path.size(); ++i) next.push_back(path[i]);
    for (std::size_t i = p.segment + 1; i <= q.segment; ++i) si_->freeState(path[i]);
    path = std::move(next);
    ++kept;
  }
  si_->freeState(a);
  si_->freeState(b);
  return kept;
}

}  // namespace jitstar::planner::refine
