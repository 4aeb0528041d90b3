// One timed planning run on an OMPL problem, as the CLI's `plan` and every benchmark run
// make it: the request (planner, seed, budget, hooks), the record of what it did, and
// the record's JSON.
#pragma once

#include <ompl/base/Planner.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>

#include <cstddef>
#include <cstdint>
#include <functional>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "jitstar/Problem.h"

namespace jitstar::bench {

/** Bad benchmark input (config, names, output folder); what() says what is wrong. */
class BenchError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/** When a run stops before its budget is spent (the budget and the iteration limit always
 *  hold). */
enum class StopRule {
  Budget,     ///< at the end of the budget (anytime planners improve until then)
  First,      ///< at the first exact solution
  Converged,  ///< when the best cost improved by less than convergeFraction (relative)
              ///< over the last convergeWindow of the budget, after a first solution
};
/** The stop rule's name in options, configs and records: "budget", "first", "converged". */
const char* stopRuleName(StopRule rule);
/** Reads a stop rule's name; throws BenchError naming the valid names (and the field as
 *  a config spells it, "stop", or with optionNames as the CLI does, "--stop"). */
StopRule parseStopRule(const std::string& name, bool optionNames = false);

/** What ends a run besides its budget. Costs are the reported path lengths. */
struct StopCriteria {
  StopRule rule{StopRule::Budget};
  /** Also stop once an exact solution of at most this cost is found (OMPL's objective
   *  cost threshold, applied to every planner alike). */
  std::optional<double> costThreshold;
  double convergeFraction{0.01};  ///< StopRule::Converged: relative improvement, in (0, 1)
  double convergeWindow{0.1};     ///< StopRule::Converged: share of the budget, in (0, 1]
};
/** Checks the criteria's numbers (a finite positive threshold, fraction in (0, 1), window
 *  in (0, 1]); throws BenchError naming the field as a config spells it
 *  ("cost_threshold"), or with optionNames as the CLI does ("--cost-threshold"). */
void checkStopCriteria(const StopCriteria& stop, bool optionNames = false);

/** What one run does. */
struct RunRequest {
  std::string planner;                         ///< a name of plannerNames()
  std::uint32_t seed{1};                       ///< planner seed (and OMPL's global seed)
  double timeLimit{1.0};                       ///< seconds, setup included
  std::optional<std::uint64_t> maxIterations;  ///< also stop after this many iterations
  double logFrequency{1000.0};                 ///< best-cost polling rate in Hz
  StopCriteria stop;                           ///< stopping before the budget
  /** Called on the new planner before the clock starts (e.g. to attach a robot's
   *  motion-performance model to JIT*); optional. */
  std::function<void(ompl::base::Planner&)> configure;
  using Path = std::vector<std::vector<double>>;
  /** Post-processing of an exact, re-validated solution within the budget (a robot's
   *  null-space refinement): gets the path and a stop predicate that turns true when the
   *  budget is spent, returns the path to report, which is re-validated. With it the
   *  search gets (1 - refineShare) of the budget and refinement the rest. Optional. */
  std::function<Path(const Path&, const std::function<bool()>& stop)> refine;
  double refineShare{0.1};
  /** Planner parameters set through planner->params() after configure (name, value),
   *  in order; checked as setPlannerParams does. */
  std::vector<std::pair<std::string, std::string>> params;
  /** Called on the planner after the run, before it is destroyed (e.g. to read its
   *  getPlannerData); optional. */
  std::function<void(const ompl::base::Planner&)> inspect;
  /** Asked along with the time limit (by the search and the refinement): once true the
   *  run ends as at its time limit (the Python module's Ctrl-C). Optional. */
  std::function<bool()> interrupted;
};

/** Planner parameters by name (the planner's ParamSet: name -> value as text). */
using PlannerParams = std::vector<std::pair<std::string, std::string>>;

/** Sets each parameter through planner.params(), as the canonical text of its value
 *  (canonicalParamValue) once every value is read strictly by its spec
 *  (plannerParamSpecs, Planners.h). An unknown name throws BenchError naming the
 *  parameter and the planner (plannerName) and listing the planner's parameters; an
 *  invalid value one naming the parameter, the planner, the value and the valid range,
 *  with nothing set; so does `seed` (the run's own setting). Implemented in
 *  src/bench/PlannerParams.cpp. */
void setPlannerParams(ompl::base::Planner& planner, const std::string& plannerName,
                      const PlannerParams& params);

/** Checks params against a fresh planner of that name (on a small R^2 space) before any
 *  run; throws BenchError as setPlannerParams. */
void checkPlannerParams(const std::string& planner, const PlannerParams& params);

/** The parameters of a planner as ParamSet reports them (name -> value), for logs. */
std::map<std::string, std::string> plannerParamValues(const ompl::base::Planner& planner);

/** What one run did. Costs are path lengths; a run without an exact solution has none. */
struct RunRecord {
  std::string problem;  ///< problem name in the campaign
  std::string planner;
  std::size_t run{0};  ///< index in the seed series
  std::uint32_t seed{1};
  std::string status;  ///< OMPL's status text, or "crashed" / "killed" / "invalid path..."
  bool exact{false};   ///< an exact solution whose path re-validated
  /** A path that does not reach the goal (OMPL's approximate solution): not a solution. */
  bool approximate{false};
  std::optional<double> goalDistance;  ///< an approximate path's distance to the goal
  /** What ended the search: "budget", "iterations", "first solution", "cost threshold",
   *  "converged", "interrupted" (RunRequest::interrupted), or "planner" (it returned on its own: a
   * non-anytime planner's first solution, an exhausted search, a failure). Empty in records of
   * older versions. */
  std::string stoppedBy;
  double timeLimit{0.0};
  double elapsed{0.0};  ///< wall time of setup + solve
  /** CPU time of the planning thread over setup + solve: elapsed minus this is time the
   *  machine did not run the planner (another process, a CPU quota), not planner work. */
  std::optional<double> cpuTime;
  std::optional<double> refineTime;     ///< wall time of RunRequest::refine, if it ran
  std::optional<double> unrefinedCost;  ///< cost of the solution before refine
  /** The exact path was simplified (PlannerTraits::simplified: OMPL's PathSimplifier
   *  within the rest of the budget, re-validated); unsimplifiedCost is the cost of the
   *  path as the planner found it. */
  bool simplified{false};
  std::optional<double> unsimplifiedCost;
  std::optional<double> initialTime, initialCost, finalCost;
  std::vector<std::pair<double, double>> costHistory;  ///< (time, best cost) improvements
  std::optional<std::uint64_t> stateChecks, edgeChecks, samples;
  std::vector<std::vector<double>> path;  ///< solution waypoints (not kept in campaigns)
  std::size_t instance{0};                ///< which instance of the problem (families have several)
  nlohmann::json metrics = nlohmann::json::object();  ///< extra path metrics (robots)
  /** The planner's parameters (ParamSet names and values) when its solve started. */
  std::map<std::string, std::string> params;
};

/** A run record as the benchmark's run files store it (every field but the path, unless
 *  withPath); runRecordFromJson reads it back. */
nlohmann::json toJson(const RunRecord& record, bool withPath = false);
RunRecord runRecordFromJson(const nlohmann::json& j);

/** The fields of a run's outcome that run files and `jitstar plan --out` share, in this
 *  order: solved, outcome, exit_status, exact, approximate, goal_distance, stopped_by,
 *  time_limit, elapsed, cpu_time, initial_solution_time,
 *  initial_solution_cost, final_cost, cost_history, then (withPath) path, then
 *  state_collision_checks, edge_collision_checks, samples. Missing values are null, and so
 *  is an empty path. */
void addOutcomeFields(nlohmann::json& j, const RunRecord& record, bool withPath);
void addOutcomeFields(nlohmann::ordered_json& j, const RunRecord& record, bool withPath);

/** Whether the run's path failed the independent re-validation (runPlanner keeps the
 *  path, for reports to say where it fails); statuses "invalid path: ...", "invalid
 *  path after simplification: ..." and "invalid path after refinement: ...". */
bool pathRejected(const RunRecord& record);
/** A solution: an exact path that passed the independent re-validation (record.exact).
 *  Approximate and rejected paths are not. */
bool solved(const RunRecord& record);
/** How a run ended, as exit statuses and result records say it. */
enum class Outcome {
  Solved,     ///< an exact, re-validated path
  NotSolved,  ///< the planner worked but returned no solution: out of time or
              ///< iterations, an approximate path, or a path that failed re-validation
  Failed,     ///< the planner could not work on the problem (invalid start or goal, a
              ///< crash, a status other than a solution or a timeout)
};
Outcome outcome(const RunRecord& record);
/** "solved", "not solved", "failed". */
const char* outcomeName(Outcome outcome);
/** Exit statuses of `jitstar plan` (and Python's result "exit_status"): 0 solved, 1 the
 *  planner failed, 2 bad input (refused before planning), 3 not solved. */
constexpr int kExitSolved = 0;
constexpr int kExitPlannerFailed = 1;
constexpr int kExitBadInput = 2;
constexpr int kExitNotSolved = 3;
int exitStatus(Outcome outcome);

/** Checks a returned path independently of the planner; empty string when valid. */
using PathValidator = std::function<std::string(const std::vector<std::vector<double>>&)>;

/** One timed run on an OMPL problem. The state validity checker and the motion validator
 *  of si are wrapped to count checks (the record's state and edge checks; JIT* reports its
 *  own); a path that validate() rejects makes the run a failure. A planner whose traits
 *  say simplified has its exact, re-validated path simplified within the rest of the
 *  budget and re-validated again. */
RunRecord runPlanner(const ompl::base::SpaceInformationPtr& si,
                     const ompl::base::ProblemDefinitionPtr& pdef, const RunRequest& request,
                     const PathValidator& validate);

/** One timed run on an abstract problem (fresh OMPL objects, re-validated path). */
RunRecord runPlanner(const Problem& problem, const RunRequest& request);

/** Extra metrics of a solution path (e.g. min sigma_min per arm), stored per run. */
using PathMetrics = std::function<nlohmann::json(const std::vector<std::vector<double>>&)>;

/** Fresh OMPL objects for one run, how to re-validate its path, and its path metrics. */
struct Instance {
  ompl::base::SpaceInformationPtr si;
  ompl::base::ProblemDefinitionPtr pdef;
  PathValidator validate;
  PathMetrics metrics;  ///< optional
  /** Adds what the run's planner (request.planner) needs on this instance to the request
   *  (e.g. JIT*'s motion-performance model and path refinement on a robot); optional. */
  std::function<void(RunRequest& request)> prepare;
};

/** One timed run on an instance; its metrics are computed for a valid exact path. */
RunRecord runPlanner(const Instance& instance, const RunRequest& request);

}  // namespace jitstar::bench
