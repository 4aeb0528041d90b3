// The MotionBenchMaker development problems load, and their start and goal states are
// valid under our collision checker.
#include <gtest/gtest.h>

#include <cstdio>
#include <set>

#include "jitstar/CollisionChecker.h"
#include "jitstar/MotionRequest.h"
#include "jitstar/Robot.h"
#include "jitstar/Scene.h"
#include "robot/RobotData.h"

namespace jitstar {
namespace {

std::string problemFile(const std::string& dir, const char* kind, int n) {
  char name[32];
  std::snprintf(name, sizeof name, "%s%04d.yaml", kind, n);
  return testing::sharedData("mbm/" + dir + "/" + name);
}

/** Checks problems first..last; `invalidGoals` lists the problems whose goal collides
 *  under the spherized model (checked to stay exactly that set). */
void expectStartAndGoalValid(RobotModel robot, const std::string& dir, int first, int last,
                             const std::set<int>& invalidGoals = {}) {
  for (int n = first; n <= last; ++n) {
    SCOPED_TRACE(dir + " problem " + std::to_string(n));
    const Scene scene = loadScene(problemFile(dir, "scene", n));
    EXPECT_FALSE(scene.primitives.empty());
    const RobotQuery q = resolveRequest(robot, loadRequest(problemFile(dir, "request", n)));
    const CollisionChecker checker(robot, scene);
    EXPECT_TRUE(checker.isValid(q.start)) << checker.describeCollision(q.start);
    if (invalidGoals.count(n)) {
      EXPECT_FALSE(checker.isValid(q.goal));
    } else {
      EXPECT_TRUE(checker.isValid(q.goal)) << checker.describeCollision(q.goal);
    }
  }
}

// A sample of each family keeps the suite fast (all 140 Panda problems pass as well).
TEST(MbmProblems, PandaStartAndGoalAreValid) {
  JITSTAR_REQUIRE_SHARED("mbm/panda/box/scene0001.yaml");
  for (const char* family : {"bookshelf_small", "bookshelf_tall", "bookshelf_thin", "box", "cage",
                             "table_pick", "table_under_pick"}) {
    expectStartAndGoalValid(RobotModel::panda(), std::string("panda/") + family, 1, 6);
  }
}

TEST(MbmProblems, BaxterStartAndGoalAreValid) {
  JITSTAR_REQUIRE_SHARED("mbm/baxter/bookshelf_tall_both_arms_easy/scene0001.yaml");
  // MotionBenchMaker generated these goals with Baxter's meshes; the conservative sphere
  // model puts ten of the 60 in collision (also hard 16 and 19, not loaded here) (the forearms of
  // both arms overlap by 1.6 to 2.9 cm, or a finger touches the shelf). Every start state is valid.
  const std::string dir = "baxter/bookshelf_tall_both_arms_";
  expectStartAndGoalValid(RobotModel::baxter(), dir + "easy", 1, 12, {2, 9});
  expectStartAndGoalValid(RobotModel::baxter(), dir + "medium", 1, 12);
  expectStartAndGoalValid(RobotModel::baxter(), dir + "hard", 1, 12, {3, 4, 5, 10, 11, 12});
}

}  // namespace
}  // namespace jitstar
