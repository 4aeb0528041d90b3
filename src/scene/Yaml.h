// Small yaml-cpp helpers that turn type errors into SceneError messages with a location.
#pragma once

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <string>
#include <vector>

#include "jitstar/Scene.h"
#include "robot/InputFile.h"

namespace jitstar::scene {

inline YAML::Node parseYaml(const std::string& text, const std::string& source) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw SceneError(source + " is not valid YAML: " + e.what());
  }
}

/** Runs a reader; a node of the wrong kind (a scalar where a map is read) makes yaml-cpp
 *  throw its own exceptions, which are bad input too: they become SceneErrors. */
template <typename Read>
auto withYamlErrors(const std::string& source, Read&& read) {
  try {
    return read();
  } catch (const YAML::Exception& e) {
    throw SceneError(source + ": unexpected YAML structure: " + e.what());
  }
}

/** readInputFile (regular files up to kMaxInputFileBytes) with SceneErrors. */
inline std::string readFile(const std::string& path, const char* what) {
  try {
    return readInputFile(path, what);
  } catch (const InputFileError& e) {
    throw SceneError(e.what());
  }
}

inline double toNumber(const YAML::Node& n, const std::string& where) {
  if (!n || !n.IsScalar()) throw SceneError(where + " must be a number");
  double v = 0.0;
  try {
    v = n.as<double>();
  } catch (const YAML::Exception&) {
    throw SceneError(where + " must be a number (got '" + n.Scalar() + "')");
  }
  if (!std::isfinite(v)) throw SceneError(where + " is not finite");
  return v;
}

inline std::string toString(const YAML::Node& n, const std::string& where) {
  if (!n || !n.IsScalar()) throw SceneError(where + " must be a string");
  return n.Scalar();
}

/** A non-empty string (a joint name; `!tag` without a value parses as an empty one). */
inline std::string toName(const YAML::Node& n, const std::string& where) {
  std::string s = toString(n, where);
  if (s.empty()) throw SceneError(where + " must be a non-empty name");
  return s;
}

/** The helpers below are written once for yaml-cpp's nodes and the scene loader's compact
 *  ones (scene/YamlTree.h), each with its toNumber. */
template <typename Node>
std::vector<double> toNumbers(const Node& n, const std::string& where) {
  if (!n || !n.IsSequence()) throw SceneError(where + " must be a list of numbers");
  std::vector<double> out;
  for (std::size_t i = 0; i < n.size(); ++i) {
    out.push_back(toNumber(n[i], where + "[" + std::to_string(i) + "]"));
  }
  return out;
}

/** A list [x, y, z, ...] or a map {x: .., y: .., ...} with the given keys. */
template <typename Node>
std::vector<double> toVector(const Node& n, const std::vector<std::string>& keys,
                             const std::string& where) {
  if (n && n.IsMap()) {
    std::vector<double> out;
    for (const auto& k : keys) out.push_back(toNumber(n[k], where + "." + k));
    return out;
  }
  std::vector<double> out = toNumbers(n, where);
  if (out.size() != keys.size()) {
    throw SceneError(where + " must have " + std::to_string(keys.size()) + " numbers (got " +
                     std::to_string(out.size()) + ")");
  }
  return out;
}

/** A list that must be absent, null or empty: input the planner cannot honour (attached
 *  objects, path constraints) is refused with `why` rather than ignored. */
template <typename Node>
void refuseNonEmpty(const Node& n, const std::string& where, const std::string& why) {
  if (!n || n.IsNull()) return;
  if (!n.IsSequence()) throw SceneError(where + " must be a list");
  if (n.size() > 0) throw SceneError(where + ": " + why);
}

}  // namespace jitstar::scene
