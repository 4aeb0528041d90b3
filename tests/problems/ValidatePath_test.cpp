#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "jitstar/Problem.h"
#include "support/PathAssertions.h"

namespace jitstar {
namespace {

using Path = std::vector<std::vector<double>>;
using jitstar::testing::pathIsValid;

std::vector<double> pt(double x, double y) { return {x, y, 0.0, 0.0}; }

bool mentions(const PathCheck& c, const std::string& s) {
  return c.reason.find(s) != std::string::npos;
}

class ValidatePathTest : public ::testing::Test {
 protected:
  Problem np = makeNarrowPassage(4);
};

TEST_F(ValidatePathTest, AcceptsPathThroughThePassage) {
  const Path path = {np.start, pt(-0.1, 0.1), pt(0.1, 0.1), np.goal};
  EXPECT_TRUE(pathIsValid(np, path));
  const PathCheck c = validatePath(np, path);
  EXPECT_TRUE(c.reason.empty());
  EXPECT_NEAR(c.length, 2.0 * std::sqrt(0.01 + 0.01) + 0.2, 1e-12);
}

TEST_F(ValidatePathTest, CatchesPathThroughTheWall) {
  const PathCheck straight = validatePath(np, {np.start, np.goal});
  EXPECT_FALSE(straight.valid);
  EXPECT_TRUE(mentions(straight, "segment 0")) << straight.reason;
  EXPECT_TRUE(mentions(straight, "collision")) << straight.reason;

  // Enters the passage, then cuts through the wall's upper part.
  const PathCheck cut = validatePath(np, {np.start, pt(-0.1, 0.1), pt(0.1, 0.3), np.goal});
  EXPECT_FALSE(cut.valid);
  EXPECT_TRUE(mentions(cut, "segment 1")) << cut.reason;
}

TEST_F(ValidatePathTest, CatchesWallThinnerThanAnyWaypointSpacing) {
  // A wall much thinner than the segment and than the step of a discretised check at
  // the problem's resolution (5e-6 * sqrt(4) = 1e-5 here).
  Problem thin = np;
  thin.boxes = {Box{{0.0312345, 0.0, 0.0, 0.0}, {1.2e-7, 1.0, 1.0, 1.0}}};
  const PathCheck c = validatePath(thin, {thin.start, thin.goal});
  EXPECT_FALSE(c.valid);
  EXPECT_TRUE(mentions(c, "segment 0")) << c.reason;
  EXPECT_TRUE(mentions(c, "boxes[0]")) << c.reason;

  // The check is exact: a coarse resolution does not let the segment step over it.
  thin.resolution = 0.5;
  EXPECT_FALSE(validatePath(thin, {thin.start, thin.goal}).valid);
}

TEST_F(ValidatePathTest, CoarseResolutionDoesNotHideTheWall) {
  // At resolution 0.5 a discretised check of the straight line tests its end points
  // only, and the straight line through the NP wall came out VALID.
  Problem coarse = np;
  coarse.resolution = 0.5;
  const PathCheck c = validatePath(coarse, {coarse.start, coarse.goal});
  EXPECT_FALSE(c.valid);
  EXPECT_TRUE(mentions(c, "collision")) << c.reason;
  EXPECT_TRUE(validatePath(coarse, {coarse.start, pt(-0.1, 0.1), pt(0.1, 0.1), coarse.goal}).valid);
}

TEST_F(ValidatePathTest, CatchesACornerClippedBetweenAnyTwoChecks) {
  // Segment 1 runs down the diagonal past the upper wall's corner (-0.1, 0.15), both its
  // waypoints clear of the wall; shifted by (d, d) it cuts the corner by about d, a
  // chord of 3e-9 that no sampling at the problem's resolution (step 1e-5) sees.
  const auto around = [&](double d) {
    return Path{np.start, pt(-0.11 + d, 0.16 + d), pt(-0.09 + d, 0.14 + d), pt(0.1, 0.1), np.goal};
  };
  const PathCheck c = validatePath(np, around(1e-9));
  EXPECT_FALSE(c.valid);
  EXPECT_TRUE(mentions(c, "segment 1")) << c.reason;
  EXPECT_TRUE(mentions(c, "boxes[1]")) << c.reason;
  // Shifted the other way it passes the corner at the same distance, outside.
  EXPECT_TRUE(pathIsValid(np, around(-1e-9)));
}

TEST_F(ValidatePathTest, RejectsALengthBelowTheKnownOptimum) {
  // No valid path beats the optimum: a shorter one means the problem or the check lies.
  Problem wrong = np;
  wrong.boxes.clear();
  wrong.optimalCost = 0.5;  // the straight line is 0.4
  const PathCheck c = validatePath(wrong, {wrong.start, wrong.goal});
  EXPECT_FALSE(c.valid);
  EXPECT_TRUE(mentions(c, "below the problem's known optimum")) << c.reason;
  wrong.optimalCost = 0.4;  // exactly the optimum is fine
  EXPECT_TRUE(validatePath(wrong, {wrong.start, wrong.goal}).valid);
}

TEST_F(ValidatePathTest, CatchesPathOffTheGoalOrStart) {
  const PathCheck offGoal =
      validatePath(np, {np.start, pt(-0.1, 0.1), pt(0.1, 0.1), pt(0.2, 0.001)});
  EXPECT_FALSE(offGoal.valid);
  EXPECT_TRUE(mentions(offGoal, "goal")) << offGoal.reason;

  const PathCheck offStart =
      validatePath(np, {pt(-0.21, 0.0), pt(-0.1, 0.1), pt(0.1, 0.1), np.goal});
  EXPECT_FALSE(offStart.valid);
  EXPECT_TRUE(mentions(offStart, "start")) << offStart.reason;

  // Within the tolerance is accepted.
  std::vector<double> nearGoal = np.goal;
  nearGoal[0] += 1e-4;
  EXPECT_FALSE(validatePath(np, {np.start, pt(-0.1, 0.1), pt(0.1, 0.1), nearGoal}).valid);
  EXPECT_TRUE(validatePath(np, {np.start, pt(-0.1, 0.1), pt(0.1, 0.1), nearGoal}, 1e-3).valid);
}

TEST_F(ValidatePathTest, CatchesWaypointOutOfBounds) {
  const PathCheck c = validatePath(np, {np.start, pt(-0.3, 0.6), pt(0.1, 0.1), np.goal});
  EXPECT_FALSE(c.valid);
  EXPECT_TRUE(mentions(c, "waypoint 1")) << c.reason;
  EXPECT_TRUE(mentions(c, "out of bounds")) << c.reason;

  std::vector<double> outside = pt(-0.2, 0.0);
  outside[3] = -0.500001;
  EXPECT_FALSE(validatePath(np, {np.start, outside, pt(-0.1, 0.1), pt(0.1, 0.1), np.goal}).valid);
}

TEST_F(ValidatePathTest, RejectsMalformedPaths) {
  EXPECT_FALSE(validatePath(np, {}).valid);
  const PathCheck shortWaypoint = validatePath(np, {np.start, {0.0, 0.1}, np.goal});
  EXPECT_FALSE(shortWaypoint.valid);
  EXPECT_TRUE(mentions(shortWaypoint, "waypoint 1")) << shortWaypoint.reason;
  std::vector<double> nan = pt(0.0, 0.1);
  nan[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(validatePath(np, {np.start, nan, np.goal}).valid);
}

TEST_F(ValidatePathTest, LengthIsTheSumOfSegmentLengths) {
  Problem open = np;
  open.boxes.clear();
  const Path path = {open.start, pt(0.0, 0.3), pt(0.0, -0.3), open.goal};
  const PathCheck c = validatePath(open, path);
  ASSERT_TRUE(c.valid) << c.reason;
  const double expected = std::hypot(0.2, 0.3) + 0.6 + std::hypot(0.2, 0.3);
  EXPECT_NEAR(c.length, expected, 1e-12);
}

}  // namespace
}  // namespace jitstar
