// JIT* (Just-in-Time Informed Trees) as an OMPL planner.
//
// JIT* is EIT*'s asymmetric bidirectional search (a lazy reverse search over a random
// geometric graph with sparse collision checks, guiding an exact forward search) plus
// the Just-in-Time module:
//  - JIT Edge: when a vertex is (re)connected, its new parent's ancestors are tried as
//    direct parents (any-angle shortcuts beyond the RGG radius), bounded by tau checks;
//    at the first blocked ancestor a surrogate vertex is placed on the blocked tree edge.
//  - JIT Sample: when the forward search finds an edge of the reverse tree invalid (a
//    bottleneck), the lens X_R = B(x_s, c) ∩ B(x_t, c) ∩ X_f around it is densified.
// With both JIT modules and expansion sampling switched off (use_jit_edge = 0,
// use_jit_sample = 0, expansion_fraction = 0) the planner is our EIT*.
//
// The motion-performance module (MotionPerformance.h) attaches through two hooks: a
// per-state penalty mixed into the keys (any function of a state; the robot layer builds
// D_tanh of a robot model), and a sample filter (the self-collision danger field).
// Without a penalty alpha has no effect; without a filter every valid sample enters the
// graph. The planner knows nothing of robots.
#pragma once

#include <ompl/base/Planner.h>
#include <ompl/base/PlannerData.h>
#include <ompl/util/RandomNumbers.h>

#include <array>
#include <atomic>
#include <boost/serialization/base_object.hpp>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include "jitstar/LengthBoundedObjective.h"
#include "jitstar/ParamSpec.h"

namespace jitstar {

/** Optional per-state penalty mixed into the search keys (paper Eq. 2):
 *  s1 = alpha * C_sum + (1 - alpha) * penalty(x_t). The robot layer supplies D_tanh
 *  (makeManipulabilityPenalty, MotionPerformance.h). */
using StatePenaltyFn = std::function<double(const ompl::base::State*)>;

/** Optional filter of new samples (batch and JIT Sample draws): false rejects the
 *  sample after its collision check (the filter sees valid states only); it never
 *  enters the graph. */
using SampleFilterFn = std::function<bool(const ompl::base::State*)>;

/** Counters of one solve, also exposed as OMPL progress properties. */
struct JITstarStatistics {
  std::uint64_t iterations{0};
  std::uint64_t stateCollisionChecks{0};
  std::uint64_t edgeCollisionChecks{0};
  std::uint64_t samples{0};
  std::uint64_t vertices{0};
  std::uint64_t batches{0};
  std::uint64_t reverseRestarts{0};
  /** Batches whose reverse search went on from the previous batch's tree instead of
   *  restarting (resume_reverse_search). */
  std::uint64_t reverseResumes{0};
  std::uint64_t jitEdgeShortcuts{0};   ///< ancestor shortcuts found collision-free
  std::uint64_t jitEdgeSurrogates{0};  ///< surrogate vertices inserted on blocked tree edges
  std::uint64_t jitSamples{0};         ///< samples added in lens regions
  std::uint64_t filteredSamples{0};    ///< samples rejected by the sample filter
  /** Batches finished without the filter after it rejected > 95 % of >= 1,000 draws. */
  std::uint64_t unfilteredBatches{0};
  /** Batches that drew expansion samples: begun while no solution was known and the
   *  reverse search could not reach the start, with expansion_fraction > 0. */
  std::uint64_t stalledBatches{0};
  std::uint64_t expansionSamples{0};  ///< samples placed next to the stalled reverse tree
  /** Expansion samples placed a step from the start rather than from the reverse tree. */
  std::uint64_t startExpansionSamples{0};
  std::uint64_t solutionShortcuts{0};  ///< shortcuts kept on the best solution path
  /** Motions of shortcuts certified free by clearance (shortcut_certificate). */
  std::uint64_t certifiedMotions{0};
  /** Paths of the graph dearer than the shortened best path, shortened to compete with
   *  it (shortcut_candidates). */
  std::uint64_t candidatePaths{0};
  std::uint64_t goalStates{0};  ///< goal states in the graph (taken at the start and later)
  double bestCost{std::numeric_limits<double>::infinity()};
};

/** Every counter of JITstarStatistics (all fields but bestCost): the one list from which
 *  the planner publishes, resets and reads its progress counters. */
inline constexpr std::array<std::uint64_t JITstarStatistics::*, 20> kStatisticsCounters{
    &JITstarStatistics::iterations,
    &JITstarStatistics::stateCollisionChecks,
    &JITstarStatistics::edgeCollisionChecks,
    &JITstarStatistics::samples,
    &JITstarStatistics::vertices,
    &JITstarStatistics::batches,
    &JITstarStatistics::reverseRestarts,
    &JITstarStatistics::reverseResumes,
    &JITstarStatistics::jitEdgeShortcuts,
    &JITstarStatistics::jitEdgeSurrogates,
    &JITstarStatistics::jitSamples,
    &JITstarStatistics::filteredSamples,
    &JITstarStatistics::unfilteredBatches,
    &JITstarStatistics::stalledBatches,
    &JITstarStatistics::expansionSamples,
    &JITstarStatistics::startExpansionSamples,
    &JITstarStatistics::solutionShortcuts,
    &JITstarStatistics::certifiedMotions,
    &JITstarStatistics::candidatePaths,
    &JITstarStatistics::goalStates};

/** The parameters of JIT*, as set on the planner (defaults here). A problem copies them
 *  when it starts, at the first solve() after setup(), clear() or
 *  setProblemDefinition(): a parameter changed between two solves of one problem takes
 *  effect at the next clear(). */
struct JITstarSettings {
  unsigned int batchSize{100};
  unsigned int batchSizeBeforeSolution{35};  ///< 0: batchSize
  unsigned int firstBatchSize{0};            ///< 0: batchSize
  double batchGrowthBeforeSolution{1.05};
  double rewireFactor{1.001};
  bool useKNearest{true};
  bool useGraphPruning{true};
  unsigned int initialSparseChecks{31};
  bool useJitEdge{true};
  unsigned int ancestorThreshold{4};
  bool jitEdgeForwardBeforeSolution{false};
  bool useJitSample{true};
  double jitSampleDensity{2.0};
  unsigned int maxJitSamples{50};
  double expansionFraction{0.5};
  unsigned int expansionPatience{50};  ///< stalled batches before the patient ones; 0: none
  unsigned int shortcutAttempts{1000};
  bool shortcutCertificate{true};
  bool shortcutCandidates{true};
  double shortcutPartialShare{0.25};  ///< 0: no partial shortcuts
  unsigned int goalSamplesPerBatch{1};
  double alpha{1.0};
  bool admissibleStop{true};
  bool motionPerformanceAfterSolution{true};
  bool resumeReverseSearch{true};
  std::uint32_t seed{0};
  StatePenaltyFn statePenalty;  ///< empty: none (alpha has no effect)
  SampleFilterFn sampleFilter;  ///< empty: every valid sample passes
};

class JITstar : public ompl::base::Planner {
 public:
  /** An edge of getPlannerData's graph and the search trees it is in: the forward tree
   *  (from the start, parent -> child) and the lazy reverse tree (from the goal, reverse
   *  parent -> child). The solution's edges are in both trees, in opposite directions; an
   *  edge with the same direction in both has both bits. */
  class TreeEdge : public ompl::base::PlannerDataEdge {
   public:
    enum Tree : unsigned { kForward = 1, kReverse = 2 };
    explicit TreeEdge(unsigned trees = kForward) : trees(trees) {}
    ompl::base::PlannerDataEdge* clone() const override { return new TreeEdge(*this); }
    bool inForwardTree() const { return (trees & kForward) != 0; }
    bool inReverseTree() const { return (trees & kReverse) != 0; }
    unsigned trees;

   private:
    friend class boost::serialization::access;
    template <class Archive>
    void serialize(Archive& ar, const unsigned int /*version*/) {
      ar& boost::serialization::base_object<ompl::base::PlannerDataEdge>(*this);
      ar& trees;
    }
  };

  explicit JITstar(const ompl::base::SpaceInformationPtr& si, const std::string& name = "JITstar");
  ~JITstar() override;

  /** Also reports (OMPL_INFORM) when the objective is neither path length nor a
   *  LengthBoundedObjective: informed samples are then uniform draws kept by the
   *  objective's heuristic instead of prolate-hyperspheroid draws. */
  void setup() override;
  void clear() override;
  void setProblemDefinition(const ompl::base::ProblemDefinitionPtr& pdef) override;
  using ompl::base::Planner::solve;  // solve(double seconds) as well
  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void getPlannerData(ompl::base::PlannerData& data) const override;

  // ---- Parameters (all declared with declareParam; they survive clear()) ----
  /** Samples per batch (EIT*: 100). */
  void setBatchSize(unsigned int n);
  unsigned int getBatchSize() const { return settings_.batchSize; }
  /** Samples in the first stalled batch (35; 0: batch_size): a batch that begins with no
   *  solution known and a reverse search that could not reach the start, the batches
   *  that draw expansion samples. Each later stalled batch is
   *  batch_growth_before_solution (1.05) times as large, up to batch_size; every other
   *  batch has batch_size. Small stalled batches search sooner after a few expansion
   *  steps, as an RRT extends its tree; the growth keeps the number of searches of a
   *  hard problem logarithmic in its samples. */
  void setBatchSizeBeforeSolution(unsigned int n) { settings_.batchSizeBeforeSolution = n; }
  unsigned int getBatchSizeBeforeSolution() const { return settings_.batchSizeBeforeSolution; }
  void setBatchGrowthBeforeSolution(double g);
  double getBatchGrowthBeforeSolution() const { return settings_.batchGrowthBeforeSolution; }
  /** Samples in the first batch (0, the default: batch_size). Until the first solution,
   *  each batch that is not stalled is batch_growth_before_solution times the last one
   *  of them, up to batch_size (stalled batches keep their own sizes). Small first
   *  batches find the solutions of easy problems after fewer samples; the robot problems
   *  of the benchmark set 15 (docs/planner.md, "First batches"). */
  void setFirstBatchSize(unsigned int n) { settings_.firstBatchSize = n; }
  unsigned int getFirstBatchSize() const { return settings_.firstBatchSize; }
  /** Rewire factor eta of the RGG (1.001). */
  void setRewireFactor(double f);
  double getRewireFactor() const { return settings_.rewireFactor; }
  /** k-nearest (true, default) or r-disc RGG. */
  void setUseKNearest(bool b) { settings_.useKNearest = b; }
  bool getUseKNearest() const { return settings_.useKNearest; }
  /** Prune states that cannot improve the solution before each new batch. */
  void setUseGraphPruning(bool b) { settings_.useGraphPruning = b; }
  bool getUseGraphPruning() const { return settings_.useGraphPruning; }
  /** Initial number of sparse checks per reverse-search edge: evenly spaced points, at
   *  every batch (31, the default; 1 = the midpoint, as in EIT* and the paper). The level
   *  grows to 2L + 1 on each blocked reverse-tree edge, and an edge with no more points
   *  than that is checked in full. More points up front find blocked edges in the reverse
   *  search, before the forward search pays full checks for them (docs/planner.md). */
  void setInitialSparseChecks(unsigned int n);
  unsigned int getInitialSparseChecks() const { return settings_.initialSparseChecks; }
  /** JIT Edge: adaptive ancestor shortcuts. */
  void setUseJitEdge(bool b) { settings_.useJitEdge = b; }
  bool getUseJitEdge() const { return settings_.useJitEdge; }
  /** tau: at most this many ancestors (edge checks) per JIT Edge walk. */
  void setAncestorThreshold(unsigned int tau) { settings_.ancestorThreshold = tau; }
  unsigned int getAncestorThreshold() const { return settings_.ancestorThreshold; }
  /** JIT Edge's walk in the forward search also before the first solution (false, the
   *  default: from the first solution on; the reverse search's walk runs from the start
   *  either way). Before a solution the forward search is greedy, and its walks pay full
   *  edge checks for a cheaper first path that shortcutting then shortens anyway: without
   *  them first solutions come sooner on the random-rectangle problems (docs/planner.md).
   *  true is the paper's JIT Edge. */
  void setJitEdgeForwardBeforeSolution(bool b) { settings_.jitEdgeForwardBeforeSolution = b; }
  bool getJitEdgeForwardBeforeSolution() const { return settings_.jitEdgeForwardBeforeSolution; }
  /** JIT Sample: densify the lens around forward-blocked reverse-tree edges. */
  void setUseJitSample(bool b) { settings_.useJitSample = b; }
  bool getUseJitSample() const { return settings_.useJitSample; }
  /** rho >= 1: lens sample density relative to the graph's density. */
  void setJitSampleDensity(double rho);
  double getJitSampleDensity() const { return settings_.jitSampleDensity; }
  /** m_max: at most this many samples per lens. */
  void setMaxJitSamples(unsigned int m) { settings_.maxJitSamples = m; }
  unsigned int getMaxJitSamples() const { return settings_.maxJitSamples; }
  /** Share of a batch (0..1) drawn as expansion samples while the reverse search cannot
   *  reach the start and no solution is known: a short step from the reverse tree (or
   *  the start) toward a uniform sample, the step halved after every batch in which the
   *  reverse tree did not grow (0.5; 0 = off). The rest of the batch stays uniform. */
  void setExpansionFraction(double f);
  double getExpansionFraction() const { return settings_.expansionFraction; }
  /** Random shortcuts tried on each new solution and once per batch on the best one
   *  (1000, the default; 0 = off, as in the paper): two points on the path joined by a
   *  straight motion, or one waypoint pulled toward its neighbours, when that is cheaper
   *  and valid (beyond the paper; docs/planner.md). */
  void setShortcutAttempts(unsigned int n) { settings_.shortcutAttempts = n; }
  unsigned int getShortcutAttempts() const { return settings_.shortcutAttempts; }
  /** Expansion batches after this many stalled batches are patient (0: none are). */
  void setExpansionPatience(unsigned int n) { settings_.expansionPatience = n; }
  unsigned int getExpansionPatience() const { return settings_.expansionPatience; }
  /** Share of shortcut attempts that are partial shortcuts, in [0, 1]. */
  void setShortcutPartialShare(double share);
  double getShortcutPartialShare() const { return settings_.shortcutPartialShare; }
  /** Shortcut motions are certified free by the clearance of their points where the
   *  validity checker gives exact clearance (OMPL's CLEARANCE_EXACT) in a real vector
   *  space (true, the default): a shortened path hugs obstacles, and checks at discrete
   *  points can miss a corner between two of them. Elsewhere, or false: checks at the
   *  resolution, like every edge. */
  void setShortcutCertificate(bool b) { settings_.shortcutCertificate = b; }
  bool getShortcutCertificate() const { return settings_.shortcutCertificate; }
  /** With shortcutting: every new path of the graph since the last pruning is shortened
   *  and compared with the best path, also when it is dearer than the (shortened) best
   *  path, so that the searches go on finding paths of other homotopy classes (default
   *  on; off: only paths cheaper than the best path count, the bound of both searches is
   *  the shortened cost). */
  void setShortcutCandidates(bool b) { settings_.shortcutCandidates = b; }
  bool getShortcutCandidates() const { return settings_.shortcutCandidates; }
  /** Goal regions that are sampled (an OMPL GoalSampleableRegion that is not a set of
   *  goal states, e.g. the IK solutions of a pose): the solve starts with one goal state
   *  and draws this many more at every batch, up to 100 in all (1; 0 = only the first).
   *  Sets of goal states (GoalState, GoalStates, GoalLazySamples) give every state they
   *  hold at the start and every state they add later at the next batch. */
  void setGoalSamplesPerBatch(unsigned int n) { settings_.goalSamplesPerBatch = n; }
  unsigned int getGoalSamplesPerBatch() const { return settings_.goalSamplesPerBatch; }
  /** alpha of the key mixing (1 = plain cost keys). */
  void setAlpha(double a);
  double getAlpha() const { return settings_.alpha; }
  /** With mixed keys (alpha < 1 and a penalty), stop each search only when no queued edge
   *  can improve the solution, by the smallest cost bound in the queue (true, the
   *  default), or when the top edge cannot (false: the paper's rule, taken over from
   *  EIT*'s cost-ordered queues; it ends batches before improving edges into badly
   *  conditioned states). No effect without mixed keys. */
  void setAdmissibleStop(bool b) { settings_.admissibleStop = b; }
  bool getAdmissibleStop() const { return settings_.admissibleStop; }
  /** Whether the motion-performance hooks (the penalty in the keys and the sample filter)
   *  start only with the first batch after the first solution (true, the default) or with
   *  the first batch (false: the paper's module). Before a solution the search then looks
   *  for any path at the cost of the plain search; the hooks shape every improvement. */
  void setMotionPerformanceAfterSolution(bool b) { settings_.motionPerformanceAfterSolution = b; }
  bool getMotionPerformanceAfterSolution() const {
    return settings_.motionPerformanceAfterSolution;
  }
  /** Whether a batch that begins before any solution, with no edge of the reverse tree
   *  found blocked since the last restart, goes on with the reverse tree it finds (true,
   *  the default: only edges that shorten a cost-to-go are queued, from every vertex of
   *  the tree to its new neighbours) or restarts the reverse search from the goals
   *  (false: EIT*'s rule). A batch only adds vertices and edges then, so both reach the
   *  same costs-to-go; going on skips re-expanding the tree of every earlier batch. */
  void setResumeReverseSearch(bool b) { settings_.resumeReverseSearch = b; }
  bool getResumeReverseSearch() const { return settings_.resumeReverseSearch; }
  /** Seed of the planner's own random numbers; 0 = draw one from OMPL's RNG. A set seed
   *  is re-applied at every clear(), so repeated solves are identical. */
  void setSeed(std::uint32_t seed) { settings_.seed = seed; }
  std::uint32_t getSeed() const { return settings_.seed; }

  /** Motion-performance hook: the state penalty of the keys; empty = none. */
  void setStatePenalty(StatePenaltyFn fn) { settings_.statePenalty = std::move(fn); }
  /** Sample filter hook (bias sampling, e.g. the danger field); empty = none. */
  void setSampleFilter(SampleFilterFn fn) { settings_.sampleFilter = std::move(fn); }
  /** Every declared parameter's kind and valid values, in declaration order (made where
   *  each is declared, so one per ParamSet entry): what a parameter's text is checked
   *  against before it is set (`jitstar plan --param`, a bench config's params). */
  const std::vector<ParamSpec>& parameterSpecs() const { return paramSpecs_; }
  /** Every parameter and hook as set (what the next problem will use). */
  const JITstarSettings& settings() const { return settings_; }

  /** Counters of the current (or last) solve. Safe to call from another thread. */
  JITstarStatistics statistics() const;

  /** Best cost found so far (infinity if none); safe from another thread. */
  double bestCost() const { return bestCost_.load(std::memory_order_relaxed); }

  class Impl;

 private:
  void declareParameters();
  /** Declares one parameter with OMPL (setter, getter, range suggestion) and records its
   *  spec: spec's range within the limits of T, its kind T's. */
  template <typename T>
  void declareChecked(ParamSpec spec, void (JITstar::*set)(T), T (JITstar::*get)() const,
                      const std::string& suggestion);
  void declareProgressProperties();
  /** The one path by which the solving thread hands counters to readers. */
  void publish(const JITstarStatistics& s);
  void resetCounters();

  JITstarSettings settings_;
  std::vector<ParamSpec> paramSpecs_;  ///< declareChecked's, one per declared parameter
  std::unique_ptr<Impl> impl_;

  // Progress counters (kStatisticsCounters order), written by the solving thread,
  // readable from any thread.
  std::array<std::atomic<std::uint64_t>, kStatisticsCounters.size()> published_{};
  std::atomic<double> bestCost_{std::numeric_limits<double>::infinity()};
};

using JITstarPtr = std::shared_ptr<JITstar>;

}  // namespace jitstar
