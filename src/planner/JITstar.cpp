#include "jitstar/JITstar.h"

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Exception.h>

#include <algorithm>
#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>
#include <boost/serialization/export.hpp>
#include <cmath>
#include <limits>
#include <string>
#include <utility>

#include "JITstarImpl.h"

// The tree-tagged edges of getPlannerData survive OMPL's PlannerDataStorage.
BOOST_CLASS_EXPORT(jitstar::JITstar::TreeEdge)

namespace jitstar {

JITstar::JITstar(const ompl::base::SpaceInformationPtr& si, const std::string& name)
    : ompl::base::Planner(si, name) {
  specs_.approximateSolutions = true;
  specs_.optimizingPaths = true;
  specs_.canReportIntermediateSolutions = true;
  specs_.multithreaded = false;
  specs_.directed = false;
  declareParameters();
  declareProgressProperties();
  resetCounters();
}

JITstar::~JITstar() = default;

namespace {

constexpr long double kInf = std::numeric_limits<long double>::infinity();

/** The valid values of a parameter beyond its C++ type's limits, which declareChecked
 *  adds: [lo, hi] (and the meaning of special values). */
ParamSpec valid(std::string name, long double lo = -kInf, long double hi = kInf,
                std::string special = "") {
  ParamSpec s;
  s.name = std::move(name);
  s.lo = lo;
  s.hi = hi;
  s.special = std::move(special);
  return s;
}

/** A factor or density that must exceed 0: (0, inf). */
ParamSpec positive(std::string name) {
  ParamSpec s = valid(std::move(name), 0.0L);
  s.loOpen = true;
  return s;
}

}  // namespace

template <typename T>
void JITstar::declareChecked(ParamSpec spec, void (JITstar::*set)(T), T (JITstar::*get)() const,
                             const std::string& suggestion) {
  const ParamSpec type = paramSpecOf<T>(spec.name);
  spec.kind = type.kind;
  spec.lo = std::max(spec.lo, type.lo);
  spec.hi = std::min(spec.hi, type.hi);
  declareParam<T>(spec.name, this, set, get, suggestion);
  paramSpecs_.push_back(std::move(spec));
}

// Each parameter's valid values (the spec: what a parameter's text is checked against
// before it is set, ParamSpec.h) and OMPL's range suggestion (a hint for GUIs).
void JITstar::declareParameters() {
  declareChecked(valid("batch_size", 1), &JITstar::setBatchSize, &JITstar::getBatchSize,
                 "1:1:100000");
  declareChecked(valid("batch_size_before_solution", 0, kInf, "0: batch_size"),
                 &JITstar::setBatchSizeBeforeSolution, &JITstar::getBatchSizeBeforeSolution,
                 "0:1:100000");
  declareChecked(valid("first_batch_size", 0, kInf, "0: batch_size"), &JITstar::setFirstBatchSize,
                 &JITstar::getFirstBatchSize, "0:1:100000");
  declareChecked(valid("batch_growth_before_solution", 1), &JITstar::setBatchGrowthBeforeSolution,
                 &JITstar::getBatchGrowthBeforeSolution, "1.0:0.05:4.0");
  declareChecked(positive("rewire_factor"), &JITstar::setRewireFactor, &JITstar::getRewireFactor,
                 "0.1:0.1:10.0");
  declareChecked(valid("use_k_nearest"), &JITstar::setUseKNearest, &JITstar::getUseKNearest, "0,1");
  declareChecked(valid("use_graph_pruning"), &JITstar::setUseGraphPruning,
                 &JITstar::getUseGraphPruning, "0,1");
  declareChecked(valid("initial_sparse_checks", 1), &JITstar::setInitialSparseChecks,
                 &JITstar::getInitialSparseChecks, "1:1:1000");
  declareChecked(valid("use_jit_edge"), &JITstar::setUseJitEdge, &JITstar::getUseJitEdge, "0,1");
  declareChecked(valid("ancestor_threshold", 0), &JITstar::setAncestorThreshold,
                 &JITstar::getAncestorThreshold, "0:1:100");
  declareChecked(valid("jit_edge_forward_before_solution"),
                 &JITstar::setJitEdgeForwardBeforeSolution,
                 &JITstar::getJitEdgeForwardBeforeSolution, "0,1");
  declareChecked(valid("use_jit_sample"), &JITstar::setUseJitSample, &JITstar::getUseJitSample,
                 "0,1");
  declareChecked(valid("jit_sample_density", 1), &JITstar::setJitSampleDensity,
                 &JITstar::getJitSampleDensity, "1.0:0.5:100.0");
  declareChecked(valid("max_jit_samples", 1), &JITstar::setMaxJitSamples,
                 &JITstar::getMaxJitSamples, "1:1:10000");
  declareChecked(valid("expansion_fraction", 0, 1, "0: off"), &JITstar::setExpansionFraction,
                 &JITstar::getExpansionFraction, "0.0:0.05:1.0");
  declareChecked(valid("expansion_patience", 0, kInf, "0: never patient"),
                 &JITstar::setExpansionPatience, &JITstar::getExpansionPatience, "0:1:100000");
  declareChecked(valid("shortcut_attempts", 0, kInf, "0: off"), &JITstar::setShortcutAttempts,
                 &JITstar::getShortcutAttempts, "0:1:100000");
  declareChecked(valid("shortcut_certificate"), &JITstar::setShortcutCertificate,
                 &JITstar::getShortcutCertificate, "0,1");
  declareChecked(valid("shortcut_partial", 0, 1), &JITstar::setShortcutPartialShare,
                 &JITstar::getShortcutPartialShare, "0.0:0.05:1.0");
  declareChecked(valid("shortcut_candidates"), &JITstar::setShortcutCandidates,
                 &JITstar::getShortcutCandidates, "0,1");
  declareChecked(valid("goal_samples_per_batch", 0, kInf, "0: only the first"),
                 &JITstar::setGoalSamplesPerBatch, &JITstar::getGoalSamplesPerBatch, "0:1:100");
  declareChecked(valid("alpha", 0, 1, "1: plain cost keys"), &JITstar::setAlpha, &JITstar::getAlpha,
                 "0.0:0.05:1.0");
  declareChecked(valid("admissible_stop"), &JITstar::setAdmissibleStop, &JITstar::getAdmissibleStop,
                 "0,1");
  declareChecked(valid("motion_performance_after_solution"),
                 &JITstar::setMotionPerformanceAfterSolution,
                 &JITstar::getMotionPerformanceAfterSolution, "0,1");
  declareChecked(valid("resume_reverse_search"), &JITstar::setResumeReverseSearch,
                 &JITstar::getResumeReverseSearch, "0,1");
  // Declared for OMPL's tools; the CLI, benchmarks and Python take the run's seed instead.
  declareChecked(valid("seed", 0, kInf, "0: drawn from OMPL's RNG"), &JITstar::setSeed,
                 &JITstar::getSeed, "");
}

void JITstar::declareProgressProperties() {
  const auto count = [this](std::uint64_t JITstarStatistics::*field) {
    std::size_t i = 0;
    while (kStatisticsCounters[i] != field) ++i;
    return [this, i]() { return std::to_string(published_[i].load(std::memory_order_relaxed)); };
  };
  addPlannerProgressProperty("best cost DOUBLE", [this]() {
    const double c = bestCost();
    return std::isfinite(c) ? ompl::toString(c) : std::string("inf");
  });
  addPlannerProgressProperty("iterations INTEGER", count(&JITstarStatistics::iterations));
  addPlannerProgressProperty("state collision checks INTEGER",
                             count(&JITstarStatistics::stateCollisionChecks));
  addPlannerProgressProperty("edge collision checks INTEGER",
                             count(&JITstarStatistics::edgeCollisionChecks));
  addPlannerProgressProperty("samples INTEGER", count(&JITstarStatistics::samples));
  addPlannerProgressProperty("vertices INTEGER", count(&JITstarStatistics::vertices));
  addPlannerProgressProperty("goal states INTEGER", count(&JITstarStatistics::goalStates));
}

void JITstar::setBatchGrowthBeforeSolution(double g) {
  if (!(g >= 1.0) || !std::isfinite(g))
    throw ompl::Exception(getName(), "batch_growth_before_solution must be at least 1");
  settings_.batchGrowthBeforeSolution = g;
}

void JITstar::setBatchSize(unsigned int n) {
  if (n == 0) throw ompl::Exception(getName(), "batch_size must be at least 1");
  settings_.batchSize = n;
}

void JITstar::setRewireFactor(double f) {
  if (!(f > 0.0) || !std::isfinite(f))
    throw ompl::Exception(getName(), "rewire_factor must be positive");
  settings_.rewireFactor = f;
}

void JITstar::setInitialSparseChecks(unsigned int n) {
  if (n == 0) throw ompl::Exception(getName(), "initial_sparse_checks must be at least 1");
  settings_.initialSparseChecks = n;
}

void JITstar::setJitSampleDensity(double rho) {
  if (!(rho >= 1.0) || !std::isfinite(rho))
    throw ompl::Exception(getName(), "jit_sample_density must be >= 1");
  settings_.jitSampleDensity = rho;
}

void JITstar::setExpansionFraction(double f) {
  if (!(f >= 0.0 && f <= 1.0))
    throw ompl::Exception(getName(), "expansion_fraction must be in [0, 1]");
  settings_.expansionFraction = f;
}

void JITstar::setShortcutPartialShare(double share) {
  if (!(share >= 0.0 && share <= 1.0))
    throw ompl::Exception(getName(), "shortcut_partial must be in [0, 1]");
  settings_.shortcutPartialShare = share;
}

void JITstar::setAlpha(double a) {
  if (!(a >= 0.0 && a <= 1.0)) throw ompl::Exception(getName(), "alpha must be in [0, 1]");
  settings_.alpha = a;
}

JITstarStatistics JITstar::statistics() const {
  JITstarStatistics s;
  for (std::size_t i = 0; i < kStatisticsCounters.size(); ++i)
    s.*kStatisticsCounters[i] = published_[i].load(std::memory_order_relaxed);
  s.bestCost = bestCost();
  return s;
}

void JITstar::publish(const JITstarStatistics& s) {
  for (std::size_t i = 0; i < kStatisticsCounters.size(); ++i)
    published_[i].store(s.*kStatisticsCounters[i], std::memory_order_relaxed);
}

void JITstar::resetCounters() {
  for (auto& c : published_) c.store(0, std::memory_order_relaxed);
  bestCost_.store(std::numeric_limits<double>::infinity(), std::memory_order_relaxed);
}

void JITstar::setup() {
  ompl::base::Planner::setup();
  if (!pdef_) return;
  if (!pdef_->hasOptimizationObjective()) {
    OMPL_INFORM("%s: no optimization objective given, using path length.", getName().c_str());
    pdef_->setOptimizationObjective(
        std::make_shared<ompl::base::PathLengthOptimizationObjective>(si_));
  }
  if (!Impl::lengthBounded(*pdef_->getOptimizationObjective()))
    OMPL_INFORM(
        "%s: the objective '%s' is not known to cost at least the path length: informed samples "
        "are "
        "uniform draws kept by its heuristic, not draws from the prolate hyperspheroid.",
        getName().c_str(), pdef_->getOptimizationObjective()->getDescription().c_str());
}

void JITstar::clear() {
  ompl::base::Planner::clear();
  impl_.reset();
  resetCounters();
}

void JITstar::setProblemDefinition(const ompl::base::ProblemDefinitionPtr& pdef) {
  ompl::base::Planner::setProblemDefinition(pdef);
  impl_.reset();
  resetCounters();
}

ompl::base::PlannerStatus JITstar::solve(const ompl::base::PlannerTerminationCondition& ptc) {
  checkValidity();
  if (!impl_) {
    // The problem starts: it keeps these settings until the next clear().
    impl_ = std::make_unique<Impl>(
        settings_, si_, pdef_,
        [this](const std::vector<const ompl::base::State*>& path, double cost) {
          bestCost_.store(cost, std::memory_order_relaxed);
          if (const auto& callback = pdef_->getIntermediateSolutionCallback())
            callback(this, path, ompl::base::Cost(cost));
        });
  }
  if (!impl_->initialised()) {
    ompl::base::PlannerStatus status;
    if (!impl_->initialise(pis_, ptc, status)) {
      if (status == ompl::base::PlannerStatus::UNRECOGNIZED_GOAL_TYPE)
        OMPL_ERROR("%s: the goal must be a sampleable region.", getName().c_str());
      return status;
    }
  }
  // Stop early when the solution cannot improve (a straight line to the goal) or meets
  // the objective's cost threshold, as OMPL's planners do.
  const auto objective = pdef_->getOptimizationObjective();
  const auto done = [this, &objective] {
    return impl_->provenOptimal() || (impl_->hasExactSolution() &&
                                      objective->isSatisfied(ompl::base::Cost(impl_->bestCost())));
  };
  while (!ptc() && !done()) {
    impl_->iterate(ptc);
    publish(impl_->statistics());
  }
  publish(impl_->statistics());

  if (impl_->hasExactSolution()) {
    auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
    for (const auto* s : impl_->bestPath()) path->append(s);
    ompl::base::PlannerSolution solution(path);
    solution.setPlannerName(getName());
    solution.setOptimized(
        pdef_->getOptimizationObjective(), ompl::base::Cost(impl_->bestCost()),
        pdef_->getOptimizationObjective()->isSatisfied(ompl::base::Cost(impl_->bestCost())));
    pdef_->addSolutionPath(solution);
    return ompl::base::PlannerStatus::EXACT_SOLUTION;
  }
  double distance = 0.0;
  const auto states = impl_->approximatePath(distance);
  if (states.size() > 1) {
    auto path = std::make_shared<ompl::geometric::PathGeometric>(si_);
    for (const auto* s : states) path->append(s);
    pdef_->addSolutionPath(path, true, distance, getName());
    return ompl::base::PlannerStatus::APPROXIMATE_SOLUTION;
  }
  return ompl::base::PlannerStatus::TIMEOUT;
}

void JITstar::getPlannerData(ompl::base::PlannerData& data) const {
  ompl::base::Planner::getPlannerData(data);
  if (impl_) impl_->fillPlannerData(data);
  data.properties["iterations INTEGER"] = std::to_string(statistics().iterations);
}

}  // namespace jitstar
