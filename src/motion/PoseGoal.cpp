// Pose goals: targets resolved to arms, pose errors in MoveIt's semantics, and the goal
// region whose samples are IK solutions improved by x*_goal.
#include "jitstar/PoseGoal.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace jitstar {

namespace {

using RV = ompl::base::RealVectorStateSpace::StateType;

/** A quaternion's norm may be off by this much before it is refused (it is normalised). */
constexpr double kQuaternionNormTolerance = 1e-3;

/** The pose of `link` in the frame of `tip` when the two are joined by fixed joints only
 *  (either may be the other's descendant); false otherwise. */
bool rigidOffset(const RobotModel& model, std::size_t tip, std::size_t link,
                 Eigen::Isometry3d& offset) {
  const auto& links = model.links();
  const auto climb = [&](std::size_t from, std::size_t to, Eigen::Isometry3d& pose) {
    pose.setIdentity();  // pose of `from` in the frame of `to`
    for (std::size_t l = from; l != to;) {
      const auto& x = links[l];
      if (x.parent < 0 || x.type != RobotModel::JointType::Fixed) return false;
      pose = x.origin * pose;
      l = static_cast<std::size_t>(x.parent);
    }
    return true;
  };
  Eigen::Isometry3d pose;
  if (climb(link, tip, pose)) {
    offset = pose;
    return true;
  }
  if (climb(tip, link, pose)) {
    offset = pose.inverse();
    return true;
  }
  return false;
}

bool positiveFinite(double x) { return std::isfinite(x) && x > 0.0; }

Eigen::Vector3d axisErrors(const Eigen::Matrix3d& diff, OrientationParameterization p) {
  if (p == OrientationParameterization::RotationVector) {
    const Eigen::AngleAxisd aa(diff);
    return (aa.angle() * aa.axis()).cwiseAbs();
  }
  // As MoveIt's OrientationConstraint: XYZ Euler angles, each folded so that a rotation
  // by pi about one axis and the equivalent angle triple compare alike.
  Eigen::Vector3d xyz = diff.eulerAngles(0, 1, 2);
  for (Eigen::Index i = 0; i < 3; ++i) xyz[i] = std::min(std::abs(xyz[i]), M_PI - std::abs(xyz[i]));
  return xyz;
}

/** Samples aim this far inside the tolerances, so that the IK's residual stays within. */
constexpr double kToleranceShare = 0.9;

/** A pose of a target's link within its tolerances: the position uniform in the sphere
 *  region, the orientation turned by per-axis angles uniform within the tolerances (in the
 *  target's parameterization; each at most pi). */
Eigen::Isometry3d sampleLinkTarget(const PoseTarget& t, std::mt19937& rng) {
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  Eigen::Vector3d offset;
  do {
    offset = Eigen::Vector3d(unit(rng), unit(rng), unit(rng));
  } while (offset.squaredNorm() > 1.0);
  Eigen::Vector3d angles;
  for (Eigen::Index i = 0; i < 3; ++i) {
    angles[i] = kToleranceShare * std::min(t.orientationTolerance[i], M_PI) * unit(rng);
  }
  Eigen::Matrix3d turn;
  if (t.parameterization == OrientationParameterization::RotationVector) {
    const double angle = angles.norm();
    turn = angle > 0.0 ? Eigen::AngleAxisd(angle, angles / angle).toRotationMatrix()
                       : Eigen::Matrix3d::Identity();
  } else {
    turn = (Eigen::AngleAxisd(angles[0], Eigen::Vector3d::UnitX()) *
            Eigen::AngleAxisd(angles[1], Eigen::Vector3d::UnitY()) *
            Eigen::AngleAxisd(angles[2], Eigen::Vector3d::UnitZ()))
               .toRotationMatrix();
  }
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = t.orientation.toRotationMatrix() * turn;
  pose.translation() = t.position + kToleranceShare * t.positionTolerance * offset;
  return pose;
}

}  // namespace

std::vector<std::size_t> resolvePoseTargets(const RobotModel& model,
                                            std::vector<PoseTarget>& targets) {
  if (targets.empty()) throw std::invalid_argument("pose goal: no target");
  std::vector<std::size_t> arms;
  for (auto& t : targets) {
    const std::string what = "pose goal for link '" + t.link + "'";
    bool known = false;
    for (const auto& l : model.links()) known = known || l.name == t.link;
    if (!known) throw std::invalid_argument(what + ": the robot has no such link");
    std::size_t arm = model.numArms();
    Eigen::Isometry3d offset;
    for (std::size_t a = 0; a < model.numArms() && arm == model.numArms(); ++a)
      if (rigidOffset(model, model.linkIndex(model.arm(a).tipLink), model.linkIndex(t.link),
                      offset))
        arm = a;
    if (arm == model.numArms()) {
      std::string tips;
      for (std::size_t a = 0; a < model.numArms(); ++a)
        tips += (a ? ", " : "") + model.arm(a).tipLink;
      throw std::invalid_argument(what + ": not an arm's end effector (tips: " + tips +
                                  ", or links fixed to them)");
    }
    if (std::find(arms.begin(), arms.end(), arm) != arms.end())
      throw std::invalid_argument(what + ": a second target on the arm ending in " +
                                  model.arm(arm).tipLink);
    if (!t.position.allFinite()) throw std::invalid_argument(what + ": position is not finite");
    if (!positiveFinite(t.positionTolerance))
      throw std::invalid_argument(what +
                                  ": the position tolerance (sphere radius) must be a "
                                  "positive finite number");
    if (!t.orientation.coeffs().allFinite())
      throw std::invalid_argument(what + ": orientation is not finite");
    const double norm = t.orientation.norm();
    if (std::abs(norm - 1.0) > kQuaternionNormTolerance)
      throw std::invalid_argument(what + ": orientation quaternion has norm " +
                                  std::to_string(norm) + ", not 1");
    t.orientation.normalize();
    for (Eigen::Index i = 0; i < 3; ++i)
      if (!positiveFinite(t.orientationTolerance[i]))
        throw std::invalid_argument(what + ": absolute_" + std::string(1, "xyz"[i]) +
                                    "_axis_tolerance must be a positive finite number");
    arms.push_back(arm);
  }
  return arms;
}

PoseError poseError(const RobotModel& model, std::size_t arm, const PoseTarget& target,
                    const Eigen::VectorXd& q) {
  Eigen::Isometry3d offset;
  if (!rigidOffset(model, model.linkIndex(model.arm(arm).tipLink), model.linkIndex(target.link),
                   offset))
    throw std::invalid_argument("pose goal: link '" + target.link + "' is not on arm " +
                                std::to_string(arm));
  const Eigen::Isometry3d pose = model.endEffectorPose(arm, q) * offset;
  PoseError e;
  e.position = (pose.translation() - target.position).norm();
  const Eigen::Matrix3d diff = target.orientation.toRotationMatrix().transpose() * pose.linear();
  e.orientation = Eigen::AngleAxisd(diff).angle();
  e.axes = axisErrors(diff, target.parameterization);
  e.within = e.position <= target.positionTolerance &&
             (e.axes.array() <= target.orientationTolerance.array()).all();
  return e;
}

PoseGoalRegion::PoseGoalRegion(const ompl::base::SpaceInformationPtr& si,
                               std::shared_ptr<const RobotModel> model,
                               std::vector<PoseTarget> targets, ConfigurationValidityFn valid,
                               PoseGoalOptions options, std::vector<Eigen::VectorXd> seeds)
    : ompl::base::GoalSampleableRegion(si),
      model_(std::move(model)),
      targets_(std::move(targets)),
      valid_(std::move(valid)),
      options_(options),
      seeds_(std::move(seeds)),
      rng_(options.seed),
      aimRng_(options.seed) {
  setThreshold(0.0);
  arms_ = resolvePoseTargets(*model_, targets_);
  if (si->getStateDimension() != model_->dof())
    throw std::invalid_argument(
        "pose goal: the space has " + std::to_string(si->getStateDimension()) +
        " dimensions, the robot " + std::to_string(model_->dof()) + " joints");
  for (std::size_t i = 0; i < targets_.size(); ++i) {
    Eigen::Isometry3d offset;
    rigidOffset(*model_, model_->linkIndex(model_->arm(arms_[i]).tipLink),
                model_->linkIndex(targets_[i].link), offset);
    Eigen::Isometry3d linkTarget = Eigen::Isometry3d::Identity();
    linkTarget.linear() = targets_[i].orientation.toRotationMatrix();
    linkTarget.translation() = targets_[i].position;
    tipTargets_.push_back(linkTarget * offset.inverse());
    tipOffsets_.push_back(offset);
  }
  for (auto& s : seeds_)
    if (s.size() != static_cast<Eigen::Index>(model_->dof()) || !s.allFinite())
      throw std::invalid_argument("pose goal: a seed configuration of the wrong size");
  if (!options_.minArmSigma.empty() && options_.minArmSigma.size() != model_->numArms())
    throw std::invalid_argument(
        "pose goal: minArmSigma has " + std::to_string(options_.minArmSigma.size()) +
        " values, the robot " + std::to_string(model_->numArms()) + " arms");
  initialSeeds_ = seeds_;
  findFirst();
}

void PoseGoalRegion::findFirst() {
  Eigen::VectorXd q;
  if (!solve(q)) {
    std::string links;
    for (const auto& t : targets_) links += (links.empty() ? "" : ", ") + t.link;
    std::string why =
        "no valid IK solution in " + std::to_string(options_.ikAttempts) + " attempts";
    if (colliding_ > 0) {
      why += "; " + std::to_string(colliding_) + " of them reached the pose in collision (with " +
             "the scene or the robot itself)";
    }
    throw std::runtime_error("pose goal for " + links + ": unreachable (" + why + ")");
  }
  found_.push_back(q);
}

void PoseGoalRegion::restart(bool optimise, std::uint32_t seed) {
  std::lock_guard<std::mutex> lock(mutex_);
  // Nothing handed out yet under the same settings: starting over would repeat the same
  // (deterministic) IK solves and x*_goal.
  if (!sampledFirst_ && found_.size() == 1 && options_.optimisation.enabled == optimise &&
      options_.seed == seed)
    return;
  options_.optimisation.enabled = optimise;
  options_.seed = seed;
  rng_.seed(seed);
  aimRng_.seed(seed);
  seeds_ = initialSeeds_;
  found_.clear();
  failed_ = 0;
  colliding_ = 0;
  sampledFirst_ = false;
  findFirst();
}

bool PoseGoalRegion::optimises() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return options_.optimisation.enabled;
}

Eigen::VectorXd PoseGoalRegion::configuration(const ompl::base::State* st) const {
  const auto* v = st->as<RV>()->values;
  return Eigen::Map<const Eigen::VectorXd>(v, static_cast<Eigen::Index>(model_->dof()));
}

std::vector<PoseError> PoseGoalRegion::errors(const Eigen::VectorXd& q) const {
  std::vector<PoseError> out;
  for (std::size_t i = 0; i < targets_.size(); ++i)
    out.push_back(poseError(*model_, arms_[i], targets_[i], q));
  return out;
}

double PoseGoalRegion::distanceGoal(const ompl::base::State* st) const {
  const Eigen::VectorXd q = configuration(st);
  if (!q.allFinite()) return std::numeric_limits<double>::infinity();
  double d = 0.0;
  for (std::size_t i = 0; i < targets_.size(); ++i) {
    const PoseError e = poseError(*model_, arms_[i], targets_[i], q);
    d += std::max(0.0, e.position - targets_[i].positionTolerance);
    d += (e.axes - targets_[i].orientationTolerance).cwiseMax(0.0).sum();
  }
  return d;
}

bool PoseGoalRegion::isSatisfied(const ompl::base::State* st) const {
  return distanceGoal(st) == 0.0;
}

bool PoseGoalRegion::isSatisfied(const ompl::base::State* st, double* distance) const {
  const double d = distanceGoal(st);
  if (distance != nullptr) *distance = d;
  return d == 0.0;
}

bool PoseGoalRegion::solve(Eigen::VectorXd& q) const {
  const auto& lower = model_->lowerLimits();
  const auto& upper = model_->upperLimits();
  for (unsigned int attempt = 0; attempt < options_.ikAttempts; ++attempt) {
    if (!seeds_.empty()) {
      q = seeds_.front();
      seeds_.erase(seeds_.begin());
    } else {
      q.resize(static_cast<Eigen::Index>(model_->dof()));
      for (Eigen::Index j = 0; j < q.size(); ++j)
        q[j] = std::uniform_real_distribution<double>(lower[j], upper[j])(rng_);
    }
    // A configuration already within the tolerances (a seed such as the start, or a random
    // one in a wide region) needs no IK.
    bool reached = model_->withinLimits(q);
    for (const PoseError& e : errors(q)) reached = reached && e.within;
    if (!reached) {
      // The first attempt aims at the targets' centres; later ones at poses drawn within
      // the tolerances, so that the samples cover the goal region, not one pose of it.
      std::vector<Eigen::Isometry3d> aims = tipTargets_;
      if (attempt > 0 || !found_.empty()) {
        for (std::size_t i = 0; i < targets_.size(); ++i) {
          aims[i] = sampleLinkTarget(targets_[i], aimRng_) * tipOffsets_[i].inverse();
        }
      }
      if (!projectToPoses(*model_, arms_, aims, q, options_.ikIterations, options_.ikTolerance,
                          true) ||
          !model_->withinLimits(q)) {
        ++failed_;
        continue;
      }
    }
    if (valid_ && !valid_(q)) {
      ++failed_;
      ++colliding_;
      continue;
    }
    GoalOptimisationOptions opt = options_.optimisation;
    opt.seed = static_cast<std::uint32_t>(rng_());
    q = optimiseGoal(*model_, q, valid_, opt).q;
    bool conditioned = minSigmaMin(*model_, q) >= options_.minSigma;
    for (std::size_t a = 0; a < options_.minArmSigma.size(); ++a)
      conditioned = conditioned && model_->sigmaMin(a, q) >= options_.minArmSigma[a];
    if (!conditioned) {
      ++failed_;
      continue;
    }
    bool within = true;
    for (const PoseError& e : errors(q)) within = within && e.within;
    if (!within) {  // the tolerances are tighter than the IK's
      ++failed_;
      continue;
    }
    return true;
  }
  return false;
}

void PoseGoalRegion::sampleGoal(ompl::base::State* st) const {
  std::lock_guard<std::mutex> lock(mutex_);
  Eigen::VectorXd q;
  if (found_.size() == 1 && sampledFirst_ == false) {
    sampledFirst_ = true;
    q = found_.front();
  } else if (solve(q)) {
    found_.push_back(q);
  } else {
    q = found_[found_.size() - 1];
  }
  auto* v = st->as<RV>()->values;
  for (Eigen::Index j = 0; j < q.size(); ++j) v[j] = q[j];
}

std::size_t PoseGoalRegion::samplesFound() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return found_.size();
}

std::size_t PoseGoalRegion::failedAttempts() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return failed_;
}

}  // namespace jitstar
