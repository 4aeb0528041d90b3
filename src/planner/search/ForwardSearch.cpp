// The exact forward search of JIT* (EIT*'s forward search): from the start over edges
// ordered by effort before the first solution (suboptimality factor infinity) and by
// the admissible cost bound after it (factor 1). Every edge it uses is fully checked.
#include <ompl/geometric/PathGeometric.h>

#include <algorithm>

#include "JITstarImpl.h"

namespace jitstar {

using planner::graph::kInf;
using planner::graph::kNoVertex;
using planner::search::EdgeKey;

EdgeKey JITstar::Impl::forwardKey(VertexId s, VertexId t) const {
  const auto& vt = graph_[t];
  const bool reached = reverseValid(t);
  const double gs = g(s);
  const double edge = costHeuristic(s, t);
  EdgeKey key;
  key.costBound = gs + edge + (reached ? vt.costToGo : kInf);
  const double estimate = gs + edge + (reached ? vt.costToGoEstimate : kInf);
  const double effort = (reached ? vt.effortToGo : kInf) + validator_.effort(s, t);
  if (costOrdered_) {
    key.primary = mixKey(key.costBound, t);
    key.secondary = estimate;
    key.tertiary = effort;
  } else {
    key.primary = effort;
    key.secondary = estimate;
    key.tertiary = key.costBound;
  }
  return key;
}

std::vector<planner::graph::VertexId>& JITstar::Impl::queuedInto(VertexId t) {
  auto& v = graph_[t];
  if (v.queuedTag != forwardTag_) {
    v.queuedIncoming.clear();
    v.queuedTag = forwardTag_;
  }
  return v.queuedIncoming;
}

void JITstar::Impl::queueForward(VertexId s, VertexId t) {
  if (graph_[t].isStart || graph_[s].forwardParent == t) return;
  if (validator_.knownInvalid(s, t)) return;
  auto& incoming = queuedInto(t);
  if (!forwardQueue_.contains(s, t)) incoming.push_back(s);
  forwardQueue_.pushOrUpdate(s, t, forwardKey(s, t));
}

void JITstar::Impl::updateForwardKeysInto(VertexId t) {
  auto& incoming = queuedInto(t);
  std::size_t kept = 0;
  for (VertexId s : incoming) {
    if (!forwardQueue_.contains(s, t)) continue;
    forwardQueue_.pushOrUpdate(s, t, forwardKey(s, t));
    incoming[kept++] = s;
  }
  incoming.resize(kept);
}

void JITstar::Impl::expandForward(VertexId v) {
  if (graph_[v].isGoal) return;
  for (VertexId n : graph_.neighbours(v)) queueForward(v, n);
  if (reverseValid(v) && graph_[v].reverseParent != kNoVertex)
    queueForward(v, graph_[v].reverseParent);
}

void JITstar::Impl::restartForwardSearch() {
  ++forwardTag_;
  forwardQueue_.clear();  // queued-incoming lists go stale with the tag (queuedInto)
  closestToGoal_ = kNoVertex;
  closestDistance_ = kInf;
  for (VertexId start : starts_) {
    auto& v = graph_[start];
    v.forwardTag = forwardTag_;
    v.forwardParent = kNoVertex;
    v.costToCome = 0.0;
    v.forwardEdgeCost = 0.0;
    v.forwardChildren.clear();
  }
  for (VertexId start : starts_) expandForward(start);
}

bool JITstar::Impl::continueForwardSearch() const {
  if (forwardQueue_.empty()) return false;
  // After the first solution: while some queued edge can still improve it. With mixed
  // keys that edge need not be the top (alpha C + (1 - alpha) D orders a cheap edge into a
  // badly conditioned state behind dearer ones), so the bound is the queue's smallest.
  if (costOrdered_) return forwardQueue_.minCostBound() < searchBound_;
  return forwardQueue_.top().key.primary < kInf;
}

void JITstar::Impl::setCostOrdered(bool on) {
  if (costOrdered_ == on) return;
  costOrdered_ = on;
  forwardQueue_.rekeyAll([this](VertexId s, VertexId t) { return forwardKey(s, t); });
}

void JITstar::Impl::connectForward(VertexId child, VertexId parent, double edgeCost) {
  auto& c = graph_[child];
  if (forwardValid(child)) {
    if (c.forwardParent != kNoVertex) {
      auto& siblings = graph_[c.forwardParent].forwardChildren;
      siblings.erase(std::remove(siblings.begin(), siblings.end(), child), siblings.end());
    }
  } else {
    c.forwardChildren.clear();
  }
  c.forwardTag = forwardTag_;
  c.forwardParent = parent;
  c.forwardEdgeCost = edgeCost;
  c.costToCome = graph_[parent].costToCome + edgeCost;
  graph_[parent].forwardChildren.push_back(child);

  // Propagate the new cost-to-come through the subtree.
  std::vector<VertexId> stack{child};
  while (!stack.empty()) {
    const VertexId v = stack.back();
    stack.pop_back();
    auto& vv = graph_[v];
    if (v != child) vv.costToCome = graph_[vv.forwardParent].costToCome + vv.forwardEdgeCost;
    if (vv.isGoal) handleSolution(v);
    if (vv.costToGoHeuristic < closestDistance_) {
      closestDistance_ = vv.costToGoHeuristic;
      closestToGoal_ = v;
    }
    for (VertexId ch : vv.forwardChildren) stack.push_back(ch);
  }
}

void JITstar::Impl::handleSolution(VertexId goal) {
  const double cost = graph_[goal].costToCome;
  if (!(cost < searchBound_)) return;
  searchBound_ = cost;
  std::vector<ompl::base::State*> path;
  for (VertexId v = goal; v != kNoVertex; v = graph_[v].forwardParent)
    path.push_back(si_->cloneState(graph_[v].state));
  std::reverse(path.begin(), path.end());
  if (cost < bestCost_) {
    // A better solution: reported at once, then shortened.
    bestCost_ = cost;
    for (auto* s : bestPath_) si_->freeState(s);
    bestPath_ = std::move(path);
    solvedInBatch_ = true;
    reportSolution();
    setCostOrdered(true);
    shortenSolution(settings_.shortcutAttempts);
    return;
  }
  // Only with shortcutting (the bound is bestCost_ otherwise): a dearer path of the graph
  // than the shortened best one, which may shorten to below it.
  if (shortcut_ && shortenCandidate(path) < bestCost_) {
    for (auto* s : bestPath_) si_->freeState(s);
    bestPath_ = std::move(path);
    bestCost_ = shortcut_->cost(bestPath_);
    solvedInBatch_ = true;
    reportSolution();
  } else {
    for (auto* s : path) si_->freeState(s);
  }
}

void JITstar::Impl::reportSolution() {
  if (!onSolution_) return;
  const std::vector<const ompl::base::State*> states(bestPath_.begin(), bestPath_.end());
  onSolution_(states, bestCost_);
}

void JITstar::Impl::iterateForwardSearch() {
  // Tops that cannot improve the solution (only with mixed keys: otherwise the search
  // stops before them) are dropped unchecked, in the same iteration: one iteration is one
  // edge that can improve it (continueForwardSearch says one is queued).
  if (costOrdered_)
    while (!forwardQueue_.empty() && forwardQueue_.top().key.costBound >= searchBound_)
      forwardQueue_.pop();
  if (forwardQueue_.empty()) return;
  const auto edge = forwardQueue_.pop();
  const VertexId s = edge.source;
  const VertexId t = edge.target;
  // Copies, not a reference into the graph: JIT Sample and JIT Edge below add vertices
  // (Graph::addNow), which can move every vertex.
  const bool targetIsStart = graph_[t].isStart;
  const double targetCostToGoHeuristic = graph_[t].costToGoHeuristic;
  if (!forwardValid(s) || targetIsStart || !reverseValid(t)) return;
  if (graph_[s].forwardParent == t || (forwardValid(t) && graph_[t].forwardParent == s)) return;
  const double gs = g(s);
  const double lower = gs + costHeuristic(s, t);
  if (lower + targetCostToGoHeuristic >= searchBound_ || lower >= g(t)) return;

  if (!validator_.fullValid(s, t)) {
    // An edge of the reverse tree is blocked: the reverse search was too optimistic here.
    if (reverseValid(s) && graph_[s].reverseParent == t) {
      if (settings_.useJitSample) jitSample(s, t);
      // Grow the sparse level (2L + 1); beyond 2^30 points every edge is fully checked
      // anyway, and the cap keeps the level far from overflow.
      sparseLevel_ = std::min<std::uint32_t>(2 * sparseLevel_ + 1, (1u << 30) - 1);
      restartReverseSearch();
    }
    return;
  }
  const double c = cost(s, t);
  if (gs + c + targetCostToGoHeuristic >= searchBound_ || gs + c >= g(t)) return;
  connectForward(t, s, c);
  expandForward(t);
  if (settings_.useJitEdge && (settings_.jitEdgeForwardBeforeSolution || hasExactSolution()))
    jitEdgeForward(s, t);
}

}  // namespace jitstar
