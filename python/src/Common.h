// What the files of the Python module share: keyword arguments, bad input, plans run
// with the GIL released and Ctrl-C heard, JSON to Python, paths as arrays. One file per
// part of the module, each with its bind* function (Bindings.h).
#pragma once

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <algorithm>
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

namespace jitstar::python {

namespace py = pybind11;

using nlohmann::ordered_json;

/** How the module names an option of the library's errors (PlanError's field names): as
 *  its keyword, quoted like its own messages ("'seed'"; "dimension" is the keyword dim). */
inline std::string keywordOf(const std::string& field) {
  return "'" + std::string(field == "dimension" ? "dim" : field) + "'";
}

/** Bad input found by the module itself (a keyword it does not know, a wrong type). */
class InputError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

inline std::string typeName(const py::handle& value) {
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
inline std::mutex gPlanning;

/** How often a call that plans runs Python's signal handlers. */
inline constexpr std::chrono::milliseconds kSignalPoll{10};

/** Runs `work` on a thread of its own with the GIL released, while this thread, the
 *  caller's (which holds the GIL), runs Python's signal handlers every kSignalPoll: a
 *  handler that raises (Ctrl-C's KeyboardInterrupt) sets `interrupted`, which `work`'s
 *  run asks along with its time limit, and is raised once `work` has returned. An
 *  exception of `work` is rethrown here. */
inline void runInterruptibly(const std::function<void()>& work, std::atomic<bool>& interrupted) {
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
inline nlohmann::json toJson(const char* function, const char* name, const py::object& value) {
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

inline py::object toPython(const ordered_json& j) {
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
inline py::array_t<double> pathArray(const std::vector<std::vector<double>>& path) {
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
inline std::vector<std::string> paramTexts(const Keywords& k) {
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

}  // namespace jitstar::python
