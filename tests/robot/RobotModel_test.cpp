#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <fstream>
#include <random>

#include "jitstar/Robot.h"
#include "robot/RobotData.h"

namespace jitstar {
namespace {

using testing::repoData;
using testing::sharedData;

Eigen::VectorXd randomState(const RobotModel& r, std::mt19937& rng) {
  Eigen::VectorXd q(static_cast<Eigen::Index>(r.dof()));
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    std::uniform_real_distribution<double> u(r.lowerLimits()[i], r.upperLimits()[i]);
    q[i] = u(rng);
  }
  return q;
}

/** Finite-difference Jacobian from endEffectorPose (central differences). */
Eigen::Matrix<double, 6, Eigen::Dynamic> numericJacobian(const RobotModel& r, std::size_t arm,
                                                         const Eigen::VectorXd& q) {
  const auto joints = r.armJoints(arm);
  Eigen::Matrix<double, 6, Eigen::Dynamic> j(6, static_cast<Eigen::Index>(joints.size()));
  const double h = 1e-6;
  for (std::size_t k = 0; k < joints.size(); ++k) {
    Eigen::VectorXd qp = q, qm = q;
    qp[static_cast<Eigen::Index>(joints[k])] += h;
    qm[static_cast<Eigen::Index>(joints[k])] -= h;
    const Eigen::Isometry3d tp = r.endEffectorPose(arm, qp), tm = r.endEffectorPose(arm, qm);
    const auto col = static_cast<Eigen::Index>(k);
    j.block<3, 1>(0, col) = (tp.translation() - tm.translation()) / (2 * h);
    // Angular velocity: vee of (Rp - Rm)/(2h) * R^T.
    const Eigen::Matrix3d w =
        (tp.linear() - tm.linear()) / (2 * h) * r.endEffectorPose(arm, q).linear().transpose();
    j.block<3, 1>(3, col) =
        Eigen::Vector3d(w(2, 1) - w(1, 2), w(0, 2) - w(2, 0), w(1, 0) - w(0, 1)) / 2;
  }
  return j;
}

TEST(RobotModel, PandaFromUrdfHasSevenJointsAndSpheres) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  const RobotModel r = RobotModel::panda();
  ASSERT_EQ(r.dof(), 7u);
  ASSERT_EQ(r.numArms(), 1u);
  for (int i = 0; i < 7; ++i) EXPECT_EQ(r.jointNames()[i], "panda_joint" + std::to_string(i + 1));
  EXPECT_EQ(r.arm(0).baseLink, "panda_link0");
  EXPECT_EQ(r.arm(0).tipLink, "panda_hand");
  EXPECT_DOUBLE_EQ(r.lowerLimits()[0], -2.9671);
  EXPECT_DOUBLE_EQ(r.upperLimits()[3], 0.0873);
  std::size_t spheres = 0;
  for (const auto& l : r.links()) spheres += l.spheres.size();
  EXPECT_EQ(spheres, 59u);
  // SRDF pairs and adjacency are excluded; the hand and link5 are not.
  EXPECT_TRUE(r.collisionDisabled(r.linkIndex("panda_link0"), r.linkIndex("panda_link1")));
  EXPECT_TRUE(r.collisionDisabled(r.linkIndex("panda_hand"), r.linkIndex("panda_link7")));
  EXPECT_FALSE(r.collisionDisabled(r.linkIndex("panda_hand"), r.linkIndex("panda_link2")));
}

TEST(RobotModel, BaxterHasBothArmsLeftFirst) {
  JITSTAR_REQUIRE_SHARED("robots/baxter/baxter_spherized.urdf");
  const RobotModel r = RobotModel::baxter();
  ASSERT_EQ(r.dof(), 14u);
  ASSERT_EQ(r.numArms(), 2u);
  const char* names[] = {"s0", "s1", "e0", "e1", "w0", "w1", "w2"};
  for (int i = 0; i < 7; ++i) {
    EXPECT_EQ(r.jointNames()[i], std::string("left_") + names[i]);
    EXPECT_EQ(r.jointNames()[7 + i], std::string("right_") + names[i]);
  }
  EXPECT_EQ(r.armJoints(1).front(), 7u);
  EXPECT_TRUE(r.hasJoint("head_pan"));
  EXPECT_FALSE(r.hasJoint("no_such_joint"));
}

TEST(RobotModel, PandaUrdfMatchesModifiedDhTable) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  const RobotModel urdf = RobotModel::fromUrdf(sharedData("robots/panda/panda_spherized.urdf"), "",
                                               {{"panda_link0", "panda_link8"}});
  const RobotModel dh = RobotModel::fromDh(repoData("robots/panda_dh.yaml"));
  ASSERT_EQ(dh.dof(), 7u);
  EXPECT_EQ(dh.jointNames(), urdf.jointNames());
  EXPECT_TRUE(dh.lowerLimits().isApprox(urdf.lowerLimits()));
  std::mt19937 rng(3);
  for (int k = 0; k < 50; ++k) {
    const Eigen::VectorXd q = randomState(urdf, rng);
    const Eigen::Isometry3d a = urdf.endEffectorPose(0, q), b = dh.endEffectorPose(0, q);
    EXPECT_LT((a.translation() - b.translation()).norm(), 1e-9) << "q = " << q.transpose();
    EXPECT_LT((a.linear() - b.linear()).norm(), 1e-9) << "q = " << q.transpose();
    EXPECT_LT((urdf.jacobian(0, q) - dh.jacobian(0, q)).norm(), 1e-9);
  }
}

TEST(RobotModel, PandaZeroPoseIsTheDocumentedFlange) {
  const RobotModel dh = RobotModel::fromDh(repoData("robots/panda_dh.yaml"));
  const Eigen::Isometry3d t = dh.endEffectorPose(0, Eigen::VectorXd::Zero(7));
  // All joints zero: x = a4 + a5... = 0.088, z = 0.333 + 0.316 + 0.384 - 0.107.
  EXPECT_NEAR(t.translation().x(), 0.088, 1e-12);
  EXPECT_NEAR(t.translation().y(), 0.0, 1e-12);
  EXPECT_NEAR(t.translation().z(), 0.333 + 0.316 + 0.384 - 0.107, 1e-12);
  EXPECT_NEAR(t.linear()(2, 2), -1.0, 1e-12);  // flange points down
}

TEST(RobotModel, JacobianMatchesFiniteDifferences) {
  JITSTAR_REQUIRE_SHARED("robots/baxter/baxter_spherized.urdf");
  std::mt19937 rng(5);
  for (const RobotModel& r : {RobotModel::panda(), RobotModel::baxter(), RobotModel::twoPandas()}) {
    for (std::size_t arm = 0; arm < r.numArms(); ++arm) {
      for (int k = 0; k < 20; ++k) {
        const Eigen::VectorXd q = randomState(r, rng);
        const auto analytic = r.jacobian(arm, q);
        const auto numeric = numericJacobian(r, arm, q);
        ASSERT_EQ(analytic.cols(), 7);
        EXPECT_LT((analytic - numeric).cwiseAbs().maxCoeff(), 1e-6)
            << r.name() << " arm " << arm << "\n"
            << analytic << "\n"
            << numeric;
      }
    }
  }
}

TEST(RobotModel, StandardDhPlanarArmFk) {
  // Two-link planar arm, standard DH: x = l1 cos q1 + l2 cos(q1 + q2).
  const std::string path = ::testing::TempDir() + "/planar_dh.json";
  std::ofstream(path) << R"({"convention": "standard", "joints": [
      {"a": 0.5, "d": 0, "alpha": 0, "lower": -3, "upper": 3},
      {"a": 0.3, "d": 0, "alpha": 0, "lower": -3, "upper": 3}]})";
  const RobotModel r = RobotModel::fromDh(path);
  Eigen::VectorXd q(2);
  q << 0.4, -1.1;
  const Eigen::Vector3d p = r.endEffectorPose(0, q).translation();
  EXPECT_NEAR(p.x(), 0.5 * std::cos(0.4) + 0.3 * std::cos(0.4 - 1.1), 1e-12);
  EXPECT_NEAR(p.y(), 0.5 * std::sin(0.4) + 0.3 * std::sin(0.4 - 1.1), 1e-12);
  const auto j = r.jacobian(0, q);
  EXPECT_NEAR(j(0, 1), -0.3 * std::sin(0.4 - 1.1), 1e-12);
  EXPECT_NEAR(j(5, 0), 1.0, 1e-12);
  const auto origins = r.armJointOrigins(0, q);
  ASSERT_EQ(origins.size(), 4u);
  EXPECT_NEAR(origins[2].x(), 0.5 * std::cos(0.4), 1e-12);
  EXPECT_NEAR((origins[3] - p).norm(), 0.0, 1e-12);
}

TEST(RobotModel, SigmaMinVanishesWhenTheElbowIsStretched) {
  const RobotModel r = RobotModel::fromDh(repoData("robots/panda_dh.yaml"));
  // Joint 4 at 0 stretches the elbow; with joints 2, 6 at 0 as well the wrist lines up too.
  Eigen::VectorXd singular(7), regular(7);
  singular << 0.0, 0.0, 0.0, 0.0, 0.0, 0.0, 0.0;
  regular << 0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785;  // SRDF "ready"
  const double s0 = r.sigmaMin(0, singular);
  const double s1 = r.sigmaMin(0, regular);
  EXPECT_LT(s0, 1e-9);
  EXPECT_GT(s1, 0.05);
  Eigen::VectorXd near = singular;
  near[3] = -0.05;
  near[5] = 0.3;
  const double sNear = r.sigmaMin(0, near);
  EXPECT_GT(sNear, s0);
  EXPECT_LT(sNear, s1);
}

TEST(RobotModel, TwoPandasFaceEachOther) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  const RobotModel r = RobotModel::twoPandas(0.8);
  ASSERT_EQ(r.dof(), 14u);
  ASSERT_EQ(r.numArms(), 2u);
  EXPECT_EQ(r.jointNames()[0], "left_panda_joint1");
  EXPECT_EQ(r.jointNames()[13], "right_panda_joint7");
  Eigen::VectorXd q = Eigen::VectorXd::Zero(14);
  q[3] = q[10] = -1.5;
  const Eigen::Vector3d a = r.endEffectorPose(0, q).translation();
  const Eigen::Vector3d b = r.endEffectorPose(1, q).translation();
  EXPECT_NEAR(a.x(), -b.x(), 1e-12);  // mirror images through the midpoint
  EXPECT_NEAR(a.y(), -b.y(), 1e-12);
  EXPECT_GT(a.x(), -0.4);  // reaching towards the other arm
  EXPECT_EQ(r.armJointOrigins(1, q).front(), Eigen::Vector3d(0.4, 0, 0));
}

TEST(RobotModel, BadInputThrowsWithAMessage) {
  EXPECT_THROW(RobotModel::fromUrdf("/nonexistent.urdf"), RobotError);
  EXPECT_THROW(RobotModel::fromDh("/nonexistent.yaml"), RobotError);
  const std::string path = ::testing::TempDir() + "/bad_dh.yaml";
  std::ofstream(path) << "convention: sideways\njoints: [{a: 0, lower: 0, upper: 1}]\n";
  try {
    RobotModel::fromDh(path);
    FAIL() << "expected RobotError";
  } catch (const RobotError& e) {
    EXPECT_NE(std::string(e.what()).find("convention"), std::string::npos) << e.what();
  }
  std::ofstream(path, std::ios::trunc) << "joints: [{a: 0, lower: 0}]\n";
  EXPECT_THROW(RobotModel::fromDh(path), RobotError);
  const RobotModel r = RobotModel::fromDh(repoData("robots/panda_dh.yaml"));
  EXPECT_THROW(r.jacobian(0, Eigen::VectorXd::Zero(6)), RobotError);
  EXPECT_THROW(r.sigmaMin(1, Eigen::VectorXd::Zero(7)), RobotError);
  if (testing::haveFile(sharedData("robots/panda/panda_spherized.urdf"))) {
    EXPECT_THROW(RobotModel::fromUrdf(sharedData("robots/panda/panda_spherized.urdf"), "",
                                      {{"panda_hand", "panda_link0"}}),
                 RobotError);
  }
}

}  // namespace
}  // namespace jitstar
