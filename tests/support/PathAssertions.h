// Test helpers: re-validate a path against its problem, independently of OMPL.
#pragma once

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathGeometric.h>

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

/** Succeeds when the path passes the problem's own checks at its resolution (OMPL's
 *  discrete motion validator). Weaker than pathIsValid: a segment can clip a box's corner
 *  between two check points, which the exact re-validation rejects. For paths that hug
 *  obstacles by construction (shortened paths, the mouth of a closed corridor). */
inline ::testing::AssertionResult validAtResolution(const Problem& problem,
                                                    const std::vector<std::vector<double>>& path) {
  if (path.size() < 2) return ::testing::AssertionFailure() << "fewer than two waypoints";
  const auto setup = makeSetup(problem);
  ompl::geometric::PathGeometric geometric(setup.si);
  for (const auto& q : path) {
    ompl::base::ScopedState<> s(setup.si);
    for (std::size_t i = 0; i < q.size(); ++i) s[i] = q[i];
    geometric.append(s.get());
  }
  if (!geometric.check()) return ::testing::AssertionFailure() << "fails at the resolution";
  return ::testing::AssertionSuccess();
}

}  // namespace jitstar::testing
