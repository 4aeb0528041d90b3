// Scene primitives prepared for sphere queries: each in its own frame (inverse rotation
// and centre), by type as structure of arrays, with a bounding sphere per primitive.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "collision/Culling.h"
#include "collision/Kernels.h"
#include "jitstar/Scene.h"

namespace jitstar::collision {

/** Primitives of one type, structure of arrays. Local point: p' = Rinv (p - c). */
struct PrimitiveSet {
  std::vector<double> r00, r01, r02, r10, r11, r12, r20, r21, r22;  ///< Rinv, row-major
  std::vector<double> px, py, pz;                                   ///< centre
  std::vector<double> a, b, c;       ///< box: half sides; cylinder: half height, radius
  std::vector<double> ex, ey, ez;    ///< half extents of the world-axis-aligned bounding box
  std::vector<std::uint32_t> index;  ///< into Scene::primitives

  std::size_t size() const { return px.size(); }
  void add(const Eigen::Isometry3d& pose, double da, double db, double dc,
           const Eigen::Vector3d& extents, std::uint32_t i) {
    const Eigen::Matrix3d inv = pose.linear().transpose();
    r00.push_back(inv(0, 0));
    r01.push_back(inv(0, 1));
    r02.push_back(inv(0, 2));
    r10.push_back(inv(1, 0));
    r11.push_back(inv(1, 1));
    r12.push_back(inv(1, 2));
    r20.push_back(inv(2, 0));
    r21.push_back(inv(2, 1));
    r22.push_back(inv(2, 2));
    px.push_back(pose.translation().x());
    py.push_back(pose.translation().y());
    pz.push_back(pose.translation().z());
    a.push_back(da);
    b.push_back(db);
    c.push_back(dc);
    ex.push_back(extents.x());
    ey.push_back(extents.y());
    ez.push_back(extents.z());
    index.push_back(i);
  }
};

struct Primitives {
  PrimitiveSet boxes, cylinders, spheres;

  /** The set of a type tag. */
  const PrimitiveSet& set(std::uint32_t type) const {
    return type == kBox ? boxes : type == kCylinder ? cylinders : spheres;
  }

  /** Bounding boxes are a pre-test only: padded (padForCulling). */
  static Eigen::Vector3d pad(const Eigen::Vector3d& e) {
    return {padForCulling(e.x()), padForCulling(e.y()), padForCulling(e.z())};
  }

  explicit Primitives(const Scene& scene) {
    for (std::uint32_t i = 0; i < scene.primitives.size(); ++i) {
      const ScenePrimitive& p = scene.primitives[i];
      const auto& d = p.dimensions;
      const Eigen::Matrix3d R = p.pose.linear();
      switch (p.type) {
        case ScenePrimitive::Type::Box: {
          const Eigen::Vector3d h(0.5 * d[0], 0.5 * d[1], 0.5 * d[2]);
          boxes.add(p.pose, h.x(), h.y(), h.z(), pad(R.cwiseAbs() * h), i);
          break;
        }
        case ScenePrimitive::Type::Cylinder: {
          const double h = 0.5 * d[0], rad = d[1];
          const Eigen::Vector3d u = R.col(2);
          const Eigen::Vector3d e(
              std::abs(u.x()) * h + rad * std::sqrt(std::max(0.0, 1.0 - u.x() * u.x())),
              std::abs(u.y()) * h + rad * std::sqrt(std::max(0.0, 1.0 - u.y() * u.y())),
              std::abs(u.z()) * h + rad * std::sqrt(std::max(0.0, 1.0 - u.z() * u.z())));
          cylinders.add(p.pose, h, rad, 0.0, pad(e), i);
          break;
        }
        case ScenePrimitive::Type::Sphere:
          spheres.add(p.pose, d[0], 0.0, 0.0, pad(Eigen::Vector3d::Constant(d[0])), i);
          break;
      }
    }
  }
};

/** Spheres begin..end (world centres x, y, z, radii r) against primitive k: true when
 *  any touches (Kernels.h; branch-free, so that compilers can vectorise it). */
template <std::uint32_t Type>
inline bool anyTouches(const PrimitiveSet& s, std::size_t k, const double* __restrict x,
                       const double* __restrict y, const double* __restrict z,
                       const double* __restrict r, std::size_t begin, std::size_t end) {
  std::uint32_t any = 0;
  for (std::size_t i = begin; i < end; ++i)
    any |= touches<Type>(s, k, x[i], y[i], z[i], r[i]) ? 1u : 0u;
  return any != 0;
}

}  // namespace jitstar::collision

namespace jitstar::collision {

/** A primitive a slot can reach: its world-axis-aligned bounding box (centre, half
 *  extents), PrimitiveType and index into that PrimitiveSet. Packed per slot so that the
 *  bounding-box pre-test reads one contiguous array. */
struct Candidate {
  double px, py, pz, ex, ey, ez;
  std::uint32_t type, k;
};

}  // namespace jitstar::collision
