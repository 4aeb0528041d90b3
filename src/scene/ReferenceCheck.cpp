#include "jitstar/ReferenceCheck.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace jitstar {

double referenceClearance(const RobotModel& robot, const Scene& scene, const Eigen::VectorXd& q) {
  const auto poses = robot.linkPoses(q);
  const auto& links = robot.links();
  struct Placed {
    std::size_t link;
    Eigen::Vector3d c;
    double r;
  };
  std::vector<Placed> spheres;
  for (std::size_t i = 0; i < links.size(); ++i) {
    for (const auto& s : links[i].spheres) spheres.push_back({i, poses[i] * s.center, s.radius});
  }
  double clearance = std::numeric_limits<double>::infinity();
  for (const ScenePrimitive& p : scene.primitives) {
    const Eigen::Isometry3d inverse = p.pose.inverse();
    for (const Placed& s : spheres) {
      const Eigen::Vector3d l = inverse * s.c;
      double d = 0.0;
      switch (p.type) {
        case ScenePrimitive::Type::Box: {
          const Eigen::Vector3d h(0.5 * p.dimensions[0], 0.5 * p.dimensions[1],
                                  0.5 * p.dimensions[2]);
          d = (l.cwiseAbs() - h).cwiseMax(0.0).norm();
          break;
        }
        case ScenePrimitive::Type::Cylinder: {
          const double radial = std::max(std::hypot(l.x(), l.y()) - p.dimensions[1], 0.0);
          const double axial = std::max(std::abs(l.z()) - 0.5 * p.dimensions[0], 0.0);
          d = std::hypot(radial, axial);
          break;
        }
        case ScenePrimitive::Type::Sphere:
          d = std::max(l.norm() - p.dimensions[0], 0.0);
          break;
      }
      clearance = std::min(clearance, d - s.r);
    }
  }
  for (std::size_t a = 0; a < spheres.size(); ++a) {
    for (std::size_t b = a + 1; b < spheres.size(); ++b) {
      if (spheres[a].link == spheres[b].link ||
          robot.collisionDisabled(spheres[a].link, spheres[b].link)) {
        continue;
      }
      clearance =
          std::min(clearance, (spheres[a].c - spheres[b].c).norm() - spheres[a].r - spheres[b].r);
    }
  }
  return clearance;
}

FinePathCheck finePathCheck(const RobotModel& robot, const Scene& scene,
                            const std::vector<std::vector<double>>& path, double step) {
  if (!(std::isfinite(step) && step > 0.0)) {
    throw std::invalid_argument("fine path check: the step must be a positive number of radians");
  }
  const std::size_t n = robot.dof();
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (path[i].size() != n) {
      throw std::invalid_argument("fine path check: waypoint " + std::to_string(i) + " has " +
                                  std::to_string(path[i].size()) + " coordinates, the robot " +
                                  std::to_string(n));
    }
  }
  FinePathCheck out;
  out.minClearance = std::numeric_limits<double>::infinity();
  Eigen::VectorXd q(static_cast<Eigen::Index>(n));
  const auto sample = [&](std::size_t segment, double t) {
    const double c = referenceClearance(robot, scene, q);
    ++out.samples;
    out.minClearance = std::min(out.minClearance, c);
    if (c <= 0.0) {
      if (out.colliding == 0) {
        out.firstSegment = segment;
        out.firstT = t;
      }
      ++out.colliding;
    }
  };
  if (path.empty()) return out;
  for (std::size_t d = 0; d < n; ++d) q[static_cast<Eigen::Index>(d)] = path[0][d];
  sample(0, 0.0);
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const auto& a = path[i];
    const auto& b = path[i + 1];
    double d2 = 0.0;
    for (std::size_t d = 0; d < n; ++d) d2 += (b[d] - a[d]) * (b[d] - a[d]);
    const double steps = std::max(1.0, std::ceil(std::sqrt(d2) / step));
    const auto count = static_cast<std::size_t>(steps);
    for (std::size_t s = 1; s <= count; ++s) {
      const double t = static_cast<double>(s) / steps;
      for (std::size_t d = 0; d < n; ++d) {
        q[static_cast<Eigen::Index>(d)] = s == count ? b[d] : a[d] + t * (b[d] - a[d]);
      }
      sample(i, t);
    }
  }
  return out;
}

}  // namespace jitstar
