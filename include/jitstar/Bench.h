// Benchmark campaigns: runs (jitstar/Run.h) over problems and planners with PDT's
// protocol (docs/benchmarking.md): the budget includes setup, the best cost is logged on
// a separate thread at a fixed frequency, the planner order is shuffled per run, and
// every planner sees the same problem instances and seeds.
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

#include "jitstar/Problem.h"
#include "jitstar/Run.h"

namespace jitstar::bench {

/** Limits of a campaign (configs, the CLI): runs per problem and planner, runs in all
 *  (the run list is built before the first run), OMPL's iteration counter (unsigned
 *  int), the first seed (as the CLI's --seed; seed + run stays within 32 bits), and the
 *  size of a config file. */
constexpr std::size_t kMaxRuns = 100000;
constexpr std::size_t kMaxScheduledRuns = 1000000;
constexpr std::uint64_t kMaxIterations = 4294967295u;
constexpr std::uint32_t kMaxSeed = 4000000000u;
constexpr std::size_t kMaxConfigFileBytes = std::size_t{1} << 20;
/** Campaigns check every exact robot path independently every this many radians
 *  (RobotPlanOptions::fineCheckStep) and report the paths with a colliding state. */
constexpr double kCampaignFineCheckStep = 1e-3;
/** With a config's mesh_check, every exact robot path is checked against the robot's
 *  original collision geometry (MeshCheck.h) every this many radians. */
constexpr double kCampaignMeshCheckStep = 2e-3;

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
  /** Robot problems: plan each joint-space request to the pose its goal puts the end
   *  effectors in (RobotPlanOptions::goalAsPose); requests with pose goals as given. An
   *  error for a campaign without robot problems. */
  bool goalAsPose{false};
  /** Robot problems: how every planner's motions and the re-validation are checked,
   *  "certified" (proven free, the default) or "resolution" (states 0.03 rad apart;
   *  MotionCheckMode, OmplCheckers.h). Written to every campaign record. */
  std::string motionCheck{"certified"};
  /** Robot problems: check every exact path against the robot's original collision
   *  geometry (its mesh URDF, meshGeometryUrdf) every kCampaignMeshCheckStep, recorded as
   *  the runs' mesh_* metrics and reported as the fraction of mesh-valid paths
   *  ("mesh_check": true). An error for a campaign without robot problems. */
  bool meshCheck{false};
  /** Parameters per planner ("params": {"PLANNER": {"name": value}}), set on every run
   *  (and warm-up) of that planner, in name order (JSON objects have no order). */
  std::map<std::string, PlannerParams> params;
  /** When every run stops before its budget ("stop", "cost_threshold",
   *  "converge_fraction", "converge_window"; StopCriteria, Run.h). */
  StopCriteria stop;
};

/** The seed of run `run` of a campaign: seed + run, computed without wrapping; throws
 *  BenchError beyond 32 bits. */
std::uint32_t runSeed(const BenchConfig& config, std::size_t run);

/** Throws BenchError naming `what` unless name is "certified" or "resolution". */
void checkMotionCheckName(const std::string& name, const std::string& what);

/** Reads and parses a config file (a regular file of at most kMaxConfigFileBytes). */
BenchConfig loadConfig(const std::string& path);

/** What `jitstar bench` is given: a config (a file, or a value), a preset, or problems and
 *  planners, and the settings that override the config's. Unset fields keep the config's. */
struct CampaignOptions {
  std::string configFile;
  std::optional<nlohmann::json> config;  ///< a config as a value (instead of configFile)
  std::optional<std::string> preset;
  std::optional<std::string> problems;  ///< comma list (splitNames)
  std::optional<std::string> planners;  ///< comma list (splitNames)
  std::optional<std::int64_t> runs;
  std::optional<double> time;
  std::optional<std::int64_t> maxIterations;
  std::optional<double> logFrequency;
  std::optional<std::int64_t> seed;
  std::optional<double> warmup;
  std::optional<bool> goalAsPose;
  std::optional<std::string> motionCheck;  ///< "certified" or "resolution"
  std::optional<std::string> stop;         ///< a stop rule's name (StopRule)
  std::optional<double> costThreshold;
  std::optional<double> convergeFraction;
  std::optional<double> convergeWindow;
};

/** The campaign of the options, each checked (the messages name the CLI's options);
 *  throws BenchError. */
BenchConfig buildConfig(const CampaignOptions& options);

/** The names of a comma list, trimmed; throws BenchError for an empty name or list. */
std::vector<std::string> splitNames(const std::string& list);

/** A shard "K/N" with 1 <= K <= N; throws BenchError naming --shard. */
std::pair<std::size_t, std::size_t> parseShard(const std::string& shard);

/** Concurrent runs of a campaign: 1 to 1024; throws BenchError naming --jobs. */
std::size_t checkJobs(std::int64_t jobs);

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
  /** Asked during the warm-up (which it ends) and once it is over, before the first
   *  run: true stops the campaign as SIGINT does (the Python module: a Ctrl-C that
   *  reached Python during the warm-up). Optional. */
  std::function<bool()> interrupted;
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
