// Covering spheres: every point of a link's surface is inside the union (dense samples of
// the Panda's and Baxter's collision geometry, boxes and cylinders of known size), the
// over-approximation is bounded, and equal input gives equal spheres.
#include "jitstar/Spherize.h"

#include <gtest/gtest.h>

#include <cstdio>
#include <map>
#include <string>

#include "jitstar/RobotGeometry.h"
#include "robot/RobotData.h"

namespace jitstar {
namespace {

/** The largest amount by which a point is outside every sphere (<= 0: inside one). */
double worstOutside(const std::vector<Eigen::Vector3d>& points,
                    const std::vector<LinkSphere>& spheres) {
  double worst = -INFINITY;
  for (const auto& p : points) {
    double best = INFINITY;
    for (const LinkSphere& s : spheres) best = std::min(best, (p - s.center).norm() - s.radius);
    worst = std::max(worst, best);
  }
  return worst;
}

std::map<std::string, std::vector<LinkGeometry>> byLink(const std::vector<LinkGeometry>& all) {
  std::map<std::string, std::vector<LinkGeometry>> out;
  for (const LinkGeometry& g : all) out[g.link].push_back(g);
  return out;
}

/** Each link of the robot's URDF is covered at 20k surface samples; returns the coverings. */
std::vector<SpherizedLink> expectCovered(const std::string& urdf, const SpherizeOptions& options) {
  const auto geometry = loadCollisionGeometry(testing::sharedData(urdf));
  const auto links = byLink(geometry);
  const auto spheres = spherize(geometry, options);
  EXPECT_EQ(spheres.size(), links.size());
  for (const SpherizedLink& s : spheres) {
    SCOPED_TRACE(s.link);
    EXPECT_GE(s.spheres.size(), 1u);
    EXPECT_LE(s.spheres.size() - s.keptSpheres, options.maxSpheresPerLink);
    const auto points = sampleSurface(links.at(s.link), 20000, 7);
    EXPECT_GE(points.size(), 20000u);
    EXPECT_LE(worstOutside(points, s.spheres), 1e-9);
    // The union's surface stays near the geometry: within 5 cm, or a fifth of the size of
    // a large link (Baxter's torso and pedestal, 0.6 to 1.3 m across, up to 17 cm).
    Eigen::AlignedBox3d box;
    for (const LinkGeometry& g : links.at(s.link)) {
      for (const auto& v : linkFrameMesh(g).vertices) box.extend(v);
    }
    const double size = box.isEmpty() ? 0.0 : box.diagonal().norm();
    EXPECT_LT(s.overApproximation, std::max(0.05, 0.2 * size)) << size;
  }
  return spheres;
}

TEST(Spherize, EveryPandaMeshIsCoveredAtDenseSurfaceSamples) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda.urdf");
  const auto spheres = expectCovered("robots/panda/panda.urdf", SpherizeOptions{});
  std::size_t total = 0;
  for (const auto& s : spheres) total += s.spheres.size();
  // The shipped panda_spherized.urdf has 59.
  EXPECT_LE(total, 59u);
}

TEST(Spherize, EveryBaxterShapeAndMeshIsCoveredAtDenseSurfaceSamples) {
  JITSTAR_REQUIRE_SHARED("robots/baxter/baxter.urdf");
  const auto spheres = expectCovered("robots/baxter/baxter.urdf", SpherizeOptions{});
  for (const auto& s : spheres) {
    if (s.link == "head") {  // a sphere stays as it is
      ASSERT_EQ(s.spheres.size(), 1u);
      EXPECT_EQ(s.keptSpheres, 1u);
      EXPECT_DOUBLE_EQ(s.spheres[0].radius, 0.22);
    }
  }
}

TEST(Spherize, BoxAndCylinderOfKnownSizeHaveABoundedOverApproximation) {
  LinkGeometry box;
  box.link = "box";
  box.type = LinkGeometry::Type::Box;
  box.dims = Eigen::Vector3d(0.1, 0.1, 0.4);
  box.origin.translation() = Eigen::Vector3d(0.3, 0, 0);
  LinkGeometry cylinder;
  cylinder.link = "cylinder";
  cylinder.type = LinkGeometry::Type::Cylinder;
  cylinder.dims = Eigen::Vector3d(0.06, 0.3, 0.0);
  cylinder.origin.linear() =
      Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 1, 0).normalized()).toRotationMatrix();
  SpherizeOptions options;
  options.maxSpheresPerLink = 6;
  options.measureVolume = true;
  for (const LinkGeometry& g : {box, cylinder}) {
    SCOPED_TRACE(g.link);
    const SpherizedLink s = spherizeLink({g}, options);
    ASSERT_GE(s.spheres.size(), 1u);
    ASSERT_LE(s.spheres.size(), 6u);
    EXPECT_LE(worstOutside(sampleSurface({g}, 20000, 3), s.spheres), 1e-9);
    // With n spheres along the long axis, each holds a slab of length L/n of the
    // cross-section (half-diagonal c): radius sqrt(c^2 + (L/2n)^2), so no boundary
    // point is farther than that radius from the shape; with 6 spheres here about 4 cm.
    const double c = g.type == LinkGeometry::Type::Box ? std::hypot(0.05, 0.05) : 0.06;
    const double slab = (g.type == LinkGeometry::Type::Box ? 0.4 : 0.3) / s.spheres.size();
    EXPECT_LE(s.overApproximation, std::hypot(c, slab / 2)) << s.spheres.size();
    EXPECT_LE(s.overApproximation, 0.045);
    EXPECT_GT(s.overApproximation, 0.0);
    EXPECT_EQ(s.volumeBasis, "mesh");
    EXPECT_GT(s.volumeRatio, 1.0);  // a covering holds the solid's surface and more
    EXPECT_LT(s.volumeRatio, 6.0);
  }
}

TEST(Spherize, SpheresOfTheGeometryStayAsTheyAre) {
  LinkGeometry sphere;
  sphere.link = "ball";
  sphere.type = LinkGeometry::Type::Sphere;
  sphere.dims = Eigen::Vector3d(0.1, 0, 0);
  sphere.origin.translation() = Eigen::Vector3d(1, 2, 3);
  const SpherizedLink s = spherizeLink({sphere});
  ASSERT_EQ(s.spheres.size(), 1u);
  EXPECT_EQ(s.keptSpheres, 1u);
  EXPECT_EQ(s.spheres[0].center, Eigen::Vector3d(1, 2, 3));
  EXPECT_EQ(s.spheres[0].radius, 0.1);
}

TEST(Spherize, EqualInputGivesEqualSpheres) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda.urdf");
  const auto geometry = loadCollisionGeometry(testing::sharedData("robots/panda/panda.urdf"));
  const auto link = byLink(geometry).at("panda_link3");
  const SpherizedLink a = spherizeLink(link), b = spherizeLink(link);
  ASSERT_EQ(a.spheres.size(), b.spheres.size());
  for (std::size_t i = 0; i < a.spheres.size(); ++i) {
    EXPECT_EQ(a.spheres[i].center, b.spheres[i].center);
    EXPECT_EQ(a.spheres[i].radius, b.spheres[i].radius);
  }
  // A smaller budget: fewer spheres, and still a covering.
  SpherizeOptions one;
  one.maxSpheresPerLink = 1;
  const SpherizedLink single = spherizeLink(link, one);
  ASSERT_EQ(single.spheres.size(), 1u);
  EXPECT_LE(worstOutside(sampleSurface(link, 20000, 5), single.spheres), 1e-9);
  EXPECT_GE(single.overApproximation, a.overApproximation);
}

}  // namespace
}  // namespace jitstar
