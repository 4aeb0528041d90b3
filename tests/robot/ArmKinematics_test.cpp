// The compiled arm kinematics (ArmKinematics) against RobotModel's generic transforms:
// joint origins, Jacobians and sigma_min on random states of every robot kind (URDF
// arms, two arms in one model, Baxter, a DH arm with prismatic and tilted joints).
#include "robot/ArmKinematics.h"

#include <gtest/gtest.h>

#include <Eigen/SVD>
#include <fstream>
#include <random>
#include <string>

#include "jitstar/Robot.h"
#include "robot/RobotData.h"

namespace jitstar {
namespace {

Eigen::VectorXd uniform(const RobotModel& robot, std::mt19937& rng) {
  Eigen::VectorXd q(static_cast<Eigen::Index>(robot.dof()));
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    q[i] = std::uniform_real_distribution<>(robot.lowerLimits()[i], robot.upperLimits()[i])(rng);
  }
  return q;
}

/** A DH arm with a prismatic joint between revolute ones and non-trivial twists. */
RobotModel prismaticDhArm() {
  const std::string path = ::testing::TempDir() + "/prismatic_dh.json";
  std::ofstream(path) << R"({"convention": "modified", "joints": [
      {"a": 0.0, "d": 0.3, "alpha": 0.0, "lower": -2.8, "upper": 2.8},
      {"a": 0.1, "d": 0.0, "alpha": -1.5707963, "lower": -1.7, "upper": 1.7},
      {"a": 0.0, "d": 0.2, "alpha": 0.7, "theta": 0.3, "type": "prismatic",
       "lower": 0.0, "upper": 0.5},
      {"a": 0.25, "d": 0.0, "alpha": 1.1, "lower": -2.0, "upper": 2.0},
      {"a": 0.0, "d": 0.15, "alpha": -0.4, "lower": -2.0, "upper": 2.0},
      {"a": 0.05, "d": 0.0, "alpha": 1.5707963, "lower": -2.5, "upper": 2.5},
      {"a": 0.0, "d": 0.1, "alpha": -1.5707963, "lower": -2.9, "upper": 2.9}],
      "flange": {"a": 0.0, "d": 0.12, "alpha": 0.0, "theta": 0.4}})";
  return RobotModel::fromDh(path);
}

void expectAgreesWithTheModel(const RobotModel& robot, const std::string& name, int states) {
  const auto arms = ArmKinematics::ofModel(robot);
  ASSERT_EQ(arms.size(), robot.numArms()) << name;
  std::mt19937 rng(31);
  double worstOrigin = 0.0, worstJacobian = 0.0, worstSigma = 0.0;
  for (int k = 0; k < states; ++k) {
    const Eigen::VectorXd q = uniform(robot, rng);
    for (std::size_t a = 0; a < arms.size(); ++a) {
      const ArmKinematics& arm = arms[a];
      const auto reference = robot.armJointOrigins(a, q);
      ASSERT_EQ(reference.size(), arm.numJoints() + 2) << name;
      Eigen::Vector3d origins[ArmKinematics::kMaxJoints + 2];
      arm.jointOrigins(q.data(), origins);
      for (std::size_t i = 0; i < reference.size(); ++i) {
        worstOrigin = std::max(worstOrigin, (origins[i] - reference[i]).norm());
      }
      const Eigen::MatrixXd j = robot.jacobian(a, q);
      Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, ArmKinematics::kMaxJoints> fast;
      arm.jacobian(q.data(), fast);
      ASSERT_EQ(fast.cols(), j.cols()) << name;
      worstJacobian = std::max(worstJacobian, (fast - j).cwiseAbs().maxCoeff());
      // sigma_min against an SVD of the reference Jacobian (independent of both
      // eigenvalue paths).
      const Eigen::JacobiSVD<Eigen::MatrixXd> svd(j);
      const double sigma = svd.singularValues()[svd.singularValues().size() - 1];
      worstSigma = std::max(worstSigma, std::abs(arm.sigmaMin(q.data()) - sigma));
      ASSERT_NEAR(arm.sigmaMin(q.data()), robot.sigmaMin(a, q), 1e-9) << name << " state " << k;
    }
  }
  EXPECT_LT(worstOrigin, 1e-12) << name;
  EXPECT_LT(worstJacobian, 1e-12) << name;
  EXPECT_LT(worstSigma, 1e-9) << name;
  std::cout << "[ ARMS     ] " << name << ": " << states << " states, largest differences "
            << worstOrigin << " m (origins), " << worstJacobian << " (Jacobian), " << worstSigma
            << " (sigma_min)\n";
}

TEST(ArmKinematics, AgreesWithTheModelOnRandomStatesOfEveryRobotKind) {
  expectAgreesWithTheModel(prismaticDhArm(), "prismatic DH arm", 2000);
  expectAgreesWithTheModel(RobotModel::fromDh(testing::repoData("robots/panda_dh.yaml")),
                           "Panda (DH)", 2000);
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  expectAgreesWithTheModel(RobotModel::panda(), "Panda", 5000);
  expectAgreesWithTheModel(RobotModel::twoPandas(), "two Pandas", 2000);
  JITSTAR_REQUIRE_SHARED("robots/baxter/baxter_spherized.urdf");
  expectAgreesWithTheModel(RobotModel::baxter(), "Baxter", 2000);
}

TEST(ArmKinematics, FollowsAHeldJointOnTheChain) {
  // A joint that is no state coordinate, held at a value, above an arm: the compiled chain
  // keeps the value it had when compiled, as the model does at that time.
  const std::string path = ::testing::TempDir() + "/held_joint.urdf";
  std::ofstream(path) << R"(<robot name="held">
    <link name="base"/><link name="turret"/><link name="l1"/><link name="l2"/>
    <joint name="turn" type="revolute"><parent link="base"/><child link="turret"/>
      <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
    <joint name="j1" type="revolute"><parent link="turret"/><child link="l1"/>
      <origin xyz="0.2 0 0.1" rpy="0.3 0 0"/><axis xyz="0 1 0"/>
      <limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
    <joint name="j2" type="prismatic"><parent link="l1"/><child link="l2"/>
      <origin xyz="0 0 0.3"/><axis xyz="0.6 0 0.8"/>
      <limit lower="0" upper="0.4" effort="1" velocity="1"/></joint>
  </robot>)";
  RobotModel robot = RobotModel::fromUrdf(path, "", {{"turret", "l2"}});
  ASSERT_EQ(robot.dof(), 2u);
  ASSERT_TRUE(robot.setFixedJointValue("turn", 0.8));
  const ArmKinematics arm(robot, 0);
  Eigen::VectorXd q(2);
  q << 0.5, 0.25;
  Eigen::Vector3d origins[ArmKinematics::kMaxJoints + 2];
  arm.jointOrigins(q.data(), origins);
  const auto reference = robot.armJointOrigins(0, q);
  ASSERT_EQ(reference.size(), 4u);
  for (std::size_t i = 0; i < 4; ++i) EXPECT_LT((origins[i] - reference[i]).norm(), 1e-12) << i;
  Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, ArmKinematics::kMaxJoints> j;
  arm.jacobian(q.data(), j);
  EXPECT_LT((j - robot.jacobian(0, q)).cwiseAbs().maxCoeff(), 1e-12);
  // The turret's angle moves the arm: a model held at another value differs.
  ASSERT_TRUE(robot.setFixedJointValue("turn", -0.4));
  EXPECT_GT((robot.armJointOrigins(0, q)[3] - origins[3]).norm(), 1e-3);
}

TEST(ArmKinematics, RefusesAnArmIndexOutOfRange) {
  const RobotModel robot = prismaticDhArm();
  EXPECT_THROW(ArmKinematics(robot, 1), RobotError);
}

}  // namespace
}  // namespace jitstar
