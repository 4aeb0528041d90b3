// Test helpers: a robot path re-validated under certified motions and, independently,
// sampled finely (referenceClearance every 0.001 rad, ReferenceCheck.h).
#pragma once

#include <gtest/gtest.h>

#include <vector>

#include "jitstar/CollisionChecker.h"
#include "jitstar/OmplCheckers.h"
#include "jitstar/ReferenceCheck.h"
#include "jitstar/RobotProblem.h"

namespace jitstar::testing {

/** Succeeds when validateRobotPath accepts the path with certified motions and the fine
 *  check at 0.001 rad finds no state with a clearance <= 0. */
inline ::testing::AssertionResult robotPathIsFree(const CollisionChecker& checker,
                                                  const Scene& scene, const RobotQuery& query,
                                                  const std::vector<std::vector<double>>& path,
                                                  double* length = nullptr) {
  const RobotPathCheck check = validateRobotPath(checker, query, path, MotionCheck{});
  if (!check.valid) return ::testing::AssertionFailure() << check.reason;
  if (length != nullptr) *length = check.length;
  const FinePathCheck fine = finePathCheck(checker.robot(), scene, path, 1e-3);
  if (fine.colliding > 0) {
    return ::testing::AssertionFailure()
           << fine.colliding << " of " << fine.samples << " samples at 0.001 rad collide (first "
           << "on segment " << fine.firstSegment << " at t = " << fine.firstT << ", deepest "
           << -fine.minClearance << " m)";
  }
  return ::testing::AssertionSuccess() << "length " << check.length << ", " << fine.samples
                                       << " fine samples, min clearance " << fine.minClearance;
}

}  // namespace jitstar::testing
