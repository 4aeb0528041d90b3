// A robot compiled for collision checking: one frame per moving joint (fixed joints and
// joints held at a fixed value are folded into constant offsets, and each revolute
// joint's frame is turned so that it rotates about its own z axis), the links that carry
// spheres ("slots") with their centres in their frame as structure of arrays, one
// bounding sphere per slot, and the slot pairs of the self check.
#pragma once

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "collision/Kernels.h"
#include "collision/Lanes.h"
#include "jitstar/Robot.h"

namespace jitstar::collision {

/** A frame: rotation and translation (with the accessors of the kinematics kernels,
 *  Kernels.h). */
struct Frame {
  Eigen::Matrix3d R;
  Eigen::Vector3d t;

  using Value = double;
  double& rot(int i, int j) { return R(i, j); }
  double rot(int i, int j) const { return R(i, j); }
  double& pos(int i) { return t[i]; }
  double pos(int i) const { return t[i]; }
};

/** kLanes frames at once: rotation (row-major) and translation, one lane per state. */
struct LaneFrame {
  LaneDouble R[9];
  LaneDouble t[3];

  using Value = LaneDouble;
  LaneDouble& rot(int i, int j) { return R[3 * i + j]; }
  LaneDouble rot(int i, int j) const { return R[3 * i + j]; }
  LaneDouble& pos(int i) { return t[i]; }
  LaneDouble pos(int i) const { return t[i]; }
};

/** One moving joint's step of forward kinematics: frame = parent frame * (R0, t0) *
 *  joint motion. */
struct KinematicStep {
  std::int32_t parent{0};                           ///< frame index; 0 is the world
  std::int32_t coordinate{0};                       ///< index into q
  bool prismatic{false};                            ///< else revolute about the frame's z axis
  Eigen::Matrix<double, 3, 3, Eigen::RowMajor> R0;  ///< row-major, as Kernels.h takes it
  Eigen::Vector3d t0;
  Eigen::Vector3d axis;  ///< prismatic: unit direction in the joint frame
};

struct SphereRobot {
  explicit SphereRobot(const RobotModel& robot);

  std::size_t numFrames() const { return steps.size() + 1; }
  /** Frames 1..numFrames()-1 from q; frames[0] must hold the identity (never written
   *  here). trig: room for 2 * steps.size() doubles. */
  void forward(const double* q, Frame* frames, double* trig) const;
  /** World sphere centres of `slot` into x, y, z (indexed like the model arrays). */
  void placeSpheres(std::size_t slot, const Frame* frames, double* x, double* y, double* z) const;
  /** forward() of kLanes states at once, with the same operations in the same order (so
   *  each lane equals the scalar frames bit for bit). q is coordinate-major:
   *  q[i * kLanes + lane]; frames[0] must hold the identity. */
  void forwardLanes(const double* q, LaneFrame* frames) const;
  /** placeSpheres() of kLanes states. */
  void placeSphereLanes(std::size_t slot, const LaneFrame* frames, Lane* x, Lane* y, Lane* z) const;

  std::vector<KinematicStep> steps;  ///< frame k + 1 is computed by steps[k]
  /** Per frame: the link whose joint moves it (-1 for the world frame). */
  std::vector<std::int32_t> frameLink;
  // Links with spheres ("slots"): the link, the frame it moves with, its sphere range and
  // its bounding sphere in that frame.
  std::vector<std::int32_t> slotLink;
  std::vector<std::int32_t> slotFrame;
  std::vector<std::uint32_t> slotBegin, slotEnd;
  std::vector<Eigen::Vector3d> slotCenter;
  std::vector<double> slotRadius;
  // Sphere centres (in the slot's frame) and radii, grouped by slot.
  std::vector<double> cx, cy, cz, r;
  // Self-check pairs of slots (a < b), grouped by the frames the two slots move with.
  std::vector<std::pair<std::uint32_t, std::uint32_t>> selfPairs;
  /** selfPairs[begin, end) are the pairs of a slot in frameA with a slot in frameB, in
   *  runs selfRuns[runBegin, runEnd) of one slot of frameA each. */
  struct SelfGroup {
    std::int32_t frameA{0}, frameB{0};
    std::uint32_t begin{0}, end{0};
    std::uint32_t runBegin{0}, runEnd{0};
  };
  /** selfPairs[begin, end) are the pairs of `slot` (in its group's frameA) with slots of
   *  the group's frameB. */
  struct SelfRun {
    std::uint32_t slot{0};
    std::uint32_t begin{0}, end{0};
  };
  std::vector<SelfGroup> selfGroups;
  std::vector<SelfRun> selfRuns;
  /** Per frame, a sphere in its coordinates around every sphere of its slots (a pre-test
   *  bound, padded as Culling.h says; radius 0 for a frame without slots): two frames'
   *  spheres apart clear every pair of their group at once. */
  std::vector<Eigen::Vector3d> frameCenter;
  std::vector<double> frameRadius;
};

}  // namespace jitstar::collision
