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

using planner::kNoVertex;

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

void JITstar::Impl::jitEdgeForward(VertexId s, VertexId t) {
  unsigned int budget = owner_.ancestorThreshold_;
  VertexId previous = s;
  VertexId a = graph_[s].forwardParent;
  const auto space = si_->getStateSpace();
  while (a != kNoVertex && budget > 0) {
    const double gt = g(t);
    if (g(a) + costHeuristic(a, t) >= gt - kGainTolerance * (1.0 + gt)) {
      previous = a;  // collinear: no gain, no check spent
      a = graph_[a].forwardParent;
      continue;
    }
    if (!validator_.knownInvalid(a, t)) {
      --budget;
      if (validator_.fullValid(a, t)) {
        ++jitShortcuts_;
        queueForward(a, t);
        previous = a;
        a = graph_[a].forwardParent;
        continue;
      }
    }
    // a is blocked from t: look for a surrogate on the tree edge (a, previous).
    if (!surrogateAllowed(a, previous)) break;
    for (double f : kSurrogateFractions) {
      if (budget == 0) break;
      space->interpolate(graph_[a].state, graph_[previous].state, f, scratch_);
      const double toSurrogate = si_->distance(graph_[a].state, scratch_);
      const double viaSurrogate = g(a) + toSurrogate + si_->distance(scratch_, graph_[t].state);
      if (viaSurrogate >= g(t) - kGainTolerance * (1.0 + g(t))) continue;
      if (!validator_.isValid(scratch_)) continue;
      --budget;
      if (!validator_.motionValid(scratch_, graph_[t].state)) continue;
      const VertexId p = addVertex(scratch_, true);
      graph_[p].isSurrogate = true;
      validator_.markValid(a, p);  // both halves lie on a validated tree edge
      validator_.markValid(p, previous);
      validator_.markValid(p, t);
      connectForward(p, a, cost(a, p));
      ++jitSurrogates_;
      queueForward(p, t);
      expandForward(p);
      break;
    }
    break;
  }
}

void JITstar::Impl::jitEdgeReverse(VertexId s, VertexId t) {
  unsigned int budget = owner_.ancestorThreshold_;
  VertexId previous = s;
  VertexId a = graph_[s].reverseParent;
  const auto space = si_->getStateSpace();
  while (a != kNoVertex && budget > 0) {
    const double ht = h(t);
    if (h(a) + costHeuristic(a, t) >= ht - kGainTolerance * (1.0 + ht)) {
      previous = a;
      a = graph_[a].reverseParent;
      continue;
    }
    if (!validator_.knownInvalid(a, t)) {
      --budget;
      if (validator_.sparseValid(a, t, sparseLevel_)) {
        ++jitShortcuts_;
        reverseQueue_.pushOrUpdate(a, t, reverseKey(a, t));
        previous = a;
        a = graph_[a].reverseParent;
        continue;
      }
    }
    if (!surrogateAllowed(a, previous)) break;
    for (double f : kSurrogateFractions) {
      if (budget == 0) break;
      space->interpolate(graph_[a].state, graph_[previous].state, f, scratch_);
      const double toSurrogate = si_->distance(graph_[a].state, scratch_);
      const double viaSurrogate = h(a) + toSurrogate + si_->distance(scratch_, graph_[t].state);
      if (viaSurrogate >= h(t) - kGainTolerance * (1.0 + h(t))) continue;
      if (!validator_.isValid(scratch_)) continue;
      --budget;
      if (!validator_.sparseMotionValid(scratch_, graph_[t].state, sparseLevel_)) continue;
      const VertexId p = addVertex(scratch_, true);
      graph_[p].isSurrogate = true;
      validator_.markSparse(a, p, sparseLevel_);
      validator_.markSparse(p, t, sparseLevel_);
      setReverseParent(p, a, h(a) + costHeuristic(a, p));
      ++jitSurrogates_;
      reverseQueue_.pushOrUpdate(p, t, reverseKey(p, t));
      expandReverse(p);
      break;
    }
    break;
  }
}

}  // namespace jitstar
