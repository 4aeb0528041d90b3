// One timed planning run (see include/jitstar/Run.h).
#include "jitstar/Run.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <time.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>

#include "bench/run/CostLogger.h"
#include "bench/run/StopRule.h"
#include "jitstar/BatchValidity.h"
#include "jitstar/JITstar.h"
#include "jitstar/MotionCertification.h"
#include "jitstar/Planners.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace jitstar::bench {
namespace {

/** CPU time of the calling thread, in seconds. */
double threadCpuTime() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/** Counts every state validity check and clearance evaluation of the wrapped checker
 *  (thread-safe), whose specs and clearance it passes on: a planner sees what the checker
 *  can do (JIT*'s shortcuts use exact clearance). */
class CountingValidityChecker : public ob::StateValidityChecker, public BatchValidityChecker {
 public:
  CountingValidityChecker(const ob::SpaceInformationPtr& si, ob::StateValidityCheckerPtr inner)
      : ob::StateValidityChecker(si),
        inner_(std::move(inner)),
        batch_(dynamic_cast<const BatchValidityChecker*>(inner_.get())) {
    specs_ = inner_->getSpecs();
  }
  // Groups pass through when the wrapped checker takes them; each state counts once.
  std::size_t batchWidth() const override { return batch_ != nullptr ? batch_->batchWidth() : 1; }
  bool allValid(const ob::State* const* states, std::size_t count) const override {
    count_.fetch_add(count, std::memory_order_relaxed);
    if (batch_ != nullptr) return batch_->allValid(states, count);
    for (std::size_t i = 0; i < count; ++i)
      if (!inner_->isValid(states[i])) return false;
    return true;
  }
  bool isValid(const ob::State* state) const override {
    count_.fetch_add(1, std::memory_order_relaxed);
    return inner_->isValid(state);
  }
  bool isValid(const ob::State* state, double& dist) const override {
    count_.fetch_add(1, std::memory_order_relaxed);
    return inner_->isValid(state, dist);
  }
  bool isValid(const ob::State* state, double& dist, ob::State* validState,
               bool& validStateAvailable) const override {
    count_.fetch_add(1, std::memory_order_relaxed);
    return inner_->isValid(state, dist, validState, validStateAvailable);
  }
  double clearance(const ob::State* state) const override {
    count_.fetch_add(1, std::memory_order_relaxed);
    return inner_->clearance(state);
  }
  double clearance(const ob::State* state, ob::State* validState,
                   bool& validStateAvailable) const override {
    count_.fetch_add(1, std::memory_order_relaxed);
    return inner_->clearance(state, validState, validStateAvailable);
  }
  std::uint64_t count() const { return count_.load(std::memory_order_relaxed); }

 private:
  ob::StateValidityCheckerPtr inner_;
  const BatchValidityChecker* batch_;  ///< inner_ as a batch checker, or null
  mutable std::atomic<std::uint64_t> count_{0};
};

/** Counts every motion check of the wrapped motion validator (thread-safe), whose
 *  certification it passes on: a planner checks its motions as with the validator itself
 *  (on robots the certified motion check). OMPL's motion counters count too. */
class CountingMotionValidator : public ob::MotionValidator, public CertifyingMotionValidator {
 public:
  CountingMotionValidator(const ob::SpaceInformationPtr& si, ob::MotionValidatorPtr inner)
      : ob::MotionValidator(si),
        inner_(std::move(inner)),
        certifier_(dynamic_cast<const CertifyingMotionValidator*>(inner_.get())) {}
  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    return counted(inner_->checkMotion(s1, s2));
  }
  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& lastValid) const override {
    return counted(inner_->checkMotion(s1, s2, lastValid));
  }
  bool certifiesMotions() const override {
    return certifier_ != nullptr && certifier_->certifiesMotions();
  }
  std::uint64_t count() const { return count_.load(std::memory_order_relaxed); }

 private:
  bool counted(bool valid) const {
    count_.fetch_add(1, std::memory_order_relaxed);
    // OMPL's counters are plain unsigned ints: incremented atomically, as planners may
    // check motions from several threads.
    __atomic_fetch_add(valid ? &valid_ : &invalid_, 1u, __ATOMIC_RELAXED);
    return valid;
  }
  ob::MotionValidatorPtr inner_;
  const CertifyingMotionValidator* certifier_;  ///< inner_ as a certifier, or null
  mutable std::atomic<std::uint64_t> count_{0};
};

std::optional<std::uint64_t> progressInteger(const ob::PlannerPtr& planner, const char* key) {
  const auto& props = planner->getPlannerProgressProperties();
  const auto it = props.find(key);
  if (it == props.end()) return std::nullopt;
  try {
    return std::stoull(it->second());
  } catch (...) {
    return std::nullopt;
  }
}

/** Puts the space information's own validity checker and motion validator back when a
 *  run ends (also by an exception): a second run on the same object must not count
 *  through the first run's counters. */
class CheckerRestorer {
 public:
  explicit CheckerRestorer(ob::SpaceInformationPtr si)
      : si_(std::move(si)),
        original_(si_->getStateValidityChecker()),
        motions_(si_->getMotionValidator()) {}
  ~CheckerRestorer() {
    si_->setStateValidityChecker(original_);
    if (motions_) si_->setMotionValidator(motions_);
  }
  CheckerRestorer(const CheckerRestorer&) = delete;
  CheckerRestorer& operator=(const CheckerRestorer&) = delete;

 private:
  ob::SpaceInformationPtr si_;
  ob::StateValidityCheckerPtr original_;
  ob::MotionValidatorPtr motions_;
};

/** A path of waypoints as OMPL's path on si. */
og::PathGeometric toPath(const ob::SpaceInformationPtr& si, const RunRequest::Path& waypoints) {
  og::PathGeometric path(si);
  const auto n = si->getStateDimension();
  for (const auto& q : waypoints) {
    if (q.size() != n) throw std::logic_error("a path of the wrong dimension");
    ob::State* s = si->allocState();
    std::copy(q.begin(), q.end(), s->as<ob::RealVectorStateSpace::StateType>()->values);
    path.append(s);
    si->freeState(s);
  }
  return path;
}

RunRequest::Path toWaypoints(const ob::SpaceInformationPtr& si, og::PathGeometric& path) {
  RunRequest::Path out;
  const auto n = si->getStateDimension();
  for (const ob::State* s : path.getStates()) {
    const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
    out.emplace_back(v, v + n);
  }
  return out;
}

/** Simplifies r's exact, re-validated path with OMPL's PathSimplifier (vertex reduction,
 *  shortcuts, smoothing) until the end of the budget, through si's motion validator (on
 *  robots the certified motion check), keeping its ends; the simplified path is
 *  re-validated (one that does not is a failed run, as after refinement). */
void simplifySolution(const ob::SpaceInformationPtr& si, const ob::ProblemDefinitionPtr& pdef,
                      const RunRequest& request, const PathValidator& validate,
                      CostHistory& history, RunRecord& r) {
  const double end = request.timeLimit;
  if (!(history.now() < end)) return;  // no budget left: the path stays as found
  const double cpuStart = threadCpuTime();
  og::PathGeometric path = toPath(si, r.path);
  og::PathSimplifier simplifier(si);  // no goal: the path keeps its end state
  const ob::PlannerTerminationCondition ptc([&history, end] { return history.now() >= end; });
  simplifier.simplify(path, ptc, false);
  r.elapsed = history.now();
  if (r.cpuTime) r.cpuTime = *r.cpuTime + (threadCpuTime() - cpuStart);
  RunRequest::Path simplified = toWaypoints(si, path);
  const std::string problem = validate ? validate(simplified) : std::string();
  r.simplified = true;
  r.unsimplifiedCost = r.finalCost;
  if (!problem.empty()) {
    r.exact = false;
    r.finalCost.reset();
    r.status = "invalid path after simplification: " + problem;
    return;
  }
  const double cost = path.cost(pdef->getOptimizationObjective()).value();
  if (cost < *r.finalCost) {
    r.finalCost = cost;
    r.path = std::move(simplified);
    history.recordAt(r.elapsed, cost, true);
  }
}

template <typename T>
std::optional<T> optionalField(const nlohmann::json& j, const char* key) {
  const auto it = j.find(key);
  if (it == j.end() || it->is_null()) return std::nullopt;
  return it->get<T>();
}

/** Runs the request's refinement on r's exact path until the end of the budget and
 *  reports the refined path if it re-validates (a refined path that does not is a
 *  failed run: refinement must keep paths valid). */
void refineSolution(const ob::SpaceInformationPtr& si, const ob::ProblemDefinitionPtr& pdef,
                    const RunRequest& request, const PathValidator& validate,
                    const CostHistory& history, RunRecord& r, double end) {
  const double start = history.now();
  const double cpuStart = threadCpuTime();
  RunRequest::Path refined = request.refine(r.path, [&history, end, &request] {
    return history.now() >= end || (request.interrupted && request.interrupted());
  });
  r.refineTime = history.now() - start;
  r.elapsed = history.now();
  if (r.cpuTime) r.cpuTime = *r.cpuTime + (threadCpuTime() - cpuStart);
  const std::string problem = validate ? validate(refined) : std::string();
  if (!problem.empty()) {
    r.exact = false;
    r.finalCost.reset();
    r.status = "invalid path after refinement: " + problem;
    return;
  }
  for (const auto& q : refined) {
    if (q.size() != si->getStateDimension())
      throw std::logic_error("refinement changed the path's dimension");
  }
  const og::PathGeometric path = toPath(si, refined);
  r.unrefinedCost = r.finalCost;
  r.finalCost = path.cost(pdef->getOptimizationObjective()).value();
  r.path = std::move(refined);
}

/** Refinement is anytime and mostly needs a small part of its share of the budget: the
 *  search resumes in the time it left, until what a second refinement needs is left
 *  (twice the first one's time, at least kResumeReserve of the budget), and a better
 *  solution it finds is validated and refined in that time in place of the first. */
void resumeAfterRefinement(const ob::PlannerPtr& planner, const ob::SpaceInformationPtr& si,
                           const ob::ProblemDefinitionPtr& pdef, const RunRequest& request,
                           const PathValidator& validate, CostHistory& history, RunRecord& r,
                           ob::IterationTerminationCondition* iterations, StopWatcher& watcher) {
  constexpr double kResumeReserve = 0.01;
  const double reserve =
      std::max(2.0 * r.refineTime.value_or(0.0), kResumeReserve * request.timeLimit);
  const double searchTime = request.timeLimit - reserve - history.now();
  if (!(searchTime > reserve) || !r.unrefinedCost) return;
  const double cpuStart = threadCpuTime();
  ob::PlannerTerminationCondition ptc = ob::timedPlannerTerminationCondition(searchTime);
  if (iterations != nullptr) ptc = ob::plannerOrTerminationCondition(ptc, *iterations);
  if (watcher.active()) ptc = ob::plannerOrTerminationCondition(ptc, watcher.termination());
  if (request.interrupted) {
    ptc = ob::plannerOrTerminationCondition(ptc,
                                            ob::PlannerTerminationCondition(request.interrupted));
  }
  {
    CostPoller poller(history, {bestCostReader(planner), solutionReader(pdef)},
                      request.logFrequency);
    planner->solve(ptc);
  }
  // The resumed search ended by the run's criteria: the run did.
  if (watcher.reason() != nullptr) r.stoppedBy = watcher.reason();
  r.elapsed = history.now();
  if (r.cpuTime) r.cpuTime = *r.cpuTime + (threadCpuTime() - cpuStart);
  const auto pg = std::dynamic_pointer_cast<og::PathGeometric>(pdef->getSolutionPath());
  if (!pdef->hasExactSolution() || !pg) return;
  const double cost = pg->cost(pdef->getOptimizationObjective()).value();
  if (!(cost < *r.unrefinedCost)) return;  // nothing better: the refined first path stays
  RunRecord candidate = r;
  candidate.path.clear();
  const auto n = si->getStateDimension();
  for (const ob::State* s : pg->getStates()) {
    const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
    candidate.path.emplace_back(v, v + n);
  }
  if (validate && !validate(candidate.path).empty()) return;  // the first path stays
  history.recordAt(history.now(), cost, true);
  candidate.finalCost = cost;
  const double firstRefinement = r.refineTime.value_or(0.0);
  refineSolution(si, pdef, request, validate, history, candidate, request.timeLimit);
  if (!candidate.exact) return;  // its refinement failed validation: the first path stays
  candidate.refineTime = firstRefinement + candidate.refineTime.value_or(0.0);
  r = std::move(candidate);
}

}  // namespace

RunRecord runPlanner(const ob::SpaceInformationPtr& si, const ob::ProblemDefinitionPtr& pdef,
                     const RunRequest& request, const PathValidator& validate) {
  // OMPL counts iterations in an unsigned int: a larger limit would wrap (2^32 -> 0).
  if (request.maxIterations && *request.maxIterations > std::numeric_limits<unsigned int>::max()) {
    throw BenchError("the iteration limit must be at most " +
                     std::to_string(std::numeric_limits<unsigned int>::max()) + " (got " +
                     std::to_string(*request.maxIterations) + ")");
  }
  auto counter = std::make_shared<CountingValidityChecker>(si, si->getStateValidityChecker());
  const CheckerRestorer restore(si);
  si->setStateValidityChecker(counter);
  // Motions too: OMPL's planners check edges through the motion validator, which on
  // robots checks states without the validity checker (the certified motion check).
  std::shared_ptr<CountingMotionValidator> motions;
  if (si->getMotionValidator()) {
    motions = std::make_shared<CountingMotionValidator>(si, si->getMotionValidator());
    si->setMotionValidator(motions);
  }

  ob::PlannerPtr planner = makePlanner(request.planner, si, request.seed);
  if (request.configure) request.configure(*planner);
  // After configure: the parameters given override what it set (e.g. JIT*'s alpha).
  setPlannerParams(*planner, request.planner, request.params);
  planner->setProblemDefinition(pdef);

  RunRecord r;
  r.planner = request.planner;
  r.seed = request.seed;
  r.timeLimit = request.timeLimit;

  // The clock and the time limit start before the planner's setup: setup is part of
  // the budget, as in PDT.
  const auto t0 = std::chrono::steady_clock::now();
  const double cpu0 = threadCpuTime();
  CostHistory history(t0);
  pdef->setIntermediateSolutionCallback(
      [&history](const ob::Planner*, const std::vector<const ob::State*>&, const ob::Cost cost) {
        history.record(cost.value(), true);
      });
  // With a refinement step the search stops early enough to leave it its share.
  const double share = request.refine ? std::clamp(request.refineShare, 0.0, 0.9) : 0.0;
  // Before the termination conditions, which poll it on their own thread until they are
  // destroyed.
  StopWatcher watcher(history, request.stop, request.timeLimit);
  std::atomic<bool> iterationsFired{false};
  ob::PlannerTerminationCondition ptc =
      ob::timedPlannerTerminationCondition(request.timeLimit * (1.0 - share));
  std::optional<ob::IterationTerminationCondition> iterations;
  if (request.maxIterations) {
    iterations.emplace(static_cast<unsigned int>(*request.maxIterations));
    // Whether the iteration limit ended the search, seen as it answers (OMPL 2.0's
    // condition counts in a copy of itself, so getTimesCalled() stays 0).
    const ob::PlannerTerminationCondition limit = *iterations;
    ptc = ob::plannerOrTerminationCondition(
        ptc, ob::PlannerTerminationCondition([limit, &iterationsFired] {
          if (!limit()) return false;
          iterationsFired = true;
          return true;
        }));
  }
  if (watcher.active()) ptc = ob::plannerOrTerminationCondition(ptc, watcher.termination());
  if (request.interrupted) {
    ptc = ob::plannerOrTerminationCondition(ptc,
                                            ob::PlannerTerminationCondition(request.interrupted));
  }
  // The cost threshold is also the objective's, for planners that stop on it themselves.
  const ob::OptimizationObjectivePtr objective = pdef->getOptimizationObjective();
  const std::optional<ob::Cost> objectiveThreshold =
      objective ? std::optional<ob::Cost>(objective->getCostThreshold()) : std::nullopt;
  if (objective && request.stop.costThreshold) {
    objective->setCostThreshold(ob::Cost(*request.stop.costThreshold));
  }
  planner->setup();

  ob::PlannerStatus status;
  {
    CostPoller poller(history, {bestCostReader(planner), solutionReader(pdef)},
                      request.logFrequency);
    status = planner->solve(ptc);
  }
  r.elapsed = history.now();
  r.cpuTime = threadCpuTime() - cpu0;
  r.status = status.asString();
  if (objective && request.stop.costThreshold) objective->setCostThreshold(*objectiveThreshold);
  const bool budgetSpent =
      status == ob::PlannerStatus::TIMEOUT || r.elapsed >= request.timeLimit * (1.0 - share);
  const bool iterationsSpent = iterationsFired.load();
  // A planner that returned on its own may have met the criteria itself (OMPL's planners
  // stop at the objective's cost threshold; RRT-Connect at its first solution).
  if (request.interrupted && request.interrupted()) {
    r.stoppedBy = "interrupted";
  } else if (watcher.reason() != nullptr ||
             (watcher.active() && !budgetSpent && !iterationsSpent && watcher.check())) {
    r.stoppedBy = watcher.reason();
  } else if (iterationsSpent) {
    r.stoppedBy = "iterations";
  } else if (budgetSpent) {
    r.stoppedBy = "budget";
  } else {
    r.stoppedBy = "planner";
  }

  // Success is judged by the exact solution the problem definition holds, not by the
  // returned status: AORRTC returns "Invalid goal" for some problems it has solved.
  const bool exactSolution = pdef->hasExactSolution();
  if (exactSolution || (status && pdef->hasSolution())) {
    if (auto pg = std::dynamic_pointer_cast<og::PathGeometric>(pdef->getSolutionPath())) {
      const auto n = si->getStateDimension();
      for (const ob::State* s : pg->getStates()) {
        const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
        r.path.emplace_back(v, v + n);
      }
      if (exactSolution && !r.path.empty()) {
        const std::string problem = validate ? validate(r.path) : std::string();
        if (problem.empty()) {
          r.exact = true;
          r.finalCost = pg->cost(pdef->getOptimizationObjective()).value();
          history.recordAt(r.elapsed, *r.finalCost, true);
          if (plannerTraits(request.planner).simplified)
            simplifySolution(si, pdef, request, validate, history, r);
          if (request.refine && r.exact) {
            // A run stopped by its criteria refines for at most its refinement share and
            // does not resume the search.
            const bool stoppedEarly =
                r.stoppedBy != "budget" && r.stoppedBy != "iterations" && r.stoppedBy != "planner";
            const double end = stoppedEarly ? std::min(request.timeLimit,
                                                       history.now() + share * request.timeLimit)
                                            : request.timeLimit;
            refineSolution(si, pdef, request, validate, history, r, end);
            if (r.exact && !stoppedEarly)
              resumeAfterRefinement(planner, si, pdef, request, validate, history, r,
                                    iterations ? &*iterations : nullptr, watcher);
          }
        } else {
          r.status = "invalid path: " + problem;
        }
      }
    }
    // A path that does not reach the goal: kept for reports (where it ends), never a
    // solution.
    if (!exactSolution && !r.path.empty()) {
      r.approximate = true;
      const double difference = pdef->getSolutionDifference();
      if (std::isfinite(difference) && difference >= 0.0) r.goalDistance = difference;
    }
  }
  if (r.exact) {
    r.costHistory = history.points();
    if (!r.costHistory.empty()) {
      r.initialTime = r.costHistory.front().first;
      r.initialCost = r.costHistory.front().second;
    }
  }

  if (auto jit = std::dynamic_pointer_cast<JITstar>(planner)) {
    const auto stats = jit->statistics();
    r.stateChecks = progressInteger(planner, "state collision checks INTEGER")
                        .value_or(stats.stateCollisionChecks);
    r.edgeChecks = progressInteger(planner, "edge collision checks INTEGER")
                       .value_or(stats.edgeCollisionChecks);
    r.samples = progressInteger(planner, "samples INTEGER").value_or(stats.samples);
  } else {
    r.stateChecks = counter->count();
    if (motions) r.edgeChecks = motions->count();
  }
  r.params = plannerParamValues(*planner);
  if (request.inspect) request.inspect(*planner);
  return r;
}

RunRecord runPlanner(const Problem& problem, const RunRequest& request) {
  ProblemSetup setup = makeSetup(problem);
  return runPlanner(setup.si, setup.pdef, request,
                    [&problem](const std::vector<std::vector<double>>& path) {
                      const PathCheck check = validatePath(problem, path);
                      return check.valid ? std::string() : check.reason;
                    });
}

RunRecord runPlanner(const Instance& instance, const RunRequest& request) {
  RunRequest prepared = request;
  if (instance.prepare) instance.prepare(prepared);
  RunRecord r = runPlanner(instance.si, instance.pdef, prepared, instance.validate);
  if (r.exact && instance.metrics) r.metrics = instance.metrics(r.path);
  return r;
}

namespace {

template <typename Json>
void putOutcome(Json& j, const RunRecord& r, bool withPath) {
  const auto orNullJ = [](const auto& v) { return v ? Json(*v) : Json(nullptr); };
  const Outcome o = outcome(r);
  j["solved"] = o == Outcome::Solved;
  j["outcome"] = outcomeName(o);
  j["exit_status"] = exitStatus(o);
  j["exact"] = r.exact;
  j["approximate"] = r.approximate;
  j["goal_distance"] = orNullJ(r.goalDistance);
  j["stopped_by"] = r.stoppedBy.empty() ? Json(nullptr) : Json(r.stoppedBy);
  j["time_limit"] = r.timeLimit;
  j["elapsed"] = r.elapsed;
  j["cpu_time"] = orNullJ(r.cpuTime);
  j["initial_solution_time"] = orNullJ(r.initialTime);
  j["initial_solution_cost"] = orNullJ(r.initialCost);
  j["final_cost"] = orNullJ(r.finalCost);
  Json history = Json::array();
  for (const auto& [t, c] : r.costHistory) history.push_back({t, c});
  j["cost_history"] = history;
  if (withPath) j["path"] = r.path.empty() ? Json(nullptr) : Json(r.path);
  j["state_collision_checks"] = orNullJ(r.stateChecks);
  j["edge_collision_checks"] = orNullJ(r.edgeChecks);
  j["samples"] = orNullJ(r.samples);
}

}  // namespace

void addOutcomeFields(nlohmann::json& j, const RunRecord& r, bool withPath) {
  putOutcome(j, r, withPath);
}

void addOutcomeFields(nlohmann::ordered_json& j, const RunRecord& r, bool withPath) {
  putOutcome(j, r, withPath);
}

bool pathRejected(const RunRecord& r) { return r.status.rfind("invalid path", 0) == 0; }

bool solved(const RunRecord& r) { return r.exact; }

Outcome outcome(const RunRecord& r) {
  if (r.exact) return Outcome::Solved;
  if (pathRejected(r) || r.approximate) return Outcome::NotSolved;
  const bool worked =
      r.status == ob::PlannerStatus(ob::PlannerStatus::EXACT_SOLUTION).asString() ||
      r.status == ob::PlannerStatus(ob::PlannerStatus::APPROXIMATE_SOLUTION).asString() ||
      r.status == ob::PlannerStatus(ob::PlannerStatus::TIMEOUT).asString();
  return worked ? Outcome::NotSolved : Outcome::Failed;
}

const char* outcomeName(Outcome o) {
  switch (o) {
    case Outcome::Solved:
      return "solved";
    case Outcome::NotSolved:
      return "not solved";
    case Outcome::Failed:
      return "failed";
  }
  return "failed";
}

int exitStatus(Outcome o) {
  switch (o) {
    case Outcome::Solved:
      return kExitSolved;
    case Outcome::NotSolved:
      return kExitNotSolved;
    case Outcome::Failed:
      return kExitPlannerFailed;
  }
  return kExitPlannerFailed;
}

nlohmann::json toJson(const RunRecord& r, bool withPath) {
  nlohmann::json j;
  j["problem"] = r.problem;
  j["planner"] = r.planner;
  j["run"] = r.run;
  j["seed"] = r.seed;
  j["status"] = r.status;
  if (r.refineTime) j["refine_time"] = *r.refineTime;
  if (r.unrefinedCost) j["unrefined_cost"] = *r.unrefinedCost;
  j["simplified"] = r.simplified;
  if (r.unsimplifiedCost) j["unsimplified_cost"] = *r.unsimplifiedCost;
  addOutcomeFields(j, r, withPath);
  j["instance"] = r.instance;
  if (!r.metrics.empty()) j["metrics"] = r.metrics;
  if (!r.params.empty()) j["params"] = r.params;
  return j;
}

RunRecord runRecordFromJson(const nlohmann::json& j) {
  try {
    RunRecord r;
    r.problem = j.at("problem").get<std::string>();
    r.planner = j.at("planner").get<std::string>();
    r.run = j.at("run").get<std::size_t>();
    r.seed = j.at("seed").get<std::uint32_t>();
    r.status = j.at("status").get<std::string>();
    r.exact = j.at("exact").get<bool>();
    if (const auto it = j.find("approximate"); it != j.end() && it->is_boolean()) {
      r.approximate = it->get<bool>();
    }
    r.goalDistance = optionalField<double>(j, "goal_distance");
    if (const auto it = j.find("stopped_by"); it != j.end() && it->is_string()) {
      r.stoppedBy = it->get<std::string>();
    }
    r.timeLimit = j.at("time_limit").get<double>();
    r.elapsed = j.at("elapsed").get<double>();
    r.cpuTime = optionalField<double>(j, "cpu_time");
    r.refineTime = optionalField<double>(j, "refine_time");
    r.unrefinedCost = optionalField<double>(j, "unrefined_cost");
    r.simplified = optionalField<bool>(j, "simplified").value_or(false);
    r.unsimplifiedCost = optionalField<double>(j, "unsimplified_cost");
    r.initialTime = optionalField<double>(j, "initial_solution_time");
    r.initialCost = optionalField<double>(j, "initial_solution_cost");
    r.finalCost = optionalField<double>(j, "final_cost");
    for (const auto& p : j.at("cost_history")) {
      r.costHistory.emplace_back(p.at(0).get<double>(), p.at(1).get<double>());
    }
    r.stateChecks = optionalField<std::uint64_t>(j, "state_collision_checks");
    r.edgeChecks = optionalField<std::uint64_t>(j, "edge_collision_checks");
    r.samples = optionalField<std::uint64_t>(j, "samples");
    if (const auto it = j.find("instance"); it != j.end()) r.instance = it->get<std::size_t>();
    if (const auto it = j.find("metrics"); it != j.end() && it->is_object()) r.metrics = *it;
    if (const auto it = j.find("params"); it != j.end() && it->is_object()) {
      r.params = it->get<std::map<std::string, std::string>>();
    }
    if (const auto it = j.find("path"); it != j.end() && it->is_array()) {
      r.path = it->get<std::vector<std::vector<double>>>();
    }
    return r;
  } catch (const nlohmann::json::exception& e) {
    throw BenchError(std::string("malformed run record: ") + e.what());
  }
}

}  // namespace jitstar::bench
