// jitstar plan --robot ...: planning for a robot (URDF or preset) in a MoveIt scene.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace jitstar::cli {

struct RobotPlanOptions {
  std::string robot;  ///< URDF file, or a preset: panda, baxter, two-pandas
  std::string srdf;
  std::string scene;
  std::string request;
  double resolution{0.03};
  std::string view;              ///< --view FILE.html (registered by the plan command)
  bool motionPerformance{true};  ///< off: --no-motion-performance
  bool allowUnspherized{false};  ///< --allow-unspherized (UrdfLoadOptions)
  bool goalAsPose{false};        ///< --goal-as-pose (bench::RobotPlanOptions::goalAsPose)
  bool given() const { return !robot.empty(); }
};

/** What the plan command decided before handing over. */
struct RobotRunSettings {
  std::string planner;
  std::uint32_t seed{1};
  double timeLimit{0.3};
  std::optional<std::uint64_t> maxIterations;
  std::string out;
  std::vector<std::pair<std::string, std::string>> params;  ///< --param name=value
};

/** Adds --robot, --srdf, --scene, --request, --resolution, --no-motion-performance,
 *  --allow-unspherized, --goal-as-pose; returns the --robot option. */
CLI::Option* addRobotPlanOptions(CLI::App& app, RobotPlanOptions& o);
/** Plans, prints a summary, writes the result JSON. Bad input throws UsageError. */
int runRobotPlan(const RobotPlanOptions& o, const RobotRunSettings& run);

}  // namespace jitstar::cli
