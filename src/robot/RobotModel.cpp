// Forward kinematics, Jacobians and manipulability of a RobotModel.
#include <Eigen/Eigenvalues>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <map>

#include "jitstar/Robot.h"
#include "robot/RobotBuilder.h"

namespace jitstar {

namespace {

/** The joint's own motion for value v. */
Eigen::Isometry3d jointMotion(const RobotModel::Link& l, double v) {
  Eigen::Isometry3d t = Eigen::Isometry3d::Identity();
  if (l.type == RobotModel::JointType::Revolute) {
    t.linear() = Eigen::AngleAxisd(v, l.axis).toRotationMatrix();
  } else if (l.type == RobotModel::JointType::Prismatic) {
    t.translation() = v * l.axis;
  }
  return t;
}

double jointValue(const RobotModel::Link& l, const Eigen::VectorXd& q) {
  return l.coordinate >= 0 ? q[l.coordinate] : l.fixedValue;
}

}  // namespace

const RobotModel::ArmChain& RobotModel::chain(std::size_t arm) const {
  if (arm >= arms_.size()) {
    throw RobotError("arm index " + std::to_string(arm) + " out of range (robot '" + name_ +
                     "' has " + std::to_string(arms_.size()) + " arms)");
  }
  return arms_[arm];
}

const ArmSpec& RobotModel::arm(std::size_t arm) const { return chain(arm).spec; }

std::vector<std::size_t> RobotModel::armJoints(std::size_t arm) const {
  std::vector<std::size_t> out;
  for (const std::size_t l : chain(arm).jointLinks) {
    out.push_back(static_cast<std::size_t>(links_[l].coordinate));
  }
  return out;
}

void RobotModel::checkState(const Eigen::VectorXd& q) const {
  if (static_cast<std::size_t>(q.size()) != dof()) {
    throw RobotError("state has " + std::to_string(q.size()) + " coordinates, robot '" + name_ +
                     "' has " + std::to_string(dof()));
  }
}

bool RobotModel::withinLimits(const Eigen::VectorXd& q) const {
  if (static_cast<std::size_t>(q.size()) != dof()) return false;
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    if (!(q[i] >= lower_[i] && q[i] <= upper_[i])) return false;
  }
  return true;
}

Eigen::VectorXd RobotModel::velocityLimits() const {
  Eigen::VectorXd v = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(dof()));
  for (const Link& l : links_) {
    if (l.coordinate >= 0) v[l.coordinate] = l.velocity;
  }
  return v;
}

std::size_t RobotModel::linkIndex(const std::string& name) const {
  for (std::size_t i = 0; i < links_.size(); ++i) {
    if (links_[i].name == name) return i;
  }
  throw RobotError("'" + name + "' is not a link of robot '" + name_ + "'");
}

void RobotModel::linkPoses(const Eigen::VectorXd& q, std::vector<Eigen::Isometry3d>& out) const {
  checkState(q);
  out.resize(links_.size());
  for (std::size_t i = 0; i < links_.size(); ++i) {
    const Link& l = links_[i];
    const Eigen::Isometry3d local = l.origin * jointMotion(l, jointValue(l, q));
    out[i] = l.parent < 0 ? local : out[static_cast<std::size_t>(l.parent)] * local;
  }
}

std::vector<Eigen::Isometry3d> RobotModel::linkPoses(const Eigen::VectorXd& q) const {
  std::vector<Eigen::Isometry3d> out;
  linkPoses(q, out);
  return out;
}

bool RobotModel::collisionDisabled(std::size_t a, std::size_t b) const {
  return a == b || disabledMatrix_.at(a * links_.size() + b) != 0;
}

bool RobotModel::hasJoint(const std::string& jointName) const {
  return std::any_of(links_.begin(), links_.end(), [&](const Link& l) {
    return !l.jointName.empty() && l.jointName == jointName;
  });
}

bool RobotModel::isWorldFrame(const std::string& frame) const {
  return std::find(worldFrames_.begin(), worldFrames_.end(), frame) != worldFrames_.end();
}

bool RobotModel::setFixedJointValue(const std::string& jointName, double value) {
  for (Link& l : links_) {
    if (l.jointName != jointName) continue;
    if (l.coordinate >= 0) {
      throw RobotError("joint '" + jointName + "' is a state coordinate, not a fixed joint");
    }
    if (l.type == JointType::Fixed) return false;
    if (!l.mimicJoint.empty()) {
      throw RobotError("joint '" + jointName + "' mimics '" + l.mimicJoint +
                       "': its value follows that joint's");
    }
    l.fixedValue = value;
    followMimics();
    return true;
  }
  throw RobotError("'" + jointName + "' is not a joint of robot '" + name_ + "'");
}

void RobotModel::followMimics() {
  for (Link& l : links_) {
    if (l.mimicJoint.empty() || l.type == JointType::Fixed) continue;
    for (const Link& master : links_) {
      if (master.jointName == l.mimicJoint) {
        l.fixedValue = l.mimicMultiplier * master.fixedValue + l.mimicOffset;
        break;
      }
    }
  }
}

std::vector<std::string> RobotModel::groupNames() const {
  std::vector<std::string> out;
  for (const auto& g : groups_) out.push_back(g.first);
  return out;
}

void RobotModel::selectGroup(const std::string& group) {
  const auto it =
      std::find_if(groups_.begin(), groups_.end(), [&](const auto& g) { return g.first == group; });
  if (it == groups_.end()) {
    std::string names;
    for (const auto& g : groups_) names += (names.empty() ? "" : ", ") + g.first;
    throw RobotError("robot '" + name_ + "' has no group '" + group + "' (" +
                     (names.empty()
                          ? std::string("it has no SRDF groups: load it with its SRDF, --srdf")
                          : "groups: " + names) +
                     ")");
  }
  const Group& g = it->second;
  if (!g.error.empty()) throw RobotError("group '" + group + "': " + g.error);
  std::vector<std::pair<std::string, std::string>> disabled;
  for (const auto& [a, b] : disabled_) disabled.emplace_back(links_[a].name, links_[b].name);
  RobotModel m;
  try {
    m = RobotBuilder::build(name_, links_, g.arms, disabled);
  } catch (const RobotError& e) {
    throw RobotError("group '" + group + "': " + e.what());
  }
  // A group of the planned joints (in any order) leaves the model as it is.
  std::vector<std::string> mine = jointNames_, theirs = m.jointNames_;
  std::sort(mine.begin(), mine.end());
  std::sort(theirs.begin(), theirs.end());
  if (mine == theirs) return;
  m.worldFrames_ = worldFrames_;
  m.warnings_ = warnings_;
  m.groups_ = groups_;
  *this = std::move(m);
}

namespace {

/** World poses of the links on one chain (indexed like links, others untouched). */
void chainPoses(const std::vector<RobotModel::Link>& links, const std::vector<std::size_t>& path,
                const Eigen::VectorXd& q, std::vector<Eigen::Isometry3d>& poses) {
  poses.resize(links.size());
  for (const std::size_t i : path) {
    const auto& l = links[i];
    const Eigen::Isometry3d local = l.origin * jointMotion(l, jointValue(l, q));
    poses[i] = l.parent < 0 ? local : poses[static_cast<std::size_t>(l.parent)] * local;
  }
}

/** The joint frame of link i in the world (before its own motion). */
Eigen::Isometry3d jointFrame(const std::vector<RobotModel::Link>& links,
                             const std::vector<Eigen::Isometry3d>& poses, std::size_t i) {
  const auto& l = links[i];
  return l.parent < 0 ? l.origin : poses[static_cast<std::size_t>(l.parent)] * l.origin;
}

}  // namespace

Eigen::Isometry3d RobotModel::endEffectorPose(std::size_t arm, const Eigen::VectorXd& q) const {
  checkState(q);
  const ArmChain& c = chain(arm);
  std::vector<Eigen::Isometry3d> poses;
  chainPoses(links_, c.path, q, poses);
  return poses[c.tip];
}

Eigen::Matrix<double, 6, Eigen::Dynamic> RobotModel::jacobian(std::size_t arm,
                                                              const Eigen::VectorXd& q) const {
  checkState(q);
  const ArmChain& c = chain(arm);
  std::vector<Eigen::Isometry3d> poses;
  chainPoses(links_, c.path, q, poses);
  const Eigen::Vector3d tip = poses[c.tip].translation();
  Eigen::Matrix<double, 6, Eigen::Dynamic> j(6, static_cast<Eigen::Index>(c.jointLinks.size()));
  for (std::size_t k = 0; k < c.jointLinks.size(); ++k) {
    const std::size_t li = c.jointLinks[k];
    const Eigen::Isometry3d frame = jointFrame(links_, poses, li);
    const Eigen::Vector3d z = frame.linear() * links_[li].axis;
    const auto col = static_cast<Eigen::Index>(k);
    if (links_[li].type == JointType::Revolute) {
      j.block<3, 1>(0, col) = z.cross(tip - frame.translation());
      j.block<3, 1>(3, col) = z;
    } else {
      j.block<3, 1>(0, col) = z;
      j.block<3, 1>(3, col).setZero();
    }
  }
  return j;
}

double RobotModel::sigmaMin(std::size_t arm, const Eigen::VectorXd& q) const {
  const Eigen::MatrixXd j = jacobian(arm, q);
  // sigma_min^2 is the smallest eigenvalue of the 6 x 6 matrix J J^T: a fixed-size
  // symmetric eigensolver is about 3x faster than an SVD of J (2.2 vs 7.6 us for 6 x 7,
  // agreeing within 1e-12). Near a singularity squaring loses precision: the SVD decides.
  if (j.rows() == 6 && j.cols() >= 6) {
    const Eigen::Matrix<double, 6, 6> gram = j * j.transpose();
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 6, 6>> eigen(gram,
                                                                           Eigen::EigenvaluesOnly);
    const double sigma = std::sqrt(std::max(0.0, eigen.eigenvalues()[0]));
    if (sigma > 1e-3) return sigma;
  }
  Eigen::JacobiSVD<Eigen::MatrixXd> svd(j);
  const auto& s = svd.singularValues();
  // 6 x n with n < 6 has n singular values; with n >= 6 the smallest of the 6.
  return s.size() > 0 ? s[s.size() - 1] : 0.0;
}

std::vector<Eigen::Vector3d> RobotModel::armJointOrigins(std::size_t arm,
                                                         const Eigen::VectorXd& q) const {
  checkState(q);
  const ArmChain& c = chain(arm);
  std::vector<Eigen::Isometry3d> poses;
  chainPoses(links_, c.path, q, poses);
  std::vector<Eigen::Vector3d> out;
  out.push_back(poses[c.base].translation());
  for (const std::size_t li : c.jointLinks)
    out.push_back(jointFrame(links_, poses, li).translation());
  out.push_back(poses[c.tip].translation());
  return out;
}

RobotModel RobotModel::combine(const std::vector<RobotModel>& models,
                               const std::vector<Eigen::Isometry3d>& basePoses,
                               const std::vector<std::string>& prefixes) {
  if (models.empty() || basePoses.size() != models.size() || prefixes.size() != models.size()) {
    throw RobotError("combine needs one base pose and one prefix per model");
  }
  RobotModel out;
  std::vector<double> lower, upper;
  for (std::size_t m = 0; m < models.size(); ++m) {
    const RobotModel& r = models[m];
    const std::size_t linkOffset = out.links_.size();
    const int coordOffset = static_cast<int>(out.jointNames_.size());
    out.name_ += (m ? "+" : "") + prefixes[m] + r.name_;
    for (Link l : r.links_) {
      l.name = prefixes[m] + l.name;
      if (!l.jointName.empty()) l.jointName = prefixes[m] + l.jointName;
      if (!l.mimicJoint.empty()) l.mimicJoint = prefixes[m] + l.mimicJoint;
      if (l.parent < 0) {
        l.origin = basePoses[m] * l.origin;
      } else {
        l.parent += static_cast<int>(linkOffset);
      }
      if (l.coordinate >= 0) l.coordinate += coordOffset;
      out.links_.push_back(std::move(l));
    }
    for (const auto& n : r.jointNames_) out.jointNames_.push_back(prefixes[m] + n);
    for (Eigen::Index i = 0; i < r.lower_.size(); ++i) {
      lower.push_back(r.lower_[i]);
      upper.push_back(r.upper_[i]);
    }
    for (ArmChain c : r.arms_) {
      c.spec.baseLink = prefixes[m] + c.spec.baseLink;
      c.spec.tipLink = prefixes[m] + c.spec.tipLink;
      c.base += linkOffset;
      c.tip += linkOffset;
      for (auto& i : c.jointLinks) i += linkOffset;
      for (auto& i : c.path) i += linkOffset;
      out.arms_.push_back(std::move(c));
    }
    for (const auto& [a, b] : r.disabled_)
      out.disabled_.emplace_back(a + linkOffset, b + linkOffset);
    // The base poses are given in the models' common world frame: a frame outside a model
    // (its virtual joint's parent, `world`) stays one; a root link only when not moved.
    const bool unmoved = basePoses[m].isApprox(Eigen::Isometry3d::Identity(), 0.0);
    for (const std::string& f : r.worldFrames_) {
      const bool isLink =
          std::any_of(r.links_.begin(), r.links_.end(), [&](const Link& l) { return l.name == f; });
      const std::string frame = isLink ? prefixes[m] + f : f;
      if ((!isLink || unmoved) && !out.isWorldFrame(frame)) out.worldFrames_.push_back(frame);
    }
    for (auto [name, group] : r.groups_) {
      for (ArmSpec& a : group.arms) {
        a.baseLink = prefixes[m] + a.baseLink;
        a.tipLink = prefixes[m] + a.tipLink;
      }
      out.groups_.emplace_back(prefixes[m] + name, std::move(group));
    }
    for (const std::string& w : r.warnings_)
      out.warnings_.push_back(prefixes[m] + r.name_ + ": " + w);
  }
  std::map<std::string, int> seen;
  for (const auto& l : out.links_) {
    if (++seen[l.name] > 1) throw RobotError("combined robot has duplicate link '" + l.name + "'");
  }
  out.lower_ = Eigen::Map<Eigen::VectorXd>(lower.data(), static_cast<Eigen::Index>(lower.size()));
  out.upper_ = Eigen::Map<Eigen::VectorXd>(upper.data(), static_cast<Eigen::Index>(upper.size()));
  const std::size_t n = out.links_.size();
  out.disabledMatrix_.assign(n * n, 0);
  for (const auto& [a, b] : out.disabled_) {
    out.disabledMatrix_[a * n + b] = 1;
    out.disabledMatrix_[b * n + a] = 1;
  }
  return out;
}

}  // namespace jitstar
