// Geometry of the views: the extent of scene primitives and states sampled along a path
// by arc length.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "jitstar/Scene.h"

namespace jitstar::view {

/** World points whose convex hull is the primitive (box corners, cylinder rims; for a
 *  sphere the corners of its bounding box). Used for the view's extent (camera). */
std::vector<Eigen::Vector3d> extentPoints(const ScenePrimitive& primitive);

/** A path parametrised by joint-space arc length (L2, straight segments). */
class ArcLengthPath {
 public:
  explicit ArcLengthPath(const std::vector<Eigen::VectorXd>& waypoints);
  double length() const { return cumulative_.back(); }
  /** The state at arc length s (clamped to [0, length()]). */
  Eigen::VectorXd at(double s) const;
  /** Arc lengths of the waypoints (first 0, last length()). */
  const std::vector<double>& waypointLengths() const { return cumulative_; }

 private:
  std::vector<Eigen::VectorXd> waypoints_;
  std::vector<double> cumulative_;
};

/** Sorted arc lengths: `count` evenly spaced ones (count >= 2: both ends included) merged
 *  with the waypoints' (duplicates within 1e-12 dropped). */
std::vector<double> sampleLengths(const ArcLengthPath& path, std::size_t count);

}  // namespace jitstar::view
