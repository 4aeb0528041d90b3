// Shortcutting of JIT*'s best solution (refine/PathShortcut.h): on every new solution and
// once per batch, so that the bound both searches and the informed set work with is the
// shortened path's cost. Its motions are certified by clearance
// (refine/ClearanceCertificate.h) where the validity checker's clearance is exact, unless
// the motion validator certifies them itself.
#include <ompl/base/StateValidityChecker.h>

#include "JITstarImpl.h"
#include "refine/ClearanceCertificate.h"

namespace jitstar {
namespace {
/** Certificates end at clearances below this share of the space's maximum extent: far above
 *  the rounding of coordinates and distances (1e-16 of it), far below any gap that
 *  matters to a path. */
constexpr double kMinRelativeClearance = 1e-9;
/** A certificate may evaluate this many clearances more than the full check of the same
 *  motion has points, so that it never costs much more than the check it replaces. */
constexpr std::uint64_t kExtraCertificateEvaluations = 64;
}  // namespace

void JITstar::Impl::makeShortcut() {
  if (settings_.shortcutAttempts == 0) return;
  const auto& checker = si_->getStateValidityChecker();
  const bool exactClearance = checker && checker->getSpecs().clearanceComputationType ==
                                             ompl::base::StateValidityCheckerSpecs::EXACT;
  // Straight motions are geodesics of the metric in real vector spaces only (as the
  // certificate needs).
  if (settings_.shortcutCertificate && exactClearance && realVector_)
    certificateScratch_ = si_->allocState();
  shortcut_ = std::make_unique<planner::refine::PathShortcut>(
      si_, objective_,
      [this](const ompl::base::State* a, const ompl::base::State* b) {
        return shortcutMotionValid(a, b);
      },
      [this](const ompl::base::State* s) { return validator_.isValid(s); },
      settings_.shortcutPartialShare);
}

bool JITstar::Impl::shortcutMotionValid(const ompl::base::State* a, const ompl::base::State* b) {
  // A motion validator that certifies motions has the last word over the clearance
  // certificate too (MotionCertification.h).
  if (!certificateScratch_ || validator_.certified()) return validator_.motionValid(a, b);
  validator_.countEdgeCheck();
  planner::refine::CertificateLimits limits;
  limits.minClearance = kMinRelativeClearance * si_->getMaximumExtent();
  limits.maxEvaluations =
      si_->getStateSpace()->validSegmentCount(a, b) + kExtraCertificateEvaluations;
  const planner::refine::Certificate c = planner::refine::certifyMotion(
      *si_, [this](const ompl::base::State* s) { return validator_.clearance(s); }, a, b, limits,
      certificateScratch_);
  if (c.free) ++counters_.certifiedMotions;
  return c.free;
}

double JITstar::Impl::shortenCandidate(std::vector<ompl::base::State*>& path) {
  ++counters_.candidatePaths;
  counters_.solutionShortcuts +=
      shortcut_->shorten(path, settings_.shortcutAttempts, rng_, [this] { return terminating(); });
  return shortcut_->cost(path);
}

void JITstar::Impl::shortenSolution(unsigned int attempts) {
  if (!shortcut_ || bestPath_.size() < 3 || attempts == 0) return;
  const unsigned int kept =
      shortcut_->shorten(bestPath_, attempts, rng_, [this] { return terminating(); });
  if (kept == 0) return;
  counters_.solutionShortcuts += kept;
  // Kept shortcuts lower the cost; the recomputed sum can differ from the graph's
  // accumulated cost by rounding only. The best cost is always the best path's, so that
  // the solution handed over at the end carries its own cost.
  const double cost = shortcut_->cost(bestPath_);
  const bool lower = cost < bestCost_;
  bestCost_ = cost;
  if (!settings_.shortcutCandidates) searchBound_ = bestCost_;
  if (lower) reportSolution();
}

}  // namespace jitstar
