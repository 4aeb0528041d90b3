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
    s.R0 = toJoint.linear() * turn;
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

void SphereRobot::forward(const double* q, Frame* frames, double* trig) const {
  // The joints' sines and cosines first: they are independent of each other, so their
  // polynomial chains overlap instead of waiting on the frame products.
  const std::size_t n = steps.size();
  for (std::size_t k = 0; k < n; ++k) {
    if (!steps[k].prismatic) sinCos(q[steps[k].coordinate], trig[2 * k], trig[2 * k + 1]);
  }
  for (std::size_t k = 0; k < n; ++k) {
    const KinematicStep& s = steps[k];
    const Frame& p = frames[s.parent];
    Frame& f = frames[k + 1];
    f.R.noalias() = p.R * s.R0;
    f.t.noalias() = p.R * s.t0;
    f.t += p.t;
    if (s.prismatic) {
      f.t += f.R * (q[s.coordinate] * s.axis);
    } else {  // rotation about the frame's z: mix the first two columns
      const double sn = trig[2 * k], c = trig[2 * k + 1];
      const Eigen::Vector3d c0 = f.R.col(0), c1 = f.R.col(1);
      f.R.col(0) = c * c0 + sn * c1;
      f.R.col(1) = c * c1 - sn * c0;
    }
  }
}

void SphereRobot::placeSpheres(std::size_t slot, const Frame* frames, double* x, double* y,
                               double* z) const {
  const Frame& f = frames[slotFrame[slot]];
  const double r00 = f.R(0, 0), r01 = f.R(0, 1), r02 = f.R(0, 2);
  const double r10 = f.R(1, 0), r11 = f.R(1, 1), r12 = f.R(1, 2);
  const double r20 = f.R(2, 0), r21 = f.R(2, 1), r22 = f.R(2, 2);
  const double tx = f.t.x(), ty = f.t.y(), tz = f.t.z();
  const double* __restrict lx = cx.data();
  const double* __restrict ly = cy.data();
  const double* __restrict lz = cz.data();
  double* __restrict ox = x;
  double* __restrict oy = y;
  double* __restrict oz = z;
  for (std::uint32_t k = slotBegin[slot]; k < slotEnd[slot]; ++k) {
    ox[k] = r00 * lx[k] + r01 * ly[k] + r02 * lz[k] + tx;
    oy[k] = r10 * lx[k] + r11 * ly[k] + r12 * lz[k] + ty;
    oz[k] = r20 * lx[k] + r21 * ly[k] + r22 * lz[k] + tz;
  }
}

}  // namespace jitstar::collision

namespace jitstar::collision {

void SphereRobot::forwardLanes(const double* q, LaneFrame* frames) const {
  const std::size_t n = steps.size();
  const auto coordinate = [&](const KinematicStep& s) {
    LaneDouble v;
    for (std::size_t l = 0; l < kLanes; ++l) {
      v[l] = q[static_cast<std::size_t>(s.coordinate) * kLanes + l];
    }
    return v;
  };
  for (std::size_t k = 0; k < n; ++k) {
    const KinematicStep& s = steps[k];
    const LaneFrame& p = frames[s.parent];
    LaneFrame& f = frames[k + 1];
    // R = pR * R0 and t = pR * t0 + pt, summed over the inner index in order as Eigen's
    // fixed-size products do.
    for (int i = 0; i < 3; ++i) {
      const LaneDouble p0 = p.R[3 * i], p1 = p.R[3 * i + 1], p2 = p.R[3 * i + 2];
      for (int j = 0; j < 3; ++j) {
        f.R[3 * i + j] = p0 * s.R0(0, j) + p1 * s.R0(1, j) + p2 * s.R0(2, j);
      }
      f.t[i] = p0 * s.t0.x() + p1 * s.t0.y() + p2 * s.t0.z();
      f.t[i] += p.t[i];
    }
    const LaneDouble v = coordinate(s);
    if (s.prismatic) {
      const LaneDouble ax = v * s.axis.x(), ay = v * s.axis.y(), az = v * s.axis.z();
      for (int i = 0; i < 3; ++i) {
        f.t[i] += f.R[3 * i] * ax + f.R[3 * i + 1] * ay + f.R[3 * i + 2] * az;
      }
    } else {  // rotation about the frame's z: mix the first two columns
      LaneDouble sn, c;
      sinCos(v, sn, c);
      for (int i = 0; i < 3; ++i) {
        const LaneDouble c0 = f.R[3 * i], c1 = f.R[3 * i + 1];
        f.R[3 * i] = c * c0 + sn * c1;
        f.R[3 * i + 1] = c * c1 - sn * c0;
      }
    }
  }
}

void SphereRobot::placeSphereLanes(std::size_t slot, const LaneFrame* frames, Lane* x, Lane* y,
                                   Lane* z) const {
  const LaneFrame& f = frames[slotFrame[slot]];
  for (std::uint32_t k = slotBegin[slot]; k < slotEnd[slot]; ++k) {
    const double lx = cx[k], ly = cy[k], lz = cz[k];
    x[k].v = f.R[0] * lx + f.R[1] * ly + f.R[2] * lz + f.t[0];
    y[k].v = f.R[3] * lx + f.R[4] * ly + f.R[5] * lz + f.t[1];
    z[k].v = f.R[6] * lx + f.R[7] * ly + f.R[8] * lz + f.t[2];
  }
}

}  // namespace jitstar::collision
