// The Python module jitstar._jitstar (wrapped by python/jitstar/__init__.py): plan(),
// problem(), bench() and planners() with the CLI's options as keyword arguments. The
// options are checked by the same library code as the CLI's (jitstar/Plan.h,
// jitstar/Bench.h); bad input raises ValueError. A plan's errors name the option at fault
// by its keyword (keywordOf), a campaign's still by the CLI's flag.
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

#include "Bindings.h"
#include "Common.h"
#include "jitstar/Bench.h"
#include "jitstar/Files.h"
#include "jitstar/Log.h"
#include "jitstar/Plan.h"
#include "jitstar/Planners.h"
#include "jitstar/Problem.h"
#include "jitstar/Robot.h"
#include "jitstar/Scene.h"
#include "jitstar/Version.h"
#include "jitstar/View.h"

namespace py = pybind11;
using namespace jitstar::python;

namespace {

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
  for (const char* robotOnly :
       {"srdf", "scene", "request", "resolution", "motion_check", "motion_performance",
        "allow_unspherized", "goal_as_pose", "mesh_check", "mesh_step", "mesh_urdf"}) {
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
                    "mesh_check",
                    "mesh_step",
                    "mesh_urdf",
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
  if (auto v = k.flag("mesh_check")) o.meshCheck = *v;
  o.meshCheckStep = k.number("mesh_step");
  if (auto v = k.path("mesh_urdf")) o.meshUrdf = *v;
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
  // The library's diagnostics (jitstar/Log.h) keep the default sink, standard error: a
  // campaign reports them from its worker thread and from its runs' forked processes,
  // where calling into Python (warnings.warn needs the interpreter's lock, which a forked
  // child of a threaded interpreter may never get) could hang. A plan's warnings reach
  // warnings.warn through PlanHooks::warn.
  jitstar::setLogSink({});
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const jitstar::bench::PlanError& e) {
      PyErr_SetString(PyExc_ValueError, e.message(keywordOf).c_str());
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
  bindInMemory(m);
  bindTrajectory(m);
  m.attr("__version__") = jitstar::projectVersion();
  m.attr("version") = "jitstar " + jitstar::projectVersion() + " (commit " + jitstar::gitCommit() +
                      ", OMPL " + jitstar::omplVersion() + ")";
}
