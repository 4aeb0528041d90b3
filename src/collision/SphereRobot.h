// A robot compiled for collision checking: the links that carry spheres (and their
// ancestors) in evaluation order, sphere centres and radii as structure of arrays, one
// bounding sphere per link, and the link pairs of the self check.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "jitstar/Robot.h"

namespace jitstar::collision {

struct Frame {
  Eigen::Matrix3d R;
  Eigen::Vector3d t;
};

/** One link's step of forward kinematics. */
struct KinematicStep {
  std::int32_t link{0};
  std::int32_t parent{-1};      ///< -1: world
  std::int32_t coordinate{-1};  ///< -1: fixed at `value`
  std::uint8_t kind{0};         ///< 0 fixed, 1 revolute about z, 2 revolute, 3 prismatic
  double value{0.0};
  Eigen::Matrix3d R0;  ///< joint frame in the parent
  Eigen::Vector3d t0;
  Eigen::Vector3d axis;
};

struct SphereRobot {
  explicit SphereRobot(const RobotModel& robot);

  /** World frames of the links in `steps` (frames indexed by link). */
  void forward(const double* q, Frame* frames) const;
  /** World sphere centres of link `slot` into x, y, z (indexed like the model arrays). */
  void placeSpheres(std::size_t slot, const Frame* frames, double* x, double* y, double* z) const;

  std::size_t numLinks{0};
  std::vector<KinematicStep> steps;
  // Links with spheres ("slots"): the link, its sphere range and local bounding sphere.
  std::vector<std::int32_t> slotLink;
  std::vector<std::uint32_t> slotBegin, slotEnd;
  std::vector<Eigen::Vector3d> slotCenter;
  std::vector<double> slotRadius;
  // Sphere centres (link frame) and radii, grouped by slot.
  std::vector<double> cx, cy, cz, r;
  // Self-check pairs of slots (a < b).
  std::vector<std::pair<std::uint32_t, std::uint32_t>> selfPairs;
};

}  // namespace jitstar::collision
