// Test helpers: re-validate a path against its problem, independently of OMPL.
#pragma once

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "jitstar/Problem.h"

namespace jitstar::testing {

/** Succeeds when validatePath accepts the path; the failure message is its reason. */
inline ::testing::AssertionResult pathIsValid(const Problem& problem,
                                              const std::vector<std::vector<double>>& path) {
  const PathCheck check = validatePath(problem, path);
  if (check.valid) return ::testing::AssertionSuccess() << "length " << check.length;
  return ::testing::AssertionFailure() << check.reason;
}

/** A path as the CLI writes it: [[x1, ..., xn], ...]. */
inline std::vector<std::vector<double>> pathFromJson(const nlohmann::json& j) {
  std::vector<std::vector<double>> path;
  for (const auto& waypoint : j) path.push_back(waypoint.get<std::vector<double>>());
  return path;
}

}  // namespace jitstar::testing
