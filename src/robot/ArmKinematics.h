// One arm of a RobotModel compiled for the per-sample kinematics of the motion-performance
// module: the chain's fixed joints (and joints held at a fixed value) folded into constant
// offsets, each revolute frame turned so that it rotates about its own z axis (as the
// collision checker's SphereRobot does), fixed-size storage and no allocation per call.
// RobotModel's jacobian(), sigmaMin() and armJointOrigins() stay the reference (generic
// Eigen transforms per link); this agrees with them to rounding (tests/robot).
#pragma once

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "jitstar/Robot.h"

namespace jitstar {

class ArmKinematics {
 public:
  /** The most joints an arm may have here (the 6 x n Jacobian lives on the stack). */
  static constexpr std::size_t kMaxJoints = 16;

  /** Throws RobotError for an arm index out of range or an arm of more than kMaxJoints
   *  joints. The model may change afterwards: this keeps its own copy of the chain. */
  ArmKinematics(const RobotModel& model, std::size_t arm);

  std::size_t numJoints() const { return columns_.size(); }
  /** RobotModel::armJointOrigins: base origin, each joint's origin, the tip (numJoints() + 2
   *  points) into out. q: all of the model's coordinates. */
  void jointOrigins(const double* q, Eigen::Vector3d* out) const;
  /** RobotModel::jacobian into j (6 x numJoints(), linear rows first). */
  void jacobian(const double* q,
                Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxJoints>& j) const;
  /** RobotModel::sigmaMin: the smallest singular value of the Jacobian. */
  double sigmaMin(const double* q) const;

  /** One per arm of the model. */
  static std::vector<ArmKinematics> ofModel(const RobotModel& model);

 private:
  /** frame = frames[parent] * (R0, t0) * the joint's motion. */
  struct Step {
    std::int32_t parent{0};       ///< frame index; 0 is the world (identity)
    std::int32_t coordinate{-1};  ///< index into q; -1: held at `value`
    double value{0.0};            ///< the held value
    bool prismatic{false};        ///< else revolute about the frame's z axis
    /** Row-major, as the kinematics kernels (collision/Kernels.h) take it. */
    Eigen::Matrix<double, 3, 3, Eigen::RowMajor> R0{Eigen::Matrix3d::Identity()};
    Eigen::Vector3d t0{Eigen::Vector3d::Zero()};
    Eigen::Vector3d axis{Eigen::Vector3d::UnitZ()};  ///< prismatic: unit, in the joint frame
  };
  /** A Jacobian column's joint: its frame (after the motion) and whether it slides. */
  struct Column {
    std::int32_t frame{0};
    bool prismatic{false};
  };
  /** A point fixed in a frame (the base and the tip origins). */
  struct Point {
    std::int32_t frame{0};
    Eigen::Vector3d p{Eigen::Vector3d::Zero()};
  };
  struct Frames;

  void forward(const double* q, Frames& f) const;

  std::vector<Step> steps_;  ///< frame k + 1 is computed by steps_[k]
  std::vector<Column> columns_;
  Point base_, tip_;
};

}  // namespace jitstar
