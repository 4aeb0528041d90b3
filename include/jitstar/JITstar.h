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
// With both JIT modules switched off the planner is our EIT*.
//
// The motion-performance module (MotionPerformance.h) attaches through two hooks: a
// per-state penalty mixed into the keys (D_tanh of a robot model, or any function), and
// a sample filter (the self-collision danger field). Without a penalty alpha has no
// effect; without a filter every valid sample enters the graph.
#pragma once

#include <ompl/base/Planner.h>
#include <ompl/util/RandomNumbers.h>

#include <atomic>
#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <string>

namespace jitstar {

/** Optional per-state penalty mixed into the search keys (paper Eq. 2):
 *  s1 = alpha * C_sum + (1 - alpha) * penalty(x_t). A robot model supplies D_tanh. */
using StatePenaltyFn = std::function<double(const ompl::base::State*)>;

/** Optional filter of new samples (batch and JIT Sample draws): false rejects the
 *  sample before its collision check; it never enters the graph. */
using SampleFilterFn = std::function<bool(const ompl::base::State*)>;

class RobotModel;

/** Counters of one solve, also exposed as OMPL progress properties. */
struct JITstarStatistics {
  std::uint64_t iterations{0};
  std::uint64_t stateCollisionChecks{0};
  std::uint64_t edgeCollisionChecks{0};
  std::uint64_t samples{0};
  std::uint64_t vertices{0};
  std::uint64_t batches{0};
  std::uint64_t reverseRestarts{0};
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
  double bestCost{std::numeric_limits<double>::infinity()};
};

class JITstar : public ompl::base::Planner {
 public:
  explicit JITstar(const ompl::base::SpaceInformationPtr& si, const std::string& name = "JITstar");
  ~JITstar() override;

  void setup() override;
  void clear() override;
  void setProblemDefinition(const ompl::base::ProblemDefinitionPtr& pdef) override;
  using ompl::base::Planner::solve;  // solve(double seconds) as well
  ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition& ptc) override;
  void getPlannerData(ompl::base::PlannerData& data) const override;

  // ---- Parameters (all declared with declareParam; they survive clear()) ----
  /** Samples per batch (EIT*: 100). */
  void setBatchSize(unsigned int n);
  unsigned int getBatchSize() const { return batchSize_; }
  /** Rewire factor eta of the RGG (1.001). */
  void setRewireFactor(double f);
  double getRewireFactor() const { return rewireFactor_; }
  /** k-nearest (true, default) or r-disc RGG. */
  void setUseKNearest(bool b) { useKNearest_ = b; }
  bool getUseKNearest() const { return useKNearest_; }
  /** Prune states that cannot improve the solution before each new batch. */
  void setUseGraphPruning(bool b) { useGraphPruning_ = b; }
  bool getUseGraphPruning() const { return useGraphPruning_; }
  /** Initial number of sparse checks per reverse-search edge (1 = the midpoint). */
  void setInitialSparseChecks(unsigned int n);
  unsigned int getInitialSparseChecks() const { return initialSparseChecks_; }
  /** JIT Edge: adaptive ancestor shortcuts. */
  void setUseJitEdge(bool b) { useJitEdge_ = b; }
  bool getUseJitEdge() const { return useJitEdge_; }
  /** tau: at most this many ancestors (edge checks) per JIT Edge walk. */
  void setAncestorThreshold(unsigned int tau) { ancestorThreshold_ = tau; }
  unsigned int getAncestorThreshold() const { return ancestorThreshold_; }
  /** JIT Sample: densify the lens around forward-blocked reverse-tree edges. */
  void setUseJitSample(bool b) { useJitSample_ = b; }
  bool getUseJitSample() const { return useJitSample_; }
  /** rho >= 1: lens sample density relative to the graph's density. */
  void setJitSampleDensity(double rho);
  double getJitSampleDensity() const { return jitSampleDensity_; }
  /** m_max: at most this many samples per lens. */
  void setMaxJitSamples(unsigned int m) { maxJitSamples_ = m; }
  unsigned int getMaxJitSamples() const { return maxJitSamples_; }
  /** Share of a batch (0..1) drawn as expansion samples while the reverse search cannot
   *  reach the start and no solution is known: a short step from the reverse tree (or
   *  the start) toward a uniform sample, the step halved after every batch in which the
   *  reverse tree did not grow (0.5; 0 = off). The rest of the batch stays uniform. */
  void setExpansionFraction(double f);
  double getExpansionFraction() const { return expansionFraction_; }
  /** Random shortcuts tried on each new solution and once per batch on the best one
   *  (0 = off): two points on the path joined by a straight motion when that is cheaper
   *  and valid (beyond the paper; see docs/planner.md). */
  void setShortcutAttempts(unsigned int n) { shortcutAttempts_ = n; }
  unsigned int getShortcutAttempts() const { return shortcutAttempts_; }
  /** alpha of the key mixing (1 = plain cost keys). */
  void setAlpha(double a);
  double getAlpha() const { return alpha_; }
  /** Seed of the planner's own random numbers; 0 = draw one from OMPL's RNG. A set seed
   *  is re-applied at every clear(), so repeated solves are identical. */
  void setSeed(std::uint32_t seed);
  std::uint32_t getSeed() const { return seed_; }

  /** eta of D_tanh = tanh(eta / (sigma_min + eps)) / (sigma_min + eps) (0.1). */
  void setManipulabilityEta(double eta);
  double getManipulabilityEta() const { return manipulabilityEta_; }
  /** eps of D_tanh (0.01): D_tanh <= 1 / eps. */
  void setManipulabilityEps(double eps);
  double getManipulabilityEps() const { return manipulabilityEps_; }
  /** D_tanh of several arms: "sum" (default) or "max". */
  void setManipulabilityAggregate(const std::string& mode);
  std::string getManipulabilityAggregate() const;

  /** Motion-performance hook (section 3 of the spec); empty = none. */
  void setStatePenalty(StatePenaltyFn fn) { statePenalty_ = std::move(fn); }
  /** D_tanh of this robot model (with the eta, eps and aggregate parameters above, read
   *  when a problem starts) as the state penalty; it takes precedence over
   *  setStatePenalty. The state space must have model->dof() real coordinates. nullptr
   *  detaches it. */
  void setManipulabilityModel(std::shared_ptr<const RobotModel> model);
  const std::shared_ptr<const RobotModel>& getManipulabilityModel() const { return robot_; }
  /** Sample filter hook (bias sampling, e.g. the danger field); empty = none. */
  void setSampleFilter(SampleFilterFn fn) { sampleFilter_ = std::move(fn); }

  /** Counters of the current (or last) solve. Safe to call from another thread. */
  JITstarStatistics statistics() const;

  /** Best cost found so far (infinity if none); safe from another thread. */
  double bestCost() const { return bestCostAtomic_.load(std::memory_order_relaxed); }

  class Impl;

 private:
  void declareParameters();
  void declareProgressProperties();
  void resetCounters();

  // Parameters.
  unsigned int batchSize_{100};
  double rewireFactor_{1.001};
  bool useKNearest_{true};
  bool useGraphPruning_{true};
  unsigned int initialSparseChecks_{1};
  bool useJitEdge_{true};
  unsigned int ancestorThreshold_{4};
  bool useJitSample_{true};
  double jitSampleDensity_{2.0};
  unsigned int maxJitSamples_{50};
  double expansionFraction_{0.5};
  unsigned int shortcutAttempts_{0};
  double alpha_{1.0};
  std::uint32_t seed_{0};
  double manipulabilityEta_{0.1};
  double manipulabilityEps_{0.01};
  bool manipulabilityMax_{false};
  StatePenaltyFn statePenalty_;
  std::shared_ptr<const RobotModel> robot_;
  SampleFilterFn sampleFilter_;

  std::unique_ptr<Impl> impl_;

  // Progress counters, written by the solving thread, readable from any thread.
  struct AtomicCounters {
    std::atomic<std::uint64_t> iterations{0}, stateChecks{0}, edgeChecks{0}, samples{0},
        vertices{0}, batches{0}, reverseRestarts{0}, jitEdgeShortcuts{0}, jitEdgeSurrogates{0},
        jitSamples{0}, filteredSamples{0}, unfilteredBatches{0}, stalledBatches{0},
        expansionSamples{0};
  };
  AtomicCounters counters_;
  std::atomic<double> bestCostAtomic_{std::numeric_limits<double>::infinity()};

  friend class Impl;
};

using JITstarPtr = std::shared_ptr<JITstar>;

}  // namespace jitstar
