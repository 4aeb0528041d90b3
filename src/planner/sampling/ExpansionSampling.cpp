// Expansion sampling: while the reverse search cannot reach the start and no solution is
// known, part of each batch is placed a short step from the reverse tree (or the start)
// toward a uniform sample, as an RRT extends its tree. A goal in a narrow pocket (a
// gripper between shelf boards) has no valid edge to uniform samples, which lie far apart
// in high dimensions; the reverse search then ends at the goal batch after batch, the
// forward search never starts, and JIT Sample (which needs a blocked forward edge) never
// fires. Short steps give the reverse tree edges it can validate.
//
// The step adapts like an expansive planner's: it starts at the graph's r-disc radius,
// is halved after every stalled batch in which the reverse tree did not grow (down to two
// collision-checking steps) and grows by half (up to that radius) after one in which it
// did. The rest of every batch stays uniform, so the sample set stays dense everywhere.
// Expansion samples skip the sample filter (the danger field): they are placed for
// connectivity, and a goal between shelf boards is often a risky state itself. JIT Edge
// rests in the reverse search of a stalled batch (ReverseSearch.cpp).
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <cmath>

#include "JITstarImpl.h"

namespace jitstar {

namespace {
/** Centres compared per expansion sample (all of a smaller tree). */
constexpr std::size_t kCentreCandidates = 64;
/** Share of expansion steps taken toward the start. */
constexpr double kStartBias = 0.05;
/** Share of expansion steps taken from the start. */
constexpr double kStartShare = 0.1;
/** Draws allowed per expansion sample wanted (rejections by bounds, informed set and
 *  collisions). */
constexpr std::size_t kDrawsPerSample = 10;
/** The same in a patient batch (expansion_patience). */
constexpr std::size_t kPatientDrawsPerSample = 100;
/** The smallest step, in collision-checking steps of the space. */
constexpr double kMinStepResolutions = 2.0;
/** The step's change after a stalled batch in which the reverse tree grew / did not. */
constexpr double kStepGrowth = 1.5;
constexpr double kStepShrink = 0.5;
}  // namespace

bool JITstar::Impl::reverseSearchStalled() const {
  return !hasExactSolution() && counters_.batches > 0 && !reverseValid(starts_.front());
}

unsigned int JITstar::Impl::sampleExpansion(unsigned int count,
                                            const ompl::base::PlannerTerminationCondition& ptc) {
  if (count == 0) return 0;
  ++counters_.stalledBatches;
  // The tree of the finished reverse search (entries may have been pruned since).
  std::vector<VertexId> tree;
  tree.reserve(reverseTree_.size() + 1);
  for (VertexId id : reverseTree_)
    if (graph_[id].alive && reverseValid(id)) tree.push_back(id);

  const double maxStep = graph_.radius();
  const double minStep =
      kMinStepResolutions * si_->getStateValidityCheckingResolution() * si_->getMaximumExtent();
  if (!(expansionStep_ > 0.0)) {
    expansionStep_ = maxStep;
  } else if (tree.size() > stalledTreeSize_) {
    expansionStep_ = std::min(kStepGrowth * expansionStep_, maxStep);
  } else {
    expansionStep_ = std::max(kStepShrink * expansionStep_, minStep);
  }
  stalledTreeSize_ = tree.size();
  if (!(expansionStep_ > 0.0) || !std::isfinite(expansionStep_)) return 0;

  const int last = static_cast<int>(tree.size()) - 1;
  // In R^n the centre candidates of a draw are a window of consecutive rows of the tree
  // in a random order (sampling/CentreWindow.h): one random number and a vectorised scan
  // per draw, where drawing each candidate costs a random number and cache misses (on the
  // Baxter problems the window takes the CPU time to the first solution to 0.75x).
  const bool windows = graph_.packedCoordinates() && tree.size() > kCentreCandidates;
  if (windows) {
    for (std::size_t i = tree.size() - 1; i > 0; --i)
      std::swap(tree[i], tree[static_cast<std::size_t>(rng_.uniformInt(0, static_cast<int>(i)))]);
    centreWindow_.reset(tree.size(), dimension_);
    for (std::size_t r = 0; r < tree.size(); ++r)
      centreWindow_.setRow(
          r, graph_[tree[r]].state->as<ompl::base::RealVectorStateSpace::StateType>()->values);
  }
  // Owned by a scope guard: the validity checker may throw.
  ompl::base::ScopedState<> scopedTarget(si_);
  ompl::base::State* target = scopedTarget.get();
  unsigned int added = 0;
  // A patient batch (after expansion_patience stalled batches; 0: never) draws until the
  // tree has its share of the samples: in a pocket nearly every step from the tree
  // collides, and with a few draws per sample the steps from the start, which rarely
  // collide, would fill the batch.
  const bool patient =
      settings_.expansionPatience > 0 && counters_.stalledBatches > settings_.expansionPatience;
  const unsigned int startCap =
      patient ? static_cast<unsigned int>(std::ceil(kStartShare * count)) : count;
  const std::size_t maxDraws =
      (patient ? kPatientDrawsPerSample : kDrawsPerSample) * static_cast<std::size_t>(count);
  unsigned int fromStart = 0;
  for (std::size_t draw = 1; draw <= maxDraws && added < count; ++draw) {
    if (draw % planner::kTerminationCheckPeriod == 0 && ptc()) break;
    // Toward the start now and then (RRT's goal bias), else toward a uniform sample.
    if (rng_.uniform01() < kStartBias) {
      si_->copyState(target, graph_[starts_.front()].state);
    } else if (!sampleInformed(target)) {
      continue;
    }
    // The centre: the nearest of (a random subset of) the tree to the uniform sample, so
    // that the tree grows toward the space it has not reached (RRT's Voronoi bias); now
    // and then the start, for a start in a pocket (in the tree's competition the start
    // would win most draws: it usually lies amid the space, the goal at its edge).
    // By squared distance from the graph's packed coordinates where it has them (R^n).
    VertexId centre = planner::graph::kNoVertex;
    double best = planner::graph::kInf;
    const double* x = graph_.packedCoordinates()
                          ? target->as<ompl::base::RealVectorStateSpace::StateType>()->values
                          : nullptr;
    const auto consider = [&](VertexId id) {
      const double d =
          x != nullptr ? graph_.squaredDistance(x, id) : si_->distance(graph_[id].state, target);
      if (d < best) {
        best = d;
        centre = id;
      }
    };
    if (rng_.uniform01() < kStartShare) {
      if (fromStart >= startCap) continue;
      consider(starts_.front());
    } else if (windows) {
      const auto first = static_cast<std::size_t>(rng_.uniformInt(0, last));
      consider(tree[centreWindow_.nearest(x, first, kCentreCandidates)]);
    } else if (tree.size() <= kCentreCandidates) {
      for (VertexId id : tree) consider(id);
    } else {
      for (std::size_t i = 0; i < kCentreCandidates; ++i)
        consider(tree[static_cast<std::size_t>(rng_.uniformInt(0, last))]);
    }
    if (centre == planner::graph::kNoVertex || !(best > 0.0)) continue;
    if (x != nullptr) best = std::sqrt(best);
    si_->getStateSpace()->interpolate(graph_[centre].state, target,
                                      std::min(1.0, expansionStep_ / best), scratch_);
    if (!si_->satisfiesBounds(scratch_) || !inInformedSet(scratch_)) continue;
    if (!validator_.isValid(scratch_)) continue;
    addVertex(scratch_, false);
    if (centre == starts_.front()) ++fromStart;
    ++added;
  }
  counters_.expansionSamples += added;
  counters_.startExpansionSamples += fromStart;
  return added;
}

}  // namespace jitstar
