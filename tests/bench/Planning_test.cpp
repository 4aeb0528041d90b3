// Planning in memory (jitstar/Planning.h): a scene built in code plans as the same scene
// read from YAML, batch validity agrees with one-by-one validity, the motion check is the
// planner's, forward kinematics agrees with one computed from urdfdom's model, pose goals
// end within their tolerances, the collision checker is reused until the scene changes,
// and bad input is refused naming the argument.
#include "jitstar/Planning.h"

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "collision/FloatLanes.h"
#include "jitstar/CollisionChecker.h"
#include "jitstar/MotionRequest.h"
#include "jitstar/Plan.h"
#include "jitstar/RobotProblem.h"
#include "jitstar/Scene.h"
#include "robot/RobotData.h"

namespace jitstar {
namespace {

using bench::PlanError;
using bench::PlanningRobot;

const char* kScene = "mbm/panda/box/scene0001.yaml";
const char* kRequest = "mbm/panda/box/request0001.yaml";

Eigen::Isometry3d pose(double x, double y, double z, double qx, double qy, double qz, double qw) {
  return scenePose({x, y, z}, {qx, qy, qz, qw}, "test");
}

/** scene0001.yaml built in code from the file's numbers. */
Scene boxScene() {
  Scene s;
  s.addCylinder("Can1", 0.14, 0.03,
                pose(0.5408380884576693, 0.3580155146897772, -0.3762264457751537, 0, 0,
                     0.07406844364750122, 0.9972531602635496));
  s.addBox("base", {0.7, 0.7, 0.04},
           pose(0.5699634262116842, 0.1630262043531711, -0.4862264457751538, 0, 0,
                0.07406844364750123, 0.9972531602635496));
  s.addBox("side_back", {0.04, 0.7, 0.7},
           pose(0.9161231321706298, 0.2147316970054624, -0.1262264457751537, 0, 0,
                0.07406844364750123, 0.9972531602635496));
  s.addBox("side_cap", {0.7, 0.7, 0.04},
           pose(0.6688661993428116, 0.1777992022538258, 0.4237735542248464, -0.0283616206065852,
                0.3818591884381666, 0.06842333535374601, 0.9212477548743235));
  s.addBox("side_front", {0.04, 0.7, 0.6},
           pose(0.2238037202527383, 0.1113207117008799, -0.2262264457751538, 0, 0,
                0.07406844364750123, 0.9972531602635496));
  s.addBox("side_left", {0.7, 0.04, 0.7},
           pose(0.6216689188639755, -0.1831335016057747, -0.1262264457751537, 0, 0,
                0.07406844364750123, 0.9972531602635496));
  s.addBox("side_right", {0.7, 0.04, 0.7},
           pose(0.5182579335593929, 0.509185910312117, -0.1262264457751537, 0, 0,
                0.07406844364750123, 0.9972531602635496));
  return s;
}

/** The Panda as request0001 plans it: group panda_arm (its fingers are fixed joints, whose
 *  start values the request gives in vain). */
PlanningRobot requestPanda() { return PlanningRobot::load("panda", "", "panda_arm"); }

Eigen::VectorXd requestStart() {
  Eigen::VectorXd q(7);
  q << 0, -0.785, 0, -2.356, 0, 1.571, 0.785;
  return q;
}

Eigen::VectorXd requestGoal() {
  Eigen::VectorXd q(7);
  q << 0.4534448383669427, 1.7628, 0.1941262264518609, -0.8667848896139277, -0.3798524112731043,
      2.606927984171601, -0.1898611792470702;
  return q;
}

TEST(InMemoryScene, HasTheYamlScenesPrimitivesBitForBit) {
  JITSTAR_REQUIRE_SHARED(kScene);
  const Scene file = loadScene(testing::sharedData(kScene));
  const Scene code = boxScene();
  ASSERT_EQ(file.primitives.size(), code.primitives.size());
  for (std::size_t i = 0; i < file.primitives.size(); ++i) {
    EXPECT_EQ(file.primitives[i].object, code.primitives[i].object);
    EXPECT_EQ(file.primitives[i].dimensions, code.primitives[i].dimensions);
    EXPECT_TRUE(file.primitives[i].pose.matrix() == code.primitives[i].pose.matrix()) << i;
  }
  EXPECT_EQ(code.names(), file.names());
}

TEST(InMemoryPlan, GivesTheYamlScenesPlan) {
  JITSTAR_REQUIRE_SHARED(kScene);
  bench::PlanOptions files;
  files.robot = "panda";
  files.scene = testing::sharedData(kScene);
  files.request = testing::sharedData(kRequest);
  files.maxIterations = 300;
  const bench::PlanResult fromFiles = bench::plan(files);
  ASSERT_TRUE(fromFiles.record.exact);
  bench::PlanOptions memory;
  memory.maxIterations = 300;
  memory.attempts = 2;  // the request's num_planning_attempts
  bench::PlanQuery query;
  query.start = requestStart();
  query.goal = requestGoal();
  const PlanningRobot robot = requestPanda();
  const bench::PlanResult inMemory = bench::planInMemory(robot, boxScene(), query, memory);
  ASSERT_TRUE(inMemory.record.exact);
  EXPECT_EQ(inMemory.record.path, fromFiles.record.path);
  EXPECT_EQ(inMemory.json["final_cost"], fromFiles.json["final_cost"]);
  EXPECT_EQ(inMemory.json["danger_field"], fromFiles.json["danger_field"]);
  EXPECT_TRUE(inMemory.json["problem"]["scene"].is_null());
  EXPECT_EQ(inMemory.json["problem"]["robot"], "panda");
  // The same keys as the file plan's result.
  std::vector<std::string> a, b;
  for (const auto& [k, v] : fromFiles.json.items()) a.push_back(k);
  for (const auto& [k, v] : inMemory.json.items()) b.push_back(k);
  EXPECT_EQ(a, b);
}

TEST(InMemoryPlan, ReusesTheCheckerUntilTheSceneChanges) {
  JITSTAR_REQUIRE_SHARED(kScene);
  const PlanningRobot robot = PlanningRobot::load("panda");
  Scene scene = boxScene();
  bench::PlanOptions o;
  o.maxIterations = 50;
  bench::PlanQuery query;
  query.start = requestStart();
  query.goal = requestGoal();
  bench::planInMemory(robot, scene, query, o);
  bench::planInMemory(robot, scene, query, o);
  EXPECT_EQ(robot.checkersBuilt(), 1u);
  const auto first = robot.checker(scene);
  scene.move("Can1", pose(2, 2, 2, 0, 0, 0, 1));
  bench::planInMemory(robot, scene, query, o);
  EXPECT_EQ(robot.checkersBuilt(), 2u);
  EXPECT_NE(robot.checker(scene), first);
}

TEST(InMemoryPlan, PoseGoalEndsWithinTolerance) {
  JITSTAR_REQUIRE_SHARED(kScene);
  const PlanningRobot robot = PlanningRobot::load("panda");
  const Eigen::Isometry3d hand = robot.model().endEffectorPose(0, requestGoal());
  PoseTarget t;
  t.link = "panda_hand";
  t.position = hand.translation();
  t.orientation = Eigen::Quaterniond(hand.linear());
  t.positionTolerance = 1e-3;
  t.orientationTolerance = Eigen::Vector3d::Constant(1e-2);
  bench::PlanQuery query;
  query.start = requestStart();
  query.poseGoal = {t};
  bench::PlanOptions o;
  o.maxIterations = 300;
  const bench::PlanResult r = bench::planInMemory(robot, boxScene(), query, o);
  ASSERT_TRUE(r.record.exact);
  const auto& end = r.record.path.back();
  std::vector<PoseTarget> targets = {t};
  const auto arms = resolvePoseTargets(robot.model(), targets);
  const PoseError e = poseError(robot.model(), arms[0], targets[0],
                                Eigen::Map<const Eigen::VectorXd>(end.data(), 7));
  EXPECT_TRUE(e.within) << e.position << " " << e.orientation;
  EXPECT_LE(r.json["goal_pose_error"][0]["position"].get<double>(), 1e-3);
}

void expectPlanError(const std::function<void()>& f, const std::string& part) {
  try {
    f();
    ADD_FAILURE() << "no error; expected one naming " << part;
  } catch (const PlanError& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

void expectSceneError(const std::function<void()>& f, const std::string& part) {
  try {
    f();
    ADD_FAILURE() << "no error; expected one naming " << part;
  } catch (const SceneError& e) {
    EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
  }
}

TEST(InMemoryPlan, RefusesBadStartsAndGoals) {
  const PlanningRobot robot = PlanningRobot::load("panda");
  const Scene scene;
  bench::PlanOptions o;
  o.maxIterations = 10;
  bench::PlanQuery q;
  q.start = Eigen::VectorXd::Zero(6);
  q.goal = requestGoal();
  expectPlanError([&] { bench::planInMemory(robot, scene, q, o); }, "start has 6 values");
  q.start = requestStart();
  q.start[2] = std::nan("");
  expectPlanError([&] { bench::planInMemory(robot, scene, q, o); }, "start: the value of joint");
  q.start = requestStart();
  q.goal = Eigen::VectorXd::Zero(8);
  expectPlanError([&] { bench::planInMemory(robot, scene, q, o); }, "goal has 8 values");
  PoseTarget t;
  t.link = "panda_link3";
  t.position = {0.3, 0, 0.5};
  q.goal.resize(0);
  q.poseGoal = {t};
  expectPlanError([&] { bench::planInMemory(robot, scene, q, o); }, "panda_link3");
  expectPlanError(
      [] {
        PlanningRobot::load("panda", "", "", {{"panda_finger_joint1", 0.02}});
      },
      "'panda_finger_joint1' is a fixed joint");
  expectPlanError(
      [] {
        PlanningRobot::load("panda", "", "", {{"panda_joint1", 0.02}});
      },
      "planned joint");
}

TEST(InMemoryScene, RefusesBadObjects) {
  Scene s;
  s.addBox("shelf", {0.4, 0.8, 0.02}, pose(0.6, 0, 0.4, 0, 0, 0, 1));
  const std::uint64_t version = s.version;
  expectSceneError([&] { s.addSphere("shelf", 0.1, {0, 0, 0}); }, "'shelf'");
  expectSceneError(
      [&] {
        s.addBox("b", {0.4, -0.8, 0.02}, pose(0, 0, 0, 0, 0, 0, 1));
      },
      "size[1] must be a positive");
  expectSceneError([&] { s.addCylinder("c", 0.2, 0.0, pose(0, 0, 0, 0, 0, 0, 1)); }, "radius");
  expectSceneError([&] { pose(0, 0, 0, 0, 0, 0, 1.01); }, "not a unit quaternion");
  expectSceneError([&] { pose(0, std::nan(""), 0, 0, 0, 0, 1); }, "position");
  expectSceneError([&] { s.move("table", pose(0, 0, 0, 0, 0, 0, 1)); }, "no object 'table'");
  expectSceneError([&] { s.remove("table"); }, "no object 'table'");
  const double bad[] = {0, 0, std::numeric_limits<double>::infinity()};
  expectSceneError([&] { s.addPoints("cloud", bad, 1, 0.01); }, "point 0");
  EXPECT_EQ(s.version, version);  // refused edits change nothing
  EXPECT_EQ(s.names(), std::vector<std::string>{"shelf"});
  s.remove("shelf");
  EXPECT_NE(s.version, version);
  EXPECT_TRUE(s.names().empty());
}

TEST(InMemoryScene, MovesObjectsRigidly) {
  Scene s;
  const double points[] = {0.1, 0, 0, 0, 0.2, 0};
  s.addPoints("cloud", points, 2, 0.01);
  s.move("cloud", pose(1, 0, 0, 0, 0, std::sqrt(0.5), std::sqrt(0.5)));  // 90 deg about z
  ASSERT_EQ(s.primitives.size(), 2u);
  EXPECT_NEAR(s.primitives[0].pose.translation().x(), 1.0, 1e-12);
  EXPECT_NEAR(s.primitives[0].pose.translation().y(), 0.1, 1e-12);
  EXPECT_NEAR(s.primitives[1].pose.translation().x(), 0.8, 1e-12);
}

/** Random Panda configurations, a fifth of them a little outside the joint limits, in
 *  the box scene (some colliding). */
std::vector<double> randomStates(const RobotModel& robot, std::size_t count) {
  std::mt19937 rng(7);
  std::vector<double> q(count * robot.dof());
  for (std::size_t k = 0; k < count; ++k) {
    for (std::size_t i = 0; i < robot.dof(); ++i) {
      const auto e = static_cast<Eigen::Index>(i);
      const double lo = robot.lowerLimits()[e], hi = robot.upperLimits()[e];
      const double pad = k % 5 == 0 ? 0.05 * (hi - lo) : 0.0;
      q[k * robot.dof() + i] = std::uniform_real_distribution<double>(lo - pad, hi + pad)(rng);
    }
  }
  return q;
}

void expectBatchEqualsSingle(bool avx2) {
  const bool before = collision::avx2LanesActive();
  if (avx2 && !collision::avx2Supported()) GTEST_SKIP() << "no AVX2 here";
  collision::setAvx2Lanes(avx2);
  const RobotModel robot = RobotModel::panda();
  const CollisionChecker checker(robot, boxScene());
  const std::size_t n = 2000;
  const std::vector<double> q = randomStates(robot, n);
  std::unique_ptr<bool[]> batch(new bool[n]);
  checker.validMany(q.data(), n, batch.get());
  std::size_t valid = 0;
  for (std::size_t k = 0; k < n; ++k) {
    EXPECT_EQ(batch[k], checker.isValid(q.data() + k * robot.dof())) << k;
    valid += batch[k] ? 1 : 0;
  }
  collision::setAvx2Lanes(before);
  EXPECT_GT(valid, n / 10);
  EXPECT_LT(valid, n - n / 10);
}

TEST(ValidMany, EqualsIsValidWithoutAvx2) { expectBatchEqualsSingle(false); }
TEST(ValidMany, EqualsIsValidInAvx2Lanes) { expectBatchEqualsSingle(true); }

TEST(MotionValid, IsThePlannersMotionCheck) {
  const RobotModel robot = RobotModel::panda();
  const Scene scene = boxScene();
  const auto checker = std::make_shared<const CollisionChecker>(robot, scene);
  const RobotQuery query(requestStart(), requestGoal());
  const std::vector<double> q = randomStates(robot, 400);
  for (const char* mode : {"certified", "resolution"}) {
    const MotionCheck check = bench::motionCheckOf(mode, 0.03);
    const RobotProblem p = makeRobotProblem(robot, scene, query, check);
    const auto& validator = *p.si->getMotionValidator();
    ompl::base::ScopedState<ompl::base::RealVectorStateSpace> a(p.si->getStateSpace()),
        b(p.si->getStateSpace());
    std::size_t agreeing = 0, free = 0;
    for (std::size_t k = 0; k + 1 < 400; k += 2) {
      // Short motions from valid states, so that some are free.
      const double* x = q.data() + k * 7;
      if (!checker->isValid(x)) continue;
      std::vector<double> y(x, x + 7);
      for (std::size_t i = 0; i < 7; ++i) y[i] += 0.3 * (q[(k + 1) * 7 + i] - x[i]);
      for (unsigned i = 0; i < 7; ++i) {
        a[i] = x[i];
        b[i] = y[i];
      }
      const bool planner = validator.checkMotion(a.get(), b.get());
      const bool ours = bench::motionValid(checker, check, x, y.data());
      agreeing += planner == ours ? 1 : 0;
      free += ours ? 1 : 0;
      EXPECT_EQ(ours, planner) << mode << " " << k;
    }
    EXPECT_GT(free, 5u) << mode;
    EXPECT_GT(agreeing, 20u) << mode;
  }
}

/** Forward kinematics written from urdfdom's model: each joint's origin (xyz, rpy) and
 *  its motion about or along its axis, composed from the root. */
std::map<std::string, Eigen::Isometry3d> urdfdomPoses(const urdf::ModelInterface& model,
                                                      const std::map<std::string, double>& q) {
  std::map<std::string, Eigen::Isometry3d> out;
  std::function<void(const urdf::Link&, const Eigen::Isometry3d&)> walk =
      [&](const urdf::Link& link, const Eigen::Isometry3d& world) {
        out[link.name] = world;
        for (const auto& child : link.child_links) {
          const urdf::Joint& j = *child->parent_joint;
          const urdf::Pose& o = j.parent_to_joint_origin_transform;
          double qx, qy, qz, qw;
          o.rotation.getQuaternion(qx, qy, qz, qw);
          Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
          t.linear() = Eigen::Quaterniond(qw, qx, qy, qz).toRotationMatrix();
          t.translation() = Eigen::Vector3d(o.position.x, o.position.y, o.position.z);
          const auto found = q.find(j.name);
          const double v = found == q.end() ? 0.0 : found->second;
          const Eigen::Vector3d axis(j.axis.x, j.axis.y, j.axis.z);
          Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
          if (j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS) {
            motion.linear() = Eigen::AngleAxisd(v, axis.normalized()).toRotationMatrix();
          } else if (j.type == urdf::Joint::PRISMATIC) {
            motion.translation() = v * axis.normalized();
          }
          walk(*child, world * t * motion);
        }
      };
  walk(*model.getRoot(), Eigen::Isometry3d::Identity());
  return out;
}

TEST(ForwardKinematics, AgreesWithUrdfdomsModel) {
  const std::string path = RobotModel::dataDirectory() + "/robots/panda/panda_spherized.urdf";
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(text.str());
  ASSERT_TRUE(model);
  const PlanningRobot robot = PlanningRobot::load("panda");
  const std::vector<double> states = randomStates(robot.model(), 50);
  for (std::size_t k = 0; k < 50; ++k) {
    const Eigen::Map<const Eigen::VectorXd> q(states.data() + k * 7, 7);
    std::map<std::string, double> values;
    for (std::size_t i = 0; i < 7; ++i)
      values[robot.model().jointNames()[i]] = q[static_cast<Eigen::Index>(i)];
    const auto reference = urdfdomPoses(*model, values);
    const auto poses = bench::forwardKinematics(robot.model(), q);
    ASSERT_EQ(poses.size(), reference.size());
    for (const auto& [link, pose] : poses) {
      ASSERT_TRUE(reference.count(link)) << link;
      EXPECT_LE((pose.matrix() - reference.at(link).matrix()).cwiseAbs().maxCoeff(), 1e-12) << link;
    }
  }
}

TEST(ForwardKinematics, SpheresAreTheLinksSpheresInTheWorld) {
  const PlanningRobot robot = PlanningRobot::load("panda");
  const Eigen::VectorXd q = requestGoal();
  const bench::WorldSpheres s = bench::worldSpheres(robot.model(), q);
  const auto poses = robot.model().linkPoses(q);
  ASSERT_EQ(static_cast<std::size_t>(s.spheres.rows()), s.links.size());
  ASSERT_GT(s.links.size(), 20u);
  std::size_t row = 0;
  for (std::size_t i = 0; i < robot.model().links().size(); ++i) {
    for (const LinkSphere& sphere : robot.model().links()[i].spheres) {
      EXPECT_EQ(s.links[row], i);
      const Eigen::Vector3d c = poses[i] * sphere.center;
      EXPECT_EQ(s.spheres(static_cast<Eigen::Index>(row), 0), c.x());
      EXPECT_EQ(s.spheres(static_cast<Eigen::Index>(row), 3), sphere.radius);
      ++row;
    }
  }
  const std::vector<double> sigma = bench::sigmaMinPerArm(robot.model(), q);
  ASSERT_EQ(sigma.size(), 1u);
  EXPECT_EQ(sigma[0], robot.model().sigmaMin(0, q));
}

}  // namespace
}  // namespace jitstar
