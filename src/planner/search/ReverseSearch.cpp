// The lazy reverse search of JIT* (EIT*'s reverse search): from the goals toward the
// start over RGG edges checked only sparsely. It yields, per state, the admissible
// cost-to-go h, the estimate h~ and the effort-to-go e that order the forward search.
#include <ompl/config.h>

#include <algorithm>

#include "JITstarImpl.h"

namespace jitstar {

using planner::graph::kInf;
using planner::graph::kNoVertex;
using planner::search::EdgeKey;

EdgeKey JITstar::Impl::reverseKey(VertexId s, VertexId t) const {
  const auto& vs = graph_[s];
  const auto& vt = graph_[t];
  EdgeKey key;
  key.costBound = vs.costToGo + costHeuristic(s, t) + vt.costToComeHeuristic;
  key.primary = mixKey(key.costBound, t);
  key.secondary = vs.effortToGo + validator_.effort(s, t) + vt.effortToComeHeuristic;
  key.tertiary = 0.0;
  return key;
}

void JITstar::Impl::setReverseParent(VertexId child, VertexId parent, double costToGo) {
  auto& c = graph_[child];
  const auto& p = graph_[parent];
  if (c.reverseTag != reverseTag_) reverseTree_.push_back(child);
  c.reverseTag = reverseTag_;
  c.reverseParent = parent;
  c.costToGo = costToGo;
#if OMPL_VERSION_VALUE >= 1007000
  // h~ uses the objective's best estimate where OMPL offers one (1.7 and later); its
  // default is the identity cost, so never let it fall below the admissible heuristic.
  c.costToGoEstimate =
      p.costToGoEstimate + std::max(costHeuristic(parent, child),
                                    objective_->motionCostBestEstimate(p.state, c.state).value());
#else
  c.costToGoEstimate = p.costToGoEstimate + costHeuristic(parent, child);
#endif
  c.effortToGo = p.effortToGo + validator_.effort(parent, child);
}

void JITstar::Impl::makeReverseRoot(VertexId goal) {
  auto& v = graph_[goal];
  v.reverseTag = reverseTag_;
  v.reverseParent = kNoVertex;
  v.costToGo = 0.0;
  v.costToGoEstimate = 0.0;
  v.effortToGo = 0.0;
}

void JITstar::Impl::restartReverseSearch() {
  ++reverseTag_;
  ++counters_.reverseRestarts;
  reverseQueue_.clear();
  reverseTree_.assign(goals_.begin(), goals_.end());
  for (VertexId goal : goals_) makeReverseRoot(goal);
  for (VertexId goal : goals_) expandReverse(goal);
  // Every forward key depends on the reverse values, which are unknown again.
  forwardQueue_.rekeyAll([this](VertexId s, VertexId t) { return forwardKey(s, t); });
}

bool JITstar::Impl::canResumeReverseSearch() const {
  return settings_.resumeReverseSearch && !hasExactSolution() && counters_.batches > 1 &&
         reverseTag_ == batchReverseTag_ && sparseLevel_ == settings_.initialSparseChecks;
}

void JITstar::Impl::resumeReverseSearch() {
  ++counters_.reverseResumes;
  // New goals are roots of the tree like the first ones.
  for (VertexId goal : goals_) {
    if (reverseValid(goal)) continue;
    reverseTree_.push_back(goal);
    makeReverseRoot(goal);
  }
  // The batch only added vertices: every cost-to-go of the tree is still reachable, and
  // one can only shorten through an edge to a vertex that is new to a neighbourhood
  // (k grows with the graph too). expandReverse queues exactly the edges that shorten
  // one; the search then settles them in the order a restart would. (An index loop:
  // expandReverse does not grow the tree, but keep it safe against reallocation.)
  for (std::size_t i = 0; i < reverseTree_.size(); ++i) {
    const VertexId v = reverseTree_[i];
    if (graph_[v].alive && reverseValid(v)) expandReverse(v);
  }
  forwardQueue_.rekeyAll([this](VertexId s, VertexId t) { return forwardKey(s, t); });
}

void JITstar::Impl::expandReverse(VertexId v) {
  const double hv = h(v);
  const VertexId parent = graph_[v].reverseParent;
  for (VertexId n : graph_.neighbours(v)) {
    if (n == parent || graph_[n].isGoal) continue;
    if (hv + costHeuristic(v, n) >= h(n)) continue;
    if (validator_.knownInvalid(v, n)) continue;
    reverseQueue_.pushOrUpdate(v, n, reverseKey(v, n));
  }
}

bool JITstar::Impl::continueReverseSearch() const {
  if (reverseQueue_.empty()) return false;
  // No queued edge can lead to a better solution: the smallest cost bound of the queue,
  // which is the top's only when the queue is ordered by cost (with mixed keys a cheap
  // edge into a badly conditioned state waits behind dearer ones).
  if (reverseQueue_.minCostBound() >= searchBound_) return false;
  if (forwardQueue_.empty()) return true;
  // Continue until the target of the best forward edge is settled in the order the queue
  // uses: no queued edge comes before the target's own key (its cost bound, or the mixed
  // key alpha C + (1 - alpha) D of it).
  const VertexId t = forwardQueue_.top().target;
  if (!reverseValid(t)) return true;
  const double targetBound = graph_[t].costToGo + graph_[t].costToComeHeuristic;
  if (!settings_.admissibleStop) return reverseQueue_.top().key.costBound < targetBound;
  return reverseQueue_.top().key.primary < mixKey(targetBound, t);
}

void JITstar::Impl::iterateReverseSearch() {
  // As in the forward search: edges that cannot lead to a better solution go unchecked in
  // the same iteration.
  while (!reverseQueue_.empty() && reverseQueue_.top().key.costBound >= searchBound_)
    reverseQueue_.pop();
  if (reverseQueue_.empty()) return;
  const auto edge = reverseQueue_.pop();
  const VertexId s = edge.source;
  const VertexId t = edge.target;
  if (!reverseValid(s) || graph_[t].isGoal) return;
  const double costToGo = h(s) + costHeuristic(s, t);
  if (costToGo >= h(t)) return;
  if (!validator_.sparseValid(s, t, sparseLevel_)) return;
  setReverseParent(t, s, costToGo);
  updateForwardKeysInto(t);
  expandReverse(t);
  // While the search is stalled its batches restart it often and it must reach the start
  // before shortcuts matter: JIT Edge waits for a batch that is not stalled.
  if (settings_.useJitEdge && !expanding_) jitEdgeReverse(s, t);
}

}  // namespace jitstar
