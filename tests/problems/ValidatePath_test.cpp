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
  // A wall much thinner than the segment: only a discretisation at the problem's
  // resolution (step 5e-6 * sqrt(4) = 1e-5 here) finds it.
  Problem thin = np;
  thin.boxes = {Box{{0.0312345, 0.0, 0.0, 0.0}, {1.2e-5, 1.0, 1.0, 1.0}}};
  const PathCheck c = validatePath(thin, {thin.start, thin.goal});
  EXPECT_FALSE(c.valid);
  EXPECT_TRUE(mentions(c, "segment 0")) << c.reason;

  // With a coarse resolution the same wall is stepped over: the resolution matters.
  thin.resolution = 0.01;
  const std::vector<double> a = {-0.2, 0.0, 0.0, 0.0}, b = {0.2, 0.0, 0.0, 0.0};
  EXPECT_TRUE(validatePath(thin, {a, b}).valid);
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
