// The compiled robot's self-check structure: the self pairs are grouped by the frames
// their slots move with and in runs of one slot, and each frame's bounding sphere holds
// every sphere of its slots, so that the checkers' group and run tests can only clear
// pairs that are clear.
#include "collision/SphereRobot.h"

#include <gtest/gtest.h>

#include <random>
#include <set>
#include <utility>

#include "collision/SceneGroups.h"
#include "jitstar/Robot.h"

namespace jitstar {
namespace {

void expectSoundGroups(const RobotModel& robot) {
  SCOPED_TRACE(robot.name());
  const collision::SphereRobot s(robot);
  // The pairs: every slot pair the model does not disable, once.
  std::set<std::pair<std::uint32_t, std::uint32_t>> expected, seen;
  for (std::uint32_t a = 0; a < s.slotLink.size(); ++a) {
    for (std::uint32_t b = a + 1; b < s.slotLink.size(); ++b) {
      if (!robot.collisionDisabled(static_cast<std::size_t>(s.slotLink[a]),
                                   static_cast<std::size_t>(s.slotLink[b]))) {
        expected.insert({a, b});
      }
    }
  }
  for (const auto& p : s.selfPairs) EXPECT_TRUE(seen.insert(p).second) << "pair listed twice";
  EXPECT_EQ(seen, expected);
  // Groups and runs tile the pairs in order; a group's pairs join its two frames, a run's
  // pairs share its slot.
  std::uint32_t nextPair = 0, nextRun = 0;
  std::set<std::pair<std::int32_t, std::int32_t>> framePairs;
  for (const auto& g : s.selfGroups) {
    EXPECT_EQ(g.begin, nextPair);
    EXPECT_EQ(g.runBegin, nextRun);
    EXPECT_LT(g.begin, g.end);
    EXPECT_TRUE(framePairs.insert({g.frameA, g.frameB}).second) << "frame pair split";
    for (std::uint32_t r = g.runBegin; r < g.runEnd; ++r) {
      const auto& run = s.selfRuns[r];
      EXPECT_EQ(run.begin, nextPair);
      EXPECT_LT(run.begin, run.end);
      for (std::uint32_t i = run.begin; i < run.end; ++i) {
        const auto [a, b] = s.selfPairs[i];
        EXPECT_EQ(a, run.slot);
        EXPECT_EQ(s.slotFrame[a], g.frameA);
        EXPECT_EQ(s.slotFrame[b], g.frameB);
      }
      nextPair = run.end;
    }
    nextRun = g.runEnd;
    EXPECT_EQ(nextPair, g.end);
  }
  EXPECT_EQ(nextPair, s.selfPairs.size());
  EXPECT_EQ(nextRun, s.selfRuns.size());
  // Every sphere lies inside its frame's sphere, with room to spare for rounding.
  ASSERT_EQ(s.frameCenter.size(), s.numFrames());
  for (std::size_t k = 0; k < s.slotLink.size(); ++k) {
    const auto f = static_cast<std::size_t>(s.slotFrame[k]);
    for (std::uint32_t i = s.slotBegin[k]; i < s.slotEnd[k]; ++i) {
      const double reach = (Eigen::Vector3d(s.cx[i], s.cy[i], s.cz[i]) - s.frameCenter[f]).norm();
      EXPECT_LT(reach + s.r[i], s.frameRadius[f]) << "slot " << k << ", sphere " << i;
    }
  }
}

TEST(SphereRobot, SelfPairsAreGroupedByFrameInRunsOfOneSlotInsideSoundFrameSpheres) {
  expectSoundGroups(RobotModel::panda());
  expectSoundGroups(RobotModel::baxter());
  expectSoundGroups(RobotModel::preset("two-pandas"));
  // Baxter's grippers: nine slots on each wrist frame, all 81 pairs one group.
  const collision::SphereRobot baxter(RobotModel::baxter());
  std::size_t largest = 0;
  for (const auto& g : baxter.selfGroups) largest = std::max<std::size_t>(largest, g.end - g.begin);
  EXPECT_EQ(largest, 81u);
}

TEST(SceneGroups, AFrameWithSeveralSlotsTestsTheUnionOfTheirPrimitivesOnce) {
  // Each slot's candidates a random subset of 12 primitives of three types; the groups
  // must hold the slots of every frame with two or more (in slot order, each once) and
  // exactly the union of their candidates, each primitive once; lone slots stay alone.
  const RobotModel robot = RobotModel::baxter();
  const collision::SphereRobot s(robot);
  std::mt19937 rng(7);
  std::vector<collision::Candidate> candidates;
  std::vector<std::uint32_t> begin{0};
  for (std::size_t k = 0; k < s.slotLink.size(); ++k) {
    for (std::uint32_t j = 0; j < 12; ++j) {
      if (rng() % 3 != 0) continue;
      const double x = static_cast<double>(j);
      candidates.push_back({x, -x, 0.5 * x, 0.1, 0.2, 0.3, j % 3, j / 3});
    }
    begin.push_back(static_cast<std::uint32_t>(candidates.size()));
  }
  const collision::SceneGroups g = collision::buildSceneGroups(s, candidates, begin);
  ASSERT_EQ(g.slotGroup.size(), s.slotLink.size());
  std::set<std::uint32_t> grouped;
  for (std::size_t i = 0; i < g.groups.size(); ++i) {
    const auto& group = g.groups[i];
    ASSERT_GE(group.slotEnd - group.slotBegin, 2u);
    std::set<std::pair<std::uint32_t, std::uint32_t>> expected, seen;
    for (std::uint32_t j = group.slotBegin; j < group.slotEnd; ++j) {
      const std::uint32_t slot = g.slots[j];
      if (j > group.slotBegin) {
        EXPECT_LT(g.slots[j - 1], slot);
      }
      EXPECT_EQ(static_cast<std::uint32_t>(s.slotFrame[slot]), group.frame);
      EXPECT_EQ(g.slotGroup[slot], static_cast<std::int32_t>(i));
      EXPECT_TRUE(grouped.insert(slot).second);
      for (std::uint32_t c = begin[slot]; c < begin[slot + 1]; ++c)
        expected.insert({candidates[c].type, candidates[c].k});
    }
    for (std::uint32_t c = group.candidateBegin; c < group.candidateEnd; ++c)
      EXPECT_TRUE(seen.insert({g.candidates[c].type, g.candidates[c].k}).second);
    EXPECT_EQ(seen, expected);
  }
  // Every slot of a frame with several is grouped; every other slot is alone.
  for (std::size_t k = 0; k < s.slotLink.size(); ++k) {
    std::size_t onFrame = 0;
    for (std::size_t j = 0; j < s.slotLink.size(); ++j) onFrame += s.slotFrame[j] == s.slotFrame[k];
    EXPECT_EQ(grouped.count(static_cast<std::uint32_t>(k)) == 1, onFrame >= 2) << "slot " << k;
    if (onFrame < 2) {
      EXPECT_EQ(g.slotGroup[k], -1);
    }
  }
  EXPECT_EQ(g.groups.size(), 3u);  // the world frame (torso, head, pedestal) and two wrists
}

}  // namespace
}  // namespace jitstar
