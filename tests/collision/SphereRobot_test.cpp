// The compiled robot's self-check structure: the self pairs are grouped by the frames
// their slots move with and in runs of one slot, and each frame's bounding sphere holds
// every sphere of its slots, so that the checkers' group and run tests can only clear
// pairs that are clear.
#include "collision/SphereRobot.h"

#include <gtest/gtest.h>

#include <set>
#include <utility>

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

}  // namespace
}  // namespace jitstar
