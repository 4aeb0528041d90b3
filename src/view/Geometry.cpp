#include "view/Geometry.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

namespace jitstar::view {

namespace {

constexpr int kRimPoints = 32;

}  // namespace

std::vector<Eigen::Vector3d> extentPoints(const ScenePrimitive& prim) {
  std::vector<Eigen::Vector3d> local;
  const auto& d = prim.dimensions;
  switch (prim.type) {
    case ScenePrimitive::Type::Box:
      for (int i = 0; i < 8; ++i) {
        local.emplace_back((i & 1 ? 0.5 : -0.5) * d[0], (i & 2 ? 0.5 : -0.5) * d[1],
                           (i & 4 ? 0.5 : -0.5) * d[2]);
      }
      break;
    case ScenePrimitive::Type::Cylinder:
      for (int i = 0; i < kRimPoints; ++i) {
        const double a = 2.0 * M_PI * i / kRimPoints;
        for (const double z : {-0.5 * d[0], 0.5 * d[0]}) {
          local.emplace_back(d[1] * std::cos(a), d[1] * std::sin(a), z);
        }
      }
      break;
    case ScenePrimitive::Type::Sphere:
      for (int i = 0; i < 8; ++i) {
        local.emplace_back(i & 1 ? d[0] : -d[0], i & 2 ? d[0] : -d[0], i & 4 ? d[0] : -d[0]);
      }
      // The sphere's extent does not depend on its orientation.
      for (auto& p : local) p += prim.pose.translation();
      return local;
  }
  for (auto& p : local) p = prim.pose * p;
  return local;
}

ArcLengthPath::ArcLengthPath(const std::vector<Eigen::VectorXd>& waypoints)
    : waypoints_(waypoints), cumulative_{0.0} {
  for (std::size_t i = 1; i < waypoints_.size(); ++i) {
    cumulative_.push_back(cumulative_.back() + (waypoints_[i] - waypoints_[i - 1]).norm());
  }
}

Eigen::VectorXd ArcLengthPath::at(double s) const {
  if (waypoints_.size() == 1 || s <= 0.0) return waypoints_.front();
  if (s >= length()) return waypoints_.back();
  const auto it = std::upper_bound(cumulative_.begin(), cumulative_.end(), s);
  const std::size_t i = static_cast<std::size_t>(it - cumulative_.begin());  // 1..n-1
  const double seg = cumulative_[i] - cumulative_[i - 1];
  const double t = seg > 0.0 ? (s - cumulative_[i - 1]) / seg : 0.0;
  return waypoints_[i - 1] + t * (waypoints_[i] - waypoints_[i - 1]);
}

std::vector<double> sampleLengths(const ArcLengthPath& path, std::size_t count) {
  std::vector<double> s = path.waypointLengths();
  const double total = path.length();
  for (std::size_t k = 0; k < count; ++k) {
    s.push_back(count < 2 ? 0.0 : total * static_cast<double>(k) / static_cast<double>(count - 1));
  }
  std::sort(s.begin(), s.end());
  std::vector<double> out;
  for (const double x : s) {
    if (out.empty() || x - out.back() > 1e-12) out.push_back(x);
  }
  return out;
}

}  // namespace jitstar::view
