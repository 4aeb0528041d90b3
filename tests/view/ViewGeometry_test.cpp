// Geometry of the views: primitive extents and arc-length sampling.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "view/Geometry.h"

namespace jitstar::view {
namespace {

TEST(ViewGeometry, ExtentOfARotatedBox) {
  ScenePrimitive box;
  box.type = ScenePrimitive::Type::Box;
  box.dimensions = {0.2, 0.2, 0.1};
  box.pose =
      Eigen::Translation3d(1.0, 0.0, 0.5) * Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ());
  const auto points = extentPoints(box);
  ASSERT_EQ(points.size(), 8u);
  double maxX = -1e9, maxZ = -1e9;
  for (const auto& p : points) {
    maxX = std::max(maxX, p.x());
    maxZ = std::max(maxZ, p.z());
  }
  EXPECT_NEAR(maxX, 1.0 + 0.1 * std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(maxZ, 0.55, 1e-12);
}

TEST(ViewGeometry, ExtentOfCylindersAndSpheres) {
  ScenePrimitive cyl;
  cyl.type = ScenePrimitive::Type::Cylinder;
  cyl.dimensions = {0.4, 0.1};  // height, radius; axis along z
  double minZ = 1e9, maxZ = -1e9, maxY = -1e9;
  for (const auto& p : extentPoints(cyl)) {
    minZ = std::min(minZ, p.z());
    maxZ = std::max(maxZ, p.z());
    maxY = std::max(maxY, p.y());
  }
  EXPECT_NEAR(minZ, -0.2, 1e-12);
  EXPECT_NEAR(maxZ, 0.2, 1e-12);
  EXPECT_NEAR(maxY, 0.1, 1e-12);
  ScenePrimitive sphere;
  sphere.type = ScenePrimitive::Type::Sphere;
  sphere.dimensions = {0.3};
  sphere.pose = Eigen::Translation3d(1, 2, 3) * Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitX());
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
  for (const auto& p : extentPoints(sphere)) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  EXPECT_TRUE(lo.isApprox(Eigen::Vector3d(0.7, 1.7, 2.7)));
  EXPECT_TRUE(hi.isApprox(Eigen::Vector3d(1.3, 2.3, 3.3)));
}

TEST(ViewGeometry, ArcLengthPathInterpolatesAndSamplesIncludeWaypoints) {
  const ArcLengthPath path({Eigen::Vector2d(0, 0), Eigen::Vector2d(3, 4), Eigen::Vector2d(3, 5)});
  EXPECT_DOUBLE_EQ(path.length(), 6.0);
  EXPECT_TRUE(path.at(2.5).isApprox(Eigen::Vector2d(1.5, 2.0)));
  EXPECT_TRUE(path.at(5.5).isApprox(Eigen::Vector2d(3.0, 4.5)));
  EXPECT_EQ(path.at(-1.0), Eigen::Vector2d(0, 0));
  EXPECT_EQ(path.at(7.0), Eigen::Vector2d(3, 5));
  const auto s = sampleLengths(path, 3);  // 0, 3, 6 plus the waypoint at 5
  ASSERT_EQ(s.size(), 4u);
  EXPECT_DOUBLE_EQ(s[1], 3.0);
  EXPECT_DOUBLE_EQ(s[2], 5.0);
}

}  // namespace
}  // namespace jitstar::view
