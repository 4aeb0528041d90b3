// The collision check of kLanes states at once, for motion validation: forward kinematics
// in lanes, each slot's bounding sphere against the primitives it can reach, then its
// spheres, then the self pairs, with the tests of the scalar checker (CollisionChecker.cpp)
// applied lane by lane. A lane collides exactly when the scalar checker says its state
// collides; the answer is whether any lane does, found at the first contact in any lane.
#pragma once

#include <cstdint>
#include <vector>

#include "collision/Lanes.h"
#include "collision/Primitives.h"
#include "collision/SphereRobot.h"

namespace jitstar::collision {

class LaneChecker {
 public:
  /** The checker's data, borrowed: it must outlive this object. candidates[candidateBegin[
   *  slot] .. candidateBegin[slot + 1]) are the primitives `slot` can reach. */
  LaneChecker(const SphereRobot& robot, const Primitives& prims,
              const std::vector<Candidate>& candidates,
              const std::vector<std::uint32_t>& candidateBegin);

  /** Scene or self collision of any of kLanes states; q is coordinate-major
   *  (q[i * kLanes + lane], robot dof x kLanes values). Joint limits are not checked. */
  bool anyInCollision(const double* q) const;

 private:
  struct Scratch;
  bool slotHitsScene(std::size_t slot, Scratch& s) const;
  bool slotsTouch(std::size_t a, std::size_t b, Scratch& s) const;
  void place(std::size_t slot, Scratch& s) const;

  const SphereRobot& robot_;
  const Primitives& prims_;
  const std::vector<Candidate>& candidates_;
  const std::vector<std::uint32_t>& candidateBegin_;
};

}  // namespace jitstar::collision
