// Batches of informed samples and graph pruning.
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <cmath>

#include "JITstarImpl.h"

namespace jitstar {

using planner::graph::kInf;

namespace {
/** The sample filter biases sampling; it must not stop it. When it has rejected at least
 *  kFilterProbe valid draws of a batch and more than 95 % of them (more than
 *  kFilterRejectedPerKept rejected per kept one), the rest of the batch is drawn without
 *  it (a filter tuned for another robot can reject nearly all). */
constexpr std::uint64_t kFilterProbe = 1000;
constexpr std::uint64_t kFilterRejectedPerKept = 19;  // 95 % : 5 %
/** The next batch of a schedule that starts at `initial` samples and grows by `growth`
 *  per batch up to `cap`: `size` (0 before the first) is kept as a double and capped
 *  before it grows out of range (a run may take thousands of stalled batches). */
unsigned int nextScheduledSize(double& size, unsigned int initial, double growth,
                               unsigned int cap) {
  if (!(size > 0.0)) size = static_cast<double>(initial);
  const unsigned int next = std::min(cap, static_cast<unsigned int>(std::lround(size)));
  size = std::min(size * growth, static_cast<double>(cap));
  return next;
}
}  // namespace

bool JITstar::Impl::sampleInformed(ompl::base::State* out) {
  if (!realVector_) {
    uniformSampler_->sampleUniform(out);
    return inInformedSet(out);
  }
  using RV = ompl::base::RealVectorStateSpace::StateType;
  auto* values = out->as<RV>()->values;
  const auto& bounds = si_->getStateSpace()->as<ompl::base::RealVectorStateSpace>()->getBounds();
  const bool usePhs = phs_ && bestCost_ < kInf &&
                      planner::sampling::prolateHyperspheroidMeasure(
                          dimension_, phs_->minCost(), bestCost_) < si_->getSpaceMeasure();
  if (usePhs) {
    phs_->sample(rng_, bestCost_, point_.data());
    std::copy(point_.begin(), point_.end(), values);
    return si_->satisfiesBounds(out);
  }
  for (std::size_t i = 0; i < dimension_; ++i)
    values[i] = rng_.uniformReal(bounds.low[i], bounds.high[i]);
  return inInformedSet(out);
}

void JITstar::Impl::prune() {
  // Only a better solution makes vertices prunable: samples are drawn inside the informed
  // set of the current cost (a surrogate vertex outside it waits for the next
  // improvement). This keeps the scan over all vertices out of every batch.
  if (!(bestCost_ < prunedAtCost_)) return;
  prunedAtCost_ = bestCost_;
  const std::size_t removed = graph_.removeIf([this](VertexId id) {
    const auto& v = graph_[id];
    return !v.isStart && !v.isGoal && v.costToComeHeuristic + v.costToGoHeuristic >= bestCost_;
  });
  if (removed == 0) return;
  // The kept trees lose the removed vertices (their ids are reused by new samples).
  solvedTrees_.erase(std::remove_if(solvedTrees_.begin(), solvedTrees_.end(),
                                    [this](const KeptEdge& e) {
                                      return !graph_[e.parent].alive || !graph_[e.child].alive;
                                    }),
                     solvedTrees_.end());
  // The searches start over: with shortcutting, any path of the pruned graph is a
  // candidate again (its shortened cost can beat the best one's).
  if (shortcut_ && settings_.shortcutCandidates) searchBound_ = planner::graph::kInf;
  validator_.forgetIf([this](VertexId id) { return !graph_[id].alive; });
  // Both trees may point at removed vertices: they are invalid from here on.
  ++forwardTag_;
  ++reverseTag_;
  forwardQueue_.clear();
  reverseQueue_.clear();
}

void JITstar::Impl::improveApproximation(const ompl::base::PlannerTerminationCondition& ptc) {
  // The batch's searches are over (they start over below).
  keepSolvedTrees();
  // The best path keeps shortening between the graph's improvements.
  shortenSolution(settings_.shortcutAttempts);
  if (!hooksActive_ && bestCost_ < kInf) {
    // The motion-performance hooks start with this batch (both queues start over below).
    hooksActive_ = true;
    trackCostBounds();
  }
  if (settings_.useGraphPruning) prune();
  takeNewGoals();
  unsigned int batch = settings_.batchSize;
  expanding_ = settings_.expansionFraction > 0.0 && reverseSearchStalled();
  // Before a solution, stalled batches (batch_size_before_solution) and the others
  // (first_batch_size, docs/planner.md, "First batches") follow schedules of their own.
  if (expanding_ && settings_.batchSizeBeforeSolution > 0) {
    batch = nextScheduledSize(batchBeforeSolution_, settings_.batchSizeBeforeSolution,
                              settings_.batchGrowthBeforeSolution, batch);
  }
  if (!expanding_ && !hasExactSolution() && settings_.firstBatchSize > 0) {
    batch = nextScheduledSize(firstBatches_, settings_.firstBatchSize,
                              settings_.batchGrowthBeforeSolution, batch);
  }
  unsigned int added = 0;
  if (expanding_) {
    const auto share = static_cast<unsigned int>(
        std::lround(settings_.expansionFraction * static_cast<double>(batch)));
    added = sampleExpansion(std::min(share, batch), ptc);
  }
  std::uint64_t filtered = 0, kept = 0;
  bool filtering = true;
  for (std::uint64_t draw = 1; added < batch; ++draw) {
    if (draw % planner::kTerminationCheckPeriod == 0 && ptc()) break;
    if (!sampleInformed(scratch_)) continue;
    // Collision first: it is the cheaper test, and the filter then sees valid states only.
    if (!validator_.isValid(scratch_)) continue;
    if (filtering) {
      if (!passesSampleFilter(scratch_)) {
        ++filtered;
        if (filtered >= kFilterProbe && filtered > kFilterRejectedPerKept * kept) {
          filtering = false;
          ++counters_.unfilteredBatches;
        }
        continue;
      }
      ++kept;
    }
    addVertex(scratch_, false);
    ++added;
  }
  ++counters_.batches;
  graph_.startBatch(informedMeasure());
  const bool resume = canResumeReverseSearch();
  sparseLevel_ = settings_.initialSparseChecks;
  if (resume) {
    resumeReverseSearch();
  } else {
    restartReverseSearch();
  }
  batchReverseTag_ = reverseTag_;
  restartForwardSearch();
}

}  // namespace jitstar
