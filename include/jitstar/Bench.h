// Benchmarks: one timed planning run, and campaigns of runs over problems and planners
// with PDT's protocol (shared/design/benchmarks.md): the budget includes setup, the
// best cost is logged on a separate thread at a fixed frequency, the planner order is
// shuffled per run, and every planner sees the same problem instances and seeds.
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
#include <string>
#include <utility>
#include <vector>

#include "jitstar/DangerField.h"
#include "jitstar/Problem.h"

namespace jitstar {
class RobotModel;
class CollisionChecker;
}  // namespace jitstar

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

nlohmann::json toJson(const RunRecord& record, bool withPath = false);
RunRecord runRecordFromJson(const nlohmann::json& j);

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

/** Whether a planner runs with JIT*'s motion-performance module on robots: JIT* and its
 *  JIT ablations do; JITstar-noMP, our EIT* (JITstar-noJIT) and OMPL's planners do not. */
bool usesMotionPerformance(const std::string& planner);

/** Sets up a run of request.planner on a robot problem: for a planner that
 *  usesMotionPerformance (and with enabled), JIT*'s manipulability keys and danger-field
 *  sampling (applyMotionPerformance) and the null-space refinement of its solution
 *  within the budget (refineRobotPath at the problem's resolution); other JIT* variants
 *  get the module switched off. Keeps a configure hook already in the request.
 *  dangerField: the sample filter's parameters (fitDangerField gives them for a robot). */
void addRobotMotionPerformance(RunRequest& request, std::shared_ptr<const RobotModel> model,
                               std::shared_ptr<const CollisionChecker> checker, double resolution,
                               bool enabled = true, const DangerFieldParams& dangerField = {});

/** Limits of a campaign (configs, the CLI): runs per problem and planner, runs in all
 *  (the run list is built before the first run), OMPL's iteration counter (unsigned
 *  int), the first seed (as the CLI's --seed; seed + run stays within 32 bits), and the
 *  size of a config file. */
constexpr std::size_t kMaxRuns = 100000;
constexpr std::size_t kMaxScheduledRuns = 1000000;
constexpr std::uint64_t kMaxIterations = 4294967295u;
constexpr std::uint32_t kMaxSeed = 4000000000u;
constexpr std::size_t kMaxConfigFileBytes = std::size_t{1} << 20;

/** A campaign: problems x planners x runs. */
struct BenchConfig {
  std::vector<std::string> problems;  ///< "np4", "rr8@7", "rr-pdt16", or problem files
  std::vector<std::string> planners;
  std::size_t runs{0};
  std::optional<double> time;  ///< budget for every problem; default: the paper's
  std::optional<std::uint64_t> maxIterations;
  double logFrequency{1000.0};
  std::uint32_t seed{1};    ///< run r uses seed + r (runSeed), for every planner
  double warmupTime{0.25};  ///< one warm-up solve per planner (0: none)
  /** Parameters per planner ("params": {"PLANNER": {"name": value}}), set on every run
   *  (and warm-up) of that planner, in name order (JSON objects have no order). */
  std::map<std::string, PlannerParams> params;
};

/** The seed of run `run` of a campaign: seed + run, computed without wrapping; throws
 *  BenchError beyond 32 bits. */
std::uint32_t runSeed(const BenchConfig& config, std::size_t run);

/** Reads and parses a config file (a regular file of at most kMaxConfigFileBytes). */
BenchConfig loadConfig(const std::string& path);

/** The names of the presets: "quick" and "paper". */
std::vector<std::string> presetNames();
BenchConfig preset(const std::string& name);

BenchConfig configFromJson(const nlohmann::json& j);  ///< throws BenchError
nlohmann::ordered_json toJson(const BenchConfig& config);

/** A resolved problem of a campaign: one instance, or a family of instances (run r
 *  plans on instance r mod instances, so every planner meets the same instance). */
struct NamedProblem {
  std::string name;
  double timeLimit{0.0};
  std::size_t instances{1};
  std::function<Instance(std::size_t index)> make;
};

/** The name under which a problem given as `spec` appears in reports and folders: a
 *  file's stem, or the spec with '/' and ':' replaced by '-'. */
std::string problemName(const std::string& spec);

/** The paper's budget for a generated problem (NP/RR in R^4, R^8, R^16), if any. */
std::optional<double> paperBudget(const Problem& problem);

/** Resolves problem names (and checks planner names); throws BenchError listing the
 *  valid ones. */
std::vector<NamedProblem> resolveProblems(const BenchConfig& config);

/** The campaign's run list in execution order: per problem and run index, the planners in
 *  an order shuffled by a seeded generator. */
struct RunKey {
  std::string problem;
  std::string planner;
  std::size_t run{0};
  bool operator==(const RunKey& o) const {
    return problem == o.problem && planner == o.planner && run == o.run;
  }
};
std::vector<RunKey> runList(const BenchConfig& config);

/** How a campaign is executed. */
struct RunnerOptions {
  std::string outDir;
  std::size_t jobs{1};   ///< concurrent timed runs (each pinned to its own core)
  std::size_t shard{1};  ///< this is shard `shard` of `shards` (1-based)
  std::size_t shards{1};
  bool resume{false};
  bool progress{false};  ///< a progress line on stderr
  bool figures{true};    ///< render figures with python3 + matplotlib if present
};

/** Runs (or resumes) a campaign and writes results.json, kpi.md, kpi.csv, figures and
 *  OMPL logs into outDir. Returns the process exit status (0, or 130 if interrupted). */
int runCampaign(const BenchConfig& config, const RunnerOptions& options);

/** Joins shard folders into one report in outDir. */
void mergeCampaigns(const std::vector<std::string>& inputs, const std::string& outDir,
                    bool figures);

/** Writes every report of a folder whose runs are complete or partial. */
void writeReports(const std::string& outDir, const BenchConfig& config,
                  const std::vector<RunRecord>& records, bool figures);

}  // namespace jitstar::bench
