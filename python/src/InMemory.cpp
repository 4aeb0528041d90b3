// Robot, Scene and plan_in_memory of the Python module: plans, validity, motion checks and
// kinematics on objects in memory (jitstar/Planning.h), NumPy arrays in and out. Checks
// and plans run with the GIL released; plans one at a time (OMPL's seed is per process),
// checks alongside them.
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>

#include "Bindings.h"
#include "Common.h"
#include "jitstar/Plan.h"
#include "jitstar/Planning.h"
#include "jitstar/Robot.h"
#include "jitstar/Scene.h"

namespace py = pybind11;
using jitstar::Scene;
using jitstar::bench::PlanningRobot;
using namespace jitstar::python;

namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

/** A float64 array of a value (array-like); a ValueError naming `what` otherwise. */
Array toArray(const py::handle& value, const std::string& what) {
  if (value.is_none()) throw InputError(what + " is None");
  Array a = Array::ensure(value);
  if (!a) throw InputError(what + " must be an array of numbers (got " + typeName(value) + ")");
  return a;
}

/** A vector of `size` finite numbers. */
Eigen::VectorXd vectorOf(const py::handle& value, const std::string& what, std::size_t size) {
  const Array a = toArray(value, what);
  if (a.ndim() != 1 || static_cast<std::size_t>(a.shape(0)) != size) {
    std::string shape;
    for (py::ssize_t i = 0; i < a.ndim(); ++i)
      shape += (i ? ", " : "") + std::to_string(a.shape(i));
    throw InputError(what + " must have " + std::to_string(size) + " values (got shape (" + shape +
                     (a.ndim() == 1 ? ",)" : ")") + ")");
  }
  Eigen::VectorXd v(static_cast<Eigen::Index>(size));
  for (std::size_t i = 0; i < size; ++i) {
    v[static_cast<Eigen::Index>(i)] = a.data()[i];
    if (!std::isfinite(v[static_cast<Eigen::Index>(i)])) {
      throw InputError(what + "[" + std::to_string(i) + "] is not finite");
    }
  }
  return v;
}

/** A robot configuration: the robot's dof values, finite. */
Eigen::VectorXd configuration(const PlanningRobot& robot, const py::handle& value,
                              const std::string& what) {
  const Array a = toArray(value, what);
  if (a.ndim() != 1) {
    throw InputError(what + " must be a vector of " + std::to_string(robot.dof()) +
                     " joint values (got an array of " + std::to_string(a.ndim()) + " dimensions)");
  }
  jitstar::bench::checkConfiguration(robot.model(), a.data(), static_cast<std::size_t>(a.shape(0)),
                                     what);
  return Eigen::Map<const Eigen::VectorXd>(a.data(), a.shape(0));
}

Eigen::Isometry3d poseOf(const py::handle& position, const py::handle& orientation,
                         const std::string& what) {
  const Eigen::Vector3d p = vectorOf(position, what + ": position", 3);
  const Eigen::Vector4d q = orientation.is_none()
                                ? Eigen::Vector4d(0, 0, 0, 1)
                                : Eigen::Vector4d(vectorOf(orientation, what + ": orientation", 4));
  return jitstar::scenePose(p, q, what);
}

double numberOf(const py::handle& v, const std::string& what) {
  if (py::isinstance<py::bool_>(v) ||
      !(py::isinstance<py::float_>(v) || py::isinstance<py::int_>(v) ||
        py::hasattr(v, "__float__"))) {
    throw InputError(what + " must be a number (got " + typeName(v) + ")");
  }
  return py::float_(py::reinterpret_borrow<py::object>(v)).cast<double>();
}

/** A scene held by Python: edits take the GIL, checks and plans read a copy. */
struct PyScene {
  std::shared_ptr<Scene> scene = std::make_shared<Scene>();
};

/** The checker of the robot in the scene: the cached one, or one built with the GIL
 *  released from a copy of the scene. */
std::shared_ptr<const jitstar::CollisionChecker> checkerOf(const PlanningRobot& robot,
                                                           const PyScene& s) {
  if (auto cached = robot.cachedChecker(s.scene->version)) return cached;
  const Scene copy = *s.scene;
  const py::gil_scoped_release release;
  return robot.checker(copy);
}

/** A temporary file holding text (urdf_string=, srdf_string=), removed with it. */
class TextFile {
 public:
  TextFile(const std::string& text, const char* suffix) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path();
    std::string name = (dir / "jitstar-XXXXXX").string() + suffix;
    std::vector<char> buffer(name.begin(), name.end());
    buffer.push_back('\0');
    const int fd = mkstemps(buffer.data(), static_cast<int>(std::strlen(suffix)));
    if (fd < 0) throw std::runtime_error("cannot create a temporary file for the robot");
    close(fd);
    path_ = buffer.data();
    std::ofstream(path_, std::ios::binary) << text;
  }
  ~TextFile() { std::remove(path_.c_str()); }
  TextFile(const TextFile&) = delete;
  TextFile& operator=(const TextFile&) = delete;
  const std::string& path() const { return path_; }

 private:
  std::string path_;
};

PlanningRobot makeRobot(const py::object& name, const py::kwargs& kwargs) {
  const Keywords k(
      "Robot", kwargs,
      {"urdf", "srdf", "urdf_string", "srdf_string", "group", "fixed_joints", "allow_unspherized"});
  const int given =
      (name.is_none() ? 0 : 1) + (k.has("urdf") ? 1 : 0) + (k.has("urdf_string") ? 1 : 0);
  if (given != 1) {
    throw InputError("Robot(): give one of a preset name, 'urdf' (a file) or 'urdf_string'");
  }
  if (k.has("srdf") && k.has("srdf_string")) {
    throw InputError("Robot(): 'srdf' excludes 'srdf_string'");
  }
  std::vector<std::pair<std::string, double>> fixed;
  if (k.has("fixed_joints")) {
    const py::object v = k.get("fixed_joints");
    if (!py::isinstance<py::dict>(v))
      k.wrongType("fixed_joints", "a dict of joint names to values");
    for (const auto& [joint, value] : py::reinterpret_borrow<py::dict>(v)) {
      if (!py::isinstance<py::str>(joint)) {
        throw InputError("Robot(): the names in 'fixed_joints' must be str");
      }
      fixed.emplace_back(joint.cast<std::string>(),
                         numberOf(value, "fixed_joints['" + joint.cast<std::string>() + "']"));
    }
  }
  const std::string group = k.text("group").value_or("");
  const bool unspherized = k.flag("allow_unspherized").value_or(false);
  std::optional<TextFile> srdfFile;
  std::string srdf = k.path("srdf").value_or("");
  if (auto text = k.text("srdf_string")) {
    srdfFile.emplace(*text, ".srdf");
    srdf = srdfFile->path();
  }
  if (!name.is_none()) {
    if (!py::isinstance<py::str>(name)) {
      throw InputError("Robot(): the preset name must be a str (got " + typeName(name) + ")");
    }
    const std::string preset = name.cast<std::string>();
    if (!jitstar::RobotModel::isPreset(preset)) {
      std::string names;
      for (const auto& n : jitstar::RobotModel::presetNames())
        names += (names.empty() ? "" : ", ") + n;
      throw InputError("Robot(): unknown preset '" + preset + "' (presets: " + names +
                       "; a URDF file is given as urdf=)");
    }
    const py::gil_scoped_release release;
    return PlanningRobot::load(preset, srdf, group, fixed, unspherized);
  }
  if (auto text = k.text("urdf_string")) {
    const TextFile urdf(*text, ".urdf");
    PlanningRobot loaded = [&] {
      const py::gil_scoped_release release;
      return PlanningRobot::load(urdf.path(), srdf, group, fixed, unspherized);
    }();
    return PlanningRobot(loaded.model(), "urdf_string");
  }
  const std::string urdf = *k.path("urdf");
  const py::gil_scoped_release release;
  return PlanningRobot::load(urdf, srdf, group, fixed, unspherized);
}

py::array_t<double> matrixArray(const Eigen::Isometry3d& t) {
  py::array_t<double> a({4, 4});
  auto v = a.mutable_unchecked<2>();
  for (py::ssize_t r = 0; r < 4; ++r) {
    for (py::ssize_t c = 0; c < 4; ++c) v(r, c) = t.matrix()(r, c);
  }
  return a;
}

/** The options of plan() that plan_in_memory takes, as PlanOptions. */
jitstar::bench::PlanOptions planOptions(const Keywords& k) {
  jitstar::bench::PlanOptions o;
  if (auto v = k.integerText("seed")) o.seed = *v;
  if (auto v = k.number("resolution")) o.resolution = *v;
  if (auto v = k.text("motion_check")) o.motionCheck = *v;
  if (auto v = k.flag("motion_performance")) o.motionPerformance = *v;
  if (auto v = k.flag("goal_as_pose")) o.goalAsPose = *v;
  if (auto v = k.text("planner")) o.planner = *v;
  o.time = k.number("time");
  o.maxIterations = k.integer("max_iterations");
  o.attempts = k.integer("attempts");
  o.params = paramTexts(k);
  if (auto v = k.text("stop")) o.stop = *v;
  o.costThreshold = k.number("cost_threshold");
  o.convergeFraction = k.number("converge_fraction");
  o.convergeWindow = k.number("converge_window");
  return o;
}

/** One pose target from a dict (PoseGoal objects arrive as dicts). */
jitstar::PoseTarget poseTarget(const py::handle& value, const std::string& what) {
  if (!py::isinstance<py::dict>(value)) {
    throw InputError(what + " must be a PoseGoal, a dict or a joint vector (got " +
                     typeName(value) + ")");
  }
  const py::dict d = py::reinterpret_borrow<py::dict>(value);
  static const std::vector<std::string> keys = {"link",
                                                "position",
                                                "orientation",
                                                "position_tolerance",
                                                "orientation_tolerance",
                                                "parameterization"};
  for (const auto& [key, _] : d) {
    const std::string name = py::str(key);
    if (std::find(keys.begin(), keys.end(), name) == keys.end()) {
      throw InputError(what + ": unknown key '" + name +
                       "' (valid: link, position, orientation, position_tolerance, "
                       "orientation_tolerance, parameterization)");
    }
  }
  jitstar::PoseTarget t;
  if (!d.contains("link") || !py::isinstance<py::str>(d["link"])) {
    throw InputError(what + ": 'link' (a str) is required");
  }
  t.link = d["link"].cast<std::string>();
  if (!d.contains("position")) throw InputError(what + ": 'position' is required");
  t.position = vectorOf(d["position"], what + ": position", 3);
  if (d.contains("orientation") && !d["orientation"].is_none()) {
    const Eigen::Vector4d q = vectorOf(d["orientation"], what + ": orientation", 4);
    const double norm = q.norm();
    if (std::abs(norm - 1.0) > 1e-3) {
      throw InputError(what + ": orientation is not a unit quaternion (norm " +
                       std::to_string(norm) + ", tolerance 1e-3)");
    }
    t.orientation = Eigen::Quaterniond(q[3], q[0], q[1], q[2]).normalized();
  }
  if (d.contains("position_tolerance") && !d["position_tolerance"].is_none()) {
    t.positionTolerance = numberOf(d["position_tolerance"], what + ": position_tolerance");
  }
  if (d.contains("orientation_tolerance") && !d["orientation_tolerance"].is_none()) {
    const py::object v = d["orientation_tolerance"];
    if (py::isinstance<py::float_>(v) || py::isinstance<py::int_>(v)) {
      t.orientationTolerance =
          Eigen::Vector3d::Constant(numberOf(v, what + ": orientation_tolerance"));
    } else {
      t.orientationTolerance = vectorOf(v, what + ": orientation_tolerance", 3);
    }
  }
  for (const double tol : {t.positionTolerance, t.orientationTolerance.x(),
                           t.orientationTolerance.y(), t.orientationTolerance.z()}) {
    if (!(std::isfinite(tol) && tol > 0.0)) {
      throw InputError(what + ": the tolerances must be positive and finite");
    }
  }
  if (d.contains("parameterization") && !d["parameterization"].is_none()) {
    const std::string p = py::str(d["parameterization"]);
    if (p == "rotation_vector") {
      t.parameterization = jitstar::OrientationParameterization::RotationVector;
    } else if (p != "xyz_euler_angles") {
      throw InputError(what +
                       ": parameterization must be 'xyz_euler_angles' or "
                       "'rotation_vector' (got '" +
                       p + "')");
    }
  }
  return t;
}

py::dict planInMemory(const PlanningRobot& robot, const py::object& sceneObject,
                      const py::object& start, const py::object& goal, const py::kwargs& kwargs) {
  const Keywords k("plan", kwargs,
                   {"seed", "resolution", "motion_check", "motion_performance", "goal_as_pose",
                    "planner", "time", "max_iterations", "attempts", "params", "stop",
                    "cost_threshold", "converge_fraction", "converge_window"});
  jitstar::bench::PlanOptions o = planOptions(k);
  jitstar::bench::PlanQuery query;
  if (start.is_none()) throw InputError("plan(): 'start' is required with a robot object");
  if (goal.is_none()) throw InputError("plan(): 'goal' is required with 'start'");
  query.start = configuration(robot, start, "start");
  if (py::isinstance<py::dict>(goal)) {
    query.poseGoal.push_back(poseTarget(goal, "goal"));
  } else if ((py::isinstance<py::list>(goal) || py::isinstance<py::tuple>(goal)) &&
             py::len(goal) > 0 && py::isinstance<py::dict>(goal[py::int_(0)])) {
    std::size_t i = 0;
    for (const auto& item : goal) {
      query.poseGoal.push_back(poseTarget(item, "goal[" + std::to_string(i++) + "]"));
    }
  } else {
    query.goal = configuration(robot, goal, "goal");
  }
  Scene scene;
  if (!sceneObject.is_none()) {
    if (!py::isinstance<PyScene>(sceneObject)) {
      throw InputError("plan(): 'scene' must be a jitstar.Scene or a scene file (got " +
                       typeName(sceneObject) + ")");
    }
    scene = *sceneObject.cast<const PyScene&>().scene;
  }
  std::vector<std::string> warnings;
  jitstar::bench::PlanHooks hooks;
  hooks.warn = [&warnings](const std::string& w) { warnings.push_back(w); };
  std::atomic<bool> interrupted{false};
  hooks.interrupted = [&interrupted] { return interrupted.load(std::memory_order_relaxed); };
  jitstar::bench::PlanResult result;
  runInterruptibly(
      [&] {
        // The checker first, outside the lock: checks of other threads need not wait.
        robot.checker(scene);
        const std::lock_guard<std::mutex> lock(gPlanning);
        result = jitstar::bench::planInMemory(robot, scene, query, o, hooks);
      },
      interrupted);
  const py::object warn = py::module_::import("warnings").attr("warn");
  for (const auto& w : warnings) warn(w, py::module_::import("builtins").attr("RuntimeWarning"));
  py::dict out = toPython(result.json);
  if (!out["path"].is_none()) out["path"] = pathArray(result.record.path);
  return out;
}

/** valid(robot, Q): a bool for one configuration, (N,) bools for an (N, dof) array. */
py::object valid(const PyScene& s, const PlanningRobot& robot, const py::object& q) {
  const Array a = toArray(q, "Q");
  const std::size_t dof = robot.dof();
  if (a.ndim() == 1) {
    const Eigen::VectorXd x = configuration(robot, q, "Q");
    const auto checker = checkerOf(robot, s);
    return py::bool_(checker->isValid(x.data()));
  }
  if (a.ndim() != 2 || static_cast<std::size_t>(a.shape(1)) != dof) {
    std::string shape;
    for (py::ssize_t i = 0; i < a.ndim(); ++i)
      shape += (i ? ", " : "") + std::to_string(a.shape(i));
    throw InputError("Q must be an (N, " + std::to_string(dof) + ") array or a vector of " +
                     std::to_string(dof) + " values (got shape (" + shape + "))");
  }
  const auto n = static_cast<std::size_t>(a.shape(0));
  const double* data = a.data();
  for (std::size_t i = 0; i < n * dof; ++i) {
    if (!std::isfinite(data[i])) {
      throw InputError("Q[" + std::to_string(i / dof) + ", " + std::to_string(i % dof) +
                       "] is not finite");
    }
  }
  const auto checker = checkerOf(robot, s);
  py::array_t<bool> out(static_cast<py::ssize_t>(n));
  bool* verdicts = out.mutable_data();
  {
    const py::gil_scoped_release release;
    checker->validMany(data, n, verdicts);
  }
  return std::move(out);
}

}  // namespace

void bindInMemory(py::module_& m) {
  py::class_<PlanningRobot>(m, "Robot", R"doc(A robot loaded once: Robot("panda"), or
Robot(urdf="robot.urdf", srdf="robot.srdf"), or Robot(urdf_string=..., srdf_string=...);
group= an SRDF group to plan, fixed_joints= values of joints that are not planned (fingers),
allow_unspherized=. Caches the collision checker of each scene it is used with.)doc")
      .def(py::init([](const py::object& name, const py::kwargs& kwargs) {
             PlanningRobot robot = makeRobot(name, kwargs);
             // What loading skipped or tolerated, as plan() warns of it for files.
             const py::object warn = py::module_::import("warnings").attr("warn");
             for (const std::string& w : robot.model().warnings()) {
               warn(w, py::module_::import("builtins").attr("RuntimeWarning"));
             }
             return robot;
           }),
           py::arg("name") = py::none())
      .def_property_readonly("dof", &PlanningRobot::dof)
      .def_property_readonly("name", [](const PlanningRobot& r) { return r.model().name(); })
      .def_property_readonly("description", &PlanningRobot::description)
      .def_property_readonly("joint_names",
                             [](const PlanningRobot& r) { return r.model().jointNames(); })
      .def_property_readonly("lower_limits",
                             [](const PlanningRobot& r) {
                               const Eigen::VectorXd& v = r.model().lowerLimits();
                               return py::array_t<double>(v.size(), v.data());
                             })
      .def_property_readonly("upper_limits",
                             [](const PlanningRobot& r) {
                               const Eigen::VectorXd& v = r.model().upperLimits();
                               return py::array_t<double>(v.size(), v.data());
                             })
      .def_property_readonly("links",
                             [](const PlanningRobot& r) {
                               std::vector<std::string> names;
                               for (const auto& l : r.model().links()) names.push_back(l.name);
                               return names;
                             })
      .def_property_readonly("tip_links",
                             [](const PlanningRobot& r) {
                               std::vector<std::string> tips;
                               for (std::size_t a = 0; a < r.model().numArms(); ++a) {
                                 tips.push_back(r.model().arm(a).tipLink);
                               }
                               return tips;
                             })
      .def_property_readonly(
          "velocity_limits",
          [](const PlanningRobot& r) {
            const Eigen::VectorXd v = r.model().velocityLimits();
            return py::array_t<double>(v.size(), v.data());
          },
          "Each joint's velocity limit from the URDF (joint_names order).")
      .def(
          "has_joint",
          [](const PlanningRobot& r, const std::string& name) { return r.model().hasJoint(name); },
          py::arg("name"), "True when the name is a joint of the robot (planned or not).")
      .def_property_readonly("warnings",
                             [](const PlanningRobot& r) { return r.model().warnings(); })
      .def_property_readonly("checkers_built", &PlanningRobot::checkersBuilt,
                             "How many collision checkers the robot built (one per scene version).")
      .def(
          "fk",
          [](const PlanningRobot& r, const py::object& q) {
            const auto poses =
                jitstar::bench::forwardKinematics(r.model(), configuration(r, q, "q"));
            py::dict out;
            for (const auto& [link, pose] : poses) out[py::str(link)] = matrixArray(pose);
            return out;
          },
          py::arg("q"), "The world pose of every link at q: {link: 4x4 array}.")
      .def(
          "spheres",
          [](const PlanningRobot& r, const py::object& q) {
            const auto s = jitstar::bench::worldSpheres(r.model(), configuration(r, q, "q"));
            py::array_t<double> a({static_cast<py::ssize_t>(s.spheres.rows()), py::ssize_t{4}});
            std::copy(s.spheres.data(), s.spheres.data() + s.spheres.size(), a.mutable_data());
            return a;
          },
          py::arg("q"), "The collision spheres at q, world frame: (M, 4) of x, y, z, radius.")
      .def_property_readonly(
          "sphere_links",
          [](const PlanningRobot& r) {
            std::vector<std::string> names;
            for (const auto& l : r.model().links()) {
              for (std::size_t i = 0; i < l.spheres.size(); ++i) names.push_back(l.name);
            }
            return names;
          },
          "The link of each row of spheres(q).")
      .def(
          "sigma_min",
          [](const PlanningRobot& r, const py::object& q) {
            const auto v = jitstar::bench::sigmaMinPerArm(r.model(), configuration(r, q, "q"));
            return py::array_t<double>(static_cast<py::ssize_t>(v.size()), v.data());
          },
          py::arg("q"), "The smallest singular value of each arm's Jacobian at q.")
      .def("__repr__", [](const PlanningRobot& r) {
        return "jitstar.Robot('" + r.description() + "', dof=" + std::to_string(r.dof()) + ")";
      });

  py::class_<PyScene>(m, "Scene", R"doc(A world of named boxes, cylinders, spheres and point
clouds: Scene(), or Scene.load("scene.yaml") (a MoveIt PlanningScene). Positions in m,
orientations as quaternions [x, y, z, w] (unit within 1e-3).)doc")
      .def(py::init<>())
      .def_static(
          "load",
          [](const std::string& path) {
            PyScene s;
            *s.scene = jitstar::loadScene(path);
            return s;
          },
          py::arg("path"))
      .def_static(
          "from_yaml",
          [](const std::string& text) {
            PyScene s;
            *s.scene = jitstar::sceneFromYaml(text);
            return s;
          },
          py::arg("text"))
      .def(
          "add_box",
          [](PyScene& s, const std::string& name, const py::object& size,
             const py::object& position, const py::object& orientation) {
            const std::string what = "box '" + name + "'";
            s.scene->addBox(name, vectorOf(size, what + ": size", 3),
                            poseOf(position, orientation, what));
          },
          py::arg("name"), py::arg("size"), py::arg("position") = py::make_tuple(0, 0, 0),
          py::arg("orientation") = py::none())
      .def(
          "add_cylinder",
          [](PyScene& s, const std::string& name, const py::object& height,
             const py::object& radius, const py::object& position, const py::object& orientation) {
            const std::string what = "cylinder '" + name + "'";
            s.scene->addCylinder(name, numberOf(height, what + ": height"),
                                 numberOf(radius, what + ": radius"),
                                 poseOf(position, orientation, what));
          },
          py::arg("name"), py::arg("height"), py::arg("radius"),
          py::arg("position") = py::make_tuple(0, 0, 0), py::arg("orientation") = py::none())
      .def(
          "add_sphere",
          [](PyScene& s, const std::string& name, const py::object& radius,
             const py::object& position) {
            const std::string what = "sphere '" + name + "'";
            s.scene->addSphere(name, numberOf(radius, what + ": radius"),
                               vectorOf(position, what + ": position", 3));
          },
          py::arg("name"), py::arg("radius"), py::arg("position") = py::make_tuple(0, 0, 0))
      .def(
          "add_points",
          [](PyScene& s, const std::string& name, const py::object& points,
             const py::object& radius) {
            const std::string what = "points '" + name + "'";
            const Array a = toArray(points, what + ": points");
            if (a.ndim() != 2 || a.shape(1) != 3) {
              throw InputError(what + ": points must be an (N, 3) array");
            }
            s.scene->addPoints(name, a.data(), static_cast<std::size_t>(a.shape(0)),
                               numberOf(radius, what + ": radius"));
          },
          py::arg("name"), py::arg("points"), py::arg("radius"))
      .def(
          "move",
          [](PyScene& s, const std::string& name, const py::object& position,
             const py::object& orientation) {
            const Eigen::Isometry3d now = s.scene->objectPose(name);
            const std::string what = "move '" + name + "'";
            Eigen::Vector3d p = now.translation();
            Eigen::Quaterniond r(now.linear());
            if (!position.is_none()) p = vectorOf(position, what + ": position", 3);
            Eigen::Vector4d q(r.x(), r.y(), r.z(), r.w());
            if (!orientation.is_none()) q = vectorOf(orientation, what + ": orientation", 4);
            Eigen::Isometry3d pose = jitstar::scenePose(p, q, what);
            if (orientation.is_none()) pose.linear() = now.linear();  // kept exactly
            s.scene->move(name, pose);
          },
          py::arg("name"), py::arg("position") = py::none(), py::arg("orientation") = py::none())
      .def(
          "remove", [](PyScene& s, const std::string& name) { s.scene->remove(name); },
          py::arg("name"))
      .def("names", [](const PyScene& s) { return s.scene->names(); })
      .def(
          "pose",
          [](const PyScene& s, const std::string& name) {
            return matrixArray(s.scene->objectPose(name));
          },
          py::arg("name"), "The object's pose as a 4x4 array.")
      .def_property_readonly("version", [](const PyScene& s) { return s.scene->version; })
      .def("__len__", [](const PyScene& s) { return s.scene->names().size(); })
      .def("valid", &valid, py::arg("robot"), py::arg("Q"),
           "Validity (joint limits and collisions): a bool for a configuration, an (N,) bool "
           "array for an (N, dof) array.")
      .def(
          "motion_valid",
          [](const PyScene& s, const PlanningRobot& robot, const py::object& qa,
             const py::object& qb, const std::string& motionCheck, double resolution) {
            const Eigen::VectorXd a = configuration(robot, qa, "qa");
            const Eigen::VectorXd b = configuration(robot, qb, "qb");
            const jitstar::MotionCheck check =
                jitstar::bench::motionCheckOf(motionCheck, resolution);
            const auto checker = checkerOf(robot, s);
            const py::gil_scoped_release release;
            return jitstar::bench::motionValid(checker, check, a.data(), b.data());
          },
          py::arg("robot"), py::arg("qa"), py::arg("qb"), py::arg("motion_check") = "certified",
          py::arg("resolution") = 0.03,
          "The planner's check of the straight motion qa -> qb (certified by default).");

  m.def("plan_in_memory", &planInMemory, py::arg("robot"), py::arg("scene"), py::arg("start"),
        py::arg("goal"), "Plans from start to goal on objects in memory (jitstar.plan).");
}
