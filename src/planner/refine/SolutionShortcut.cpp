// Shortcutting of JIT*'s best solution (refine/PathShortcut.h): on every new solution and
// once per batch, so that the bound both searches and the informed set work with is the
// shortened path's cost.
#include "JITstarImpl.h"

namespace jitstar {

void JITstar::Impl::shortenSolution(unsigned int attempts) {
  if (!shortcut_ || bestPath_.size() < 3 || attempts == 0) return;
  const unsigned int kept = shortcut_->shorten(bestPath_, attempts, rng_);
  if (kept == 0) return;
  counters_.solutionShortcuts += kept;
  const double cost = shortcut_->cost(bestPath_);
  // Kept shortcuts lower the cost; the recomputed sum can differ from the graph's
  // accumulated cost by rounding only.
  if (cost < bestCost_) {
    bestCost_ = cost;
    reportSolution();
  }
}

}  // namespace jitstar
