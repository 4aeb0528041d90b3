#include "jitstar/JITstar.h"

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Exception.h>

#include <cmath>
#include <string>

#include "JITstarImpl.h"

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
}

JITstar::~JITstar() = default;

void JITstar::declareParameters() {
  declareParam<unsigned int>("batch_size", this, &JITstar::setBatchSize, &JITstar::getBatchSize,
                             "1:1:100000");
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
  declareParam<bool>("use_jit_sample", this, &JITstar::setUseJitSample, &JITstar::getUseJitSample,
                     "0,1");
  declareParam<double>("jit_sample_density", this, &JITstar::setJitSampleDensity,
                       &JITstar::getJitSampleDensity, "1.0:0.5:100.0");
  declareParam<unsigned int>("max_jit_samples", this, &JITstar::setMaxJitSamples,
                             &JITstar::getMaxJitSamples, "1:1:10000");
  declareParam<double>("expansion_fraction", this, &JITstar::setExpansionFraction,
                       &JITstar::getExpansionFraction, "0.0:0.05:1.0");
  declareParam<unsigned int>("shortcut_attempts", this, &JITstar::setShortcutAttempts,
                             &JITstar::getShortcutAttempts, "0:1:100000");
  declareParam<double>("alpha", this, &JITstar::setAlpha, &JITstar::getAlpha, "0.0:0.05:1.0");
  declareParam<double>("manipulability_eta", this, &JITstar::setManipulabilityEta,
                       &JITstar::getManipulabilityEta, "0.001:0.001:10.0");
  declareParam<double>("manipulability_eps", this, &JITstar::setManipulabilityEps,
                       &JITstar::getManipulabilityEps, "0.0001:0.0001:1.0");
  declareParam<std::string>("manipulability_aggregate", this, &JITstar::setManipulabilityAggregate,
                            &JITstar::getManipulabilityAggregate, "sum,max");
  declareParam<std::uint32_t>("seed", this, &JITstar::setSeed, &JITstar::getSeed);
}

void JITstar::declareProgressProperties() {
  const auto count = [](const std::atomic<std::uint64_t>& c) {
    return [&c]() { return std::to_string(c.load(std::memory_order_relaxed)); };
  };
  addPlannerProgressProperty("best cost DOUBLE", [this]() {
    const double c = bestCostAtomic_.load(std::memory_order_relaxed);
    return std::isfinite(c) ? ompl::toString(c) : std::string("inf");
  });
  addPlannerProgressProperty("iterations INTEGER", count(counters_.iterations));
  addPlannerProgressProperty("state collision checks INTEGER", count(counters_.stateChecks));
  addPlannerProgressProperty("edge collision checks INTEGER", count(counters_.edgeChecks));
  addPlannerProgressProperty("samples INTEGER", count(counters_.samples));
  addPlannerProgressProperty("vertices INTEGER", count(counters_.vertices));
}

void JITstar::setBatchSize(unsigned int n) {
  if (n == 0) throw ompl::Exception(getName(), "batch_size must be at least 1");
  batchSize_ = n;
}

void JITstar::setRewireFactor(double f) {
  if (!(f > 0.0) || !std::isfinite(f))
    throw ompl::Exception(getName(), "rewire_factor must be positive");
  rewireFactor_ = f;
}

void JITstar::setInitialSparseChecks(unsigned int n) {
  if (n == 0) throw ompl::Exception(getName(), "initial_sparse_checks must be at least 1");
  initialSparseChecks_ = n;
}

void JITstar::setJitSampleDensity(double rho) {
  if (!(rho >= 1.0) || !std::isfinite(rho))
    throw ompl::Exception(getName(), "jit_sample_density must be >= 1");
  jitSampleDensity_ = rho;
}

void JITstar::setExpansionFraction(double f) {
  if (!(f >= 0.0 && f <= 1.0))
    throw ompl::Exception(getName(), "expansion_fraction must be in [0, 1]");
  expansionFraction_ = f;
}

void JITstar::setAlpha(double a) {
  if (!(a >= 0.0 && a <= 1.0)) throw ompl::Exception(getName(), "alpha must be in [0, 1]");
  alpha_ = a;
}

void JITstar::setSeed(std::uint32_t seed) { seed_ = seed; }

void JITstar::setManipulabilityEta(double eta) {
  if (!(eta > 0.0) || !std::isfinite(eta))
    throw ompl::Exception(getName(), "manipulability_eta must be positive");
  manipulabilityEta_ = eta;
}

void JITstar::setManipulabilityEps(double eps) {
  if (!(eps > 0.0) || !std::isfinite(eps))
    throw ompl::Exception(getName(), "manipulability_eps must be positive");
  manipulabilityEps_ = eps;
}

void JITstar::setManipulabilityAggregate(const std::string& mode) {
  if (mode != "sum" && mode != "max")
    throw ompl::Exception(getName(),
                          "manipulability_aggregate must be 'sum' or 'max', got '" + mode + "'");
  manipulabilityMax_ = mode == "max";
}

std::string JITstar::getManipulabilityAggregate() const {
  return manipulabilityMax_ ? "max" : "sum";
}

void JITstar::setManipulabilityModel(std::shared_ptr<const RobotModel> model) {
  robot_ = std::move(model);
}

JITstarStatistics JITstar::statistics() const {
  JITstarStatistics s;
  s.iterations = counters_.iterations.load(std::memory_order_relaxed);
  s.stateCollisionChecks = counters_.stateChecks.load(std::memory_order_relaxed);
  s.edgeCollisionChecks = counters_.edgeChecks.load(std::memory_order_relaxed);
  s.samples = counters_.samples.load(std::memory_order_relaxed);
  s.vertices = counters_.vertices.load(std::memory_order_relaxed);
  s.batches = counters_.batches.load(std::memory_order_relaxed);
  s.reverseRestarts = counters_.reverseRestarts.load(std::memory_order_relaxed);
  s.jitEdgeShortcuts = counters_.jitEdgeShortcuts.load(std::memory_order_relaxed);
  s.jitEdgeSurrogates = counters_.jitEdgeSurrogates.load(std::memory_order_relaxed);
  s.jitSamples = counters_.jitSamples.load(std::memory_order_relaxed);
  s.filteredSamples = counters_.filteredSamples.load(std::memory_order_relaxed);
  s.unfilteredBatches = counters_.unfilteredBatches.load(std::memory_order_relaxed);
  s.stalledBatches = counters_.stalledBatches.load(std::memory_order_relaxed);
  s.expansionSamples = counters_.expansionSamples.load(std::memory_order_relaxed);
  s.bestCost = bestCost();
  return s;
}

void JITstar::resetCounters() {
  for (auto* c :
       {&counters_.iterations, &counters_.stateChecks, &counters_.edgeChecks, &counters_.samples,
        &counters_.vertices, &counters_.batches, &counters_.reverseRestarts,
        &counters_.jitEdgeShortcuts, &counters_.jitEdgeSurrogates, &counters_.jitSamples,
        &counters_.filteredSamples, &counters_.unfilteredBatches, &counters_.stalledBatches,
        &counters_.expansionSamples})
    c->store(0, std::memory_order_relaxed);
  bestCostAtomic_.store(std::numeric_limits<double>::infinity(), std::memory_order_relaxed);
}

void JITstar::setup() {
  ompl::base::Planner::setup();
  if (pdef_ && !pdef_->hasOptimizationObjective()) {
    OMPL_INFORM("%s: no optimization objective given, using path length.", getName().c_str());
    pdef_->setOptimizationObjective(
        std::make_shared<ompl::base::PathLengthOptimizationObjective>(si_));
  }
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
  if (!impl_) impl_ = std::make_unique<Impl>(*this, si_, pdef_);
  if (!impl_->initialised_) {
    ompl::base::PlannerStatus status;
    if (!impl_->initialise(ptc, status)) return status;
  }
  auto& iterations = counters_.iterations;
  // Stop early when the solution cannot improve (a straight line to the goal) or meets
  // the objective's cost threshold, as OMPL's planners do.
  const auto objective = pdef_->getOptimizationObjective();
  const auto done = [this, &objective] {
    return impl_->provenOptimal() || (impl_->hasExactSolution() &&
                                      objective->isSatisfied(ompl::base::Cost(impl_->bestCost())));
  };
  while (!ptc() && !done()) {
    impl_->iterate(ptc);
    iterations.fetch_add(1, std::memory_order_relaxed);
    impl_->publish();
  }
  impl_->publish();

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
  data.properties["iterations INTEGER"] = std::to_string(counters_.iterations.load());
}

}  // namespace jitstar
