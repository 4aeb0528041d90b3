// A self-contained HTML view of a planned robot path: three orthographic projections
// (top x-y, front x-z, side y-z) of the scene primitives, each arm's end-effector trace
// and link polylines at several poses, with a legend and a slider to scrub the path.
// The file needs nothing beyond itself (inline SVG and script, no network).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "jitstar/Robot.h"
#include "jitstar/Scene.h"

namespace jitstar {

/** Thrown for a path the view cannot show or a file it cannot write; what() says why. */
class ViewError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

struct PathViewOptions {
  std::string title{"JIT* robot path"};
  /** Poses drawn as link polylines, evenly spaced along the path's joint-space length:
   *  the start and the goal (solid) and poses - 2 faint ones between (>= 2). */
  std::size_t poses{6};
  /** Joint-space step (radians) of the end-effector trace and the slider frames. */
  double traceStep{0.05};
  /** At most this many slider frames (the trace is never thinned below the waypoints). */
  std::size_t maxFrames{200};
  bool slider{true};
};

/** The HTML text of the view. The path is a list of robot states (robot.dof() values
 *  each, at least one). Throws ViewError for an empty path, a state of the wrong size or
 *  a non-finite value, or bad options. */
std::string pathViewHtml(const RobotModel& robot, const Scene& scene,
                         const std::vector<Eigen::VectorXd>& path,
                         const PathViewOptions& options = {});

/** Writes pathViewHtml(...) to htmlFile atomically (htmlFile.tmp, then renamed). */
void writePathView(const RobotModel& robot, const Scene& scene,
                   const std::vector<Eigen::VectorXd>& path, const std::string& htmlFile,
                   const PathViewOptions& options = {});

/** The same for a path given as rows of robot.dof() numbers (a planner's waypoints). */
void writePathView(const RobotModel& robot, const Scene& scene,
                   const std::vector<std::vector<double>>& path, const std::string& htmlFile,
                   const PathViewOptions& options = {});

}  // namespace jitstar
