#include "robot/ArmKinematics.h"

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <string>

#include "collision/Kernels.h"

namespace jitstar {

namespace {

/** Frames on the stack: the arm's moving joints and those above its base. */
constexpr std::size_t kMaxFrames = 2 * ArmKinematics::kMaxJoints + 1;

/** A rotation that takes the z axis to `axis` (unit). */
Eigen::Matrix3d zTo(const Eigen::Vector3d& axis) {
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();
}

}  // namespace

struct ArmKinematics::Frames {
  Eigen::Matrix3d R[kMaxFrames];
  Eigen::Vector3d t[kMaxFrames];
  Eigen::Vector3d origin[kMaxFrames];  ///< the joint frame's origin before its motion
};

namespace {

/** Frame k of Frames for the kinematics kernels (collision/Kernels.h). */
struct FrameRef {
  Eigen::Matrix3d& R;
  Eigen::Vector3d& t;

  using Value = double;
  double& rot(int i, int j) { return R(i, j); }
  double rot(int i, int j) const { return R(i, j); }
  double& pos(int i) { return t[i]; }
  double pos(int i) const { return t[i]; }
};

}  // namespace

ArmKinematics::ArmKinematics(const RobotModel& model, std::size_t arm) {
  const RobotModel::ArmChain& c = model.chain(arm);
  if (c.jointLinks.size() > kMaxJoints) {
    throw RobotError("arm '" + c.spec.baseLink + "' -> '" + c.spec.tipLink + "' has " +
                     std::to_string(c.jointLinks.size()) + " joints; at most " +
                     std::to_string(kMaxJoints) + " are supported");
  }
  const auto& links = model.links();
  // Per link of the chain: its frame and its pose in that frame. A revolute link's frame
  // is the link frame turned by zTo(axis), so its offset is that rotation's inverse.
  std::vector<std::int32_t> frameOf(links.size(), 0);
  std::vector<Eigen::Isometry3d> offset(links.size(), Eigen::Isometry3d::Identity());
  std::vector<std::int32_t> stepOfLink(links.size(), -1);
  for (const std::size_t i : c.path) {
    const auto& l = links[i];
    const std::size_t p = static_cast<std::size_t>(std::max(l.parent, 0));
    const Eigen::Isometry3d toJoint = l.parent >= 0 ? offset[p] * l.origin : l.origin;
    const std::int32_t parentFrame = l.parent >= 0 ? frameOf[p] : 0;
    if (l.type == RobotModel::JointType::Fixed) {
      frameOf[i] = parentFrame;
      offset[i] = toJoint;
      continue;
    }
    if (steps_.size() + 1 >= kMaxFrames) {
      throw RobotError("arm '" + c.spec.baseLink + "' -> '" + c.spec.tipLink +
                       "' has too many movable joints above its tip");
    }
    Step s;
    s.parent = parentFrame;
    s.coordinate = l.coordinate;
    s.value = l.fixedValue;
    s.prismatic = l.type == RobotModel::JointType::Prismatic;
    const Eigen::Matrix3d turn = s.prismatic ? Eigen::Matrix3d::Identity() : zTo(l.axis);
    s.R0 = Eigen::Matrix3d(toJoint.linear() * turn);
    s.t0 = toJoint.translation();
    s.axis = l.axis;
    steps_.push_back(s);
    frameOf[i] = static_cast<std::int32_t>(steps_.size());
    stepOfLink[i] = frameOf[i];
    offset[i] = Eigen::Isometry3d::Identity();
    offset[i].linear() = turn.transpose();
  }
  for (const std::size_t li : c.jointLinks) {
    columns_.push_back({stepOfLink[li], links[li].type == RobotModel::JointType::Prismatic});
  }
  base_ = {frameOf[c.base], offset[c.base].translation()};
  tip_ = {frameOf[c.tip], offset[c.tip].translation()};
}

std::vector<ArmKinematics> ArmKinematics::ofModel(const RobotModel& model) {
  std::vector<ArmKinematics> arms;
  for (std::size_t a = 0; a < model.numArms(); ++a) arms.emplace_back(model, a);
  return arms;
}

void ArmKinematics::forward(const double* q, Frames& f) const {
  f.R[0].setIdentity();
  f.t[0].setZero();
  f.origin[0].setZero();
  for (std::size_t k = 0; k < steps_.size(); ++k) {
    const Step& s = steps_[k];
    const auto p = static_cast<std::size_t>(s.parent);
    const double v = s.coordinate >= 0 ? q[s.coordinate] : s.value;
    // The same transform chain as the collision checker's (SphereRobot), with libm's
    // sine and cosine and the joint origins kept for the Jacobian.
    const FrameRef parent{f.R[p], f.t[p]};
    FrameRef frame{f.R[k + 1], f.t[k + 1]};
    collision::composeFrame(parent, s.R0.data(), s.t0.data(), frame);
    f.origin[k + 1] = f.t[k + 1];
    if (s.prismatic) {
      collision::translateAlong(frame, v, s.axis.data());
    } else {  // rotation about the frame's z: mix the first two columns
      collision::rotateAboutZ(frame, std::sin(v), std::cos(v));
    }
  }
}

void ArmKinematics::jointOrigins(const double* q, Eigen::Vector3d* out) const {
  Frames f;
  forward(q, f);
  const auto at = [&](const Point& pt) {
    const auto k = static_cast<std::size_t>(pt.frame);
    return Eigen::Vector3d(f.R[k] * pt.p + f.t[k]);
  };
  out[0] = at(base_);
  for (std::size_t j = 0; j < columns_.size(); ++j) {
    out[j + 1] = f.origin[static_cast<std::size_t>(columns_[j].frame)];
  }
  out[columns_.size() + 1] = at(tip_);
}

void ArmKinematics::jacobian(const double* q,
                             Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxJoints>& j) const {
  Frames f;
  forward(q, f);
  const auto tf = static_cast<std::size_t>(tip_.frame);
  const Eigen::Vector3d tip = f.R[tf] * tip_.p + f.t[tf];
  j.resize(6, static_cast<Eigen::Index>(columns_.size()));
  for (std::size_t k = 0; k < columns_.size(); ++k) {
    const auto fk = static_cast<std::size_t>(columns_[k].frame);
    const auto col = static_cast<Eigen::Index>(k);
    if (columns_[k].prismatic) {
      j.block<3, 1>(0, col) = f.R[fk] * steps_[fk - 1].axis;
      j.block<3, 1>(3, col).setZero();
    } else {
      const Eigen::Vector3d z = f.R[fk].col(2);
      j.block<3, 1>(0, col) = z.cross(tip - f.origin[fk]);
      j.block<3, 1>(3, col) = z;
    }
  }
}

double ArmKinematics::sigmaMin(const double* q) const {
  Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxJoints> j;
  jacobian(q, j);
  // As RobotModel::sigmaMin: the smallest eigenvalue of J J^T, and the SVD near a
  // singularity, where squaring loses precision.
  if (j.cols() >= 6) {
    const Eigen::Matrix<double, 6, 6> gram = j * j.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eigen(gram,
                                                                           Eigen::EigenvaluesOnly);
    const double sigma = std::sqrt(std::max(0.0, eigen.eigenvalues()[0]));
    if (sigma > 1e-3) return sigma;
  }
  Eigen::JacobiSVD<Eigen::Matrix<double, 6, Eigen::Dynamic, 0, 6, kMaxJoints>> svd(j);
  const auto& s = svd.singularValues();
  return s.size() > 0 ? s[s.size() - 1] : 0.0;
}

}  // namespace jitstar
