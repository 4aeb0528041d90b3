// Benchmark configurations: presets, JSON, problem names and the run list.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <limits>
#include <map>
#include <random>
#include <set>
#include <string>

#include "bench/campaign/RobotProblems.h"
#include "jitstar/Bench.h"
#include "jitstar/DataFiles.h"
#include "jitstar/Files.h"
#include "jitstar/JsonInput.h"
#include "jitstar/Planners.h"

namespace jitstar::bench {
namespace {

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

/** "np4", "rr-pdt16@3": type, dimension and optional seed. */
struct ParsedName {
  std::string type;
  std::size_t dimension{0};
  std::uint64_t seed{1};
};

std::optional<ParsedName> parseGeneratedName(const std::string& name) {
  ParsedName p;
  std::string body = name;
  if (const auto at = name.find('@'); at != std::string::npos) {
    const std::string seed = name.substr(at + 1);
    if (seed.empty() || seed.size() > 19 ||
        !std::all_of(seed.begin(), seed.end(), [](char c) { return c >= '0' && c <= '9'; })) {
      return std::nullopt;
    }
    p.seed = std::stoull(seed);
    body = name.substr(0, at);
  }
  for (const char* type : {"rr-pdt", "np", "rr"}) {
    const std::string t = type;
    if (body.rfind(t, 0) != 0) continue;
    const std::string dim = body.substr(t.size());
    if (dim.empty() || dim.size() > 4 ||
        !std::all_of(dim.begin(), dim.end(), [](char c) { return c >= '0' && c <= '9'; })) {
      return std::nullopt;
    }
    p.type = t;
    p.dimension = std::stoul(dim);
    return p;
  }
  return std::nullopt;
}

bool looksLikeFile(const std::string& name) {
  return name.find('/') != std::string::npos ||
         (name.size() > 5 && name.compare(name.size() - 5, 5, ".json") == 0);
}

const std::vector<std::string> kPaperProblems = {"np4", "np8", "np16", "rr4", "rr8", "rr16"};

/** Abstract problems: every planner the OMPL in use has, except those the same as another
 *  there (PlannerVariant::sameOnAbstractAs: JITstar-noMP, ...) and those run only when
 *  named (the single-rule ablations, RRTConnect-raw). */
std::vector<std::string> allPlanners() {
  std::vector<std::string> names;
  for (const PlannerVariant& v : plannerVariants()) {
    if (v.available && v.sameOnAbstractAs.empty() && !v.onlyWhenNamed) names.push_back(v.name);
  }
  return names;
}

/** Robot problems: the planners of the robot presets (PlannerVariant::robotPresetOrder),
 *  in their order, that the OMPL in use has; with poseGoals also those only for pose goals
 *  (JITstar-noGoalOpt: x*_goal's share, as an ablation). */
std::vector<std::string> robotPlanners(bool poseGoals) {
  std::vector<const PlannerVariant*> rows;
  for (const PlannerVariant& v : plannerVariants()) {
    if (v.available && v.robotPresetOrder > 0 && (poseGoals || !v.poseGoalPresetsOnly))
      rows.push_back(&v);
  }
  std::stable_sort(rows.begin(), rows.end(), [](const PlannerVariant* a, const PlannerVariant* b) {
    return a->robotPresetOrder < b->robotPresetOrder;
  });
  std::vector<std::string> names;
  for (const PlannerVariant* v : rows) names.push_back(v->name);
  return names;
}

const std::vector<std::string> kPandaFamilies = {
    "bookshelf_small", "bookshelf_tall",  "bookshelf_thin", "box", "cage",
    "table_pick",      "table_under_pick"};
const std::vector<std::string> kBaxterFamilies = {"bookshelf_tall_both_arms_easy",
                                                  "bookshelf_tall_both_arms_medium",
                                                  "bookshelf_tall_both_arms_hard"};

/** A field converted to T; a JSON type error names the field and what it must be. */
template <typename T>
T fieldAs(const nlohmann::json& j, const char* key, const char* expected) {
  const nlohmann::json& v = j.at(key);
  try {
    return v.get<T>();
  } catch (const nlohmann::json::exception&) {
    throw BenchError(std::string("benchmark config: '") + key + "' must be " + expected + " (got " +
                     v.type_name() + (v.is_primitive() ? " " + v.dump() : "") + ")");
  }
}

/** An integer field in [lo, hi]; nlohmann converts any number to an integer type
 *  (out-of-range floats are undefined behaviour), so only JSON integers are accepted. */
std::uint64_t integerField(const nlohmann::json& j, const char* key, std::uint64_t lo,
                           std::uint64_t hi) {
  const nlohmann::json& v = j.at(key);
  const bool integer =
      v.is_number_unsigned() || (v.is_number_integer() && v.get<std::int64_t>() >= 0);
  if (!integer || v.get<std::uint64_t>() < lo || v.get<std::uint64_t>() > hi) {
    throw BenchError(std::string("benchmark config: '") + key + "' must be an integer between " +
                     std::to_string(lo) + " and " + std::to_string(hi) + " (got " +
                     (v.is_primitive() ? v.dump() : std::string(v.type_name())) + ")");
  }
  return v.get<std::uint64_t>();
}

/** "params": {"PLANNER": {"name": value}}: values are numbers (their JSON text), booleans
 *  (1 or 0) or strings, read as --param reads them (setPlannerParams). */
std::map<std::string, PlannerParams> paramsField(const nlohmann::json& j) {
  if (!j.is_object()) {
    throw BenchError(
        "benchmark config: 'params' must be an object of planner names, each an "
        "object of parameter names and values (got " +
        std::string(j.type_name()) + ")");
  }
  std::map<std::string, PlannerParams> out;
  for (const auto& [planner, params] : j.items()) {
    if (!params.is_object()) {
      throw BenchError("benchmark config: 'params' of planner '" + planner +
                       "' must be an object of parameter names and values (got " +
                       params.type_name() + ")");
    }
    PlannerParams& list = out[planner];
    for (const auto& [name, value] : params.items()) {
      if (value.is_boolean()) {
        list.emplace_back(name, value.get<bool>() ? "1" : "0");
      } else if (value.is_string()) {
        list.emplace_back(name, value.get<std::string>());
      } else if (value.is_number()) {
        list.emplace_back(name, value.dump());
      } else {
        throw BenchError("benchmark config: parameter '" + name + "' of planner '" + planner +
                         "' must be a number, a boolean or a string (got " + value.type_name() +
                         ")");
      }
    }
  }
  return out;
}

}  // namespace

std::vector<std::string> presetNames() {
  return {"quick", "paper", "mbm-panda", "mbm-baxter", "arm-tasks"};
}

BenchConfig preset(const std::string& name) {
  BenchConfig c;
  c.problems = kPaperProblems;
  c.planners = allPlanners();
  if (name == "paper") {
    c.runs = 100;
  } else if (name == "quick") {
    c.runs = 5;
  } else if (name == "mbm-panda" || name == "mbm-baxter") {
    // One run per problem of each family (20 development problems each).
    c.problems.clear();
    const bool panda = name == "mbm-panda";
    for (const auto& f : panda ? kPandaFamilies : kBaxterFamilies) {
      c.problems.push_back(std::string("mbm:") + (panda ? "panda/" : "baxter/") + f);
    }
    c.planners = robotPlanners(false);
    c.runs = 20;
  } else if (name == "arm-tasks") {
    // The paper's single- and dual-arm tasks (data/tasks), 30 trials as in the paper.
    const std::string dir = projectDataDirectory() + "/tasks/";
    c.problems = {"panda:" + dir + "gpit", "two-pandas:" + dir + "dopot",
                  "two-pandas:" + dir + "pwt"};
    // The grasp and place stages are pose goals: x*_goal's share, as an ablation.
    c.planners = robotPlanners(true);
    c.runs = 30;
  } else {
    throw BenchError("unknown preset '" + name + "' (valid presets: " + joinNames(presetNames()) +
                     ")");
  }
  return c;
}

BenchConfig configFromJson(const nlohmann::json& j) {
  if (!j.is_object()) throw BenchError("benchmark config: expected a JSON object");
  static const std::set<std::string> kKeys = {
      "preset",          "problems",       "planners",      "runs",           "time",
      "params",          "max_iterations", "log_frequency", "seed",           "warmup_time",
      "goal_as_pose",    "motion_check",   "stop",          "cost_threshold", "converge_fraction",
      "converge_window", "mesh_check"};
  for (const auto& [key, value] : j.items()) {
    (void)value;
    if (!kKeys.count(key)) {
      throw BenchError("benchmark config: unknown field '" + key + "' (valid fields: problems, " +
                       "planners, params, runs, time, max_iterations, log_frequency, seed, " +
                       "warmup_time, goal_as_pose, motion_check, stop, cost_threshold, " +
                       "converge_fraction, converge_window, mesh_check, preset)");
    }
  }
  BenchConfig c;
  if (j.contains("preset")) c = preset(fieldAs<std::string>(j, "preset", "a preset name"));
  if (j.contains("problems")) {
    c.problems = fieldAs<std::vector<std::string>>(j, "problems", "an array of problem names");
  }
  if (j.contains("planners")) {
    c.planners = fieldAs<std::vector<std::string>>(j, "planners", "an array of planner names");
  }
  if (j.contains("params")) c.params = paramsField(j.at("params"));
  if (j.contains("runs")) {
    c.runs = static_cast<std::size_t>(integerField(j, "runs", 1, kMaxRuns));
  }
  if (j.contains("time") && !j.at("time").is_null()) {
    c.time = fieldAs<double>(j, "time", "a number of seconds");
  }
  if (j.contains("max_iterations") && !j.at("max_iterations").is_null()) {
    c.maxIterations = integerField(j, "max_iterations", 1, kMaxIterations);
  }
  if (j.contains("log_frequency")) {
    c.logFrequency = fieldAs<double>(j, "log_frequency", "a number of Hz");
  }
  // As the CLI's --seed: 0 would make runs 0 and 1 both use OMPL's seed 1.
  if (j.contains("seed")) c.seed = static_cast<std::uint32_t>(integerField(j, "seed", 1, kMaxSeed));
  if (j.contains("warmup_time")) {
    c.warmupTime = fieldAs<double>(j, "warmup_time", "a number of seconds");
  }
  if (j.contains("goal_as_pose")) c.goalAsPose = fieldAs<bool>(j, "goal_as_pose", "true or false");
  if (j.contains("mesh_check")) c.meshCheck = fieldAs<bool>(j, "mesh_check", "true or false");
  if (j.contains("motion_check")) {
    c.motionCheck = fieldAs<std::string>(j, "motion_check", "\"certified\" or \"resolution\"");
    checkMotionCheckName(c.motionCheck, "motion_check");
  }
  if (j.contains("stop")) {
    c.stop.rule =
        parseStopRule(fieldAs<std::string>(j, "stop", "\"budget\", \"first\" or \"converged\""));
  }
  if (j.contains("cost_threshold") && !j.at("cost_threshold").is_null()) {
    c.stop.costThreshold = fieldAs<double>(j, "cost_threshold", "a cost");
  }
  if (j.contains("converge_fraction")) {
    c.stop.convergeFraction = fieldAs<double>(j, "converge_fraction", "a fraction");
  }
  if (j.contains("converge_window")) {
    c.stop.convergeWindow = fieldAs<double>(j, "converge_window", "a share of the budget");
  }
  checkStopCriteria(c.stop);
  return c;
}

void checkMotionCheckName(const std::string& name, const std::string& what) {
  if (name != "certified" && name != "resolution") {
    throw BenchError(what + " must be 'certified' or 'resolution' (got '" + printable(name) + "')");
  }
}

std::uint32_t runSeed(const BenchConfig& c, std::size_t run) {
  const std::uint64_t seed = static_cast<std::uint64_t>(c.seed) + run;
  if (seed > std::numeric_limits<std::uint32_t>::max()) {
    throw BenchError("run " + std::to_string(run) + " of first seed " + std::to_string(c.seed) +
                     " would need seed " + std::to_string(seed) + ", beyond 32 bits");
  }
  return static_cast<std::uint32_t>(seed);
}

BenchConfig loadConfig(const std::string& path) {
  std::string text;
  try {
    text = readInputFile(path, kMaxConfigFileBytes, "config file");
  } catch (const FileError& e) {
    throw BenchError(e.what());
  }
  nlohmann::json j;
  try {
    j = parseJsonInput(text);
  } catch (const nlohmann::json::exception& e) {
    throw BenchError("config file '" + printable(path) + "' is not valid JSON: " + e.what());
  } catch (const JsonInputError& e) {
    throw BenchError("config file '" + printable(path) + "': " + printable(e.what()));
  }
  try {
    return configFromJson(j);
  } catch (const BenchError& e) {
    throw BenchError("config file '" + printable(path) + "': " + e.what());
  }
}

nlohmann::ordered_json toJson(const BenchConfig& c) {
  nlohmann::ordered_json j;
  j["problems"] = c.problems;
  j["planners"] = c.planners;
  j["runs"] = c.runs;
  j["time"] = c.time ? nlohmann::ordered_json(*c.time) : nlohmann::ordered_json(nullptr);
  j["max_iterations"] =
      c.maxIterations ? nlohmann::ordered_json(*c.maxIterations) : nlohmann::ordered_json(nullptr);
  j["log_frequency"] = c.logFrequency;
  j["seed"] = c.seed;
  j["warmup_time"] = c.warmupTime;
  if (c.goalAsPose) j["goal_as_pose"] = true;  // absent when off: older configs read the same
  j["motion_check"] = c.motionCheck;
  if (c.meshCheck) j["mesh_check"] = true;  // absent when off: older configs read the same
  j["stop"] = stopRuleName(c.stop.rule);
  j["cost_threshold"] = c.stop.costThreshold ? nlohmann::ordered_json(*c.stop.costThreshold)
                                             : nlohmann::ordered_json(nullptr);
  j["converge_fraction"] = c.stop.convergeFraction;
  j["converge_window"] = c.stop.convergeWindow;
  if (!c.params.empty()) {
    nlohmann::ordered_json params = nlohmann::ordered_json::object();
    for (const auto& [planner, list] : c.params) {
      nlohmann::ordered_json p = nlohmann::ordered_json::object();
      for (const auto& [name, value] : list) p[name] = value;
      params[planner] = std::move(p);
    }
    j["params"] = std::move(params);
  }
  return j;
}

std::optional<double> paperBudget(const Problem& problem) {
  const std::size_t n = problem.dimension();
  if (problem.type == "np") {
    if (n == 4) return 0.3;
    if (n == 8) return 2.3;
    if (n == 16) return 2.5;
  }
  if (problem.type == "rr" || problem.type == "rr-pdt") {
    if (n == 4) return 1.6;
    if (n == 8) return 2.0;
    if (n == 16) return 4.0;
  }
  return std::nullopt;
}

std::vector<NamedProblem> resolveProblems(const BenchConfig& c) {
  if (c.runs == 0) throw BenchError("the number of runs must be at least 1");
  if (c.runs > kMaxRuns) {
    throw BenchError("the number of runs must be at most " + std::to_string(kMaxRuns) + " (got " +
                     std::to_string(c.runs) + ")");
  }
  if (c.maxIterations && *c.maxIterations > kMaxIterations) {
    throw BenchError("the iteration limit must be at most " + std::to_string(kMaxIterations) +
                     " (got " + std::to_string(*c.maxIterations) + ")");
  }
  if (c.seed < 1 || c.seed > kMaxSeed) {
    throw BenchError("the first seed must be between 1 and " + std::to_string(kMaxSeed) + " (got " +
                     std::to_string(c.seed) + ")");
  }
  // The run list is built before the first run: bound it (runs are capped above, and
  // problems x planners here) instead of letting it grow for minutes.
  const double scheduled = static_cast<double>(c.runs) * static_cast<double>(c.problems.size()) *
                           static_cast<double>(c.planners.size());
  if (scheduled > static_cast<double>(kMaxScheduledRuns)) {
    throw BenchError("the campaign has " + std::to_string(c.problems.size()) + " problems x " +
                     std::to_string(c.planners.size()) + " planners x " + std::to_string(c.runs) +
                     " runs, more than the limit of " + std::to_string(kMaxScheduledRuns) +
                     " runs: split it into several campaigns");
  }
  if (c.problems.empty()) throw BenchError("no problems given");
  if (c.planners.empty()) throw BenchError("no planners given");
  // OMPL's deadline (now + budget) overflows beyond about 7e9 s: cap budgets at 1e6 s.
  if (c.time && !(std::isfinite(*c.time) && *c.time > 0.0 && *c.time <= 1e6)) {
    throw BenchError("the time budget must be a positive number of seconds, at most 1e6");
  }
  if (!(std::isfinite(c.logFrequency) && c.logFrequency > 0.0 && c.logFrequency <= 1e5)) {
    throw BenchError("the cost-logging frequency must be in (0, 100000] Hz");
  }
  if (!(std::isfinite(c.warmupTime) && c.warmupTime >= 0.0 && c.warmupTime <= 1e6)) {
    throw BenchError("the warm-up time must be between 0 and 1e6 seconds");
  }
  const auto valid = plannerNames();
  std::set<std::string> seenPlanners;
  for (const auto& p : c.planners) {
    if (std::find(valid.begin(), valid.end(), p) == valid.end()) {
      throw BenchError("unknown planner '" + p + "' (valid planners: " + joinNames(valid) + ")");
    }
    if (!seenPlanners.insert(p).second) throw BenchError("planner '" + p + "' is listed twice");
  }
  for (const auto& [planner, params] : c.params) {
    if (!seenPlanners.count(planner)) {
      throw BenchError("'params' names planner '" + planner +
                       "', which the campaign does not run (planners: " + joinNames(c.planners) +
                       ")");
    }
    checkPlannerParams(planner, params);
  }
  std::vector<NamedProblem> out;
  std::set<std::string> seen;
  // The problem each spelling names (np4 and np4@1, a file by two paths), and the first
  // spelling of it: a campaign runs each problem once.
  std::map<std::string, std::string> spellings;
  const auto once = [&spellings](const std::string& identity, const std::string& name) {
    const auto [it, fresh] = spellings.emplace(identity, name);
    if (fresh) return;
    if (it->second == name) throw BenchError("problem '" + printable(name) + "' is listed twice");
    throw BenchError("problems '" + printable(it->second) + "' and '" + printable(name) +
                     "' are the same problem, listed twice (list it once)");
  };
  std::size_t robotProblems = 0;
  for (const auto& name : c.problems) {
    if (auto robot = robotProblem(name, c)) {
      once("robot " + robot->name, name);
      if (!seen.insert(robot->name).second) {
        throw BenchError("problem '" + robot->name + "' is listed twice");
      }
      out.push_back(std::move(*robot));
      ++robotProblems;
      continue;
    }
    NamedProblem np;
    np.name = problemName(name);
    Problem problem;
    if (looksLikeFile(name)) {
      problem = loadProblem(name);
      std::error_code ec;
      const auto canonical = std::filesystem::weakly_canonical(name, ec);
      once("file " + (ec ? name : canonical.string()), name);
    } else if (const auto parsed = parseGeneratedName(name)) {
      if (parsed->dimension < 2) {
        throw BenchError("problem '" + name + "': the dimension must be at least 2");
      }
      once(parsed->type + std::to_string(parsed->dimension) + "@" + std::to_string(parsed->seed),
           name);
      problem = makeProblem(parsed->type, parsed->dimension, parsed->seed);
    } else {
      throw BenchError("unknown problem '" + name +
                       "' (valid: npN, rrN, rr-pdtN for a dimension N >= 2, optionally "
                       "followed by @SEED, e.g. np4, rr8@3, rr-pdt16; a problem JSON file; "
                       "mbm:panda/FAMILY, mbm:baxter/FAMILY; or ROBOT:FOLDER of MoveIt "
                       "scene/request pairs, ROBOT one of panda, baxter, two-pandas)");
    }
    if (!seen.insert(np.name).second) {
      throw BenchError("problem '" + np.name + "' is listed twice");
    }
    if (c.time) {
      np.timeLimit = *c.time;
    } else if (const auto budget = paperBudget(problem)) {
      np.timeLimit = *budget;
    } else if (c.maxIterations) {
      np.timeLimit = 1e6;  // iterations only: no wall-clock limit
    } else {
      throw BenchError("problem '" + name +
                       "' has no paper budget (only NP and RR in R^4, R^8, R^16 do): give a time "
                       "budget");
    }
    np.make = [problem = std::move(problem)](std::size_t) {
      ProblemSetup setup = makeSetup(problem);
      Instance instance;
      instance.si = setup.si;
      instance.pdef = setup.pdef;
      instance.validate = [problem](const std::vector<std::vector<double>>& path) {
        const PathCheck check = validatePath(problem, path);
        return check.valid ? std::string() : check.reason;
      };
      return instance;
    };
    out.push_back(std::move(np));
  }
  if (c.meshCheck && robotProblems == 0) {
    throw BenchError("mesh_check applies to robot problems, and the campaign has none");
  }
  if (c.goalAsPose && robotProblems == 0) {
    throw BenchError(
        "goal_as_pose (--goal-as-pose) applies to robot problems, and the campaign "
        "has none");
  }
  return out;
}

std::string problemName(const std::string& spec) {
  // ROBOT:FOLDER -> ROBOT-<folder name>
  for (const char* robot : {"panda:", "baxter:", "two-pandas:"}) {
    const std::string prefix = robot;
    if (spec.rfind(prefix, 0) == 0) {
      std::filesystem::path folder = spec.substr(prefix.size());
      if (folder.filename().empty()) folder = folder.parent_path();
      return prefix.substr(0, prefix.size() - 1) + "-" + folder.filename().string();
    }
  }
  if (spec.rfind("mbm:", 0) != 0 && looksLikeFile(spec)) {
    return std::filesystem::path(spec).stem().string();
  }
  std::string name = spec;
  std::replace(name.begin(), name.end(), '/', '-');
  std::replace(name.begin(), name.end(), ':', '-');
  return name;
}

std::vector<RunKey> runList(const BenchConfig& c) {
  std::vector<RunKey> keys;
  for (std::size_t p = 0; p < c.problems.size(); ++p) {
    const std::string name = problemName(c.problems[p]);
    for (std::size_t r = 0; r < c.runs; ++r) {
      std::vector<std::string> order = c.planners;
      // A portable shuffle (Fisher-Yates on mt19937_64), seeded by campaign, problem and run.
      std::mt19937_64 rng(static_cast<std::uint64_t>(c.seed) * 1000003ULL + p * 7919ULL + r);
      for (std::size_t i = order.size(); i > 1; --i) {
        const std::size_t k = static_cast<std::size_t>(rng() % i);
        std::swap(order[i - 1], order[k]);
      }
      for (auto& planner : order) keys.push_back({name, std::move(planner), r});
    }
  }
  return keys;
}

}  // namespace jitstar::bench
