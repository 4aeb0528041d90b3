// The Python module jitstar._jitstar (wrapped by python/jitstar/__init__.py): plan(),
// problem(), bench() and planners() with the CLI's options as keyword arguments. The
// options are checked by the same library code as the CLI's (jitstar/Plan.h,
// jitstar/Bench.h), whose messages name the CLI's options; bad input raises ValueError.
#include <ompl/util/Console.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstdint>
#include <exception>
#include <functional>
#include <limits>
#include <map>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "jitstar/Bench.h"
#include "jitstar/Files.h"
#include "jitstar/Plan.h"
#include "jitstar/Planners.h"
#include "jitstar/Problem.h"
#include "jitstar/Robot.h"
#include "jitstar/Scene.h"
#include "jitstar/Version.h"
#include "jitstar/View.h"

namespace py = pybind11;

namespace {

using nlohmann::ordered_json;

/** Bad input found by the module itself (a keyword it does not know, a wrong type). */
class InputError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

std::string typeName(const py::handle& value) {
  return py::str(py::type::handle_of(value).attr("__name__"));
}

/** The keyword arguments of one call, each taken once; unknown ones are refused. */
class Keywords {
 public:
  Keywords(const char* function, const py::kwargs& kwargs, std::vector<std::string> valid)
      : function_(function), valid_(std::move(valid)) {
    for (const auto& [key, value] : kwargs) {
      const std::string name = py::str(key);
      if (std::find(valid_.begin(), valid_.end(), name) == valid_.end()) {
        std::string list;
        for (const auto& v : valid_) list += (list.empty() ? "" : ", ") + v;
        throw InputError(std::string(function_) + "(): unknown keyword argument '" + name +
                         "' (valid: " + list + ")");
      }
      values_[name] = py::reinterpret_borrow<py::object>(value);
    }
  }

  bool has(const std::string& name) const { return values_.count(name) > 0; }
  py::object get(const std::string& name) const { return values_.at(name); }

  [[noreturn]] void wrongType(const std::string& name, const char* expected) const {
    throw InputError(std::string(function_) + "(): '" + name + "' must be " + expected + " (got " +
                     typeName(get(name)) + ")");
  }

  std::optional<std::string> text(const std::string& name) const {
    if (!has(name)) return std::nullopt;
    const py::object v = get(name);
    if (py::isinstance<py::str>(v)) return v.cast<std::string>();
    wrongType(name, "a str");
  }
  /** A str or an os.PathLike (a file name). */
  std::optional<std::string> path(const std::string& name) const {
    if (!has(name)) return std::nullopt;
    const py::object v = get(name);
    if (py::isinstance<py::str>(v)) return v.cast<std::string>();
    if (py::hasattr(v, "__fspath__")) {
      const py::object p = py::module_::import("os").attr("fspath")(v);
      if (py::isinstance<py::str>(p)) return p.cast<std::string>();
    }
    wrongType(name, "a str or an os.PathLike");
  }
  static bool isInteger(const py::object& v) {
    return py::isinstance<py::int_>(v) && !py::isinstance<py::bool_>(v);
  }
  /** An int as the text the CLI would parse (the seed's checks are the CLI's). */
  std::optional<std::string> integerText(const std::string& name) const {
    if (!has(name)) return std::nullopt;
    const py::object v = get(name);
    if (!isInteger(v)) wrongType(name, "an int");
    return py::str(v).cast<std::string>();
  }
  /** An int, clamped to the range of int64 (the library's checks then refuse it). */
  std::optional<std::int64_t> integer(const std::string& name) const {
    if (!has(name)) return std::nullopt;
    const py::object v = get(name);
    if (!isInteger(v)) wrongType(name, "an int");
    const py::int_ i = v;
    if (i < py::int_(std::numeric_limits<std::int64_t>::min())) {
      return std::numeric_limits<std::int64_t>::min();
    }
    if (i > py::int_(std::numeric_limits<std::int64_t>::max())) {
      return std::numeric_limits<std::int64_t>::max();
    }
    return v.cast<std::int64_t>();
  }
  std::optional<double> number(const std::string& name) const {
    if (!has(name)) return std::nullopt;
    const py::object v = get(name);
    if (py::isinstance<py::bool_>(v) || !(py::isinstance<py::float_>(v) || isInteger(v))) {
      wrongType(name, "a number");
    }
    return py::float_(v).cast<double>();
  }
  std::optional<bool> flag(const std::string& name) const {
    if (!has(name)) return std::nullopt;
    const py::object v = get(name);
    if (!py::isinstance<py::bool_>(v)) wrongType(name, "a bool");
    return v.cast<bool>();
  }
  /** A str, or a list or tuple of str (joined with commas, as the CLI's lists). */
  std::optional<std::string> names(const std::string& name) const {
    if (!has(name)) return std::nullopt;
    const py::object v = get(name);
    if (py::isinstance<py::str>(v)) return v.cast<std::string>();
    if (py::isinstance<py::list>(v) || py::isinstance<py::tuple>(v)) {
      std::string joined;
      bool first = true;
      for (const auto& item : v) {
        if (!py::isinstance<py::str>(item)) {
          throw InputError(std::string(function_) + "(): '" + name +
                           "' must be a str or a list of str (got an item of type " +
                           typeName(item) + ")");
        }
        const std::string text = item.cast<std::string>();
        if (text.find_first_not_of(" \t") == std::string::npos) {
          throw InputError(std::string(function_) + "(): '" + name + "' has an empty name");
        }
        if (text.find(',') != std::string::npos) {
          throw InputError(std::string(function_) + "(): '" + name +
                           "' has a name with a comma ('" + text + "')");
        }
        joined += (first ? "" : ",") + text;
        first = false;
      }
      if (first) throw InputError(std::string(function_) + "(): '" + name + "' is an empty list");
      return joined;
    }
    wrongType(name, "a str or a list of str");
  }
  const char* function() const { return function_; }

 private:
  const char* function_;
  std::vector<std::string> valid_;
  std::map<std::string, py::object> values_;
};

/** Plans and campaigns one at a time: OMPL's global seed and log level are per process,
 *  and a campaign forks. Taken with the GIL released. */
std::mutex gPlanning;

/** How often a call that plans runs Python's signal handlers. */
constexpr std::chrono::milliseconds kSignalPoll{10};

/** Runs `work` on a thread of its own with the GIL released, while this thread, the
 *  caller's (which holds the GIL), runs Python's signal handlers every kSignalPoll: a
 *  handler that raises (Ctrl-C's KeyboardInterrupt) sets `interrupted`, which `work`'s
 *  run asks along with its time limit, and is raised once `work` has returned. An
 *  exception of `work` is rethrown here. */
void runInterruptibly(const std::function<void()>& work, std::atomic<bool>& interrupted) {
  std::exception_ptr failure;
  std::mutex mutex;
  std::condition_variable cv;
  bool finished = false;
  py::object type, value, trace;  // the handler's exception
  {
    py::gil_scoped_release release;
    std::thread worker([&] {
      try {
        work();
      } catch (...) {
        failure = std::current_exception();
      }
      const std::lock_guard<std::mutex> lock(mutex);
      finished = true;
      cv.notify_all();
    });
    std::unique_lock<std::mutex> lock(mutex);
    while (!cv.wait_for(lock, kSignalPoll, [&] { return finished; })) {
      if (interrupted.load()) continue;
      lock.unlock();
      {
        const py::gil_scoped_acquire acquire;
        if (PyErr_CheckSignals() != 0) {
          PyObject *t = nullptr, *v = nullptr, *tb = nullptr;
          PyErr_Fetch(&t, &v, &tb);
          type = py::reinterpret_steal<py::object>(t);
          value = py::reinterpret_steal<py::object>(v);
          trace = py::reinterpret_steal<py::object>(tb);
          interrupted.store(true);
        }
      }
      lock.lock();
    }
    lock.unlock();
    worker.join();
  }
  if (type) {
    PyErr_Restore(type.release().ptr(), value.release().ptr(), trace.release().ptr());
    throw py::error_already_set();
  }
  if (failure) std::rethrow_exception(failure);
}

/** A Python value (a dict from JSON) as JSON, through Python's json module; NumPy arrays
 *  and numbers are taken as lists and numbers. */
nlohmann::json toJson(const char* function, const char* name, const py::object& value) {
  const py::cpp_function toList([](const py::object& o) -> py::object {
    if (py::hasattr(o, "tolist")) return o.attr("tolist")();
    throw py::type_error("a value of type " + typeName(o) + " is no JSON value");
  });
  std::string text;
  try {
    text = py::module_::import("json")
               .attr("dumps")(value, py::arg("default") = toList, py::arg("allow_nan") = false)
               .cast<std::string>();
  } catch (const py::error_already_set& e) {
    if (!e.matches(PyExc_TypeError) && !e.matches(PyExc_ValueError)) throw;
    throw InputError(std::string(function) + "(): '" + name +
                     "' is not a JSON value: " + py::str(e.value()).cast<std::string>());
  }
  return nlohmann::json::parse(text);
}

py::object toPython(const ordered_json& j) {
  switch (j.type()) {
    case ordered_json::value_t::null:
      return py::none();
    case ordered_json::value_t::boolean:
      return py::bool_(j.get<bool>());
    case ordered_json::value_t::number_integer:
      return py::int_(j.get<std::int64_t>());
    case ordered_json::value_t::number_unsigned:
      return py::int_(j.get<std::uint64_t>());
    case ordered_json::value_t::number_float:
      return py::float_(j.get<double>());
    case ordered_json::value_t::string:
      return py::str(j.get<std::string>());
    case ordered_json::value_t::array: {
      py::list list;
      for (const auto& item : j) list.append(toPython(item));
      return std::move(list);
    }
    case ordered_json::value_t::object: {
      py::dict dict;
      for (const auto& [key, value] : j.items()) dict[py::str(key)] = toPython(value);
      return std::move(dict);
    }
    default:
      throw std::runtime_error("unexpected JSON value");
  }
}

/** The waypoints as a float64 array of shape (waypoints, dof). */
py::array_t<double> pathArray(const std::vector<std::vector<double>>& path) {
  const std::size_t dof = path.empty() ? 0 : path.front().size();
  py::array_t<double> array({path.size(), dof});
  auto view = array.mutable_unchecked<2>();
  for (std::size_t i = 0; i < path.size(); ++i) {
    for (std::size_t k = 0; k < dof; ++k) {
      view(static_cast<py::ssize_t>(i), static_cast<py::ssize_t>(k)) = path[i][k];
    }
  }
  return array;
}

/** "params": a dict of parameter names to str, int, float or bool values, as the
 *  CLI's --param NAME=VALUE texts. */
std::vector<std::string> paramTexts(const Keywords& k) {
  std::vector<std::string> texts;
  if (!k.has("params")) return texts;
  const py::object v = k.get("params");
  if (!py::isinstance<py::dict>(v)) k.wrongType("params", "a dict");
  for (const auto& [key, value] : py::reinterpret_borrow<py::dict>(v)) {
    if (!py::isinstance<py::str>(key)) {
      throw InputError(std::string(k.function()) + "(): the names in 'params' must be str (got " +
                       typeName(key) + ")");
    }
    std::string text;
    if (py::isinstance<py::bool_>(value)) {
      text = value.cast<bool>() ? "1" : "0";
    } else if (py::isinstance<py::str>(value)) {
      text = value.cast<std::string>();
    } else if (py::isinstance<py::int_>(value) || py::isinstance<py::float_>(value)) {
      text = py::repr(value).cast<std::string>();
    } else {
      throw InputError(std::string(k.function()) + "(): params['" + key.cast<std::string>() +
                       "'] must be a str, int, float or bool (got " + typeName(value) + ")");
    }
    texts.push_back(key.cast<std::string>() + "=" + text);
  }
  return texts;
}

/** The CLI's exclusions: a problem or a generated one, a robot or an abstract problem. */
void checkExclusions(const Keywords& k) {
  const auto excludes = [&](const char* a, const char* b) {
    if (k.has(a) && k.has(b)) {
      throw InputError(std::string(k.function()) + "(): '" + a + "' excludes '" + b + "'");
    }
  };
  excludes("problem", "type");
  excludes("problem", "dim");
  for (const char* abstract : {"problem", "type", "dim"}) excludes("robot", abstract);
  for (const char* robotOnly : {"srdf", "scene", "request", "resolution", "motion_check",
                                "motion_performance", "allow_unspherized", "goal_as_pose"}) {
    if (k.has(robotOnly) && !k.has("robot")) {
      throw InputError(std::string(k.function()) + "(): '" + robotOnly + "' needs 'robot'");
    }
  }
}

py::dict plan(const py::kwargs& kwargs) {
  const Keywords k("plan", kwargs,
                   {"type",
                    "dim",
                    "seed",
                    "problem",
                    "robot",
                    "srdf",
                    "scene",
                    "request",
                    "resolution",
                    "motion_check",
                    "motion_performance",
                    "allow_unspherized",
                    "goal_as_pose",
                    "planner",
                    "time",
                    "max_iterations",
                    "params",
                    "stop",
                    "cost_threshold",
                    "converge_fraction",
                    "converge_window"});
  checkExclusions(k);
  jitstar::bench::PlanOptions o;
  if (k.has("problem")) {
    const py::object p = k.get("problem");
    if (py::isinstance<py::dict>(p)) {
      o.problem = jitstar::problemFromJson(toJson("plan", "problem", p));
    } else {
      o.problemFile = *k.path("problem");
    }
  }
  if (auto v = k.text("type")) o.type = *v;
  if (auto v = k.integer("dim")) o.dimension = *v;
  if (auto v = k.integerText("seed")) o.seed = *v;
  if (auto v = k.path("robot")) o.robot = *v;
  if (auto v = k.path("srdf")) o.srdf = *v;
  if (auto v = k.path("scene")) o.scene = *v;
  if (auto v = k.path("request")) o.request = *v;
  if (auto v = k.number("resolution")) o.resolution = *v;
  if (auto v = k.text("motion_check")) o.motionCheck = *v;
  if (auto v = k.flag("motion_performance")) o.motionPerformance = *v;
  if (auto v = k.flag("allow_unspherized")) o.allowUnspherized = *v;
  if (auto v = k.flag("goal_as_pose")) o.goalAsPose = *v;
  if (auto v = k.text("planner")) o.planner = *v;
  o.time = k.number("time");
  o.maxIterations = k.integer("max_iterations");
  o.params = paramTexts(k);
  if (auto v = k.text("stop")) o.stop = *v;
  o.costThreshold = k.number("cost_threshold");
  o.convergeFraction = k.number("converge_fraction");
  o.convergeWindow = k.number("converge_window");
  // As the CLI: an empty file name is no file (CLI11 keeps an empty value).
  if (k.has("robot") && o.robot.empty()) throw InputError("plan(): 'robot' is empty");

  std::vector<std::string> warnings;
  jitstar::bench::PlanHooks hooks;
  hooks.warn = [&warnings](const std::string& w) { warnings.push_back(w); };
  // Ctrl-C ends the run as its time limit would, and raises KeyboardInterrupt.
  std::atomic<bool> interrupted{false};
  hooks.interrupted = [&interrupted] { return interrupted.load(std::memory_order_relaxed); };
  jitstar::bench::PlanResult result;
  runInterruptibly(
      [&] {
        const std::lock_guard<std::mutex> lock(gPlanning);
        result = jitstar::bench::plan(o, hooks);
      },
      interrupted);
  const py::object warn = py::module_::import("warnings").attr("warn");
  for (const auto& w : warnings) warn(w, py::module_::import("builtins").attr("RuntimeWarning"));
  py::dict out = toPython(result.json);
  if (!out["path"].is_none()) out["path"] = pathArray(result.record.path);
  return out;
}

py::dict problem(const py::kwargs& kwargs) {
  const Keywords k("problem", kwargs, {"type", "dim", "seed"});
  if (!k.has("type")) throw InputError("problem(): 'type' is required");
  if (!k.has("dim")) throw InputError("problem(): 'dim' is required");
  const jitstar::Problem p = jitstar::bench::generateProblem(*k.text("type"), *k.integer("dim"),
                                                             k.integerText("seed").value_or("1"));
  return toPython(jitstar::toOrderedJson(p));
}

/** Runs a campaign; returns the output folder (the Python side reads its kpi.csv). */
std::string bench(const py::kwargs& kwargs) {
  const Keywords k(
      "bench", kwargs,
      {"config",         "preset",         "problems",      "planners",       "runs",
       "time",           "max_iterations", "log_frequency", "seed",           "warmup",
       "goal_as_pose",   "motion_check",   "out",           "jobs",           "shard",
       "resume",         "figures",        "stop",          "cost_threshold", "converge_fraction",
       "converge_window"});
  jitstar::bench::CampaignOptions c;
  if (k.has("config")) {
    const py::object v = k.get("config");
    if (py::isinstance<py::dict>(v)) {
      c.config = toJson("bench", "config", v);
    } else {
      c.configFile = *k.path("config");
    }
  }
  c.preset = k.text("preset");
  c.problems = k.names("problems");
  c.planners = k.names("planners");
  c.runs = k.integer("runs");
  c.time = k.number("time");
  c.maxIterations = k.integer("max_iterations");
  c.logFrequency = k.number("log_frequency");
  c.seed = k.integer("seed");
  c.warmup = k.number("warmup");
  c.goalAsPose = k.flag("goal_as_pose");
  c.motionCheck = k.text("motion_check");
  c.stop = k.text("stop");
  c.costThreshold = k.number("cost_threshold");
  c.convergeFraction = k.number("converge_fraction");
  c.convergeWindow = k.number("converge_window");
  const jitstar::bench::BenchConfig config = jitstar::bench::buildConfig(c);
  const std::optional<std::string> out = k.path("out");
  if (out && out->empty()) throw jitstar::bench::BenchError("--out: the folder name is empty");
  if (!out) throw jitstar::bench::BenchError("give an output folder (--out DIR)");
  jitstar::bench::RunnerOptions r;
  r.outDir = *out;
  r.jobs = jitstar::bench::checkJobs(k.integer("jobs").value_or(1));
  const auto [shard, shards] = jitstar::bench::parseShard(k.text("shard").value_or("1/1"));
  r.shard = shard;
  r.shards = shards;
  r.resume = k.flag("resume").value_or(false);
  r.figures = k.flag("figures").value_or(true);
  // A Ctrl-C during the warm-up reaches Python's handler (run every kSignalPoll): the
  // warm-up stops and the campaign ends before its first run. From then on the
  // campaign's own handler takes SIGINT: it stops the runs, writes the reports of those
  // that finished and returns 130.
  std::atomic<bool> interrupted{false};
  r.interrupted = [&interrupted] { return interrupted.load(); };
  int status = 0;
  runInterruptibly(
      [&] {
        const std::lock_guard<std::mutex> lock(gPlanning);
        // The campaign quiets OMPL for its runs; later plans get the level they had.
        const ompl::msg::LogLevel level = ompl::msg::getLogLevel();
        try {
          status = jitstar::bench::runCampaign(config, r);
        } catch (...) {
          ompl::msg::setLogLevel(level);
          throw;
        }
        ompl::msg::setLogLevel(level);
      },
      interrupted);
  if (status == 130) {
    PyErr_SetNone(PyExc_KeyboardInterrupt);
    throw py::error_already_set();
  }
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();
  if (status != 0) {
    throw std::runtime_error("the campaign failed with status " + std::to_string(status));
  }
  return *out;
}

}  // namespace

void bindTrajectory(py::module_& m);  // python/src/Trajectory.cpp

PYBIND11_MODULE(_jitstar, m) {
  m.doc() = "JIT* motion planning: plans, problems and benchmark campaigns";
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const jitstar::bench::PlanError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const jitstar::bench::BenchError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const jitstar::ProblemError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const jitstar::FileError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const jitstar::RobotError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const jitstar::SceneError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const jitstar::ViewError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const std::invalid_argument& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const nlohmann::json::exception& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
  m.def("plan", &plan, "Plans once, as `jitstar plan`; returns the result of `--out`.");
  m.def("problem", &problem, "Generates a problem, as `jitstar problem`.");
  m.def("bench", &bench, "Runs a campaign, as `jitstar bench`; returns its folder.");
  m.def("planners", &jitstar::plannerNames, "The names of the planners.");
  bindTrajectory(m);
  m.attr("__version__") = jitstar::projectVersion();
  m.attr("version") = "jitstar " + jitstar::projectVersion() + " (commit " + jitstar::gitCommit() +
                      ", OMPL " + jitstar::omplVersion() + ")";
}
