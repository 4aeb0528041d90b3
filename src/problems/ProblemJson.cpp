// Problem <-> JSON, and problem files.
#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "jitstar/Files.h"
#include "jitstar/JsonInput.h"
#include "jitstar/Problem.h"

namespace jitstar {
namespace {

using nlohmann::json;

std::string typeName(const json& v) { return v.type_name(); }

const json& requireField(const json& j, const char* name) {
  const auto it = j.find(name);
  if (it == j.end()) throw ProblemError(std::string("missing field '") + name + "'");
  return *it;
}

double readNumber(const json& v, const std::string& where) {
  if (!v.is_number()) {
    throw ProblemError(where + ": expected a number, got " + typeName(v) +
                       (v.is_string() ? " \"" + v.get<std::string>() + "\"" : std::string()));
  }
  const double x = v.get<double>();
  if (!std::isfinite(x)) throw ProblemError(where + ": must be a finite number");
  return x;
}

std::vector<double> readVector(const json& v, const std::string& where) {
  if (!v.is_array())
    throw ProblemError(where + ": expected an array of numbers, got " + typeName(v));
  std::vector<double> out;
  out.reserve(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    out.push_back(readNumber(v[i], where + "[" + std::to_string(i) + "]"));
  }
  return out;
}

void requireSize(const std::vector<double>& v, std::size_t n, const std::string& where) {
  if (v.size() != n) {
    throw ProblemError(where + ": has " + std::to_string(v.size()) + " coordinates, expected " +
                       std::to_string(n) + " (the dimension of bounds)");
  }
}

}  // namespace

nlohmann::ordered_json toOrderedJson(const Problem& p) {
  using nlohmann::ordered_json;
  ordered_json j;
  j["type"] = p.type;
  if (p.seed) j["seed"] = *p.seed;
  ordered_json bounds = ordered_json::array();
  for (const auto& [lo, hi] : p.bounds) bounds.push_back({lo, hi});
  j["bounds"] = bounds;
  j["start"] = p.start;
  j["goal"] = p.goal;
  ordered_json boxes = ordered_json::array();
  for (const Box& b : p.boxes) {
    ordered_json box;
    box["center"] = b.center;
    box["widths"] = b.widths;
    boxes.push_back(box);
  }
  j["boxes"] = boxes;
  j["resolution"] = p.resolution;
  if (p.optimalCost) j["optimal_cost"] = *p.optimalCost;
  return j;
}

nlohmann::json toJson(const Problem& p) { return nlohmann::json(toOrderedJson(p)); }

namespace {

void formatInto(const nlohmann::ordered_json& j, std::size_t indent, std::string& out) {
  const std::string pad(indent + 2, ' ');
  const auto structured = [](const nlohmann::ordered_json& e) { return e.is_structured(); };
  if (j.is_object() && !j.empty()) {
    out += "{\n";
    std::size_t i = 0;
    for (auto it = j.begin(); it != j.end(); ++it, ++i) {
      out += pad + nlohmann::ordered_json(it.key()).dump() + ": ";
      formatInto(it.value(), indent + 2, out);
      out += i + 1 < j.size() ? ",\n" : "\n";
    }
    out += std::string(indent, ' ') + "}";
  } else if (j.is_array() && std::any_of(j.begin(), j.end(), structured)) {
    out += "[\n";
    for (std::size_t i = 0; i < j.size(); ++i) {
      out += pad + j[i].dump() + (i + 1 < j.size() ? ",\n" : "\n");
    }
    out += std::string(indent, ' ') + "]";
  } else {
    out += j.dump();
  }
}

}  // namespace

std::string formatJson(const nlohmann::ordered_json& j) {
  std::string out;
  formatInto(j, 0, out);
  out += '\n';
  return out;
}

Problem problemFromJson(const nlohmann::json& j) {
  if (!j.is_object()) throw ProblemError("a problem must be a JSON object, got " + typeName(j));
  Problem p;

  if (const auto it = j.find("type"); it != j.end()) {
    if (!it->is_string()) throw ProblemError("type: expected a string, got " + typeName(*it));
    p.type = it->get<std::string>();  // validate() refuses unknown types
  }
  if (const auto it = j.find("seed"); it != j.end() && !it->is_null()) {
    if (!it->is_number_unsigned()) {
      throw ProblemError("seed: expected a non-negative integer, got " + typeName(*it));
    }
    p.seed = it->get<std::uint64_t>();
  }

  const json& bounds = requireField(j, "bounds");
  if (!bounds.is_array()) {
    throw ProblemError("bounds: expected an array of [lo, hi] pairs, got " + typeName(bounds));
  }
  // Before anything of size n is read: a file in R^10000 is refused at once.
  if (bounds.size() > kMaxProblemDimension) {
    throw ProblemError("bounds: the dimension must be between 2 and " +
                       std::to_string(kMaxProblemDimension) + " (got " +
                       std::to_string(bounds.size()) + ")");
  }
  for (std::size_t d = 0; d < bounds.size(); ++d) {
    const std::string where = "bounds[" + std::to_string(d) + "]";
    if (!bounds[d].is_array() || bounds[d].size() != 2) {
      throw ProblemError(where + ": expected a pair [lo, hi]");
    }
    p.bounds.emplace_back(readNumber(bounds[d][0], where + "[0]"),
                          readNumber(bounds[d][1], where + "[1]"));
  }
  const std::size_t n = p.bounds.size();
  if (n < 2) {
    throw ProblemError("bounds: the dimension must be at least 2 (got " + std::to_string(n) + ")");
  }

  p.start = readVector(requireField(j, "start"), "start");
  requireSize(p.start, n, "start");
  p.goal = readVector(requireField(j, "goal"), "goal");
  requireSize(p.goal, n, "goal");

  const json& boxes = requireField(j, "boxes");
  if (!boxes.is_array()) throw ProblemError("boxes: expected an array, got " + typeName(boxes));
  for (std::size_t k = 0; k < boxes.size(); ++k) {
    const std::string where = "boxes[" + std::to_string(k) + "]";
    const json& b = boxes[k];
    if (!b.is_object()) throw ProblemError(where + ": expected an object, got " + typeName(b));
    Box box;
    if (!b.contains("center")) throw ProblemError(where + ": missing field 'center'");
    if (!b.contains("widths")) throw ProblemError(where + ": missing field 'widths'");
    box.center = readVector(b["center"], where + ".center");
    requireSize(box.center, n, where + ".center");
    box.widths = readVector(b["widths"], where + ".widths");
    requireSize(box.widths, n, where + ".widths");
    p.boxes.push_back(std::move(box));
  }

  p.resolution = readNumber(requireField(j, "resolution"), "resolution");
  if (const auto it = j.find("optimal_cost"); it != j.end() && !it->is_null()) {
    p.optimalCost = readNumber(*it, "optimal_cost");
  }

  p.validate();
  return p;
}

Problem loadProblem(const std::string& path) {
  std::string text;
  try {
    text = readInputFile(path, kMaxProblemFileBytes, "problem file");
  } catch (const FileError& e) {
    throw ProblemError(e.what());
  }
  json j;
  try {
    j = parseJsonInput(text);
  } catch (const json::exception& e) {  // syntax errors, and numbers too large for a double
    throw ProblemError("problem file '" + printable(path) + "' is not valid JSON: " + e.what());
  } catch (const JsonInputError& e) {
    throw ProblemError("problem file '" + printable(path) + "': " + printable(e.what()));
  }
  try {
    return problemFromJson(j);
  } catch (const ProblemError& e) {
    throw ProblemError("problem file '" + printable(path) + "': " + e.what());
  }
}

void saveProblem(const Problem& p, const std::string& path) {
  p.validate();
  try {
    writeFileAtomically(path, formatJson(toOrderedJson(p)), "problem file");
  } catch (const FileError& e) {
    throw ProblemError(e.what());
  }
}

}  // namespace jitstar
