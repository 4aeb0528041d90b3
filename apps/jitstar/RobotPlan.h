// jitstar plan --robot ...: planning for a robot (URDF or preset) in a MoveIt scene.
#pragma once

#include <CLI/CLI.hpp>
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "jitstar/Plan.h"
#include "jitstar/Trajectory.h"

namespace jitstar::cli {

struct RobotPlanOptions {
  std::string robot;  ///< URDF file, or a preset: panda, baxter, two-pandas
  std::string srdf;
  std::string scene;
  std::string request;
  double resolution{0.03};
  std::string motionCheck{"certified"};   ///< --motion-check
  std::string view;                       ///< --view FILE.html (registered by the plan command)
  bool motionPerformance{true};           ///< off: --no-motion-performance
  bool allowUnspherized{false};           ///< --allow-unspherized (UrdfLoadOptions)
  std::vector<std::string> packagePath;   ///< --package-path (UrdfLoadOptions)
  bool goalAsPose{false};                 ///< --goal-as-pose (bench::RobotPlanOptions::goalAsPose)
  bool meshCheck{false};                  ///< --mesh-check (bench::PlanOptions::meshCheck)
  double meshStep{0.002};                 ///< --mesh-step
  std::string meshUrdf;                   ///< --mesh-urdf
  std::string trajectory;                 ///< --trajectory FILE.yaml (moveit_msgs/RobotTrajectory)
  std::string jointLimits;                ///< --joint-limits joint_limits.yaml
  std::optional<double> velocityScaling;  ///< --velocity-scaling
  std::optional<double> accelerationScaling;  ///< --acceleration-scaling
  bool given() const { return !robot.empty(); }
};

/** Adds --robot, --srdf, --scene, --request, --resolution, --no-motion-performance,
 *  --allow-unspherized, --package-path, --goal-as-pose, --mesh-check, --mesh-step, --mesh-urdf,
 *  --trajectory, --joint-limits, --velocity-scaling, --acceleration-scaling; returns the
 *  --robot option. */
CLI::Option* addRobotPlanOptions(CLI::App& app, RobotPlanOptions& o);
/** Before planning, with --trajectory: the limits file and the scaling factors are read
 *  and checked against the robot's joints; throws UsageError naming the fault. */
void checkTrajectoryOptions(const RobotPlanOptions& o);
/** Prints the summary of a robot plan, writes its result JSON to out (unless empty) and
 *  the view; returns the exit status. */
int reportRobotPlan(const RobotPlanOptions& o, const std::string& planner,
                    const bench::PlanResult& result, const std::string& out);

}  // namespace jitstar::cli
