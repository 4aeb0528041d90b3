#include "collision/SceneGroups.h"

#include <algorithm>
#include <utility>

namespace jitstar::collision {

SceneGroups buildSceneGroups(const SphereRobot& robot, const std::vector<Candidate>& candidates,
                             const std::vector<std::uint32_t>& candidateBegin) {
  SceneGroups out;
  const std::size_t slots = robot.slotLink.size();
  out.slotGroup.assign(slots, -1);
  for (std::size_t k = 0; k < slots; ++k) {
    if (out.slotGroup[k] >= 0) continue;
    const std::int32_t frame = robot.slotFrame[k];
    std::vector<std::uint32_t> members;
    for (std::size_t j = k; j < slots; ++j)
      if (robot.slotFrame[j] == frame) members.push_back(static_cast<std::uint32_t>(j));
    if (members.size() < 2) continue;
    SceneGroups::Group g;
    g.frame = static_cast<std::uint32_t>(frame);
    g.slotBegin = static_cast<std::uint32_t>(out.slots.size());
    out.slots.insert(out.slots.end(), members.begin(), members.end());
    g.slotEnd = static_cast<std::uint32_t>(out.slots.size());
    std::vector<Candidate> all;
    for (const std::uint32_t j : members)
      all.insert(all.end(), candidates.begin() + candidateBegin[j],
                 candidates.begin() + candidateBegin[j + 1]);
    const auto key = [](const Candidate& c) { return std::make_pair(c.type, c.k); };
    std::sort(all.begin(), all.end(),
              [&](const Candidate& a, const Candidate& b) { return key(a) < key(b); });
    all.erase(std::unique(all.begin(), all.end(),
                          [&](const Candidate& a, const Candidate& b) { return key(a) == key(b); }),
              all.end());
    g.candidateBegin = static_cast<std::uint32_t>(out.candidates.size());
    out.candidates.insert(out.candidates.end(), all.begin(), all.end());
    g.candidateEnd = static_cast<std::uint32_t>(out.candidates.size());
    const auto index = static_cast<std::int32_t>(out.groups.size());
    for (const std::uint32_t j : members) out.slotGroup[j] = index;
    out.groups.push_back(g);
  }
  return out;
}

}  // namespace jitstar::collision
