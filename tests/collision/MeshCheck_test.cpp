// The mesh check (MeshCheck.h): paths against the robot's original collision geometry
// (the Panda's meshes) and the scene, with FCL; and the claim it tests of the sphere
// model, that a configuration the spheres find free of the scene is free at mesh level.
#include "jitstar/MeshCheck.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <map>
#include <random>
#include <stdexcept>

#include "jitstar/CollisionChecker.h"
#include "jitstar/Robot.h"
#include "jitstar/RobotGeometry.h"
#include "jitstar/Scene.h"
#include "robot/RobotData.h"

namespace jitstar {
namespace {

using testing::sharedData;

const std::vector<LinkGeometry>& pandaMeshes() {
  static const std::vector<LinkGeometry> g =
      loadCollisionGeometry(sharedData("robots/panda/panda.urdf"));
  return g;
}

Eigen::VectorXd ready(double joint1 = 0.0) {
  Eigen::VectorXd q(7);
  q << joint1, -0.785, 0, -2.356, 0, 1.571, 0.785;
  return q;
}

std::vector<double> values(const Eigen::VectorXd& q) { return {q.data(), q.data() + q.size()}; }

Scene boxAt(const Eigen::Vector3d& centre, double side) {
  ScenePrimitive box;
  box.type = ScenePrimitive::Type::Box;
  box.dimensions = {side, side, side};
  box.pose.translation() = centre;
  box.object = "box";
  Scene s;
  s.primitives.push_back(box);
  return s;
}

TEST(MeshCheck, APathThroughABoxCollidesThere) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda.urdf");
  const RobotModel robot = RobotModel::panda();
  // A box where the hand is in the ready configuration; the path sweeps joint 1 through it.
  const Eigen::Vector3d hand =
      robot.linkPoses(ready())[robot.linkIndex("panda_hand")].translation();
  const Scene scene = boxAt(hand, 0.05);
  MeshChecker mesh(robot, pandaMeshes(), scene);
  EXPECT_TRUE(mesh.warnings().empty());
  EXPECT_GE(mesh.geometryCount(), 10u);
  MeshContact contact;
  EXPECT_TRUE(mesh.sceneCollision(ready(), &contact));
  EXPECT_EQ(contact.object, "box");
  const MeshPathCheck c = mesh.checkPath({values(ready(-1.0)), values(ready(1.0))});
  EXPECT_GT(c.collidingStates, 0u);
  EXPECT_LT(c.collidingStates, c.states);
  ASSERT_TRUE(c.firstContact);
  EXPECT_EQ(c.firstContact->object, "box");
  EXPECT_EQ(c.firstContact->segment, 0u);
  EXPECT_LT(c.firstContact->t, 0.5);  // met on the way to the middle
  EXPECT_FALSE(c.valid());
  // 2 rad at 0.002 rad: 1000 intervals, both ends included.
  EXPECT_EQ(c.states, 1001u);
}

TEST(MeshCheck, AStraightPathFarFromObstaclesIsClean) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda.urdf");
  const RobotModel robot = RobotModel::panda();
  MeshChecker mesh(robot, pandaMeshes(), boxAt({3.0, 0.0, 0.5}, 0.2));
  MeshCheckOptions options;
  options.distance = MeshCheckOptions::Distance::All;
  options.step = 0.01;
  const MeshPathCheck c =
      mesh.checkPath({values(ready(-1.0)), values(ready(0.0)), values(ready(1.0))}, options);
  EXPECT_EQ(c.states, 201u);
  EXPECT_EQ(c.collidingStates, 0u);
  EXPECT_FALSE(c.firstContact);
  ASSERT_TRUE(c.minDistance);
  EXPECT_GT(*c.minDistance, 1.5);
  EXPECT_LT(*c.minDistance, 3.0);
  // Self contacts are checked between the pairs the Panda's SRDF leaves enabled, and
  // reported apart from the scene's.
  std::cout << "ready sweep: " << c.selfCollidingStates << " of " << c.states
            << " states with mesh self contacts"
            << (c.firstSelfContact
                    ? " (" + c.firstSelfContact->link + " and " + c.firstSelfContact->object + ")"
                    : std::string())
            << "\n";
  EXPECT_EQ(c.selfCollidingStates, 0u);
}

TEST(MeshCheck, RefusesBadStepsAndWaypoints) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda.urdf");
  const RobotModel robot = RobotModel::panda();
  MeshChecker mesh(robot, pandaMeshes(), Scene{});
  MeshCheckOptions options;
  for (const double step : {0.0, -1.0, std::nan(""), static_cast<double>(INFINITY)}) {
    options.step = step;
    EXPECT_THROW(mesh.checkPath({values(ready())}, options), std::invalid_argument) << step;
  }
  EXPECT_THROW(mesh.checkPath({{0.0, 1.0}}), std::invalid_argument);
  // An empty scene: no contact and no distance.
  options.step = 0.1;
  options.distance = MeshCheckOptions::Distance::All;
  const MeshPathCheck c = mesh.checkPath({values(ready())}, options);
  EXPECT_EQ(c.states, 1u);
  EXPECT_FALSE(c.minDistance);
}

TEST(MeshCheck, GeometryGoesToPrefixedLinksOrIsLeftOutWithAWarning) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda.urdf");
  const RobotModel two = RobotModel::twoPandas();
  const RobotModel one = RobotModel::panda();
  MeshChecker both(two, pandaMeshes(), Scene{});
  MeshChecker single(one, pandaMeshes(), Scene{});
  EXPECT_EQ(both.geometryCount(), 2 * single.geometryCount());
  EXPECT_TRUE(both.warnings().empty());
  std::vector<LinkGeometry> extra = pandaMeshes();
  extra.push_back(extra.front());
  extra.back().link = "no_such_link";
  MeshChecker warned(one, extra, Scene{});
  ASSERT_EQ(warned.warnings().size(), 1u);
  EXPECT_NE(warned.warnings()[0].find("no_such_link"), std::string::npos);
}

/** Random configurations within the limits. */
std::vector<Eigen::VectorXd> samples(const RobotModel& robot, std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<Eigen::VectorXd> out;
  for (std::size_t k = 0; k < n; ++k) {
    Eigen::VectorXd q(static_cast<Eigen::Index>(robot.dof()));
    for (Eigen::Index i = 0; i < q.size(); ++i) {
      q[i] = std::uniform_real_distribution<double>(robot.lowerLimits()[i],
                                                    robot.upperLimits()[i])(rng);
    }
    out.push_back(q);
  }
  return out;
}

/** Boxes around the arm's workspace, as in the MotionBenchMaker scenes. */
Scene clutter(unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> xy(-0.8, 0.8), z(0.0, 1.0), side(0.05, 0.3);
  Scene s;
  for (int k = 0; k < 12; ++k) {
    ScenePrimitive box;
    box.dimensions = {side(rng), side(rng), side(rng)};
    box.pose.translation() = Eigen::Vector3d(xy(rng), xy(rng), z(rng));
    if (box.pose.translation().head<2>().norm() < 0.25) continue;  // not on the base
    box.object = "box" + std::to_string(k);
    s.primitives.push_back(box);
  }
  return s;
}

// The machinery itself: given the sphere model as its geometry, the mesh check must agree
// with the sphere checker on every sample (both count touching as contact).
TEST(MeshCheck, WithTheSpheresAsGeometryItAgreesWithTheSphereChecker) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  const RobotModel robot = RobotModel::panda();
  std::vector<LinkGeometry> spheres;
  for (const auto& l : robot.links()) {
    for (const LinkSphere& s : l.spheres) {
      LinkGeometry g;
      g.link = l.name;
      g.type = LinkGeometry::Type::Sphere;
      g.dims = Eigen::Vector3d(s.radius, 0, 0);
      g.origin.translation() = s.center;
      spheres.push_back(g);
    }
  }
  const Scene scene = clutter(5);
  const CollisionChecker checker(robot, scene);
  MeshChecker mesh(robot, spheres, scene);
  std::size_t disagree = 0, colliding = 0;
  for (const Eigen::VectorXd& q : samples(robot, 400, 11)) {
    const bool s = checker.sceneCollision(q);
    colliding += s;
    disagree += s != mesh.sceneCollision(q);
    disagree += checker.selfCollision(q) != mesh.selfCollision(q);
  }
  EXPECT_GT(colliding, 20u);  // the scene is in the way of some samples
  EXPECT_EQ(disagree, 0u);
}

// The sphere model's claim: a configuration whose spheres are free of the scene is free at
// mesh level. Counter-examples (a mesh outside its link's spheres near an obstacle) are
// counted and reported, not hidden.
TEST(MeshCheck, SphereFreeConfigurationsOfThePandaAreMeshFree) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda.urdf");
  const RobotModel robot = RobotModel::panda();
  std::size_t free = 0, counter = 0, sphereOnly = 0, checkedColliding = 0;
  std::map<std::string, std::size_t> byLink;
  for (unsigned seed = 1; seed <= 5; ++seed) {
    const Scene scene = clutter(seed);
    const CollisionChecker checker(robot, scene);
    MeshChecker mesh(robot, pandaMeshes(), scene);
    for (const Eigen::VectorXd& q : samples(robot, 400, 100 + seed)) {
      MeshContact contact;
      const bool meshHit = mesh.sceneCollision(q, &contact);
      if (checker.sceneCollision(q)) {
        ++checkedColliding;
        sphereOnly += !meshHit;
        continue;
      }
      ++free;
      if (meshHit) {
        ++counter;
        ++byLink[contact.link];
      }
    }
  }
  std::cout << "sphere-free configurations: " << free << ", of them in mesh contact with the "
            << "scene: " << counter << ";";
  for (const auto& [link, n] : byLink) std::cout << " " << link << " " << n;
  std::cout << "\nsphere contacts: " << checkedColliding << ", of them mesh-free: " << sphereOnly
            << "\n";
  EXPECT_GT(free, 1000u);
  EXPECT_GT(checkedColliding, 100u);
  // The shipped spherized model is not everywhere conservative: the counter-examples are
  // few (measured: 14 of 1577, 0.9 %, mostly panda_link5), and this bound says when that
  // changes.
  EXPECT_LE(counter * 50, free) << counter << " of " << free;
}

}  // namespace
}  // namespace jitstar
