#include "jitstar/JITstar.h"

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Exception.h>

#include <boost/archive/binary_iarchive.hpp>
#include <boost/archive/binary_oarchive.hpp>
#include <boost/serialization/export.hpp>
#include <cmath>
#include <string>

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

void JITstar::declareParameters() {
  declareParam<unsigned int>("batch_size", this, &JITstar::setBatchSize, &JITstar::getBatchSize,
                             "1:1:100000");
  declareParam<unsigned int>("batch_size_before_solution", this,
                             &JITstar::setBatchSizeBeforeSolution,
                             &JITstar::getBatchSizeBeforeSolution, "0:1:100000");
  declareParam<unsigned int>("first_batch_size", this, &JITstar::setFirstBatchSize,
                             &JITstar::getFirstBatchSize, "0:1:100000");
  declareParam<double>("batch_growth_before_solution", this, &JITstar::setBatchGrowthBeforeSolution,
                       &JITstar::getBatchGrowthBeforeSolution, "1.0:0.05:4.0");
  declareParam<double>("rewire_factor", this, &JITstar::setRewireFactor, &JITstar::getRewireFactor,
                       "0.1:0.1:10.0");
  declareParam<bool>("use_k_nearest", this, &JITstar::setUseKNearest, &JITstar::getUseKNearest,
                     "0,1");
  declareParam<bool>("use_graph_pruning", this, &JITstar::setUseGraphPruning,
                     &JITstar::getUseGraphPruning, "0,1");
  declareParam<unsigned int>("initial_sparse_checks", this, &JITstar::setInitialSparseChecks,
                             &JITstar::getInitialSparseChecks, "1:1:1000");
  declareParam<bool>("use_jit_edge", this, &JITstar::setUseJitEdge, &JITstar::getUseJitEdge, "0,1");
  declareParam<unsigned int>("ancestor_threshold", this, &JITstar::setAncestorThreshold,
                             &JITstar::getAncestorThreshold, "0:1:100");
  declareParam<bool>("jit_edge_forward_before_solution", this,
                     &JITstar::setJitEdgeForwardBeforeSolution,
                     &JITstar::getJitEdgeForwardBeforeSolution, "0,1");
  declareParam<bool>("use_jit_sample", this, &JITstar::setUseJitSample, &JITstar::getUseJitSample,
                     "0,1");
  declareParam<double>("jit_sample_density", this, &JITstar::setJitSampleDensity,
                       &JITstar::getJitSampleDensity, "1.0:0.5:100.0");
  declareParam<unsigned int>("max_jit_samples", this, &JITstar::setMaxJitSamples,
                             &JITstar::getMaxJitSamples, "1:1:10000");
  declareParam<double>("expansion_fraction", this, &JITstar::setExpansionFraction,
                       &JITstar::getExpansionFraction, "0.0:0.05:1.0");
  declareParam<unsigned int>("expansion_patience", this, &JITstar::setExpansionPatience,
                             &JITstar::getExpansionPatience, "0:1:100000");
  declareParam<unsigned int>("shortcut_attempts", this, &JITstar::setShortcutAttempts,
                             &JITstar::getShortcutAttempts, "0:1:100000");
  declareParam<bool>("shortcut_certificate", this, &JITstar::setShortcutCertificate,
                     &JITstar::getShortcutCertificate, "0,1");
  declareParam<double>("shortcut_partial", this, &JITstar::setShortcutPartialShare,
                       &JITstar::getShortcutPartialShare, "0.0:0.05:1.0");
  declareParam<bool>("shortcut_candidates", this, &JITstar::setShortcutCandidates,
                     &JITstar::getShortcutCandidates, "0,1");
  declareParam<unsigned int>("goal_samples_per_batch", this, &JITstar::setGoalSamplesPerBatch,
                             &JITstar::getGoalSamplesPerBatch, "0:1:100");
  declareParam<double>("alpha", this, &JITstar::setAlpha, &JITstar::getAlpha, "0.0:0.05:1.0");
  declareParam<bool>("admissible_stop", this, &JITstar::setAdmissibleStop,
                     &JITstar::getAdmissibleStop, "0,1");
  declareParam<bool>("motion_performance_after_solution", this,
                     &JITstar::setMotionPerformanceAfterSolution,
                     &JITstar::getMotionPerformanceAfterSolution, "0,1");
  declareParam<bool>("resume_reverse_search", this, &JITstar::setResumeReverseSearch,
                     &JITstar::getResumeReverseSearch, "0,1");
  declareParam<std::uint32_t>("seed", this, &JITstar::setSeed, &JITstar::getSeed);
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
