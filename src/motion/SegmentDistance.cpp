// Closest points of two 3-D segments. The squared distance is a convex quadratic in
// (s, t) over the unit square; where the unconstrained minimum lies outside it, the
// minimum is on the boundary: clamp one parameter, solve the other and clamp again
// (Ericson, Real-Time Collision Detection, 5.1.9).
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "jitstar/DangerField.h"

namespace jitstar {

namespace {
double clamp01(double x) { return std::clamp(x, 0.0, 1.0); }
}  // namespace

SegmentClosestPoints closestPoints(const Segment& first, const Segment& second) {
  const Eigen::Vector3d d1 = first.b - first.a;
  const Eigen::Vector3d d2 = second.b - second.a;
  const Eigen::Vector3d r = first.a - second.a;
  const double a = d1.squaredNorm();
  const double e = d2.squaredNorm();
  const double f = d2.dot(r);
  // Zero-length tests relative to the scene's scale, so that tiny links still count.
  const double scale = std::max({1.0, r.squaredNorm(), a, e});
  const double tiny = 1e-24 * scale;
  double s = 0.0;
  double t = 0.0;
  if (a <= tiny && e <= tiny) {
    // Two points.
  } else if (a <= tiny) {
    t = clamp01(f / e);
  } else {
    const double c = d1.dot(r);
    if (e <= tiny) {
      s = clamp01(-c / a);
    } else {
      const double b = d1.dot(d2);
      // a e - b^2 and b f - c e by Lagrange's identity from cross products: no
      // cancellation for nearly parallel segments. Parallel (denom = 0): any s will do,
      // the clamping below then finds the minimum.
      const Eigen::Vector3d n = d1.cross(d2);
      const double denom = n.squaredNorm();
      s = denom > 0.0 ? clamp01(n.dot(d2.cross(r)) / denom) : 0.0;
      t = (b * s + f) / e;
      if (t < 0.0) {
        t = 0.0;
        s = clamp01(-c / a);
      } else if (t > 1.0) {
        t = 1.0;
        s = clamp01((b - c) / a);
      }
    }
  }
  const Eigen::Vector3d p = first.a + s * d1;
  const Eigen::Vector3d q = second.a + t * d2;
  return {(p - q).norm(), s, t};
}

double segmentDistance(const Segment& first, const Segment& second) {
  return closestPoints(first, second).distance;
}

}  // namespace jitstar
