// Geometry of the path view: convex hulls, projected outlines and arc-length sampling.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include "view/Geometry.h"

namespace jitstar::view {
namespace {

TEST(ViewGeometry, ConvexHullDropsInteriorAndCollinearPoints) {
  const auto hull = convexHull({{0, 0}, {1, 0}, {1, 1}, {0, 1}, {0.5, 0.5}, {0.5, 0}, {0, 0}});
  ASSERT_EQ(hull.size(), 4u);
  double area = 0.0;  // shoelace: positive for counter-clockwise
  for (std::size_t i = 0; i < hull.size(); ++i) {
    const auto& a = hull[i];
    const auto& b = hull[(i + 1) % hull.size()];
    area += a.x() * b.y() - b.x() * a.y();
  }
  EXPECT_NEAR(area / 2.0, 1.0, 1e-12);
}

TEST(ViewGeometry, RotatedBoxProjectsToARotatedRectangle) {
  ScenePrimitive box;
  box.type = ScenePrimitive::Type::Box;
  box.dimensions = {0.2, 0.2, 0.1};
  box.pose =
      Eigen::Translation3d(1.0, 0.0, 0.5) * Eigen::AngleAxisd(M_PI / 4, Eigen::Vector3d::UnitZ());
  const Outline top = projectPrimitive(box, {0, 1});
  ASSERT_EQ(top.polygon.size(), 4u);
  double maxX = -1e9;
  for (const auto& p : top.polygon) maxX = std::max(maxX, p.x());
  EXPECT_NEAR(maxX, 1.0 + 0.1 * std::sqrt(2.0), 1e-12);
  const Outline front = projectPrimitive(box, {0, 2});
  ASSERT_EQ(front.polygon.size(), 4u);
  double maxZ = -1e9;
  for (const auto& p : front.polygon) maxZ = std::max(maxZ, p.y());
  EXPECT_NEAR(maxZ, 0.55, 1e-12);
}

TEST(ViewGeometry, CylinderAndSphereOutlines) {
  ScenePrimitive cyl;
  cyl.type = ScenePrimitive::Type::Cylinder;
  cyl.dimensions = {0.4, 0.1};  // height, radius; axis along z
  const Outline side = projectPrimitive(cyl, {1, 2});
  double minZ = 1e9, maxZ = -1e9, maxY = -1e9;
  for (const auto& p : side.polygon) {
    minZ = std::min(minZ, p.y());
    maxZ = std::max(maxZ, p.y());
    maxY = std::max(maxY, p.x());
  }
  EXPECT_NEAR(minZ, -0.2, 1e-12);
  EXPECT_NEAR(maxZ, 0.2, 1e-12);
  EXPECT_NEAR(maxY, 0.1, 1e-12);
  ScenePrimitive sphere;
  sphere.type = ScenePrimitive::Type::Sphere;
  sphere.dimensions = {0.3};
  sphere.pose.translation() = Eigen::Vector3d(1, 2, 3);
  const Outline c = projectPrimitive(sphere, {1, 2});
  EXPECT_TRUE(c.circle);
  EXPECT_EQ(c.center, Eigen::Vector2d(2, 3));
  EXPECT_DOUBLE_EQ(c.radius, 0.3);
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
