// The self-collision danger field on hand-made link configurations.
#include "jitstar/DangerField.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

#include "jitstar/Robot.h"
#include "robot/RobotData.h"

namespace jitstar {
namespace {

using Eigen::Vector3d;

// An arm in the x-z plane: up 1, across 1, then down toward the first link.
std::vector<Vector3d> hook(double endX) {
  return {Vector3d(0, 0, 0), Vector3d(0, 0, 1), Vector3d(1, 0, 1), Vector3d(endX, 0, 0.5)};
}

TEST(DangerField, LinksMergeCoincidentOrigins) {
  const std::vector<Vector3d> origins{Vector3d(0, 0, 0), Vector3d(0, 0, 0.333),
                                      Vector3d(0, 0, 0.333), Vector3d(0, 0, 0.649),
                                      Vector3d(0.0825, 0, 0.649)};
  const auto links = linksFromOrigins(origins, 1e-6);
  ASSERT_EQ(links.size(), 3u);
  EXPECT_NEAR((links[1].a - Vector3d(0, 0, 0.333)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((links[1].b - Vector3d(0, 0, 0.649)).norm(), 0.0, 1e-15);
  // At minLinkLength 0.1 the 0.0825 offset is merged into the point before it: two links.
  const auto coarse = linksFromOrigins(origins, 0.1);
  ASSERT_EQ(coarse.size(), 2u);
  EXPECT_NEAR((coarse[1].b - Vector3d(0, 0, 0.649)).norm(), 0.0, 1e-15);
  EXPECT_TRUE(linksFromOrigins({}, 0.0).empty());
  EXPECT_TRUE(linksFromOrigins({Vector3d(1, 2, 3)}, 0.0).empty());
  EXPECT_THROW(
      linksFromOrigins(
          {Vector3d(0, 0, 0), Vector3d(0, std::numeric_limits<double>::quiet_NaN(), 0)}, 0.0),
      std::invalid_argument);
}

TEST(DangerField, WithinArmRiskByHand) {
  const double kappa = 1.5e-3;
  // Links 0 (x = 0, z in [0, 1]) and 2 (from (1, 0, 1) to (endX, 0, 0.5)): the closest
  // point of link 2 is its end, endX from the z axis.
  EXPECT_NEAR(withinArmRisk(linksFromOrigins(hook(1.0), 0.0), kappa), kappa / 1.0, 1e-15);
  EXPECT_NEAR(withinArmRisk(linksFromOrigins(hook(0.1), 0.0), kappa), kappa / 0.1, 1e-15);
  // Touching links: infinite risk.
  EXPECT_EQ(withinArmRisk(linksFromOrigins(hook(0.0), 0.0), kappa),
            std::numeric_limits<double>::infinity());
  // Two links only: no pair (i, i + 2).
  EXPECT_EQ(
      withinArmRisk(
          linksFromOrigins({Vector3d(0, 0, 0), Vector3d(0, 0, 1), Vector3d(1, 0, 1)}, 0.0), kappa),
      0.0);
  // Four links: pairs (0, 2) and (1, 3). A square spiral: link 3 runs from (0.2, 0, 0.5)
  // to (0.2, 0, 0.9), 0.1 below link 1 (z = 1, x in [0, 1]) and 0.2 from link 0.
  auto spiral = hook(0.2);
  spiral.push_back(Vector3d(0.2, 0, 0.9));
  EXPECT_NEAR(withinArmRisk(linksFromOrigins(spiral, 0.0), kappa), kappa / 0.2 + kappa / 0.1,
              1e-15);
}

TEST(DangerField, BetweenArmsRiskByHand) {
  const double kappa = 2e-4;
  // Two single-link arms, vertical, 0.5 apart: one pair.
  const std::vector<Segment> left{{Vector3d(0, 0, 0), Vector3d(0, 0, 1)}};
  const std::vector<Segment> right{{Vector3d(0.5, 0, 0), Vector3d(0.5, 0, 1)}};
  EXPECT_NEAR(betweenArmsRisk(left, right, kappa), kappa / 0.5, 1e-15);
  // A second link on the right arm bending over to (0.5, 0, 1) -> (0.1, 0, 1): 0.1 away.
  std::vector<Segment> bent = right;
  bent.push_back({Vector3d(0.5, 0, 1), Vector3d(0.1, 0, 1)});
  EXPECT_NEAR(betweenArmsRisk(left, bent, kappa), kappa / 0.5 + kappa / 0.1, 1e-15);
  EXPECT_EQ(betweenArmsRisk(left, {}, kappa), 0.0);
}

TEST(DangerField, RejectsAtLambda) {
  DangerFieldParams params;
  params.kappaLinks = 1.5e-3;
  params.kappaArms = 2e-4;
  params.lambda = 0.018;
  // kappa / 0.1 = 0.015 < 0.018: accepted; kappa / 0.05 = 0.03: rejected.
  const auto open = assessDanger({linksFromOrigins(hook(0.1), 0.0)}, params);
  EXPECT_TRUE(open.acceptable);
  EXPECT_NEAR(open.maxWithinArm, 0.015, 1e-15);
  EXPECT_EQ(open.maxBetweenArms, 0.0);
  EXPECT_FALSE(assessDanger({linksFromOrigins(hook(0.05), 0.0)}, params).acceptable);
  // Around the threshold: kappa / d = lambda at d = 1/12.
  EXPECT_FALSE(assessDanger({linksFromOrigins(hook(0.99 / 12.0), 0.0)}, params).acceptable);
  EXPECT_TRUE(assessDanger({linksFromOrigins(hook(1.01 / 12.0), 0.0)}, params).acceptable);
  // Arms: 0.5 apart with kappa 2e-4: 4e-4, fine; with a bent arm 0.01 away: 0.0204.
  params.kappaLinks = 1.5e-3;
  const std::vector<Segment> left{{Vector3d(0, 0, 0), Vector3d(0, 0, 1)}};
  const std::vector<Segment> right{{Vector3d(0.5, 0, 0), Vector3d(0.5, 0, 1)},
                                   {Vector3d(0.5, 0, 1), Vector3d(0.01, 0, 1)}};
  const auto arms = assessDanger({left, right}, params);
  EXPECT_NEAR(arms.maxBetweenArms, 2e-4 / 0.5 + 2e-4 / 0.01, 1e-15);
  EXPECT_FALSE(arms.acceptable);
  EXPECT_EQ(arms.maxWithinArm, 0.0);
}

TEST(DangerField, ParamsValidate) {
  DangerFieldParams params;
  EXPECT_NO_THROW(params.validate());
  params.kappaLinks = 0.0;
  EXPECT_THROW(params.validate(), std::invalid_argument);
  params = {};
  params.lambda = std::numeric_limits<double>::infinity();
  EXPECT_THROW(params.validate(), std::invalid_argument);
  params = {};
  params.minLinkLength = -1.0;
  EXPECT_THROW(params.validate(), std::invalid_argument);
}

}  // namespace
}  // namespace jitstar

namespace jitstar {
namespace {

TEST(DangerFieldFit, PandaKeepsItsCalibrationBaxterIsRefitted) {
  JITSTAR_REQUIRE_SHARED("robots/baxter/baxter_spherized.urdf");
  const DangerFieldFit panda = fitDangerField(RobotModel::panda());
  EXPECT_FALSE(panda.refittedWithin);
  EXPECT_FALSE(panda.refittedBetween);
  EXPECT_EQ(panda.params.kappaLinks, DangerFieldParams{}.kappaLinks);
  EXPECT_GT(panda.freeSamples, 1000u);
  // The Panda calibration rejected 3.5 % (20,000 states); 2,000 states land nearby.
  EXPECT_GT(panda.rejectedWithin, 0.01);
  EXPECT_LT(panda.rejectedWithin, 0.07);

  const RobotModel baxterModel = RobotModel::baxter();
  const DangerFieldFit baxter = fitDangerField(baxterModel);
  EXPECT_GT(baxter.freeSamples, 500u);
  // The Panda's kappas reject most collision-free Baxter states; the refit rejects
  // the Panda's fractions.
  const DangerFieldFit unfitted = fitDangerField(baxterModel, {}, 2000, 1, 1.0);
  EXPECT_GT(std::max(unfitted.rejectedWithin, unfitted.rejectedBetween), 0.5);
  EXPECT_TRUE(baxter.refittedWithin || baxter.refittedBetween);
  EXPECT_NEAR(baxter.rejectedWithin, 0.035, 0.01);
  EXPECT_NEAR(baxter.rejectedBetween, 0.017, 0.01);
  // Seeded: the same fit twice.
  EXPECT_EQ(fitDangerField(baxterModel).params.kappaArms, baxter.params.kappaArms);
}

}  // namespace
}  // namespace jitstar
