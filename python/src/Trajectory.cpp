// jitstar.trajectory: a path timed for execution (jitstar/Trajectory.h), as
// `jitstar plan --trajectory` times it, returned as NumPy arrays.
#include "jitstar/Trajectory.h"

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <optional>
#include <string>
#include <vector>

#include "jitstar/Robot.h"

namespace py = pybind11;

namespace {

/** What the limits need of `robot`: a preset name or a URDF file (with an optional SRDF),
 *  or an object with joint_names, velocity_limits and has_joint (a loaded robot). */
jitstar::TrajectoryJoints robotJoints(const py::object& robot, const std::string& srdf) {
  if (py::isinstance<py::str>(robot)) {
    const std::string name = robot.cast<std::string>();
    jitstar::UrdfLoadOptions load;
    load.allowUnspherized = true;  // collision geometry plays no part in the timing
    const jitstar::RobotModel model = jitstar::RobotModel::isPreset(name)
                                          ? jitstar::RobotModel::preset(name)
                                          : jitstar::RobotModel::fromUrdf(name, srdf, {}, load);
    return jitstar::trajectoryJoints(model);
  }
  if (!py::hasattr(robot, "joint_names") || !py::hasattr(robot, "velocity_limits")) {
    throw std::invalid_argument(
        "robot must be a preset name, a URDF file or a robot with joint_names and "
        "velocity_limits");
  }
  jitstar::TrajectoryJoints joints;
  joints.names = robot.attr("joint_names").cast<std::vector<std::string>>();
  const auto v = robot.attr("velocity_limits").cast<std::vector<double>>();
  joints.velocityLimits =
      Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
  if (py::hasattr(robot, "has_joint")) {
    const py::object hasJoint = robot.attr("has_joint");
    joints.hasJoint = [hasJoint](const std::string& n) { return hasJoint(n).cast<bool>(); };
  }
  return joints;
}

py::array_t<double> toArray(const Eigen::MatrixXd& m) {
  py::array_t<double> out({static_cast<py::ssize_t>(m.rows()), static_cast<py::ssize_t>(m.cols())});
  auto view = out.mutable_unchecked<2>();
  for (Eigen::Index r = 0; r < m.rows(); ++r) {
    for (Eigen::Index c = 0; c < m.cols(); ++c) view(r, c) = m(r, c);
  }
  return out;
}

py::dict trajectory(const py::object& robot, const py::object& path,
                    std::optional<double> velocityScaling,
                    std::optional<double> accelerationScaling,
                    std::optional<std::string> jointLimits, const std::string& blending,
                    double maxDeviation, double samplePeriod, const std::string& srdf) {
  const auto array = py::array_t<double, py::array::c_style | py::array::forcecast>::ensure(path);
  if (!array || array.ndim() != 2) {
    throw std::invalid_argument("path must be an (N, dof) array of waypoints");
  }
  Eigen::MatrixXd waypoints(array.shape(0), array.shape(1));
  const auto view = array.unchecked<2>();
  for (py::ssize_t r = 0; r < array.shape(0); ++r) {
    for (py::ssize_t c = 0; c < array.shape(1); ++c) waypoints(r, c) = view(r, c);
  }
  jitstar::TrajectoryOptions options;
  if (blending == "blend") {
    options.blending = jitstar::TrajectoryBlending::Blend;
  } else if (blending == "stop") {
    options.blending = jitstar::TrajectoryBlending::Stop;
  } else {
    throw std::invalid_argument("blending must be 'blend' or 'stop' (got '" + blending + "')");
  }
  options.maxDeviation = maxDeviation;
  options.samplePeriod = samplePeriod;
  const jitstar::JointLimitsFile file =
      jointLimits ? jitstar::loadJointLimits(*jointLimits) : jitstar::JointLimitsFile{};
  const jitstar::TrajectoryLimits limits = jitstar::trajectoryLimits(
      robotJoints(robot, srdf), file, velocityScaling, accelerationScaling);
  jitstar::Trajectory t;
  {
    py::gil_scoped_release release;
    t = jitstar::timeParameterize(waypoints, limits, options);
  }
  py::dict out;
  out["joint_names"] = t.jointNames;
  out["time"] = py::array_t<double>(static_cast<py::ssize_t>(t.time.size()), t.time.data());
  out["positions"] = toArray(t.positions);
  out["velocities"] = toArray(t.velocities);
  out["accelerations"] = toArray(t.accelerations);
  out["max_velocity"] = py::array_t<double>(limits.maxVelocity.size(), limits.maxVelocity.data());
  out["max_acceleration"] =
      py::array_t<double>(limits.maxAcceleration.size(), limits.maxAcceleration.data());
  out["lower_bound"] = jitstar::trajectoryLowerBound(
      waypoints, limits,
      options.blending == jitstar::TrajectoryBlending::Blend ? options.maxDeviation : 0.0);
  return out;
}

}  // namespace

void bindTrajectory(py::module_& m) {
  m.def("trajectory", &trajectory, py::arg("robot"), py::arg("path"),
        py::arg("velocity_scaling") = py::none(), py::arg("acceleration_scaling") = py::none(),
        py::arg("joint_limits") = py::none(), py::arg("blending") = "blend",
        py::arg("max_deviation") = jitstar::kDefaultMaxDeviation,
        py::arg("sample_period") = jitstar::kDefaultSamplePeriod, py::arg("srdf") = "",
        "Times a path for execution, as `jitstar plan --trajectory`.");
}
