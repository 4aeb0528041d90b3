// The state of one JIT* planning problem: graph, both searches and the JIT module.
// The public class (JITstar.cpp) owns one Impl per problem and rebuilds it on clear().
#pragma once

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>

#include <cmath>
#include <memory>
#include <optional>
#include <vector>

#include "graph/EdgeValidator.h"
#include "refine/PathShortcut.h"
#include "graph/Graph.h"
#include "jitstar/JITstar.h"
#include "sampling/InformedSampling.h"
#include "search/EdgeQueue.h"

namespace jitstar {

class JITstar::Impl {
 public:
  using VertexId = planner::VertexId;

  Impl(JITstar& owner, ompl::base::SpaceInformationPtr si, ompl::base::ProblemDefinitionPtr pdef);
  ~Impl();

  /** Adds the start and goal states; returns false (and sets status) if there are none. */
  bool initialise(const ompl::base::PlannerTerminationCondition& ptc,
                  ompl::base::PlannerStatus& status);
  /** One iteration: a reverse step, a forward step, or a new batch. */
  void iterate(const ompl::base::PlannerTerminationCondition& ptc);
  /** Copies counters into the owner's atomics (called once per iteration). */
  void publish();

  bool hasExactSolution() const { return bestCost_ < planner::kInf; }
  double bestCost() const { return bestCost_; }
  /** The solution is as short as the admissible heuristic allows: it cannot improve. */
  bool provenOptimal() const;
  /** Path of the best approximate solution (forward vertex closest to the goal). */
  std::vector<const ompl::base::State*> approximatePath(double& distanceToGoal) const;
  const std::vector<ompl::base::State*>& bestPath() const { return bestPath_; }
  void fillPlannerData(ompl::base::PlannerData& data) const;

  // ---- Internals below are used by the search's translation units and tests. ----
  // Graph and validity.
  ompl::base::SpaceInformationPtr si_;
  ompl::base::ProblemDefinitionPtr pdef_;
  ompl::base::OptimizationObjectivePtr objective_;
  JITstar& owner_;
  planner::Graph graph_;
  planner::EdgeValidator validator_;
  std::vector<VertexId> starts_;
  std::vector<VertexId> goals_;
  std::size_t dimension_{0};
  bool realVector_{false};

  // Sampling.
  ompl::RNG rng_;
  ompl::base::StateSamplerPtr uniformSampler_;  // general state spaces
  std::unique_ptr<sampling::PhsSampler> phs_;   // R^n, one start, one goal
  ompl::base::State* scratch_{nullptr};
  std::vector<double> point_;

  // Searches.
  planner::EdgeQueue reverseQueue_;
  planner::EdgeQueue forwardQueue_;
  std::uint64_t reverseTag_{1};
  std::uint64_t forwardTag_{1};
  double prunedAtCost_{planner::kInf};  ///< the best cost of the last pruning
  std::uint32_t sparseLevel_{1};
  bool costOrdered_{false};  // forward suboptimality factor: false = infinity, true = 1
  bool initialised_{false};

  // Solution.
  double bestCost_{planner::kInf};
  std::vector<ompl::base::State*> bestPath_;
  VertexId closestToGoal_{planner::kNoVertex};
  double closestDistance_{planner::kInf};

  // Solution shortcutting (refine/SolutionShortcut.cpp); empty when off.
  std::unique_ptr<refine::PathShortcut> shortcut_;
  std::uint64_t shortcutsKept_{0};
  /** Shortcuts the best path with this many attempts; reports an improvement. */
  void shortenSolution(unsigned int attempts);
  /** Makes bestPath_ (cost bestCost_) the reported solution. */
  void reportSolution();

  // Counters not kept by the validator.
  std::uint64_t batches_{0}, reverseRestarts_{0}, jitShortcuts_{0}, jitSurrogates_{0},
      jitSamples_{0}, sampleCount_{0};

  // Motion-performance hooks, fixed when the problem starts.
  StatePenaltyFn penalty_;       // empty: no penalty, alpha has no effect
  SampleFilterFn sampleFilter_;  // empty: every sample passes
  std::uint64_t filteredSamples_{0}, unfilteredBatches_{0};

  // Expansion sampling (sampling/ExpansionSampling.cpp): the vertices the current reverse
  // search reached, and the step while it cannot reach the start.
  std::vector<VertexId> reverseTree_;
  double expansionStep_{0.0};       ///< 0: no stalled batch yet
  bool expanding_{false};           ///< this batch began stalled
  std::size_t stalledTreeSize_{0};  ///< reverse-tree size at the last stalled batch
  std::uint64_t stalledBatches_{0}, expansionSamples_{0};

  /** s1 of the paper's Eq. 2: alpha * cost + (1 - alpha) * motion-performance penalty of
   *  the edge's target t. */
  double mixKey(double cost, VertexId t) const {
    const double alpha = owner_.alpha_;
    return alpha >= 1.0 || !penalty_ ? cost : alpha * cost + (1.0 - alpha) * penalty(t);
  }
  /** The vertex's penalty, computed on first use. */
  double penalty(VertexId v) const {
    const auto& x = graph_[v];
    if (std::isnan(x.penalty)) x.penalty = penalty_ ? penalty_(x.state) : 0.0;
    return x.penalty;
  }
  /** The sample filter's verdict (counts rejections). */
  bool passesSampleFilter(const ompl::base::State* s) {
    if (!sampleFilter_ || sampleFilter_(s)) return true;
    ++filteredSamples_;
    return false;
  }

  // Heuristics and costs (additive costs, doubles).
  double costHeuristic(VertexId a, VertexId b) const;
  double cost(VertexId a, VertexId b) const;
  double informedMeasure() const;
  bool inInformedSet(const ompl::base::State* s) const;
  VertexId addVertex(const ompl::base::State* s, bool linkNow);

  // Reverse search (ReverseSearch.cpp).
  bool reverseValid(VertexId v) const { return graph_[v].reverseTag == reverseTag_; }
  double h(VertexId v) const { return reverseValid(v) ? graph_[v].costToGo : planner::kInf; }
  void restartReverseSearch();
  bool continueReverseSearch() const;
  void iterateReverseSearch();
  void expandReverse(VertexId v);
  planner::EdgeKey reverseKey(VertexId s, VertexId t) const;
  void setReverseParent(VertexId child, VertexId parent, double costToGo);

  // Forward search (ForwardSearch.cpp).
  bool forwardValid(VertexId v) const { return graph_[v].forwardTag == forwardTag_; }
  double g(VertexId v) const { return forwardValid(v) ? graph_[v].costToCome : planner::kInf; }
  void restartForwardSearch();
  /** The vertex's queued-incoming list of the current forward search. */
  std::vector<VertexId>& queuedInto(VertexId t);
  bool continueForwardSearch() const;
  void iterateForwardSearch();
  void expandForward(VertexId v);
  planner::EdgeKey forwardKey(VertexId s, VertexId t) const;
  void queueForward(VertexId s, VertexId t);
  void connectForward(VertexId child, VertexId parent, double edgeCost);
  void updateForwardKeysInto(VertexId t);
  void setCostOrdered(bool on);
  void handleSolution(VertexId goal);

  // Just-in-Time module (jit/JitEdge.cpp, jit/JitSample.cpp).
  void jitEdgeReverse(VertexId s, VertexId t);
  void jitEdgeForward(VertexId s, VertexId t);
  bool surrogateAllowed(VertexId a, VertexId b) const;
  template <typename Tree>
  void jitEdgeWalk(VertexId s, VertexId t, Tree&& tree);
  /** Densifies the lens around the blocked edge; returns the number of states added. */
  std::size_t jitSample(VertexId s, VertexId t);

  // Batches (Batch.cpp).
  void improveApproximation(const ompl::base::PlannerTerminationCondition& ptc);
  /** True when the finished reverse search did not reach the start (no solution yet). */
  bool reverseSearchStalled() const;
  /** Adds up to `count` expansion samples next to the reverse tree; returns how many. */
  unsigned int sampleExpansion(unsigned int count,
                               const ompl::base::PlannerTerminationCondition& ptc);
  bool sampleInformed(ompl::base::State* out);
  void prune();
};

}  // namespace jitstar
