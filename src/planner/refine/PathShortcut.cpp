#include "refine/PathShortcut.h"

#include <algorithm>
#include <cstddef>
#include <utility>

namespace jitstar::refine {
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

}  // namespace

PathShortcut::PathShortcut(ompl::base::SpaceInformationPtr si,
                           ompl::base::OptimizationObjectivePtr objective, MotionCheck motionValid,
                           StateCheck stateValid)
    : si_(std::move(si)),
      objective_(std::move(objective)),
      motionValid_(std::move(motionValid)),
      stateValid_(std::move(stateValid)) {}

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

unsigned int PathShortcut::shorten(std::vector<ompl::base::State*>& path, unsigned int attempts,
                                   ompl::RNG& rng) const {
  unsigned int kept = 0;
  std::vector<double> segmentCost;
  ompl::base::State* a = si_->allocState();
  ompl::base::State* b = si_->allocState();
  for (unsigned int attempt = 0; attempt < attempts && path.size() >= 3; ++attempt) {
    const std::size_t segments = path.size() - 1;
    segmentCost.resize(segments);
    double total = 0.0;
    for (std::size_t i = 0; i < segments; ++i) {
      segmentCost[i] = motionCost(path[i], path[i + 1]);
      total += segmentCost[i];
    }
    if (!(total > 0.0)) break;

    const double move = rng.uniform01();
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
      double u = rng.uniformReal(0.0, total), v = rng.uniformReal(0.0, total);
      if (u > v) std::swap(u, v);
      const auto locate = [&](double s) {
        std::size_t i = 0;
        while (i + 1 < segments && s > segmentCost[i]) s -= segmentCost[i++];
        const double t = segmentCost[i] > 0.0 ? std::clamp(s / segmentCost[i], 0.0, 1.0) : 0.0;
        return PathPoint{i, t};
      };
      p = locate(u);
      q = locate(v);
      if (p.segment == q.segment) continue;  // one straight segment: nothing to shorten
    }

    si_->getStateSpace()->interpolate(path[p.segment], path[p.segment + 1], p.t, a);
    si_->getStateSpace()->interpolate(path[q.segment], path[q.segment + 1], q.t, b);
    // The cost of the path between the two points, and of the straight motion.
    double replaced = motionCost(a, path[p.segment + 1]);
    for (std::size_t i = p.segment + 1; i < q.segment; ++i) replaced += segmentCost[i];
    replaced += motionCost(path[q.segment], b);
    const double direct = motionCost(a, b);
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

}  // namespace jitstar::refine
