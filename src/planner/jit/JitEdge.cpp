// Just-in-Time Edge (paper Alg. 2, the adaptive ancestor strategy): when x_t has been
// connected below x_s, walk x_s's ancestors a_1, a_2, ... and offer each ancestor with a
// collision-free straight edge to x_t as a direct parent (any-angle shortcuts beyond the
// RGG's neighbourhoods). At the first blocked ancestor, try a few bisection points of the
// blocked tree edge (a_k, a_{k-1}) as a surrogate parent; the first that sees x_t becomes
// a vertex on that tree edge. At most tau edge checks per walk; the queues then decide,
// by key, whether a shortcut wins.
#include <array>

#include "JITstarImpl.h"

namespace jitstar {

using planner::graph::kNoVertex;
using VertexId = planner::graph::VertexId;

namespace {
// Surrogate candidates on the blocked tree edge, as fractions from a_k toward a_{k-1}.
constexpr std::array<double, 3> kSurrogateFractions{0.5, 0.25, 0.75};
constexpr double kGainTolerance = 1e-9;
// A surrogate is only placed on a tree edge of at least this many collision-check
// segments, and never on an edge that ends in a surrogate: this rules out chains of
// ever-shorter surrogates that pile up at a vertex (and would crowd its k-neighbourhood).
constexpr unsigned int kMinSurrogateEdgeSegments = 8;
}  // namespace

bool JITstar::Impl::surrogateAllowed(VertexId a, VertexId b) const {
  const auto& va = graph_[a];
  const auto& vb = graph_[b];
  if (va.isSurrogate || vb.isSurrogate) return false;
  return si_->getStateSpace()->validSegmentCount(va.state, vb.state) >= kMinSurrogateEdgeSegments;
}

/** One search's view of JIT Edge: its tree, its cost values and its kind of check. */
struct JITstar::Impl::ForwardTree {
  JITstar::Impl& impl;
  VertexId parent(VertexId v) const { return impl.graph_[v].forwardParent; }
  double value(VertexId v) const { return impl.g(v); }
  bool edgeValid(VertexId a, VertexId t) { return impl.validator_.fullValid(a, t); }
  bool motionValid(const ompl::base::State* p, VertexId t) {
    return impl.validator_.motionValid(p, impl.graph_[t].state);
  }
  void offer(VertexId a, VertexId t) { impl.queueForward(a, t); }
  void adopt(VertexId p, VertexId a, VertexId t) {
    // p lies on a validated tree edge, but the edge (a, p) has its own discretisation
    // points: check them, so the tree holds only edges checked at the resolution.
    if (!impl.validator_.fullValid(a, p)) return;
    impl.validator_.markValid(p, t);  // checked by motionValid at its own points
    impl.connectForward(p, a, impl.cost(a, p));
    impl.queueForward(p, t);
    impl.expandForward(p);
  }
};

struct JITstar::Impl::ReverseTree {
  JITstar::Impl& impl;
  VertexId parent(VertexId v) const { return impl.graph_[v].reverseParent; }
  double value(VertexId v) const { return impl.h(v); }
  bool edgeValid(VertexId a, VertexId t) {
    return impl.validator_.sparseValid(a, t, impl.sparseLevel_);
  }
  bool motionValid(const ompl::base::State* p, VertexId t) {
    return impl.validator_.sparseMotionValid(p, impl.graph_[t].state, impl.sparseLevel_);
  }
  void offer(VertexId a, VertexId t) {
    impl.reverseQueue_.pushOrUpdate(a, t, impl.reverseKey(a, t));
  }
  void adopt(VertexId p, VertexId a, VertexId t) {
    // p lies on a tree edge that was checked at that edge's sparse points, which are not
    // the sparse points of (a, p): check those (a record claiming them would let a later
    // full check skip them).
    if (!impl.validator_.sparseValid(a, p, impl.sparseLevel_)) return;
    impl.validator_.markSparse(p, t, impl.sparseLevel_);  // checked by motionValid
    impl.setReverseParent(p, a, impl.h(a) + impl.costHeuristic(a, p));
    offer(p, t);
    impl.expandReverse(p);
  }
};

namespace {

bool improves(double candidate, double current) {
  return candidate < current - kGainTolerance * (1.0 + current);
}

}  // namespace

template <typename Tree>
void JITstar::Impl::jitEdgeWalk(VertexId s, VertexId t, Tree&& tree) {
  unsigned int budget = settings_.ancestorThreshold;
  VertexId previous = s;
  VertexId a = tree.parent(s);
  const auto space = si_->getStateSpace();
  while (a != kNoVertex && budget > 0) {
    if (!improves(tree.value(a) + costHeuristic(a, t), tree.value(t))) {
      previous = a;  // collinear: no gain, no check spent
      a = tree.parent(a);
      continue;
    }
    if (!validator_.knownInvalid(a, t)) {
      --budget;
      if (tree.edgeValid(a, t)) {
        ++counters_.jitEdgeShortcuts;
        tree.offer(a, t);
        previous = a;
        a = tree.parent(a);
        continue;
      }
    }
    // a is blocked from t: look for a surrogate on the tree edge (a, previous).
    if (!surrogateAllowed(a, previous)) break;
    for (double f : kSurrogateFractions) {
      if (budget == 0) break;
      space->interpolate(graph_[a].state, graph_[previous].state, f, scratch_);
      const double via = tree.value(a) + si_->distance(graph_[a].state, scratch_) +
                         si_->distance(scratch_, graph_[t].state);
      if (!improves(via, tree.value(t))) continue;
      if (!validator_.isValid(scratch_)) continue;
      --budget;
      if (!tree.motionValid(scratch_, t)) continue;
      const VertexId p = addVertex(scratch_, true);
      graph_[p].isSurrogate = true;
      ++counters_.jitEdgeSurrogates;
      tree.adopt(p, a, t);
      break;
    }
    break;
  }
}

void JITstar::Impl::jitEdgeForward(VertexId s, VertexId t) {
  jitEdgeWalk(s, t, ForwardTree{*this});
}

void JITstar::Impl::jitEdgeReverse(VertexId s, VertexId t) {
  jitEdgeWalk(s, t, ReverseTree{*this});
}

}  // namespace jitstar
