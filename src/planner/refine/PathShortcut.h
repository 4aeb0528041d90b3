// Shortcutting of a solution path through free space (beyond the paper).
//
// A solution found in the random geometric graph zig-zags between samples; in high
// dimensions the graph needs very many samples before its paths straighten. Planners that
// simplify each solution (AORRTC uses OMPL's PathSimplifier) converge much faster. This is
// the same idea inside JIT*. Each attempt is one of: two random points on the path
// (positions drawn uniformly by cost along it, or two waypoints) joined by a straight
// motion that replaces the part between them; or one waypoint pulled part of the way
// toward the midpoint of its neighbours; or, in a real vector space, one coordinate made
// linear between two points of the path while the others keep their course (the partial
// shortcut of Geraerts and Overmars: an arm's joint that swings out and back while the
// others must detour). A change is kept only when it lowers the objective's cost and is
// valid, so the cost never rises, whatever the objective.
//
// Works on OMPL states through the space information (interpolation) and the objective
// (motion costs); collision checks go through the caller's checks so that they are
// counted with the planner's other checks. Every segment a kept shortcut creates is
// checked as a whole by the motion check, with its end states: the two points split
// segments of the old path, whose checked points were those of the old segment. JIT*'s
// motion check is the clearance certificate (refine/ClearanceCertificate.h) where the
// validity checker's clearance is exact, and otherwise the check at the resolution, which
// can miss an obstacle's corner between two points: shortened paths hug obstacles.
#pragma once

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/util/RandomNumbers.h>

#include <functional>
#include <vector>

namespace jitstar::planner::refine {

/** Check of the straight motion between two states (the end states are also checked
 *  separately). */
using MotionCheck = std::function<bool(const ompl::base::State*, const ompl::base::State*)>;
/** Validity of one state. */
using StateCheck = std::function<bool(const ompl::base::State*)>;
/** True once the work must end (the planner's termination condition). */
using StopCheck = std::function<bool()>;

class PathShortcut {
 public:
  /** `partialShare`: the share of attempts that are partial shortcuts (real vector
   *  spaces only; elsewhere, and at 0, none). */
  PathShortcut(ompl::base::SpaceInformationPtr si, ompl::base::OptimizationObjectivePtr objective,
               MotionCheck motionValid, StateCheck stateValid, double partialShare = 0.0);

  /** Additive cost of a path (sum of the objective's motion costs). */
  double cost(const std::vector<ompl::base::State*>& path) const;

  /** Tries `attempts` random shortcuts on `path`, a valid path whose states the caller owns
   *  (allocated with the space information; states removed from it are freed, states added
   *  are allocated). The first and last states never change. Returns the number of
   *  shortcuts kept. `stop`, when set, is asked before each attempt and before each
   *  check of a partial shortcut's states: once it is true the path is left as it is (a
   *  valid path: a change is only made after all its checks passed). */
  unsigned int shorten(std::vector<ompl::base::State*>& path, unsigned int attempts, ompl::RNG& rng,
                       const StopCheck& stop = {}) const;

 private:
  double motionCost(const ompl::base::State* a, const ompl::base::State* b) const;
  /** Moves a random interior waypoint part of the way to its neighbours' midpoint when
   *  that is cheaper and valid (scratch states: midpoint, moved). */
  bool pull(std::vector<ompl::base::State*>& path, ompl::RNG& rng, ompl::base::State* midpoint,
            ompl::base::State* moved) const;

  /** Makes one random coordinate linear (by arc length) between two random points of the
   *  path when that is cheaper and valid (scratch states: the two points). */
  bool partial(std::vector<ompl::base::State*>& path, const std::vector<double>& segmentCost,
               double total, ompl::RNG& rng, ompl::base::State* a, ompl::base::State* b,
               const StopCheck& stop) const;

  ompl::base::SpaceInformationPtr si_;
  ompl::base::OptimizationObjectivePtr objective_;
  MotionCheck motionValid_;
  StateCheck stateValid_;
  /** Share of partial shortcuts; 0 outside real vector spaces. */
  double partialShare_{0.0};
  /** Coordinates of the real vector space (0 elsewhere). */
  unsigned int dimension_{0};
};

}  // namespace jitstar::planner::refine
