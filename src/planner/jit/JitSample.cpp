// Just-in-Time Sample: when the forward search finds an edge of the reverse tree
// blocked, the reverse search succeeded where the forward search failed: a bottleneck.
// Before the reverse search restarts, add m = ceil(rho * lambda(X_R) * N / lambda(X_f))
// states (clamped to [1, m_max]) uniformly in the lens X_R = B(x_s, c) ∩ B(x_t, c) ∩ X_f,
// c = |x_s - x_t|, drawn from the lens's bounding ball and rejected outside the lens,
// the bounds, the informed set, or in collision. lambda(X_R) ignores the intersection
// with X_f, as in the paper; the density only needs to be consistent.
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <cmath>

#include "JITstarImpl.h"
#include "jit/LensRegion.h"

namespace jitstar {

namespace {
/** Draws allowed per lens sample wanted, beyond the lens's own acceptance ratio: slack
 *  for the draws the bounds, the informed set, collisions and the filter reject. */
constexpr double kDrawSlack = 10.0;
}  // namespace

std::size_t JITstar::Impl::jitSample(VertexId s, VertexId t) {
  if (!realVector_) return 0;
  using RV = ompl::base::RealVectorStateSpace::StateType;
  const std::vector<double> xs(graph_[s].state->as<RV>()->values,
                               graph_[s].state->as<RV>()->values + dimension_);
  const std::vector<double> xt(graph_[t].state->as<RV>()->values,
                               graph_[t].state->as<RV>()->values + dimension_);
  const double c = si_->distance(graph_[s].state, graph_[t].state);
  if (!(c > 0.0)) return 0;
  const double lens = planner::jit::lensMeasure(dimension_, c);
  const std::size_t m = planner::jit::lensSampleCount(
      settings_.jitSampleDensity, lens, graph_.size(), informedMeasure(), settings_.maxJitSamples);
  // Bound the draws: the lens takes a known fraction of its bounding ball.
  const double acceptance = planner::jit::lensAcceptanceRatio(dimension_);
  const auto maxDraws =
      static_cast<std::size_t>(std::ceil(kDrawSlack * static_cast<double>(m) / acceptance));
  std::size_t added = 0;
  auto* values = scratch_->as<RV>()->values;
  for (std::size_t draw = 0; draw < maxDraws && added < m; ++draw) {
    if (!planner::jit::drawInLens(rng_, xs.data(), xt.data(), c, dimension_, point_.data()))
      continue;
    std::copy(point_.begin(), point_.end(), values);
    if (!si_->satisfiesBounds(scratch_) || !inInformedSet(scratch_)) continue;
    if (!validator_.isValid(scratch_)) continue;
    if (!passesSampleFilter(scratch_)) continue;
    addVertex(scratch_, true);
    ++added;
  }
  counters_.jitSamples += added;
  return added;
}

}  // namespace jitstar
