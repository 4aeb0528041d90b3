#include "collision/SphereRobot.h"

#include <algorithm>
#include <cmath>

namespace jitstar::collision {

SphereRobot::SphereRobot(const RobotModel& robot) : numLinks(robot.links().size()) {
  const auto& links = robot.links();
  // Links needed: those with spheres and their ancestors.
  std::vector<char> needed(links.size(), 0);
  for (std::size_t i = links.size(); i-- > 0;) {
    if (!links[i].spheres.empty()) needed[i] = 1;
    if (needed[i] && links[i].parent >= 0) needed[static_cast<std::size_t>(links[i].parent)] = 1;
  }
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (!needed[i]) continue;
    const auto& l = links[i];
    KinematicStep s;
    s.link = static_cast<std::int32_t>(i);
    s.parent = l.parent;
    s.coordinate = l.coordinate;
    s.value = l.fixedValue;
    s.R0 = l.origin.linear();
    s.t0 = l.origin.translation();
    s.axis = l.axis;
    switch (l.type) {
      case RobotModel::JointType::Fixed:
        s.kind = 0;
        break;
      case RobotModel::JointType::Revolute:
        s.kind = (l.axis - Eigen::Vector3d::UnitZ()).norm() < 1e-15 ? 1 : 2;
        break;
      case RobotModel::JointType::Prismatic:
        s.kind = 3;
        break;
    }
    steps.push_back(s);
  }
  for (std::size_t i = 0; i < links.size(); ++i) {
    const auto& spheres = links[i].spheres;
    if (spheres.empty()) continue;
    slotLink.push_back(static_cast<std::int32_t>(i));
    slotBegin.push_back(static_cast<std::uint32_t>(r.size()));
    Eigen::Vector3d lo = spheres[0].center, hi = spheres[0].center;
    for (const auto& s : spheres) {
      cx.push_back(s.center.x());
      cy.push_back(s.center.y());
      cz.push_back(s.center.z());
      r.push_back(s.radius);
      lo = lo.cwiseMin(s.center);
      hi = hi.cwiseMax(s.center);
    }
    slotEnd.push_back(static_cast<std::uint32_t>(r.size()));
    const Eigen::Vector3d c = 0.5 * (lo + hi);
    double radius = 0.0;
    for (const auto& s : spheres) radius = std::max(radius, (s.center - c).norm() + s.radius);
    slotCenter.push_back(c);
    slotRadius.push_back(radius * (1.0 + 1e-12) + 1e-12);  // never cull a true contact
  }
  for (std::uint32_t a = 0; a < slotLink.size(); ++a) {
    for (std::uint32_t b = a + 1; b < slotLink.size(); ++b) {
      if (!robot.collisionDisabled(static_cast<std::size_t>(slotLink[a]),
                                   static_cast<std::size_t>(slotLink[b]))) {
        selfPairs.emplace_back(a, b);
      }
    }
  }
}

void SphereRobot::forward(const double* q, Frame* frames) const {
  for (const KinematicStep& s : steps) {
    const double v = s.coordinate >= 0 ? q[s.coordinate] : s.value;
    Frame& f = frames[s.link];
    Eigen::Matrix3d R;
    Eigen::Vector3d t;
    if (s.parent >= 0) {
      const Frame& p = frames[s.parent];
      R.noalias() = p.R * s.R0;
      t.noalias() = p.R * s.t0;
      t += p.t;
    } else {
      R = s.R0;
      t = s.t0;
    }
    switch (s.kind) {
      case 1: {  // rotation about local z: mix the first two columns
        const double c = std::cos(v), sn = std::sin(v);
        const Eigen::Vector3d c0 = R.col(0), c1 = R.col(1);
        R.col(0) = c * c0 + sn * c1;
        R.col(1) = c * c1 - sn * c0;
        break;
      }
      case 2:
        R = R * Eigen::AngleAxisd(v, s.axis).toRotationMatrix();
        break;
      case 3:
        t += R * (v * s.axis);
        break;
      default:
        break;
    }
    f.R = R;
    f.t = t;
  }
}

void SphereRobot::placeSpheres(std::size_t slot, const Frame* frames, double* x, double* y,
                               double* z) const {
  const Frame& f = frames[slotLink[slot]];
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
