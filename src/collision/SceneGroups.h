// The scene test of the slots that move with one frame, as a group: a frame with several
// slots (a gripper's fingers on the wrist) gets the union of their candidate primitives,
// so that a check tests the frame's bounding sphere (SphereRobot::frameCenter) against a
// primitive once before any of its slots. Built once per checker from the slots'
// candidate lists; the scalar checker and the AVX2 filter test the same groups.
#pragma once

#include <cstdint>
#include <vector>

#include "collision/Primitives.h"
#include "collision/SphereRobot.h"

namespace jitstar::collision {

struct SceneGroups {
  struct Group {
    std::uint32_t frame{0};
    std::uint32_t candidateBegin{0}, candidateEnd{0};  ///< into candidates
    std::uint32_t slotBegin{0}, slotEnd{0};            ///< into slots
  };
  std::vector<Group> groups;
  /** Per group, every primitive any of its slots can reach, once, by (type, index). */
  std::vector<Candidate> candidates;
  /** Per group, its slots in slot order. */
  std::vector<std::uint32_t> slots;
  /** Per slot, its group, or -1 for a slot tested alone (the only slot of its frame). */
  std::vector<std::int32_t> slotGroup;
};

/** The groups of the frames with two or more slots; candidates[candidateBegin[slot] ..
 *  candidateBegin[slot + 1]) are the primitives `slot` can reach. */
SceneGroups buildSceneGroups(const SphereRobot& robot, const std::vector<Candidate>& candidates,
                             const std::vector<std::uint32_t>& candidateBegin);

}  // namespace jitstar::collision
