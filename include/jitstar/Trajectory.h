// Timed trajectories along a planned joint-space path: the path's corners blended by
// circular arcs (at most a given deviation from the path), then the time-optimal timing
// along it under per-joint velocity and acceleration limits, sampled at a fixed period
// and written as a MoveIt moveit_msgs/RobotTrajectory. Also the limits: velocities from
// the robot model, accelerations from a MoveIt joint_limits.yaml or a default.
#pragma once

#include <Eigen/Core>
#include <functional>
#include <optional>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace jitstar {

class RobotModel;

/** Bad input of a trajectory (path, limits, options, limits file); what() names it. */
class TrajectoryError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

/** Acceleration limit of a joint that the limits file gives none (rad/s^2, or m/s^2 for a
 *  prismatic joint): MoveIt's time parameterisation's default. */
constexpr double kDefaultMaxAcceleration = 1.0;
/** Largest distance (joint space, Euclidean, rad) of a blended trajectory from the
 *  piecewise-linear path: the corners' circular blends stay this close to it. */
constexpr double kDefaultMaxDeviation = 0.01;
/** Time between two samples of a trajectory (s). */
constexpr double kDefaultSamplePeriod = 0.01;

/** A MoveIt joint_limits.yaml: {joint_limits: {JOINT: {has_velocity_limits,
 *  max_velocity, has_acceleration_limits, max_acceleration, ...}},
 *  default_velocity_scaling_factor?, default_acceleration_scaling_factor?}. A limit is
 *  read only where its has_*_limits is true. Position, jerk and effort limits
 *  (has_position_limits, min_position, max_position, has_jerk_limits, max_jerk,
 *  has_effort_limits, max_effort, angle_wraps) are accepted and not used; any other key is
 *  an error naming it. */
struct JointLimitsFile {
  struct Joint {
    std::string name;
    std::optional<double> maxVelocity;
    std::optional<double> maxAcceleration;
  };
  std::string source;  ///< the file, for messages
  std::vector<Joint> joints;
  std::optional<double> defaultVelocityScaling;
  std::optional<double> defaultAccelerationScaling;
};

/** Reads a limits file (regular files up to kMaxInputFileBytes). Throws TrajectoryError
 *  naming the file and the key for a value that is not a positive finite number (a
 *  scaling factor: in (0, 1]), a key given twice, or an unknown key. */
JointLimitsFile loadJointLimits(const std::string& path);
/** The same from text; source names it in messages. */
JointLimitsFile parseJointLimits(const std::string& text, const std::string& source);

/** What the limits need of a robot: the path's coordinates, the model's velocity limits
 *  (0: none given) and the joints a limits file may name. */
struct TrajectoryJoints {
  std::vector<std::string> names;  ///< the path's coordinates, in order
  Eigen::VectorXd velocityLimits;  ///< per name; 0 where the model gives none
  std::function<bool(const std::string&)> hasJoint;
};
/** The planned joints of a robot (RobotModel::jointNames, velocityLimits, hasJoint). */
TrajectoryJoints trajectoryJoints(const RobotModel& robot);

/** Per-joint limits of a trajectory, scaled. */
struct TrajectoryLimits {
  std::vector<std::string> jointNames;
  Eigen::VectorXd maxVelocity;
  Eigen::VectorXd maxAcceleration;
};

/** The limits of each joint: max_velocity from the file where it has one, else the
 *  model's (an error naming the joint when that is not positive); max_acceleration from
 *  the file, else kDefaultMaxAcceleration; each times its scaling factor (given, else the
 *  file's default_*_scaling_factor, else 1; in (0, 1]). A joint the file names that the
 *  robot does not have is an error naming it (the robot's joints that are not planned,
 *  such as fingers, are allowed). */
TrajectoryLimits trajectoryLimits(const TrajectoryJoints& joints, const JointLimitsFile& file = {},
                                  std::optional<double> velocityScaling = std::nullopt,
                                  std::optional<double> accelerationScaling = std::nullopt);

/** How the path's interior waypoints are passed. */
enum class TrajectoryBlending {
  /** At most maxDeviation from the path: waypoints within half of it of the chord that
   *  skips them are dropped (Douglas-Peucker), the corners left are blended by circular
   *  arcs within the other half; time-optimal along the blended path (up to its
   *  discretisation). The default. */
  Blend,
  /** Exactly along the path, at rest at every waypoint: each segment's time-optimal
   *  trapezoidal (or triangular) profile, in closed form. */
  Stop,
};

struct TrajectoryOptions {
  TrajectoryBlending blending{TrajectoryBlending::Blend};
  double maxDeviation{kDefaultMaxDeviation};  ///< Blend: >= 0 (0: at rest at each corner)
  double samplePeriod{kDefaultSamplePeriod};  ///< > 0
  /** Blend: largest step (rad) of the grid along the path on which the timing is found
   *  (each blend and segment has at least a few steps). */
  double pathStep{2e-3};
};

/** A trajectory sampled at time[k] = k * samplePeriod, and a last sample at its duration:
 *  the path's last waypoint exactly, velocities and accelerations zero. The first sample
 *  is the first waypoint with zero velocity. Rows: samples, columns: joints. */
struct Trajectory {
  std::vector<std::string> jointNames;
  std::vector<double> time;
  Eigen::MatrixXd positions;
  Eigen::MatrixXd velocities;
  Eigen::MatrixXd accelerations;
  /** Uniform time stretch (>= 1) applied after the timing so that every sample is within
   *  the limits (the timing meets them on its grid; between grid points on a blend it may
   *  exceed them slightly). */
  double timeStretch{1.0};
  double duration() const { return time.empty() ? 0.0 : time.back(); }
};

/** Times path (waypoints x joints; at least one waypoint, finite) under limits. Repeated
 *  consecutive waypoints are merged; a path that does not move gives a single sample at
 *  time 0. Throws TrajectoryError for a path of the wrong shape or with a value that is
 *  not finite, limits that are not positive finite numbers, and bad options. */
Trajectory timeParameterize(const Eigen::MatrixXd& path, const TrajectoryLimits& limits,
                            const TrajectoryOptions& options = {});

/** A lower bound of the duration of any trajectory at rest at both ends that stays within
 *  deviation of the path (each joint then comes within deviation of each waypoint's value,
 *  in order) under the limits: the largest over the joints of the sum, over the monotone
 *  runs of the joint's waypoint values, of the rest-to-rest time of the run's length less
 *  2 * deviation (a joint is at rest where it turns). */
double trajectoryLowerBound(const Eigen::MatrixXd& path, const TrajectoryLimits& limits,
                            double deviation = 0.0);

/** The largest distance (Euclidean, joint space) of the positions' rows from the polyline
 *  through the path's waypoints. */
double pathDeviation(const Eigen::MatrixXd& path, const Eigen::MatrixXd& positions);

/** The trajectory as a moveit_msgs/RobotTrajectory in YAML: {joint_trajectory:
 *  {joint_names, points: [{positions, velocities, accelerations, time_from_start: {sec,
 *  nanosec}}]}} (numbers as the shortest text that reads back as the same double). */
std::string trajectoryYaml(const Trajectory& trajectory);

}  // namespace jitstar
