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

/** What one run does. */
struct RunRequest {
  std::string planner;                         ///< a name of plannerNames()
  std::uint32_t seed{1};                       ///< planner seed (and OMPL's global seed)
  double timeLimit{1.0};                       ///< seconds, setup included
  std::optional<std::uint64_t> maxIterations;  ///< also stop after this many iterations
  double logFrequency{1000.0};                 ///< best-cost polling rate in Hz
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
  std::function<bool()> stop;
};

/** Planner parameters by name (the planner's ParamSet: name -> value as text). */
using PlannerParams = std::vector<std::pair<std::string, std::string>>;

/** Sets each parameter through planner.params(); an unknown name or a value the
 *  parameter refuses throws BenchError naming the parameter and the planner (plannerName)
 *  and listing the planner's parameters. */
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
  std::string status;  ///< OMPL's status text, or "crashed" / "killed" / "invalid path"
  bool exact{false};   ///< an exact solution whose path re-validated
  double timeLimit{0.0};
  double elapsed{0.0};  ///< wall time of setup + solve
  /** CPU time of the planning thread over setup + solve: elapsed minus this is time the
   *  machine did not run the planner (another process, a CPU quota), not planner work. */
  std::optional<double> cpuTime;
  std::optional<double> refineTime;     ///< wall time of RunRequest::refine, if it ran
  std::optional<double> unrefinedCost;  ///< cost of the solution before refine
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
 *  order: exact, time_limit, elapsed, cpu_time, initial_solution_time,
 *  initial_solution_cost, final_cost, cost_history, then (withPath) path, then
 *  state_collision_checks, edge_collision_checks, samples. Missing values are null, and so
 *  is an empty path. */
void addOutcomeFields(nlohmann::json& j, const RunRecord& record, bool withPath);
void addOutcomeFields(nlohmann::ordered_json& j, const RunRecord& record, bool withPath);

/** Whether the run's path failed the independent re-validation (runPlanner keeps the
 *  path, for reports to say where it fails); statuses "invalid path: ..." and "invalid
 *  path after refinement: ...". */
bool pathRejected(const RunRecord& record);
/** A path that counts as a solution: exact, or approximate; never a rejected one. */
bool solved(const RunRecord& record);
/** The planner could not work on the problem: a status other than an exact or
 *  approximate solution or a timeout (a rejected path included). */
bool plannerFailed(const RunRecord& record);

/** Checks a returned path independently of the planner; empty string when valid. */
using PathValidator = std::function<std::string(const std::vector<std::vector<double>>&)>;

/** One timed run on an OMPL problem. The state validity checker of si is wrapped to
 *  count checks; a path that validate() rejects makes the run a failure. */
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
