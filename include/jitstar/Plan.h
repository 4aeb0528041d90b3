// One plan as `jitstar plan` makes it, for the CLI and the Python module alike: the
// options checked in one place (PlanError names them by field name, and each caller
// spells them its way: the CLI as flags, Python as keywords), the run on an
// abstract problem or a robot in a MoveIt scene, and the result JSON that
// `jitstar plan --out` writes. Also the checked inputs of `jitstar problem`.
#pragma once

#include <ompl/base/Planner.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include "jitstar/DangerField.h"
#include "jitstar/MeshCheck.h"
#include "jitstar/Problem.h"
#include "jitstar/Robot.h"
#include "jitstar/RobotRun.h"
#include "jitstar/Run.h"
#include "jitstar/Scene.h"

namespace jitstar::bench {

/** Bad input of a plan or problem, in the library's own terms: field() names the option at
 *  fault as the library does, PlanOptions' member in snake case ("scene", "motion_check",
 *  "max_iterations", "dimension", "params"; empty for an error about no single option),
 *  and the message names options by those names. what() is the message with the names as
 *  they are ("robot needs scene"); message(spell) spells each as a caller does: the CLI
 *  by its flags ("--robot needs --scene"), the Python module by its keywords. */
class PlanError : public std::runtime_error {
 public:
  /** A piece of a message: text as it is, or an option's field name (option()). */
  struct Part {
    Part(std::string text) : text(std::move(text)) {}
    Part(const char* text) : text(text) {}
    std::string text;
    bool isOption{false};
  };
  static Part option(std::string field) {
    Part p(std::move(field));
    p.isOption = true;
    return p;
  }

  /** About no single option: the message as it is. */
  explicit PlanError(const std::string& message) : PlanError("", std::vector<Part>{message}) {}
  /** About `field`: the field's name, a space, then `rest` ("must be at least 2"). */
  PlanError(const std::string& field, const std::string& rest)
      : PlanError(field, std::vector<Part>{option(field), " " + rest}) {}
  /** About `field`, the message made of parts. */
  PlanError(std::string field, std::vector<Part> parts)
      : std::runtime_error(spelled(parts, [](const std::string& name) { return name; })),
        field_(std::move(field)),
        parts_(std::move(parts)) {}

  const std::string& field() const { return field_; }
  /** The message with each option named spell(field name). */
  std::string message(const std::function<std::string(const std::string&)>& spell) const {
    return spelled(parts_, spell);
  }

 private:
  static std::string spelled(const std::vector<Part>& parts,
                             const std::function<std::string(const std::string&)>& spell) {
    std::string text;
    for (const Part& p : parts) text += p.isOption ? spell(p.text) : p.text;
    return text;
  }
  std::string field_;
  std::vector<Part> parts_;
};

/** Time limit when only an iteration budget is given: large, so that runs are repeatable;
 *  also the largest time limit (OMPL's clock overflows beyond about 7e9 s). */
constexpr double kIterationsOnlyTimeLimit = 1e6;

/** A number for messages: the shortest text that reads back as the same double, so that
 *  a value just over a limit never prints as the limit itself. */
inline std::string formatNumber(double v) {
  int digits = 17;
  char buffer[32];
  for (int precision = 1; precision <= 17; ++precision) {
    std::snprintf(buffer, sizeof buffer, "%.*g", precision, v);
    if (std::strtod(buffer, nullptr) == v) {
      digits = precision;
      break;
    }
  }
  // Whole numbers below 10^15 in full (100, not 1e+02).
  if (std::abs(v) >= 1.0 && std::abs(v) < 1e15) {
    const int whole = static_cast<int>(std::floor(std::log10(std::abs(v)))) + 1;
    digits = std::max(digits, whole);
  }
  std::snprintf(buffer, sizeof buffer, "%.*g", digits, v);
  return buffer;
}

/** The most attempts one plan may make. */
constexpr std::int64_t kMaxPlanAttempts = 1000;

/** Parses a seed: decimal digits only, at most max; throws PlanError about "seed". */
std::uint64_t parseSeed(const std::string& text, std::uint64_t max);

/** `jitstar problem`: a generated problem of a type ("np", "rr", "rr-pdt") in R^dimension
 *  (at least 2) with a seed as parseSeed reads it (64 bits). Throws PlanError or
 *  ProblemError. */
Problem generateProblem(const std::string& type, std::int64_t dimension, const std::string& seed);

/** What `jitstar plan` is given. */
struct PlanOptions {
  // An abstract problem: a problem file, a problem given as a value, or a generated one.
  std::string problemFile;
  std::optional<Problem> problem;
  std::string type{"np"};
  std::int64_t dimension{4};
  // Or a robot (a URDF file or a preset) in a MoveIt scene, with a MoveIt request.
  std::string robot;
  std::string srdf;
  std::string scene;
  std::string request;
  double resolution{0.03};  ///< joint-space checking resolution (rad)
  /** "certified" (motions proven free, the default) or "resolution" (MotionCheckMode). */
  std::string motionCheck{"certified"};
  bool motionPerformance{true};
  bool allowUnspherized{false};
  /** Package folders for a URDF's `package://` mesh names (UrdfLoadOptions::packagePath). */
  std::vector<std::string> packagePath;
  bool goalAsPose{false};  ///< plan to the pose of the request's joint goal (RobotPlanOptions)
  /** Checks the returned path against the robot's original collision geometry
   *  (MeshCheck.h, --mesh-check): the result's mesh_check. */
  bool meshCheck{false};
  /** rad, positive and at most 0.5 (--mesh-step); default 0.002. Only with meshCheck. */
  std::optional<double> meshCheckStep;
  /** The URDF whose collision geometry is checked (--mesh-urdf); empty: the robot's own
   *  URDF, for a preset its original mesh URDF (meshGeometryUrdf). */
  std::string meshUrdf;
  // Both.
  std::string seed{"1"};  ///< as text (decimal digits, at most 2^32 - 1; 0: unseeded)
  /** The planner; empty: a robot request's planner_id when it names one of ours (a
   *  planner name or a MoveIt id such as RRTConnectkConfigDefault), else JITstar (with a
   *  warning when planner_id names a planner we do not have). A planner given here wins
   *  over planner_id. */
  std::string planner;
  /** Seconds; default: a robot request's allowed_planning_time, else 0.3. */
  std::optional<double> time;
  std::optional<std::int64_t> maxIterations;  ///< at least 1
  /** Seeded attempts sharing the budget (1 to kMaxPlanAttempts); default: a robot
   *  request's num_planning_attempts, else 1. */
  std::optional<std::int64_t> attempts;
  std::vector<std::string> params;         ///< planner parameters as NAME=VALUE, in order
  std::string stop{"budget"};              ///< a stop rule's name (StopRule, Run.h)
  std::optional<double> costThreshold;     ///< stop at a solution this short
  std::optional<double> convergeFraction;  ///< StopRule::Converged (default 0.01)
  std::optional<double> convergeWindow;    ///< StopRule::Converged (default 0.1)
  bool robotGiven() const { return !robot.empty(); }
};

/** Where a caller takes part in a plan. */
struct PlanHooks {
  /** After the options, the problem, the planner and its parameters are checked, before
   *  robots are loaded or anything is planned (the CLI checks its view there). */
  std::function<void(const Problem& problem)> checked;
  /** Warnings about the robot's model (links without collision spheres, ...). */
  std::function<void(const std::string& warning)> warn;
  /** Abstract problems: called on the planner after the run (RunRequest::inspect). */
  std::function<void(const ompl::base::Planner& planner)> inspect;
  /** Asked along with the time limit: true ends the run as at its limit
   *  (RunRequest::interrupted). */
  std::function<bool()> interrupted;
};

/** A robot plan's models, for summaries and views. */
struct RobotPlanDetails {
  RobotModel robot;  ///< as loaded
  Scene scene;
  RobotInstance instance;
  RobotRun run;
  /** --mesh-check: the geometry's URDF, and the check of the returned path (none without
   *  a path). */
  std::string meshUrdf;
  std::shared_ptr<const std::vector<LinkGeometry>> meshGeometry;
  std::optional<MeshPathCheck> meshCheck;
};

/** What a plan did. */
struct PlanResult {
  std::uint32_t seed{1};
  double timeLimit{0.3};  ///< the whole plan's budget (shared by its attempts)
  /** Where the budget came from: "option" (--time), "iterations" (an iteration limit
   *  alone), "allowed_planning_time" (the request's), "default". */
  std::string timeSource{"default"};
  /** Where the planner came from: "option", "planner_id" (the request's), "default". */
  std::string plannerSource{"default"};
  /** The request's num_planning_attempts (1 without it): seeded attempts that share the
   *  budget; record is the best, attemptRecords all of them (robots). */
  unsigned attempts{1};
  std::vector<RunRecord> attemptRecords;
  StopCriteria stop;
  std::optional<std::uint64_t> maxIterations;
  Problem problem;  ///< the abstract problem (for robots the default problem, unused)
  RunRecord record;
  std::optional<RobotPlanDetails> robot;  ///< set for robots
  /** The result as `jitstar plan --out` writes it. */
  nlohmann::ordered_json json;
};

/** Checks the options, plans and assembles the result. Bad input throws PlanError (and
 *  ProblemError, FileError or BenchError from the loaders and the parameter check) before
 *  anything is planned. Sets OMPL's global seed (unless the seed is 0). */
PlanResult plan(const PlanOptions& options, const PlanHooks& hooks = {});

}  // namespace jitstar::bench
