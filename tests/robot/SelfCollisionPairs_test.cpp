// The self-collision pairs found without an SRDF (MoveIt Setup Assistant's search on the
// collision spheres), the SRDF written for them, and their automatic use by fromUrdf.
#include "jitstar/SelfCollisionPairs.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <set>
#include <stdexcept>
#include <string>
#include <utility>

#include "jitstar/CollisionChecker.h"
#include "jitstar/Robot.h"
#include "jitstar/Scene.h"
#include "robot/RobotData.h"
#include "robot/SrdfReader.h"
#include "support/CliRunner.h"

namespace jitstar {
namespace {

using testing::sharedData;
using testing::TempDir;
using testing::writeFile;
using NamePair = std::pair<std::string, std::string>;

NamePair ordered(std::string a, std::string b) {
  if (b < a) std::swap(a, b);
  return {a, b};
}

std::set<NamePair> generatedSet(const SelfCollisionPairs& pairs) {
  std::set<NamePair> out;
  for (const DisabledPair& p : pairs.pairs) out.insert(ordered(p.link1, p.link2));
  return out;
}

/** The shipped SRDF's pairs between links that both have collision spheres. */
std::set<NamePair> shippedSet(const RobotModel& robot, const std::string& srdf) {
  std::set<std::string> withSpheres;
  for (const auto& l : robot.links()) {
    if (!l.spheres.empty()) withSpheres.insert(l.name);
  }
  std::set<NamePair> out;
  for (const auto& [a, b] : readSrdf(srdf).disabledPairs) {
    if (withSpheres.count(a) && withSpheres.count(b)) out.insert(ordered(a, b));
  }
  return out;
}

/** Sets JITSTAR_CACHE_DIR for the scope of a test. */
class CacheDir {
 public:
  explicit CacheDir(const std::string& dir) {
    if (const char* v = std::getenv("JITSTAR_CACHE_DIR")) old_ = v, had_ = true;
    ::setenv("JITSTAR_CACHE_DIR", dir.c_str(), 1);
  }
  ~CacheDir() {
    if (had_) {
      ::setenv("JITSTAR_CACHE_DIR", old_.c_str(), 1);
    } else {
      ::unsetenv("JITSTAR_CACHE_DIR");
    }
  }
  CacheDir(const CacheDir&) = delete;
  CacheDir& operator=(const CacheDir&) = delete;

 private:
  std::string old_;
  bool had_{false};
};

bool mentions(const std::vector<std::string>& warnings, const std::string& text) {
  return std::any_of(warnings.begin(), warnings.end(),
                     [&](const std::string& w) { return w.find(text) != std::string::npos; });
}

/** Agreement with a shipped SRDF, printed for the record. */
void report(const std::string& robot, const std::set<NamePair>& generated,
            const std::set<NamePair>& shipped) {
  std::size_t both = 0;
  for (const NamePair& p : generated) both += shipped.count(p);
  std::cout << robot << ": generated " << generated.size() << " disabled pairs, shipped "
            << shipped.size() << ", in both " << both << ", generated only "
            << generated.size() - both << ", shipped only " << shipped.size() - both << "\n";
}

TEST(SelfCollisionPairs, PandaAdjacentDefaultAndAgreementWithTheShippedSrdf) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  const RobotModel robot = RobotModel::fromUrdf(sharedData("robots/panda/panda_spherized.urdf"));
  const SelfCollisionPairs pairs = computeSelfCollisionPairs(robot);
  const auto generated = generatedSet(pairs);
  const auto shipped = shippedSet(robot, sharedData("robots/panda/panda.srdf"));
  report("panda", generated, shipped);
  std::cout << "panda: " << pairs.count(DisableReason::Adjacent) << " Adjacent, "
            << pairs.count(DisableReason::Default) << " Default, "
            << pairs.count(DisableReason::Always) << " Always, "
            << pairs.count(DisableReason::Never) << " Never of " << pairs.linkPairs << "\n";
  // Every pair of links with spheres joined by a joint is adjacent, and so are links
  // joined through a link without spheres (panda_link7 - panda_link8 - panda_hand).
  const auto& links = robot.links();
  for (std::size_t i = 0; i < links.size(); ++i) {
    if (links[i].parent < 0 || links[i].spheres.empty()) continue;
    const auto& parent = links[static_cast<std::size_t>(links[i].parent)];
    if (parent.spheres.empty()) continue;
    const auto it = std::find_if(pairs.pairs.begin(), pairs.pairs.end(), [&](const auto& p) {
      return ordered(p.link1, p.link2) == ordered(parent.name, links[i].name);
    });
    ASSERT_NE(it, pairs.pairs.end()) << parent.name << " - " << links[i].name;
    EXPECT_EQ(it->reason, DisableReason::Adjacent) << parent.name << " - " << links[i].name;
  }
  EXPECT_TRUE(generated.count(ordered("panda_link7", "panda_hand")));
  // Every Adjacent pair of the shipped SRDF is found.
  const SrdfContents srdf = readSrdf(sharedData("robots/panda/panda.srdf"));
  for (std::size_t k = 0; k < srdf.disabledPairs.size(); ++k) {
    if (srdf.disabledReasons[k] != "Adjacent") continue;
    const auto& [a, b] = srdf.disabledPairs[k];
    if (!shipped.count(ordered(a, b))) continue;  // a link without spheres here
    EXPECT_TRUE(generated.count(ordered(a, b))) << a << " - " << b;
  }
  // Most of the shipped pairs are found (the shipped ones were judged on the meshes).
  std::size_t both = 0;
  for (const NamePair& p : shipped) both += generated.count(p);
  EXPECT_GE(both * 10, shipped.size() * 8) << both << " of " << shipped.size();
}

TEST(SelfCollisionPairs, NoEnabledPairCollidesInTheDefaultOrReadyConfiguration) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  TempDir dir;
  const std::string urdf = sharedData("robots/panda/panda_spherized.urdf");
  const RobotModel bare = RobotModel::fromUrdf(urdf);
  const std::string srdf = dir.file("panda.srdf");
  writeFile(srdf, selfCollisionSrdf(bare, computeSelfCollisionPairs(bare)));
  const RobotModel robot = RobotModel::fromUrdf(urdf, srdf);
  const CollisionChecker checker(robot, Scene{});
  EXPECT_FALSE(checker.selfCollision(defaultConfiguration(robot)));
  Eigen::VectorXd ready(7);
  ready << 0, -0.785, 0, -2.356, 0, 1.571, 0.785;
  EXPECT_FALSE(checker.selfCollision(ready)) << checker.describeCollision(ready);
  // Without the pairs the default configuration is in self collision (hand and link 6
  // touch), so the check above could fail.
  const CollisionChecker unpaired(bare, Scene{});
  EXPECT_TRUE(unpaired.selfCollision(defaultConfiguration(bare)));
}

TEST(SelfCollisionPairs, TheSameSeedGivesTheSamePairs) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  const RobotModel robot = RobotModel::fromUrdf(sharedData("robots/panda/panda_spherized.urdf"));
  SelfCollisionOptions options;
  options.samples = 300;
  options.seed = 7;
  const auto a = computeSelfCollisionPairs(robot, options);
  const auto b = computeSelfCollisionPairs(robot, options);
  ASSERT_EQ(a.pairs.size(), b.pairs.size());
  for (std::size_t i = 0; i < a.pairs.size(); ++i) {
    EXPECT_EQ(a.pairs[i].link1, b.pairs[i].link1);
    EXPECT_EQ(a.pairs[i].link2, b.pairs[i].link2);
    EXPECT_EQ(a.pairs[i].reason, b.pairs[i].reason);
  }
  EXPECT_EQ(selfCollisionSrdf(robot, a), selfCollisionSrdf(robot, b));
  // Fewer samples can only call more pairs "Never".
  options.samples = 20;
  EXPECT_GE(computeSelfCollisionPairs(robot, options).count(DisableReason::Never),
            a.count(DisableReason::Never));
}

TEST(SelfCollisionPairs, TheWrittenSrdfLoadsBackWithTheSamePairsAndGroups) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  TempDir dir;
  const std::string urdf = sharedData("robots/panda/panda_spherized.urdf");
  const RobotModel bare = RobotModel::fromUrdf(urdf);
  const SelfCollisionPairs pairs = computeSelfCollisionPairs(bare);
  const std::string srdf = dir.file("panda.srdf");
  writeFile(srdf, selfCollisionSrdf(bare, pairs, "a comment -- with dashes"));
  RobotModel robot = RobotModel::fromUrdf(urdf, srdf);
  EXPECT_TRUE(robot.warnings().empty()) << robot.warnings().front();
  for (const DisabledPair& p : pairs.pairs) {
    EXPECT_TRUE(robot.collisionDisabled(robot.linkIndex(p.link1), robot.linkIndex(p.link2)))
        << p.link1 << " - " << p.link2;
  }
  // Nothing else is disabled beyond what the model disables without an SRDF.
  std::set<std::pair<std::size_t, std::size_t>> expected(bare.disabledCollisionPairs().begin(),
                                                         bare.disabledCollisionPairs().end());
  for (const DisabledPair& p : pairs.pairs) {
    const std::size_t a = robot.linkIndex(p.link1), b = robot.linkIndex(p.link2);
    expected.emplace(std::min(a, b), std::max(a, b));
  }
  const std::set<std::pair<std::size_t, std::size_t>> loaded(robot.disabledCollisionPairs().begin(),
                                                             robot.disabledCollisionPairs().end());
  EXPECT_EQ(loaded, expected);
  // The arm's group (the MotionBenchMaker requests' group_name) and the world frame.
  EXPECT_EQ(robot.groupNames(), std::vector<std::string>{"panda_arm"});
  EXPECT_TRUE(robot.isWorldFrame("world"));
  robot.selectGroup("panda_arm");
  EXPECT_EQ(robot.dof(), 7u);
}

TEST(SelfCollisionPairs, BaxterAgreementGroupsAndRoundTrip) {
  JITSTAR_REQUIRE_SHARED("robots/baxter/baxter_spherized.urdf");
  TempDir dir;
  const std::string urdf = sharedData("robots/baxter/baxter_spherized.urdf");
  const RobotModel bare = RobotModel::fromUrdf(urdf);
  const SelfCollisionPairs pairs = computeSelfCollisionPairs(bare);
  const auto generated = generatedSet(pairs);
  const auto shipped = shippedSet(bare, sharedData("robots/baxter/baxter.srdf"));
  report("baxter", generated, shipped);
  std::cout << "baxter: " << pairs.count(DisableReason::Adjacent) << " Adjacent, "
            << pairs.count(DisableReason::Default) << " Default, "
            << pairs.count(DisableReason::Always) << " Always, "
            << pairs.count(DisableReason::Never) << " Never of " << pairs.linkPairs << "\n";
  std::size_t both = 0;
  for (const NamePair& p : shipped) both += generated.count(p);
  EXPECT_GE(both * 10, shipped.size() * 8) << both << " of " << shipped.size();
  const std::string srdf = dir.file("baxter.srdf");
  writeFile(srdf, selfCollisionSrdf(bare, pairs));
  RobotModel robot = RobotModel::fromUrdf(urdf, srdf);
  for (const DisabledPair& p : pairs.pairs) {
    EXPECT_TRUE(robot.collisionDisabled(robot.linkIndex(p.link1), robot.linkIndex(p.link2)));
  }
  const CollisionChecker checker(robot, Scene{});
  EXPECT_FALSE(checker.selfCollision(defaultConfiguration(robot)));
  const auto groups = robot.groupNames();
  EXPECT_EQ(std::set<std::string>(groups.begin(), groups.end()),
            (std::set<std::string>{"left_arm", "right_arm", "both_arms"}));
  robot.selectGroup("right_arm");
  EXPECT_EQ(robot.dof(), 7u);
}

// A chain a - b - c where b has no spheres: a and c are adjacent (MoveIt's connection
// graph); a - d (d below c, with spheres) is not, and is judged by sampling.
constexpr const char* kChainUrdf = R"(<robot name="chain">
  <link name="a"><collision><geometry><sphere radius="0.1"/></geometry></collision></link>
  <link name="b"/>
  <link name="c"><collision><origin xyz="0.5 0 0"/><geometry><sphere radius="0.1"/></geometry></collision></link>
  <link name="d"><collision><origin xyz="0.5 0 0"/><geometry><sphere radius="0.1"/></geometry></collision></link>
  <joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>
  <joint name="bc" type="revolute"><parent link="b"/><child link="c"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
  <joint name="cd" type="revolute"><parent link="c"/><child link="d"/><origin xyz="0.5 0 0"/>
    <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
</robot>)";

TEST(SelfCollisionPairs, LinksWithoutSpheresJoinTheirNeighboursAndSampledPairsAreJudged) {
  TempDir dir;
  const std::string urdf = dir.file("chain.urdf");
  writeFile(urdf, kChainUrdf);
  const RobotModel robot = RobotModel::fromUrdf(urdf);
  SelfCollisionOptions options;
  options.samples = 2000;
  const SelfCollisionPairs pairs = computeSelfCollisionPairs(robot, options);
  EXPECT_EQ(pairs.linkPairs, 3u);
  std::map<NamePair, DisableReason> reason;
  for (const DisabledPair& p : pairs.pairs) reason[ordered(p.link1, p.link2)] = p.reason;
  ASSERT_TRUE(reason.count({"a", "c"}));
  EXPECT_EQ(reason.at({"a", "c"}), DisableReason::Adjacent);
  ASSERT_TRUE(reason.count({"c", "d"}));
  EXPECT_EQ(reason.at({"c", "d"}), DisableReason::Adjacent);
  // d's sphere is 1 m from a's at the default and within 0.2 m of it (touching) when the
  // joint cd folds it back (|cd| above 2.74): in about 9 % of the samples, so checked.
  EXPECT_FALSE(reason.count({"a", "d"}));
}

TEST(SelfCollisionPairs, RefusesZeroSamplesAndBadFractions) {
  TempDir dir;
  const std::string urdf = dir.file("chain.urdf");
  writeFile(urdf, kChainUrdf);
  const RobotModel robot = RobotModel::fromUrdf(urdf);
  SelfCollisionOptions options;
  options.samples = 0;
  EXPECT_THROW(computeSelfCollisionPairs(robot, options), std::invalid_argument);
  options.samples = 10;
  options.alwaysFraction = 0.0;
  EXPECT_THROW(computeSelfCollisionPairs(robot, options), std::invalid_argument);
  options.alwaysFraction = 1.5;
  EXPECT_THROW(computeSelfCollisionPairs(robot, options), std::invalid_argument);
}

TEST(SelfCollisionPairs, FromUrdfGeneratesCachesAndReusesThePairs) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  TempDir dir;
  const CacheDir cache(dir.file("cache"));
  const std::string urdf = sharedData("robots/panda/panda_spherized.urdf");
  UrdfLoadOptions load;
  load.autoSelfCollisionPairs = true;
  const RobotModel first = RobotModel::fromUrdf(urdf, "", {}, load);
  EXPECT_TRUE(mentions(first.warnings(), "self-collision pairs generated")) << first.warnings()[0];
  EXPECT_TRUE(mentions(first.warnings(), "cached in '" + dir.file("cache") + "/srdf/"));
  std::size_t files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir.file("cache") + "/srdf")) {
    files += e.path().extension() == ".srdf";
  }
  EXPECT_EQ(files, 1u);
  const RobotModel second = RobotModel::fromUrdf(urdf, "", {}, load);
  EXPECT_TRUE(mentions(second.warnings(), "read from the cache")) << second.warnings()[0];
  EXPECT_EQ(first.disabledCollisionPairs(), second.disabledCollisionPairs());
  // The same pairs as the computed ones; more than the model's own without them.
  const RobotModel bare = RobotModel::fromUrdf(urdf);
  for (const DisabledPair& p : computeSelfCollisionPairs(bare).pairs) {
    EXPECT_TRUE(first.collisionDisabled(first.linkIndex(p.link1), first.linkIndex(p.link2)));
  }
  EXPECT_GT(first.disabledCollisionPairs().size(), bare.disabledCollisionPairs().size());
  EXPECT_EQ(first.groupNames(), std::vector<std::string>{"panda_arm"});
  // A given SRDF wins: nothing is generated.
  const RobotModel given =
      RobotModel::fromUrdf(urdf, sharedData("robots/panda/panda.srdf"), {}, load);
  EXPECT_FALSE(mentions(given.warnings(), "generated"));
}

TEST(SelfCollisionPairs, AnEditedUrdfIsSearchedAgainAndABrokenCacheFileIsReplaced) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  TempDir dir;
  const CacheDir cache(dir.file("cache"));
  std::string text = testing::readFile(sharedData("robots/panda/panda_spherized.urdf"));
  const std::string urdf = dir.file("panda.urdf");
  writeFile(urdf, text);
  UrdfLoadOptions load;
  load.autoSelfCollisionPairs = true;
  (void)RobotModel::fromUrdf(urdf, "", {}, load);
  // A different sphere radius: another cache key, searched again (never stale).
  const std::string radius = "radius=\"";
  text.insert(text.find(radius) + radius.size(), "1");  // e.g. 0.08 -> 10.08
  writeFile(urdf, text);
  const RobotModel edited = RobotModel::fromUrdf(urdf, "", {}, load);
  EXPECT_TRUE(mentions(edited.warnings(), "self-collision pairs generated"));
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(dir.file("cache") + "/srdf")) {
    files.push_back(e.path());
  }
  ASSERT_EQ(files.size(), 2u);
  for (const auto& f : files) writeFile(f.string(), "<robot");  // truncated
  const RobotModel again = RobotModel::fromUrdf(urdf, "", {}, load);
  EXPECT_TRUE(mentions(again.warnings(), "cached SRDF is not used"));
  EXPECT_EQ(again.disabledCollisionPairs(), edited.disabledCollisionPairs());
}

TEST(SelfCollisionPairs, AnUnwritableCacheIsAWarning) {
  TempDir dir;
  const std::string urdf = dir.file("chain.urdf");
  writeFile(urdf, kChainUrdf);
  writeFile(dir.file("file"), "not a folder");
  const CacheDir cache(dir.file("file"));
  UrdfLoadOptions load;
  load.autoSelfCollisionPairs = true;
  const RobotModel robot = RobotModel::fromUrdf(urdf, "", {}, load);
  EXPECT_TRUE(mentions(robot.warnings(), "the generated SRDF is not cached"))
      << robot.warnings().front();
  EXPECT_TRUE(robot.collisionDisabled(robot.linkIndex("a"), robot.linkIndex("c")));
}

}  // namespace
}  // namespace jitstar
