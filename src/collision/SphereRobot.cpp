#include "collision/SphereRobot.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>

#include "collision/Culling.h"
#include "collision/SinCos.h"

namespace jitstar::collision {

namespace {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

/** A rotation that takes the z axis to `axis` (unit). */
Eigen::Matrix3d zTo(const Eigen::Vector3d& axis) {
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();
}

/** The motion of a joint held at a constant value. */
Eigen::Isometry3d heldMotion(const RobotModel::Link& l) {
  Eigen::Isometry3d m = Eigen::Isometry3d::Identity();
  if (l.type == RobotModel::JointType::Revolute) {
    m.linear() = Eigen::AngleAxisd(l.fixedValue, l.axis).toRotationMatrix();
  } else if (l.type == RobotModel::JointType::Prismatic) {
    m.translation() = l.fixedValue * l.axis;
  }
  return m;
}

}  // namespace

SphereRobot::SphereRobot(const RobotModel& robot) {
  const auto& links = robot.links();
  // Links needed: those with spheres and their ancestors.
  std::vector<char> needed(links.size(), 0);
  for (std::size_t i = links.size(); i-- > 0;) {
    if (!links[i].spheres.empty()) needed[i] = 1;
    if (needed[i] && links[i].parent >= 0) needed[static_cast<std::size_t>(links[i].parent)] = 1;
  }
  // Per link: its frame and the link's pose in that frame. A moving link's frame is the
  // link frame turned by zTo(axis), so the offset is that rotation's inverse.
  std::vector<std::int32_t> frameOf(links.size(), 0);
  std::vector<Eigen::Isometry3d> offset(links.size(), Eigen::Isometry3d::Identity());
  frameLink.push_back(-1);
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (!needed[i]) continue;
    const auto& l = links[i];
    const std::size_t p = static_cast<std::size_t>(std::max(l.parent, 0));
    const Eigen::Isometry3d toJoint = l.parent >= 0 ? offset[p] * l.origin : l.origin;
    const std::int32_t parentFrame = l.parent >= 0 ? frameOf[p] : 0;
    if (l.coordinate < 0 || l.type == RobotModel::JointType::Fixed) {
      frameOf[i] = parentFrame;
      offset[i] = toJoint * heldMotion(l);
      continue;
    }
    KinematicStep s;
    s.parent = parentFrame;
    s.coordinate = l.coordinate;
    s.prismatic = l.type == RobotModel::JointType::Prismatic;
    const Eigen::Matrix3d turn = s.prismatic ? Eigen::Matrix3d::Identity() : zTo(l.axis);
    s.R0 = Eigen::Matrix3d(toJoint.linear() * turn);
    s.t0 = toJoint.translation();
    s.axis = l.axis;
    steps.push_back(s);
    frameOf[i] = static_cast<std::int32_t>(steps.size());
    frameLink.push_back(static_cast<std::int32_t>(i));
    offset[i] = Eigen::Isometry3d::Identity();
    offset[i].linear() = turn.transpose();
  }
  for (std::size_t i = 0; i < links.size(); ++i) {
    const auto& spheres = links[i].spheres;
    if (spheres.empty()) continue;
    slotLink.push_back(static_cast<std::int32_t>(i));
    slotFrame.push_back(frameOf[i]);
    slotBegin.push_back(static_cast<std::uint32_t>(r.size()));
    std::vector<Eigen::Vector3d> centres;
    for (const auto& s : spheres) centres.push_back(offset[i] * s.center);
    Eigen::Vector3d lo = centres[0], hi = centres[0];
    for (std::size_t k = 0; k < spheres.size(); ++k) {
      cx.push_back(centres[k].x());
      cy.push_back(centres[k].y());
      cz.push_back(centres[k].z());
      r.push_back(spheres[k].radius);
      lo = lo.cwiseMin(centres[k]);
      hi = hi.cwiseMax(centres[k]);
    }
    slotEnd.push_back(static_cast<std::uint32_t>(r.size()));
    const Eigen::Vector3d c = 0.5 * (lo + hi);
    double radius = 0.0;
    for (std::size_t k = 0; k < spheres.size(); ++k) {
      radius = std::max(radius, (centres[k] - c).norm() + spheres[k].radius);
    }
    slotCenter.push_back(c);
    slotRadius.push_back(padForCulling(radius));  // a pre-test bound (Culling.h)
  }
  for (std::uint32_t a = 0; a < slotLink.size(); ++a) {
    for (std::uint32_t b = a + 1; b < slotLink.size(); ++b) {
      if (!robot.collisionDisabled(static_cast<std::size_t>(slotLink[a]),
                                   static_cast<std::size_t>(slotLink[b]))) {
        selfPairs.emplace_back(a, b);
      }
    }
  }
  // Groups by frame pair, the pairs of a group in their order above.
  const auto frames = [this](const std::pair<std::uint32_t, std::uint32_t>& p) {
    return std::make_pair(slotFrame[p.first], slotFrame[p.second]);
  };
  std::stable_sort(selfPairs.begin(), selfPairs.end(),
                   [&](const auto& x, const auto& y) { return frames(x) < frames(y); });
  for (std::uint32_t i = 0; i < selfPairs.size(); ++i) {
    const auto [fa, fb] = frames(selfPairs[i]);
    const auto runs = static_cast<std::uint32_t>(selfRuns.size());
    if (selfGroups.empty() || selfGroups.back().frameA != fa || selfGroups.back().frameB != fb) {
      selfGroups.push_back({fa, fb, i, i, runs, runs});
    }
    SelfGroup& g = selfGroups.back();
    if (g.runEnd == g.runBegin || selfRuns.back().slot != selfPairs[i].first) {
      selfRuns.push_back({selfPairs[i].first, i, i});
      g.runEnd = runs + 1;
    }
    selfRuns.back().end = i + 1;
    g.end = i + 1;
  }
  frameCenter.assign(numFrames(), Eigen::Vector3d::Zero());
  frameRadius.assign(numFrames(), 0.0);
  for (std::size_t f = 0; f < numFrames(); ++f) {
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(kInfinity), hi = -lo;
    for (std::size_t k = 0; k < slotLink.size(); ++k) {
      if (static_cast<std::size_t>(slotFrame[k]) != f) continue;
      for (std::uint32_t i = slotBegin[k]; i < slotEnd[k]; ++i) {
        const Eigen::Vector3d c(cx[i], cy[i], cz[i]);
        lo = lo.cwiseMin(c);
        hi = hi.cwiseMax(c);
      }
    }
    if (!(lo.x() <= hi.x())) continue;  // no slot moves with this frame
    frameCenter[f] = 0.5 * (lo + hi);
    double radius = 0.0;
    for (std::size_t k = 0; k < slotLink.size(); ++k) {
      if (static_cast<std::size_t>(slotFrame[k]) != f) continue;
      for (std::uint32_t i = slotBegin[k]; i < slotEnd[k]; ++i) {
        radius =
            std::max(radius, (Eigen::Vector3d(cx[i], cy[i], cz[i]) - frameCenter[f]).norm() + r[i]);
      }
    }
    frameRadius[f] = padForCulling(radius);
  }
}

namespace {

/** The joint values of one state for forwardChain (Kernels.h): sines and cosines computed
 *  beforehand. */
struct ScalarJoints {
  const SphereRobot& robot;
  const double* q;
  const double* trig;
  static const double* rotation(const KinematicStep& s) { return s.R0.data(); }
  static const double* offset(const KinematicStep& s) { return s.t0.data(); }
  static const double* axis(const KinematicStep& s) { return s.axis.data(); }
  double value(std::size_t k) const { return q[robot.steps[k].coordinate]; }
  void sinCos(std::size_t k, double& s, double& c) const {
    s = trig[2 * k];
    c = trig[2 * k + 1];
  }
};

/** The joint values of kLanes states (q coordinate-major). */
struct LaneJoints {
  const SphereRobot& robot;
  const double* q;
  static const double* rotation(const KinematicStep& s) { return s.R0.data(); }
  static const double* offset(const KinematicStep& s) { return s.t0.data(); }
  static const double* axis(const KinematicStep& s) { return s.axis.data(); }
  LaneDouble value(std::size_t k) const {
    LaneDouble v;
    const std::size_t i = static_cast<std::size_t>(robot.steps[k].coordinate) * kLanes;
    for (std::size_t l = 0; l < kLanes; ++l) v[l] = q[i + l];
    return v;
  }
  void sinCos(std::size_t k, LaneDouble& s, LaneDouble& c) const {
    collision::sinCos(value(k), s, c);
  }
};

}  // namespace

void SphereRobot::forward(const double* q, Frame* frames, double* trig) const {
  // The joints' sines and cosines first: they are independent of each other, so their
  // polynomial chains overlap instead of waiting on the frame products.
  const std::size_t n = steps.size();
  for (std::size_t k = 0; k < n; ++k) {
    if (!steps[k].prismatic) sinCos(q[steps[k].coordinate], trig[2 * k], trig[2 * k + 1]);
  }
  ScalarJoints joints{*this, q, trig};
  forwardChain(steps.data(), n, frames, joints);
}

void SphereRobot::placeSpheres(std::size_t slot, const Frame* frames, double* x, double* y,
                               double* z) const {
  const Frame f = frames[slotFrame[slot]];  // a copy: the stores below cannot change it
  const double* __restrict lx = cx.data();
  const double* __restrict ly = cy.data();
  const double* __restrict lz = cz.data();
  double* __restrict ox = x;
  double* __restrict oy = y;
  double* __restrict oz = z;
  for (std::uint32_t k = slotBegin[slot]; k < slotEnd[slot]; ++k) {
    placePoint(f, lx[k], ly[k], lz[k], ox[k], oy[k], oz[k]);
  }
}

void SphereRobot::forwardLanes(const double* q, LaneFrame* frames) const {
  LaneJoints joints{*this, q};
  forwardChain(steps.data(), steps.size(), frames, joints);
}

void SphereRobot::placeSphereLanes(std::size_t slot, const LaneFrame* frames, Lane* x, Lane* y,
                                   Lane* z) const {
  const LaneFrame& f = frames[slotFrame[slot]];
  for (std::uint32_t k = slotBegin[slot]; k < slotEnd[slot]; ++k) {
    placePoint(f, cx[k], cy[k], cz[k], x[k].v, y[k].v, z[k].v);
  }
}

}  // namespace jitstar::collision
