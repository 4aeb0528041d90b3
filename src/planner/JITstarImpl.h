// The state of one JIT* planning problem: graph, both searches and the JIT module.
// The public class (JITstar.cpp) owns one Impl per problem and rebuilds it on clear().
//
// An Impl knows the planner only through what it is given when the problem starts: the
// settings (copied, fixed for the problem), the space, the problem definition and a
// callback for new solutions. It hands its counters back through statistics().
#pragma once

#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/Planner.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>

#include <chrono>
#include <cmath>
#include <cstdint>
#include <functional>
#include <memory>
#include <vector>

#include "graph/EdgeValidator.h"
#include "graph/Graph.h"
#include "jitstar/JITstar.h"
#include "refine/PathShortcut.h"
#include "sampling/CentreWindow.h"
#include "sampling/InformedSampling.h"
#include "search/EdgeQueue.h"

namespace jitstar {

namespace planner {
/** Draws between two looks at the termination condition in the sampling loops: valid
 *  samples can be scarce, and a batch must never outlive the time budget, but a look
 *  can cost a clock read. */
inline constexpr std::uint64_t kTerminationCheckPeriod = 256;
/** Work inside one iteration (solution shortcuts) looks at the termination condition
 *  only once it has run this long, and then this often, in CPU time of the planning
 *  thread (so that a loaded machine, which stretches wall time, does not change when it
 *  looks). A look may count: OMPL's IterationTerminationCondition counts every call as
 *  an iteration, so an iteration budget stays exact (and a run repeatable) only while no
 *  iteration takes this much CPU time: on box problems they take micro- to milliseconds,
 *  also under the sanitizers. A time budget is kept to about this much. */
inline constexpr double kInIterationTerminationPeriod = 0.25;  ///< seconds of CPU time
/** CPU time of the calling thread, in seconds. */
double threadCpuSeconds();
}  // namespace planner

class JITstar::Impl {
 public:
  using VertexId = planner::graph::VertexId;
  /** Called with the path and cost of every better solution. */
  using SolutionFn = std::function<void(const std::vector<const ompl::base::State*>&, double)>;

  Impl(JITstarSettings settings, ompl::base::SpaceInformationPtr si,
       ompl::base::ProblemDefinitionPtr pdef, SolutionFn onSolution = {});
  ~Impl();
  Impl(const Impl&) = delete;
  Impl& operator=(const Impl&) = delete;

  /** True if every motion of the objective costs at least its length, so that the prolate
   *  hyperspheroid holds its informed set (see LengthBoundedObjective). */
  static bool lengthBounded(const ompl::base::OptimizationObjective& objective);

  /** Adds the start and goal states; returns false (and sets status) if there are none
   *  or the goal cannot be sampled. */
  bool initialise(ompl::base::PlannerInputStates& pis,
                  const ompl::base::PlannerTerminationCondition& ptc,
                  ompl::base::PlannerStatus& status);
  bool initialised() const { return initialised_; }
  /** One iteration: a reverse step, a forward step, or a new batch. */
  void iterate(const ompl::base::PlannerTerminationCondition& ptc);
  /** The counters of this problem so far (bestCost included). */
  JITstarStatistics statistics() const;

  bool hasExactSolution() const { return bestCost_ < planner::graph::kInf; }
  double bestCost() const { return bestCost_; }
  /** The solution is as short as the admissible heuristic allows: it cannot improve. */
  bool provenOptimal() const;
  /** Path of the best approximate solution (forward vertex closest to the goal). */
  std::vector<const ompl::base::State*> approximatePath(double& distanceToGoal) const;
  const std::vector<ompl::base::State*>& bestPath() const { return bestPath_; }
  void fillPlannerData(ompl::base::PlannerData& data) const;

  /** The tests' one way to the internals (tests/planner/PlannerInternals.h). */
  class TestAccess;

 private:
  // JIT Edge's view of either search (jit/JitEdge.cpp).
  struct ForwardTree;
  struct ReverseTree;

  // ---- Problem, fixed when it starts ----
  const JITstarSettings settings_;
  ompl::base::SpaceInformationPtr si_;
  ompl::base::ProblemDefinitionPtr pdef_;
  ompl::base::OptimizationObjectivePtr objective_;
  SolutionFn onSolution_;
  std::size_t dimension_{0};
  bool realVector_{false};

  // ---- Graph and validity ----
  planner::graph::Graph graph_;
  planner::graph::EdgeValidator validator_;
  std::vector<VertexId> starts_;
  std::vector<VertexId> goals_;
  /** The planner's input states (starts and goals), kept for goals sampled later. */
  ompl::base::PlannerInputStates* pis_{nullptr};

  // ---- Sampling ----
  ompl::RNG rng_;
  ompl::base::StateSamplerPtr uniformSampler_;          // general state spaces
  std::unique_ptr<planner::sampling::PhsSampler> phs_;  // R^n, one start, one goal, length-bounded
  ompl::base::State* scratch_{nullptr};
  std::vector<double> point_;

  // ---- Searches ----
  planner::search::EdgeQueue reverseQueue_;
  planner::search::EdgeQueue forwardQueue_;
  std::uint64_t reverseTag_{1};
  /** reverseTag_ as the last batch left it: a restart or pruning since changes it. */
  std::uint64_t batchReverseTag_{0};
  std::uint64_t forwardTag_{1};
  double prunedAtCost_{planner::graph::kInf};  ///< the best cost of the last pruning
  std::uint32_t sparseLevel_{1};
  double batchBeforeSolution_{0.0};  ///< the size of the next batch before a solution
  /** The size of the next batch before a solution that is not stalled (first_batch_size
   *  grown); 0: none yet. */
  double firstBatches_{0.0};
  bool costOrdered_{false};  // forward suboptimality factor: false = infinity, true = 1
  bool initialised_{false};

  // ---- Solution ----
  double bestCost_{planner::graph::kInf};
  /** The cost a path of the graph must beat for the searches: the graph's best path
   *  since the last pruning. Without shortcutting it is bestCost_; with it, it can be
   *  above: the best path is a shortened one, and a dearer graph path of another homotopy
   *  class can shorten to below it. */
  double searchBound_{planner::graph::kInf};
  std::vector<ompl::base::State*> bestPath_;
  /** Solution shortcutting (refine/SolutionShortcut.cpp); empty when off. */
  std::unique_ptr<planner::refine::PathShortcut> shortcut_;
  /** The scratch state of the shortcuts' clearance certificate; null when its motions are
   *  checked at the resolution instead. */
  ompl::base::State* certificateScratch_{nullptr};
  /** The termination condition of the running iterate() (null outside it): the work
   *  inside one iteration that can run long (shortcuts) ends when it fires
   *  (terminating()). */
  const ompl::base::PlannerTerminationCondition* ptc_{nullptr};
  /** When terminating() last looked at ptc_ (or the iteration began); whether it fired. */
  double lastTerminationLook_{0.0};  ///< threadCpuSeconds() at the last look
  bool terminationFired_{false};
  VertexId closestToGoal_{planner::graph::kNoVertex};
  double closestDistance_{planner::graph::kInf};

  // ---- The trees fillPlannerData hands over ----
  /** An edge of a kept tree: parent -> child, of the forward or the reverse tree. */
  struct KeptEdge {
    VertexId parent;
    VertexId child;
    bool reverse;
  };
  /** The trees of the last finished batch whose forward search found the best path (at
   *  that batch's end, less the vertices pruned since): what found the final path when
   *  the running batch's searches have not improved it (they start over each batch). */
  std::vector<KeptEdge> solvedTrees_;
  /** True when a path of the running batch's forward tree became the best path. */
  bool solvedInBatch_{false};

  /** Every counter but the validator's checks and the graph's size, which statistics()
   *  reads from them. */
  JITstarStatistics counters_;

  // ---- Expansion sampling (sampling/ExpansionSampling.cpp): the vertices the current
  // reverse search reached, and the step while it cannot reach the start ----
  std::vector<VertexId> reverseTree_;
  double expansionStep_{0.0};       ///< 0: no stalled batch yet
  bool expanding_{false};           ///< this batch began stalled
  std::size_t stalledTreeSize_{0};  ///< reverse-tree size at the last stalled batch
  /** The reverse tree in the random order of the last expansion batch (R^n). */
  planner::sampling::CentreWindow centreWindow_;

  /** s1 of the paper's Eq. 2: alpha * cost + (1 - alpha) * motion-performance penalty of
   *  the edge's target t, with the alpha the problem started with. */
  double mixKey(double cost, VertexId t) const {
    return mixedKeys() ? settings_.alpha * cost + (1.0 - settings_.alpha) * penalty(t) : cost;
  }
  /** Whether the penalty enters the keys (alpha < 1 with a penalty): the queues are then
   *  not ordered by cost bound, and their stop rules use EdgeQueue::minCostBound(). */
  bool mixedKeys() const {
    return hooksActive_ && settings_.alpha < 1.0 && settings_.statePenalty != nullptr;
  }
  /** Whether the motion-performance hooks act in this batch (see
   *  JITstar::setMotionPerformanceAfterSolution): they switch on at a batch's start only,
   *  when both queues start over, so that no queue mixes two kinds of keys. */
  bool hooksActive_{true};
  /** Both queues keep the cost-bound heap that mixed keys' stop rules need (with the
   *  admissible stop), and only then. */
  void trackCostBounds() {
    forwardQueue_.trackCostBound(mixedKeys() && settings_.admissibleStop);
    reverseQueue_.trackCostBound(mixedKeys() && settings_.admissibleStop);
  }
  /** The vertex's penalty, computed on first use. */
  double penalty(VertexId v) const {
    const auto& x = graph_[v];
    if (std::isnan(x.penalty))
      x.penalty = settings_.statePenalty ? settings_.statePenalty(x.state) : 0.0;
    return x.penalty;
  }
  /** The sample filter's verdict (counts rejections). */
  bool passesSampleFilter(const ompl::base::State* s) {
    if (!hooksActive_ || !settings_.sampleFilter || settings_.sampleFilter(s)) return true;
    ++counters_.filteredSamples;
    return false;
  }

  // Heuristics and costs (additive costs, doubles).
  double costHeuristic(VertexId a, VertexId b) const;
  double cost(VertexId a, VertexId b) const;
  double informedMeasure() const;
  /** Adds a goal vertex, sets its heuristics and lowers every vertex's cost-to-go
   *  heuristic to it (goals taken after the start). */
  VertexId addGoal(const ompl::base::State* goal);
  /** Takes the goal states the input states offer at a new batch (see
   *  JITstar::setGoalSamplesPerBatch); returns how many were added. */
  std::size_t takeNewGoals();
  bool inInformedSet(const ompl::base::State* s) const;
  VertexId addVertex(const ompl::base::State* s, bool linkNow);

  // Reverse search (search/ReverseSearch.cpp).
  bool reverseValid(VertexId v) const { return graph_[v].reverseTag == reverseTag_; }
  double h(VertexId v) const { return reverseValid(v) ? graph_[v].costToGo : planner::graph::kInf; }
  /** A goal as a root of the current reverse tree (cost-to-go, estimate and effort 0). */
  void makeReverseRoot(VertexId goal);
  void restartReverseSearch();
  /** Whether this batch may go on with the reverse tree (resume_reverse_search): no
   *  solution yet, the tree is the one the last batch left (no restart after a blocked
   *  tree edge, no pruning) and at the initial sparse level. */
  bool canResumeReverseSearch() const;
  /** Goes on with the reverse tree after a batch added vertices (and goals): every tree
   *  vertex queues the edges to its new neighbourhood that shorten a cost-to-go. */
  void resumeReverseSearch();
  bool continueReverseSearch() const;
  void iterateReverseSearch();
  void expandReverse(VertexId v);
  planner::search::EdgeKey reverseKey(VertexId s, VertexId t) const;
  void setReverseParent(VertexId child, VertexId parent, double costToGo);

  // Forward search (search/ForwardSearch.cpp).
  bool forwardValid(VertexId v) const { return graph_[v].forwardTag == forwardTag_; }
  double g(VertexId v) const {
    return forwardValid(v) ? graph_[v].costToCome : planner::graph::kInf;
  }
  void restartForwardSearch();
  /** The vertex's queued-incoming list of the current forward search. */
  std::vector<VertexId>& queuedInto(VertexId t);
  void queueForward(VertexId s, VertexId t);
  /** Re-keys the queued forward edges into t (after t's reverse values changed). */
  void updateForwardKeysInto(VertexId t);
  bool continueForwardSearch() const;
  void iterateForwardSearch();
  void expandForward(VertexId v);
  planner::search::EdgeKey forwardKey(VertexId s, VertexId t) const;
  void connectForward(VertexId child, VertexId parent, double edgeCost);
  void setCostOrdered(bool on);
  void handleSolution(VertexId goal);
  /** Reports bestPath_ (cost bestCost_) as the newest solution. */
  void reportSolution();
  /** Builds shortcut_ (with the clearance certificate where it applies). */
  void makeShortcut();
  /** The motion check of shortcuts: the clearance certificate, else the full check. */
  bool shortcutMotionValid(const ompl::base::State* a, const ompl::base::State* b);
  /** Shortens a path of the graph that is dearer than the best path; returns its cost
   *  after. */
  double shortenCandidate(std::vector<ompl::base::State*>& path);
  /** True once the running iteration's termination condition fired. */
  bool terminating();
  /** Tries this many shortcuts on the best path (fewer once terminating()); reports an
   *  improvement. */
  void shortenSolution(unsigned int attempts);

  // Just-in-Time module (jit/JitEdge.cpp, jit/JitSample.cpp).
  void jitEdgeReverse(VertexId s, VertexId t);
  void jitEdgeForward(VertexId s, VertexId t);
  bool surrogateAllowed(VertexId a, VertexId b) const;
  template <typename Tree>
  void jitEdgeWalk(VertexId s, VertexId t, Tree&& tree);
  /** Densifies the lens around the blocked edge; returns the number of states added. */
  std::size_t jitSample(VertexId s, VertexId t);

  // Batches (sampling/Batch.cpp, sampling/ExpansionSampling.cpp).
  void improveApproximation(const ompl::base::PlannerTerminationCondition& ptc);
  /** True when the finished reverse search did not reach the start (no solution yet). */
  bool reverseSearchStalled() const;
  /** Adds up to `count` expansion samples next to the reverse tree; returns how many. */
  unsigned int sampleExpansion(unsigned int count,
                               const ompl::base::PlannerTerminationCondition& ptc);
  bool sampleInformed(ompl::base::State* out);
  void prune();
  /** At a batch's end: keeps its trees in solvedTrees_ when they found the best path. */
  void keepSolvedTrees();
  /** The edges of the trees as they are now. */
  std::vector<KeptEdge> currentTrees() const;
};

}  // namespace jitstar
