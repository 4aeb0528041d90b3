#include "jitstar/ReferenceCheck.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace jitstar {

namespace {

/** The model's spheres (link, centre in the link frame, radius) and the pairs of them on
 *  links whose pair is enabled, listed once for a robot. */
struct Reference {
  struct Sphere {
    std::size_t link;
    Eigen::Vector3d centre;
    double r;
  };
  std::vector<Sphere> spheres;
  std::vector<std::pair<std::size_t, std::size_t>> pairs;

  explicit Reference(const RobotModel& robot) {
    const auto& links = robot.links();
    for (std::size_t i = 0; i < links.size(); ++i) {
      for (const auto& s : links[i].spheres) spheres.push_back({i, s.center, s.radius});
    }
    for (std::size_t a = 0; a < spheres.size(); ++a) {
      for (std::size_t b = a + 1; b < spheres.size(); ++b) {
        if (spheres[a].link == spheres[b].link ||
            robot.collisionDisabled(spheres[a].link, spheres[b].link)) {
          continue;
        }
        pairs.emplace_back(a, b);
      }
    }
  }

  double clearance(const RobotModel& robot, const Scene& scene, const Eigen::VectorXd& q,
                   std::vector<Eigen::Vector3d>& placed) const {
    const auto poses = robot.linkPoses(q);
    placed.resize(spheres.size());
    for (std::size_t i = 0; i < spheres.size(); ++i) {
      placed[i] = poses[spheres[i].link] * spheres[i].centre;
    }
    double out = std::numeric_limits<double>::infinity();
    for (const ScenePrimitive& p : scene.primitives) {
      const Eigen::Isometry3d inverse = p.pose.inverse();
      for (std::size_t i = 0; i < spheres.size(); ++i) {
        const Eigen::Vector3d l = inverse * placed[i];
        double d = 0.0;
        switch (p.type) {
          case ScenePrimitive::Type::Box: {
            const Eigen::Vector3d h(0.5 * p.dimensions[0], 0.5 * p.dimensions[1],
                                    0.5 * p.dimensions[2]);
            d = (l.cwiseAbs() - h).cwiseMax(0.0).norm();
            break;
          }
          case ScenePrimitive::Type::Cylinder: {
            const double radial =
                std::max(std::sqrt(l.x() * l.x() + l.y() * l.y()) - p.dimensions[1], 0.0);
            const double axial = std::max(std::abs(l.z()) - 0.5 * p.dimensions[0], 0.0);
            d = std::sqrt(radial * radial + axial * axial);
            break;
          }
          case ScenePrimitive::Type::Sphere:
            d = std::max(l.norm() - p.dimensions[0], 0.0);
            break;
        }
        out = std::min(out, d - spheres[i].r);
      }
    }
    for (const auto& [a, b] : pairs) {
      out = std::min(out, (placed[a] - placed[b]).norm() - spheres[a].r - spheres[b].r);
    }
    return out;
  }
};

}  // namespace

double referenceClearance(const RobotModel& robot, const Scene& scene, const Eigen::VectorXd& q) {
  std::vector<Eigen::Vector3d> placed;
  return Reference(robot).clearance(robot, scene, q, placed);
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
  const Reference reference(robot);
  std::vector<Eigen::Vector3d> placed;
  Eigen::VectorXd q(static_cast<Eigen::Index>(n));
  const auto sample = [&](std::size_t segment, double t) {
    const double c = reference.clearance(robot, scene, q, placed);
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
