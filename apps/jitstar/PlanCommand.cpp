// jitstar plan: solve one problem with one planner, print a summary, optionally write
// the result as JSON.
#include <ompl/base/Planner.h>
#include <ompl/base/PlannerData.h>
#include <ompl/util/Console.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <iomanip>
#include <iostream>
#include <limits>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "Commands.h"
#include "Messages.h"
#include "OptionNames.h"
#include "RobotPlan.h"
#include "RunSummary.h"
#include "StopOptions.h"
#include "jitstar/Files.h"
#include "jitstar/JITstar.h"
#include "jitstar/Plan.h"
#include "jitstar/Planners.h"
#include "jitstar/Problem.h"
#include "jitstar/Robot.h"
#include "jitstar/Run.h"
#include "jitstar/View.h"

namespace ob = ompl::base;

namespace jitstar::cli {
namespace {

struct PlanOptions {
  std::string problemFile;
  std::string type{"np"};
  std::int64_t dimension{4};
  std::string seedText{"1"};
  std::string planner{kDefaultPlanner};
  double time{0.3};
  std::int64_t maxIterations{0};
  std::string out;
  bool verbose{false};
  std::vector<std::string> paramTexts;  ///< --param name=value, repeated
  RobotPlanOptions robot;               ///< --robot ...: a robot in a MoveIt scene instead
  StopOptions stop;
  // Set after parsing.
  bool timeGiven{false};
  bool plannerGiven{false};
  bool iterationsGiven{false};
};

template <typename T>
std::string countString(const std::optional<T>& v) {
  return v ? std::to_string(*v) : std::string("n/a");
}

void printSummary(std::ostream& os, const Problem& problem, const PlanOptions& o,
                  std::uint32_t seed, double timeLimit, const bench::RunRecord& r) {
  os << std::setprecision(6);
  os << "problem:          " << printable(problem.type) << " in R^" << problem.dimension();
  if (problem.seed) os << " (seed " << *problem.seed << ")";
  os << ", " << problem.boxes.size() << " boxes\n";
  os << "planner:          " << o.planner << " (seed " << seed << "), time limit " << timeLimit
     << " s";
  if (o.iterationsGiven) os << ", at most " << o.maxIterations << " iterations";
  os << "\n";
  printOutcome(os, r);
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
  } else if (r.approximate) {
    os << "path:             " << r.path.size() << " waypoints, approximate (not a solution)\n";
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

/** The robot's URDF file, unless --robot names a preset. */
bool robotIsFile(const RobotPlanOptions& o) { return o.given() && !RobotModel::isPreset(o.robot); }

/** Output files are checked before any planning: each can be written (jitstar/Files.h:
 *  checkOutputFile), none is an input file or another output. */
void checkOutputs(const CLI::App& app, const PlanOptions& o) {
  requireNonEmpty(app, "--out", o.out);
  requireNonEmpty(app, "--view", o.robot.view);
  requireNonEmpty(app, "--trajectory", o.robot.trajectory);
  requireNonEmpty(app, "--joint-limits", o.robot.jointLimits);
  const std::vector<std::pair<const char*, std::string>> inputs = {
      {"--joint-limits", o.robot.jointLimits},
      {"--problem", o.problemFile},
      {"--robot", robotIsFile(o.robot) ? o.robot.robot : std::string()},
      {"--srdf", o.robot.srdf},
      {"--scene", o.robot.scene},
      {"--request", o.robot.request}};
  const std::vector<std::pair<const char*, std::string>> outputs = {
      {"--out", o.out}, {"--view", o.robot.view}, {"--trajectory", o.robot.trajectory}};
  for (const auto& [option, path] : outputs) {
    if (path.empty()) continue;
    for (const auto& [input, inputPath] : inputs) {
      if (!inputPath.empty() && sameFile(path, inputPath)) {
        throw UsageError(std::string(option) + " '" + printable(path) + "' is the " + input +
                         " file: refusing to overwrite an input");
      }
    }
    checkOutputFile(path, option);
  }
  for (std::size_t i = 0; i < outputs.size(); ++i) {
    for (std::size_t j = i + 1; j < outputs.size(); ++j) {
      const std::string& a = outputs[i].second;
      if (!a.empty() && !outputs[j].second.empty() && sameFile(a, outputs[j].second)) {
        throw UsageError(std::string(outputs[i].first) + " and " + outputs[j].first +
                         " name the same file '" + printable(a) + "'");
      }
    }
  }
}

int runPlan(const CLI::App& app, PlanOptions& o) {
  if (o.verbose) ompl::msg::setLogLevel(ompl::msg::LOG_INFO);
  // OMPL's and urdfdom's messages go to the verbose output, not before the error line.
  routeLibraryMessages(o.verbose);
  checkOutputs(app, o);
  checkTrajectoryOptions(o.robot);
  bench::PlanOptions plan;
  plan.problemFile = o.problemFile;
  plan.type = o.type;
  plan.dimension = o.dimension;
  plan.robot = o.robot.robot;
  plan.srdf = o.robot.srdf;
  plan.scene = o.robot.scene;
  plan.request = o.robot.request;
  plan.resolution = o.robot.resolution;
  plan.motionPerformance = o.robot.motionPerformance;
  plan.allowUnspherized = o.robot.allowUnspherized;
  plan.packagePath = o.robot.packagePath;
  plan.goalAsPose = o.robot.goalAsPose;
  plan.meshCheck = o.robot.meshCheck;
  if (o.robot.meshCheck) plan.meshCheckStep = o.robot.meshStep;  // --mesh-step needs it
  plan.meshUrdf = o.robot.meshUrdf;
  plan.motionCheck = o.robot.motionCheck;
  plan.seed = o.seedText;
  // Without --planner a robot request's planner_id may choose (bench::plan).
  plan.planner = o.plannerGiven ? o.planner : std::string();
  if (o.timeGiven) plan.time = o.time;
  if (o.iterationsGiven) plan.maxIterations = o.maxIterations;
  plan.params = o.paramTexts;
  if (const auto stop = o.stop.stopGiven()) plan.stop = *stop;
  plan.costThreshold = o.stop.thresholdGiven();
  plan.convergeFraction = o.stop.fractionGiven();
  plan.convergeWindow = o.stop.windowGiven();

  const std::string& view = o.robot.view;
  bench::PlanHooks hooks;
  hooks.checked = [&](const Problem& problem) {
    if (view.empty()) return;
    if (!o.robot.given() && !problemViewSupports(problem.dimension())) {
      throw UsageError("--view shows robots and problems in R^2 and R^3; this problem is in R^" +
                       std::to_string(problem.dimension()));
    }
    try {
      checkThreeModule();
    } catch (const ViewError& e) {
      throw UsageError(std::string("--view: ") + e.what());
    }
  };
  hooks.warn = [](const std::string& w) { std::cerr << "warning: " << w << "\n"; };
  PlannerTrees trees;
  if (!view.empty() && !o.robot.given()) {
    hooks.inspect = [&trees](const ob::Planner& planner) {
      ob::PlannerData data(planner.getSpaceInformation());
      planner.getPlannerData(data);
      trees = plannerTrees(data);
    };
  }
  bench::PlanResult result;
  try {
    result = bench::plan(plan, hooks);
  } catch (const bench::PlanError& e) {
    throw UsageError(cliMessage(e));
  }
  o.planner = result.record.planner;  // as chosen
  if (o.robot.given()) return reportRobotPlan(o.robot, o.planner, result, o.out);

  const Problem& problem = result.problem;
  const bench::RunRecord& r = result.record;
  printSummary(std::cout, problem, o, result.seed, result.timeLimit, r);
  if (!o.out.empty()) writeFileAtomically(o.out, formatJson(result.json));
  if (!view.empty()) {
    ProblemViewOptions options;
    options.title = o.planner + " on " + problem.type + " in R^" +
                    std::to_string(problem.dimension()) + " (seed " + std::to_string(result.seed) +
                    ")";
    // A rejected path is not shown as the plan.
    const std::vector<std::vector<double>> none;
    writeProblemView(problem, bench::solved(r) ? r.path : none, trees, view, options);
  }
  return planExitStatus(std::cerr, r);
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
  addRobotPlanOptions(*app, opts->robot)->excludes(problemOpt)->excludes(typeOpt)->excludes(dimOpt);
  auto* plannerOpt = app->add_option(
      "--planner", opts->planner,
      "Planner name (default: a robot request's planner_id when it names one of ours, else "
      "JITstar)");
  auto* timeOpt = app->add_option("--time", opts->time, "Time limit in seconds (default 0.3)");
  auto* iterOpt = app->add_option("--max-iterations", opts->maxIterations,
                                  "Stop after this many planner iterations (termination checks)");
  app->add_option(
      "--seed", opts->seedText,
      "Seed of the run (OMPL RNG and planner) and of generated problems (default 1; 0 = "
      "unseeded)");
  app->add_option("--out", opts->out, "Write the result as JSON to this file");
  app->add_option("--view", opts->robot.view,
                  "Write a self-contained HTML page with a 3-D view of the plan (robots; "
                  "problems in R^2 and R^3 with the planner's final trees)");
  app->add_option("--param", opts->paramTexts,
                  "Set a planner parameter, NAME=VALUE (repeatable; the planner's "
                  "parameters, e.g. batch_size=200 for JITstar)")
      ->expected(1)
      ->multi_option_policy(CLI::MultiOptionPolicy::TakeAll);
  addStopOptions(*app, opts->stop);
  app->add_flag("--verbose", opts->verbose,
                "Show OMPL's and urdfdom's messages (warnings and errors included), one line "
                "each");

  Command cmd;
  cmd.app = app;
  cmd.run = [opts, app, timeOpt, iterOpt, plannerOpt]() {
    opts->timeGiven = timeOpt->count() > 0;
    opts->plannerGiven = plannerOpt->count() > 0;
    opts->iterationsGiven = iterOpt->count() > 0;
    return runPlan(*app, *opts);
  };
  return cmd;
}

}  // namespace jitstar::cli
