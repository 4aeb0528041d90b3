// Forward kinematics against Orocos KDL, an independent implementation. Its own test
// binary: liborocos-kdl exports Eigen template instances that, linked into the main test
// binary, took the place of OMPL's (built with other flags) and crashed OMPL's informed
// samplers.
#include <gtest/gtest.h>
#include <urdf_parser/urdf_parser.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <fstream>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>
#include <map>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "jitstar/Planning.h"
#include "jitstar/Robot.h"
#include "robot/RobotData.h"

namespace jitstar {
namespace {

std::vector<double> randomStates(const RobotModel& robot, std::size_t count) {
  std::mt19937 rng(7);
  std::vector<double> q(count * robot.dof());
  for (std::size_t k = 0; k < count; ++k) {
    for (std::size_t i = 0; i < robot.dof(); ++i) {
      const auto e = static_cast<Eigen::Index>(i);
      q[k * robot.dof() + i] = std::uniform_real_distribution<double>(robot.lowerLimits()[e],
                                                                      robot.upperLimits()[e])(rng);
    }
  }
  return q;
}

TEST(ForwardKinematics, AgreesWithKdl) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  std::ifstream in(RobotModel::dataDirectory() + "/robots/panda/panda_spherized.urdf");
  std::stringstream text;
  text << in.rdbuf();
  const urdf::ModelInterfaceSharedPtr model = urdf::parseURDF(text.str());
  ASSERT_TRUE(model);
  // The chain panda_link0 -> panda_hand, as kdl_parser builds one from URDF joints: each
  // segment's joint at its origin, its axis in the parent frame.
  std::vector<std::string> links;
  for (std::string link = "panda_hand"; link != "panda_link0";) {
    links.insert(links.begin(), link);
    link = model->getLink(link)->getParent()->name;
  }
  KDL::Chain chain;
  for (const std::string& link : links) {
    const urdf::Joint& j = *model->getLink(link)->parent_joint;
    const urdf::Pose& o = j.parent_to_joint_origin_transform;
    double qx, qy, qz, qw;
    o.rotation.getQuaternion(qx, qy, qz, qw);
    const KDL::Frame origin(KDL::Rotation::Quaternion(qx, qy, qz, qw),
                            KDL::Vector(o.position.x, o.position.y, o.position.z));
    const KDL::Vector axis = origin.M * KDL::Vector(j.axis.x, j.axis.y, j.axis.z);
    const KDL::Joint joint = j.type == urdf::Joint::REVOLUTE
                                 ? KDL::Joint(j.name, origin.p, axis, KDL::Joint::RotAxis)
                                 : KDL::Joint(j.name, KDL::Joint::None);
    chain.addSegment(KDL::Segment(link, joint, origin));
  }
  ASSERT_EQ(chain.getNrOfJoints(), 7u);
  KDL::ChainFkSolverPos_recursive solver(chain);
  const bench::PlanningRobot robot = bench::PlanningRobot::load("panda");
  const std::vector<double> states = randomStates(robot.model(), 200);
  double worst = 0.0;
  for (std::size_t k = 0; k < 200; ++k) {
    const Eigen::Map<const Eigen::VectorXd> q(states.data() + k * 7, 7);
    KDL::JntArray values(7);
    for (unsigned i = 0; i < 7; ++i) values(i) = q[i];
    const auto poses = bench::forwardKinematics(robot.model(), q);
    std::map<std::string, Eigen::Isometry3d> byName(poses.begin(), poses.end());
    for (std::size_t s = 0; s < links.size(); ++s) {
      KDL::Frame f;
      ASSERT_GE(solver.JntToCart(values, f, static_cast<int>(s) + 1), 0);
      const Eigen::Matrix4d& ours = byName.at(links[s]).matrix();
      for (int r = 0; r < 3; ++r) {
        worst = std::max(worst, std::abs(ours(r, 3) - f.p(r)));
        for (int c = 0; c < 3; ++c) worst = std::max(worst, std::abs(ours(r, c) - f.M(r, c)));
      }
    }
  }
  EXPECT_LE(worst, 1e-12);
}

}  // namespace
}  // namespace jitstar
