// Self-contained HTML views of plans, rendered in 3-D with three.js: a robot path in its
// MoveIt scene (the scene's boxes, cylinders and spheres, the robot's collision spheres per
// link at each waypoint, an animation of the path with play/pause and a slider, each arm's
// end-effector trace) and an abstract problem in R^2 or R^3 (the bounds, the boxes, the
// path and the planner's final forward and reverse trees). Both have an orbit camera.
//
// A page needs nothing beyond itself: three.js (the ES module build of the npm package
// pinned in web/package.json) and the data are inlined when the page is written. The
// module is read from $JITSTAR_WEB_DIR/node_modules/three/build/three.module.min.js, or
// else from the web/ folder of the source tree the library was built from (`npm ci` there
// installs it; scripts/deps.sh does).
#pragma once

#include <ompl/base/PlannerData.h>

#include <Eigen/Core>
#include <array>
#include <cstddef>
#include <stdexcept>
#include <string>
#include <vector>

#include "jitstar/Problem.h"
#include "jitstar/Robot.h"
#include "jitstar/Scene.h"

namespace jitstar {

/** Thrown for a path the view cannot show, a missing three.js or a file it cannot write;
 *  what() says why. */
class ViewError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/** The three.js module file the views inline (it need not exist). */
std::string threeModulePath();
/** Checks that threeModulePath() is a readable three.js module build the views can inline
 *  (one file with a final `export{...}` and no imports); throws ViewError naming the file
 *  and how to install it. Cheap after the first call. */
void checkThreeModule();

struct PathViewOptions {
  std::string title{"JIT* robot path"};
  /** Joint-space step (radians) of the end-effector trace and the animation frames. */
  double traceStep{0.05};
  /** At most this many animation frames (the waypoints are always frames). */
  std::size_t maxFrames{200};
};

/** The HTML text of the view. The path is a list of robot states (robot.dof() values
 *  each, at least one). Throws ViewError for an empty path, a state of the wrong size or
 *  a non-finite value, bad options, or a missing three.js. */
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

/** The edges of a planner's final trees, as pairs of points (parent, child). */
struct PlannerTrees {
  using Edge = std::array<std::vector<double>, 2>;
  std::vector<Edge> forward;  ///< the tree from the start
  std::vector<Edge> reverse;  ///< the tree from the goal
  std::vector<Edge> other;    ///< edges of a planner that does not say which tree
};

/** The trees of getPlannerData's result: JIT*'s edges say their tree (JITstar::TreeEdge),
 *  OMPL's RRTConnect tags its vertices 1 (start tree) and 2 (goal tree) and stores its goal
 *  tree's edges child -> parent (turned around here); the edge it adds between its trees
 *  repeats one of their edges and is left out, as are edges between two copies of one state.
 *  Other planners' edges go to `other`. States
 *  must be real vectors, and still held by the planner (or data.decoupleFromPlanner()). */
PlannerTrees plannerTrees(const ompl::base::PlannerData& data);

struct ProblemViewOptions {
  std::string title{"JIT* plan"};
  std::size_t maxFrames{200};  ///< animation frames along the path
};

/** Problems the view can show: R^2 and R^3. */
bool problemViewSupports(std::size_t dimension);

/** The HTML text of an abstract problem's view; path may be empty (no solution). Throws
 *  ViewError for a problem outside R^2 and R^3, a waypoint or tree point of the wrong size
 *  or a non-finite value, or a missing three.js. */
std::string problemViewHtml(const Problem& problem, const std::vector<std::vector<double>>& path,
                            const PlannerTrees& trees, const ProblemViewOptions& options = {});

/** Writes problemViewHtml(...) to htmlFile atomically. */
void writeProblemView(const Problem& problem, const std::vector<std::vector<double>>& path,
                      const PlannerTrees& trees, const std::string& htmlFile,
                      const ProblemViewOptions& options = {});

}  // namespace jitstar
