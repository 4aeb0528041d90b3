// A check of robot states and paths against a URDF's original collision geometry (its
// meshes, boxes, cylinders and spheres, RobotGeometry.h) and the scene's primitives, with
// FCL: what the sphere model the planner checks stands in for. Self collisions are checked
// between the links the robot model does not disable (adjacent links, rigidly joined links
// and the SRDF's pairs), and reported apart from scene collisions.
#pragma once

#include <cstddef>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "jitstar/Robot.h"
#include "jitstar/Scene.h"

namespace jitstar {

struct LinkGeometry;

/** What a mesh check is asked to do. */
struct MeshCheckOptions {
  /** States at most this far apart (L2 in joint space, rad) on every segment of a path,
   *  waypoints included. Positive and finite. */
  double step{0.002};
  /** Where the smallest distance between the robot's geometry and the scene (FCL's
   *  distance, 0 in contact) is measured: nowhere, at the path's waypoints, or at every
   *  checked state. A distance costs some 20 times a collision check (the Panda's meshes
   *  against a MotionBenchMaker box scene: about 3 ms a state, the check 0.15 ms). */
  enum class Distance { None, Waypoints, All };
  Distance distance{Distance::None};
  /** Also self collisions between links the robot model does not disable. */
  bool selfCollision{true};
};

/** The first contact a check found. */
struct MeshContact {
  std::size_t state{0};    ///< the index of the checked state along the path
  std::size_t segment{0};  ///< the path segment it is on (0-based)
  double t{0.0};           ///< its parameter on the segment, in [0, 1]
  std::string link;        ///< the robot link in contact
  std::string object;      ///< the scene object's id, or the other link (self collisions)
};

/** What a path check found. */
struct MeshPathCheck {
  double step{0.0};
  std::size_t states{0};                        ///< states checked
  std::size_t collidingStates{0};               ///< of them, with a scene contact
  std::size_t selfCollidingStates{0};           ///< of them, with a self contact (MeshCheckOptions)
  std::optional<MeshContact> firstContact;      ///< the first scene contact
  std::optional<MeshContact> firstSelfContact;  ///< the first self contact
  /** The smallest robot-scene distance (m; 0 in contact) where MeshCheckOptions::distance
   *  asks for it, in a scene with primitives. */
  std::optional<double> minDistance;
  bool valid() const { return collidingStates == 0 && selfCollidingStates == 0; }
};

/** The robot's links with their original collision geometry, in a scene. A geometry
 *  element is given to the model's link of its name; a link the model does not have (by
 *  that name or, for a combined model, as a prefixed name such as left_panda_link1 for
 *  panda_link1) is left out with a warning. Not thread-safe (FCL objects are moved). */
class MeshChecker {
 public:
  MeshChecker(const RobotModel& robot, const std::vector<LinkGeometry>& geometry,
              const Scene& scene);
  ~MeshChecker();
  MeshChecker(const MeshChecker&) = delete;
  MeshChecker& operator=(const MeshChecker&) = delete;

  /** True when a link's geometry touches a scene primitive at q; contact (optional) names
   *  the first pair found (link, object). */
  bool sceneCollision(const Eigen::VectorXd& q, MeshContact* contact = nullptr);
  /** True when two links whose pair the model does not disable touch at q. */
  bool selfCollision(const Eigen::VectorXd& q, MeshContact* contact = nullptr);
  /** The smallest distance between the robot's geometry and the scene at q (0 in contact;
   *  infinity for an empty scene or a robot without geometry). */
  double sceneDistance(const Eigen::VectorXd& q);
  /** Checks every waypoint of the path and states at most options.step apart on every
   *  segment. Throws std::invalid_argument for a step that is not positive and finite,
   *  or a waypoint of the wrong size. */
  MeshPathCheck checkPath(const std::vector<std::vector<double>>& path,
                          const MeshCheckOptions& options = {});
  /** Geometry elements placed on links, and those left out (one warning per link). */
  std::size_t geometryCount() const;
  const std::vector<std::string>& warnings() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/** The URDF whose original collision geometry a preset is checked against (panda and
 *  two-pandas: panda/panda.urdf, baxter: baxter/baxter.urdf in the shared data), or the
 *  name itself when it is not a preset. */
std::string meshGeometryUrdf(const std::string& robot);

}  // namespace jitstar
