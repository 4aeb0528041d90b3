// jitstar plan: solve one problem with one planner, print a summary, optionally write
// the result as JSON.
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/RRTXstatic.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "Commands.h"
#include "jitstar/JITstar.h"
#include "jitstar/Planners.h"
#include "jitstar/Problem.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace jitstar::cli {
namespace {

/** Time limit when only --max-iterations is given: large, so that runs are repeatable. */
constexpr double kIterationsOnlyTimeLimit = 1e6;

struct PlanOptions {
  std::string problemFile;
  std::string type{"np"};
  std::int64_t dimension{4};
  std::string seedText{"1"};
  std::uint32_t seed{1};
  std::string planner{"JITstar"};
  double time{0.3};
  std::int64_t maxIterations{0};
  std::string out;
  bool verbose{false};
  // Set after parsing.
  bool timeGiven{false};
  bool iterationsGiven{false};
};

/** Counts every state validity check of the wrapped checker (thread-safe). */
class CountingValidityChecker : public ob::StateValidityChecker {
 public:
  CountingValidityChecker(const ob::SpaceInformationPtr& si, ob::StateValidityCheckerPtr inner)
      : ob::StateValidityChecker(si), inner_(std::move(inner)) {}
  bool isValid(const ob::State* state) const override {
    count_.fetch_add(1, std::memory_order_relaxed);
    return inner_->isValid(state);
  }
  std::uint64_t count() const { return count_.load(std::memory_order_relaxed); }

 private:
  ob::StateValidityCheckerPtr inner_;
  mutable std::atomic<std::uint64_t> count_{0};
};

/** Best cost over time: improvements only, times in seconds since the run started.
 *  Costs polled from progress properties are printed by OMPL with about 6 significant
 *  digits; an exact cost of the same solution arriving later replaces the rounded one. */
class CostHistory {
 public:
  explicit CostHistory(std::chrono::steady_clock::time_point t0) : t0_(t0) {}
  double now() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0_).count();
  }
  void record(double cost, bool exact) { recordAt(now(), cost, exact); }
  void recordAt(double t, double cost, bool exact) {
    if (!std::isfinite(cost)) return;
    std::lock_guard<std::mutex> lock(mutex_);
    if (!points_.empty()) {
      const double last = points_.back().second;
      const bool sameSolution = std::abs(cost - last) <= 1e-5 * std::max(1.0, std::abs(cost));
      if (exact && !lastExact_ && sameSolution) {
        points_.back().second = cost;
        lastExact_ = true;
        return;
      }
      if (!(cost < last) || (!exact && sameSolution)) return;
    }
    points_.emplace_back(t, cost);
    lastExact_ = exact;
  }
  std::vector<std::pair<double, double>> points() const {
    std::lock_guard<std::mutex> lock(mutex_);
    return points_;
  }

 private:
  std::chrono::steady_clock::time_point t0_;
  mutable std::mutex mutex_;
  std::vector<std::pair<double, double>> points_;
  bool lastExact_{true};
};

/** A best-cost reader: the cost, and whether it is exact (not parsed from text). */
struct BestCostReader {
  std::function<double()> read;
  bool exact{false};
  explicit operator bool() const { return static_cast<bool>(read); }
};

/** Reads a planner's best cost while it runs, or returns an empty reader when there is
 *  no safe way to. */
BestCostReader bestCostReader(const ob::PlannerPtr& planner) {
  if (auto jit = std::dynamic_pointer_cast<JITstar>(planner)) {
    return {[jit] { return jit->bestCost(); }, true};
  }
  // BIT*'s (and ABIT*'s) progress properties crash when read from another thread on
  // OMPL 1.5.2 (OMPL issue 779); they report through the intermediate solution callback.
  if (std::dynamic_pointer_cast<og::BITstar>(planner)) return {};
  // Typed accessors give exact costs (the properties print about 6 digits).
  if (auto ait = std::dynamic_pointer_cast<og::AITstar>(planner)) {
    return {[ait] { return ait->bestCost().value(); }, true};
  }
  if (auto rrt = std::dynamic_pointer_cast<og::RRTstar>(planner)) {
    return {[rrt] { return rrt->bestCost().value(); }, true};
  }
  if (auto rrtx = std::dynamic_pointer_cast<og::RRTXstatic>(planner)) {
    return {[rrtx] { return rrtx->bestCost().value(); }, true};
  }
  const auto& props = planner->getPlannerProgressProperties();
  for (const char* key : {"best cost DOUBLE", "best cost REAL"}) {
    if (auto it = props.find(key); it != props.end()) {
      auto fn = it->second;
      return {[fn] {
                try {
                  return std::stod(fn());
                } catch (...) {
                  return std::numeric_limits<double>::infinity();
                }
              },
              false};
    }
  }
  return {};
}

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

bool isInvalidStatus(ob::PlannerStatus::StatusType s) {
  switch (s) {
    case ob::PlannerStatus::EXACT_SOLUTION:
    case ob::PlannerStatus::APPROXIMATE_SOLUTION:
    case ob::PlannerStatus::TIMEOUT:
      return false;
    default:
      return true;
  }
}

struct RunResult {
  ob::PlannerStatus status;
  bool solved{false};
  bool exact{false};
  std::vector<std::pair<double, double>> history;
  std::optional<double> finalCost;
  std::vector<std::vector<double>> path;
  std::optional<std::uint64_t> stateChecks, edgeChecks, samples;
  double elapsed{0.0};
};

RunResult run(const Problem& problem, const PlanOptions& o, double timeLimit) {
  ProblemSetup setup = makeSetup(problem);
  auto counter =
      std::make_shared<CountingValidityChecker>(setup.si, setup.si->getStateValidityChecker());
  setup.si->setStateValidityChecker(counter);

  ob::PlannerPtr planner = makePlanner(o.planner, setup.si, o.seed);
  planner->setProblemDefinition(setup.pdef);

  // The clock (and the time limit) start before the planner's setup: setup is part of
  // the budget, as in the benchmarks.
  const auto t0 = std::chrono::steady_clock::now();
  CostHistory history(t0);
  setup.pdef->setIntermediateSolutionCallback(
      [&history](const ob::Planner*, const std::vector<const ob::State*>&, const ob::Cost cost) {
        history.record(cost.value(), true);
      });
  ob::PlannerTerminationCondition ptc = ob::timedPlannerTerminationCondition(timeLimit);
  std::optional<ob::IterationTerminationCondition> iterations;
  if (o.iterationsGiven) {
    iterations.emplace(static_cast<unsigned int>(o.maxIterations));
    ptc = ob::plannerOrTerminationCondition(ptc, *iterations);
  }
  planner->setup();

  // 1 kHz poller of the best cost, as PDT logs it.
  std::atomic<bool> stop{false};
  std::thread poller;
  if (auto reader = bestCostReader(planner)) {
    poller = std::thread([&history, &stop, reader] {
      while (!stop.load(std::memory_order_relaxed)) {
        history.record(reader.read(), reader.exact);
        std::this_thread::sleep_for(std::chrono::milliseconds(1));
      }
    });
  }
  RunResult r;
  try {
    r.status = planner->solve(ptc);
  } catch (...) {
    stop = true;
    if (poller.joinable()) poller.join();
    throw;
  }
  stop = true;
  if (poller.joinable()) poller.join();
  r.elapsed = history.now();

  const auto status = static_cast<ob::PlannerStatus::StatusType>(r.status);
  if (r.status && setup.pdef->hasSolution()) {
    if (auto pg = std::dynamic_pointer_cast<og::PathGeometric>(setup.pdef->getSolutionPath())) {
      const auto n = setup.si->getStateDimension();
      for (const ob::State* s : pg->getStates()) {
        const double* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
        r.path.emplace_back(v, v + n);
      }
      r.solved = !r.path.empty();
      r.exact = r.solved && status == ob::PlannerStatus::EXACT_SOLUTION;
      if (r.exact) {
        r.finalCost = pg->cost(setup.pdef->getOptimizationObjective()).value();
        history.recordAt(r.elapsed, *r.finalCost, true);
      }
    }
  }
  r.history = history.points();

  if (std::dynamic_pointer_cast<JITstar>(planner)) {
    const auto stats = std::static_pointer_cast<JITstar>(planner)->statistics();
    r.stateChecks = progressInteger(planner, "state collision checks INTEGER")
                        .value_or(stats.stateCollisionChecks);
    r.edgeChecks = progressInteger(planner, "edge collision checks INTEGER")
                       .value_or(stats.edgeCollisionChecks);
    r.samples = progressInteger(planner, "samples INTEGER").value_or(stats.samples);
  } else {
    r.stateChecks = counter->count();
  }
  return r;
}

template <typename T>
nlohmann::ordered_json orNull(const std::optional<T>& v) {
  return v ? nlohmann::ordered_json(*v) : nlohmann::ordered_json(nullptr);
}

nlohmann::ordered_json resultJson(const Problem& problem, const PlanOptions& o, double timeLimit,
                                  const RunResult& r) {
  using nlohmann::ordered_json;
  ordered_json j;
  j["planner"] = o.planner;
  j["problem"] = toOrderedJson(problem);
  j["seed"] = o.seed;
  j["solved"] = r.solved;
  j["exact"] = r.exact;
  j["time_limit"] = timeLimit;
  j["initial_solution_time"] =
      r.history.empty() ? ordered_json(nullptr) : ordered_json(r.history.front().first);
  j["initial_solution_cost"] =
      r.history.empty() ? ordered_json(nullptr) : ordered_json(r.history.front().second);
  j["final_cost"] = orNull(r.finalCost);
  ordered_json history = ordered_json::array();
  for (const auto& [t, c] : r.history) history.push_back({t, c});
  j["cost_history"] = history;
  j["path"] = r.path.empty() ? ordered_json(nullptr) : ordered_json(r.path);
  j["state_collision_checks"] = orNull(r.stateChecks);
  j["edge_collision_checks"] = orNull(r.edgeChecks);
  j["samples"] = orNull(r.samples);
  return j;
}

template <typename T>
std::string countString(const std::optional<T>& v) {
  return v ? std::to_string(*v) : std::string("n/a");
}

void printSummary(std::ostream& os, const Problem& problem, const PlanOptions& o, double timeLimit,
                  const RunResult& r) {
  os << std::setprecision(6);
  os << "problem:          " << problem.type << " in R^" << problem.dimension();
  if (problem.seed) os << " (seed " << *problem.seed << ")";
  os << ", " << problem.boxes.size() << " boxes\n";
  os << "planner:          " << o.planner << " (seed " << o.seed << "), time limit " << timeLimit
     << " s";
  if (o.iterationsGiven) os << ", at most " << o.maxIterations << " iterations";
  os << "\n";
  os << "status:           " << r.status.asString() << " after " << r.elapsed << " s\n";
  os << "solution:         "
     << (r.exact    ? "exact"
         : r.solved ? "approximate only (does not reach the goal)"
                    : "none")
     << "\n";
  if (!r.history.empty()) {
    os << "first solution:   " << r.history.front().first << " s, cost " << r.history.front().second
       << "\n";
  } else {
    os << "first solution:   none\n";
  }
  os << "final cost:       ";
  if (r.finalCost) {
    os << *r.finalCost;
  } else {
    os << "none";
  }
  if (problem.optimalCost) os << " (optimum " << *problem.optimalCost << ")";
  os << "\n";
  os << "collision checks: " << countString(r.stateChecks) << " states, "
     << countString(r.edgeChecks) << " edges\n";
  os << "samples:          " << countString(r.samples) << "\n";
  if (r.path.empty()) {
    os << "path:             none\n";
  } else {
    const PathCheck check = validatePath(problem, r.path);
    os << "path:             " << r.path.size() << " waypoints, ";
    if (check.valid) {
      os << "VALID (length " << check.length << ")\n";
    } else {
      os << "INVALID: " << check.reason << "\n";
    }
  }
}

int runPlan(PlanOptions& o) {
  if (o.verbose) ompl::msg::setLogLevel(ompl::msg::LOG_INFO);
  o.seed =
      static_cast<std::uint32_t>(parseSeed(o.seedText, std::numeric_limits<std::uint32_t>::max()));
  // Before anything creates an OMPL RNG. OMPL cannot use seed 0: that run is unseeded.
  if (o.seed != 0) ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(o.seed));

  if (o.timeGiven && !(std::isfinite(o.time) && o.time > 0.0)) {
    throw UsageError("--time must be a positive number of seconds (got " + formatNumber(o.time) +
                     ")");
  }
  if (o.iterationsGiven &&
      (o.maxIterations < 1 || o.maxIterations > std::numeric_limits<unsigned int>::max())) {
    throw UsageError("--max-iterations must be between 1 and " +
                     std::to_string(std::numeric_limits<unsigned int>::max()) + " (got " +
                     std::to_string(o.maxIterations) + ")");
  }
  const double timeLimit = (o.iterationsGiven && !o.timeGiven) ? kIterationsOnlyTimeLimit : o.time;

  Problem problem;
  if (!o.problemFile.empty()) {
    problem = loadProblem(o.problemFile);
  } else {
    if (o.dimension < 2) {
      throw UsageError("--dim must be at least 2 (got " + std::to_string(o.dimension) + ")");
    }
    problem = makeProblem(o.type, static_cast<std::size_t>(o.dimension), o.seed);
  }
  // Fail on an unknown planner name before doing any work.
  {
    const auto names = plannerNames();
    if (std::find(names.begin(), names.end(), o.planner) == names.end()) {
      std::string valid;
      for (const auto& n : names) valid += (valid.empty() ? "" : ", ") + n;
      throw UsageError("unknown planner '" + o.planner + "' (valid planners: " + valid + ")");
    }
  }

  const RunResult r = run(problem, o, timeLimit);
  printSummary(std::cout, problem, o, timeLimit, r);
  if (!o.out.empty()) {
    writeFileAtomically(o.out, formatJson(resultJson(problem, o, timeLimit, r)));
  }
  if (isInvalidStatus(r.status)) {
    std::cerr << "error: the planner returned status '" << r.status.asString() << "'\n";
    return 1;
  }
  return 0;
}

}  // namespace

Command addPlanCommand(CLI::App& parent) {
  auto opts = std::make_shared<PlanOptions>();
  CLI::App* app = parent.add_subcommand("plan", "Solve a problem with a planner");
  auto* problemOpt = app->add_option("--problem", opts->problemFile,
                                     "Problem JSON file (instead of --type/--dim)");
  auto* typeOpt =
      app->add_option("--type", opts->type, "Problem type: np, rr, rr-pdt (default np)");
  auto* dimOpt = app->add_option("--dim", opts->dimension, "Dimension of R^n (default 4)");
  problemOpt->excludes(typeOpt)->excludes(dimOpt);
  app->add_option("--planner", opts->planner, "Planner name (default JITstar)");
  auto* timeOpt = app->add_option("--time", opts->time, "Time limit in seconds (default 0.3)");
  auto* iterOpt = app->add_option("--max-iterations", opts->maxIterations,
                                  "Stop after this many planner iterations (termination checks)");
  app->add_option(
      "--seed", opts->seedText,
      "Seed of the run (OMPL RNG and planner) and of generated problems (default 1; 0 = "
      "unseeded)");
  app->add_option("--out", opts->out, "Write the result as JSON to this file");
  app->add_flag("--verbose", opts->verbose, "Show OMPL's informational messages");

  Command cmd;
  cmd.app = app;
  cmd.run = [opts, timeOpt, iterOpt]() {
    opts->timeGiven = timeOpt->count() > 0;
    opts->iterationsGiven = iterOpt->count() > 0;
    return runPlan(*opts);
  };
  return cmd;
}

}  // namespace jitstar::cli
