// Robot descriptions whose collision model or SRDF would be silently degraded: every
// <collision> element loads or the link is named in an error; links without spheres are
// refused unless allowed; unknown SRDF pairs are warned about; files are read with limits.
#include <gtest/gtest.h>
#include <stdlib.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>
#include <string>

#include "jitstar/Robot.h"
#include "robot/RobotData.h"
#include "support/CliRunner.h"

namespace jitstar {
namespace {

/** A two-link arm whose link "arm" has the given <collision> elements. */
std::string armUrdf(const std::string& collision) {
  return R"(<?xml version="1.0"?>
<robot name="arm">
  <link name="base"><collision><geometry><sphere radius="0.1"/></geometry></collision></link>
  <link name="arm">)" +
         collision + R"(</link>
  <link name="tool"/>
  <joint name="j1" type="revolute"><parent link="base"/><child link="arm"/>
    <axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="j2" type="revolute"><parent link="arm"/><child link="tool"/>
    <origin xyz="0.5 0 0"/><axis xyz="0 0 1"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>
)";
}

std::string sphere(const std::string& radius, const std::string& origin = "0.25 0 0") {
  return "<collision><origin xyz=\"" + origin + "\"/><geometry><sphere radius=\"" + radius +
         "\"/></geometry></collision>";
}

std::string writeTemp(const std::string& name, const std::string& text) {
  const std::string path =
      ::testing::TempDir() + "/robot_inputs_" + std::to_string(::getpid()) + "_" + name;
  std::ofstream(path, std::ios::trunc) << text;
  return path;
}

/** Expects RobotError whose message contains every part. */
template <typename F>
void expectRobotError(F&& f, std::initializer_list<std::string> parts) {
  try {
    f();
    ADD_FAILURE() << "expected RobotError mentioning '" << *parts.begin() << "'";
  } catch (const RobotError& e) {
    for (const auto& part : parts) {
      EXPECT_NE(std::string(e.what()).find(part), std::string::npos) << e.what();
    }
  }
}

TEST(RobotInputs, SpheresLoadWithTheirOrigins) {
  const RobotModel r = RobotModel::fromUrdf(writeTemp("good.urdf", armUrdf(sphere("0.06"))));
  const auto& arm = r.links()[r.linkIndex("arm")];
  ASSERT_EQ(arm.spheres.size(), 1u);
  EXPECT_DOUBLE_EQ(arm.spheres[0].radius, 0.06);
  EXPECT_EQ(arm.spheres[0].center, Eigen::Vector3d(0.25, 0, 0));
  EXPECT_TRUE(r.warnings().empty());
}

// urdfdom drops a <collision> it cannot parse with a console warning and loads the link
// without it: the arm then had no collision model at all and plans went through it.
TEST(RobotInputs, UnparsableCollisionSpheresNameTheLink) {
  for (const std::string& bad :
       {sphere("0,06"), sphere("nan"), sphere("inf"), sphere("1e6x"), sphere(""), sphere("-0.1"),
        sphere("0.06", "nan 0 0"), sphere("0.06", "0 0"),
        std::string("<collision><geometry><sphere/></geometry></collision>"),
        std::string("<collision><origin rpy=\"0 x 0\"/><geometry><sphere radius=\"0.1\"/>"
                    "</geometry></collision>"),
        std::string("<collision><geometry/></collision>")}) {
    SCOPED_TRACE(bad);
    const std::string path = writeTemp("bad.urdf", armUrdf(bad));
    expectRobotError([&] { RobotModel::fromUrdf(path); }, {"link 'arm'", path});
  }
}

TEST(RobotInputs, NonFiniteJointOriginIsAnError) {
  std::string text = armUrdf(sphere("0.06"));
  text.replace(text.find("0.5 0 0"), 7, "nan 0 0");
  const std::string path = writeTemp("nan_joint.urdf", text);
  try {
    const RobotModel r = RobotModel::fromUrdf(path);
    // urdfdom may refuse the number itself; if it loads, the origin must be finite.
    EXPECT_TRUE(r.links()[r.linkIndex("tool")].origin.matrix().allFinite());
  } catch (const RobotError& e) {
    EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
  }
}

// A mesh, box or cylinder link without spheres is spherised (SphereCache_test.cpp); a mesh
// that is missing is an error naming the link and the file, or, allowed unspherized, the
// link is kept without a collision model and a warning names it.
TEST(RobotInputs, LinksWithoutSpheresAreSpherizedOrAllowedWithout) {
  const testing::TempDir cache;
  ::setenv("JITSTAR_CACHE_DIR", cache.path().c_str(), 1);
  for (const char* shape :
       {"<mesh filename=\"package://arm/arm.stl\"/>", "<box size=\"0.1 0.1 0.5\"/>",
        "<cylinder radius=\"0.05\" length=\"0.5\"/>"}) {
    SCOPED_TRACE(shape);
    const std::string path = writeTemp("mesh.urdf", armUrdf(std::string("<collision><geometry>") +
                                                            shape + "</geometry></collision>"));
    if (std::string(shape).find("mesh") != std::string::npos) {
      expectRobotError([&] { RobotModel::fromUrdf(path); },
                       {"link 'arm'", "package://arm/arm.stl", "not found", "--allow-unspherized"});
    } else {
      const RobotModel r = RobotModel::fromUrdf(path);
      EXPECT_FALSE(r.links()[r.linkIndex("arm")].spheres.empty());
      ASSERT_EQ(r.warnings().size(), 1u);
      EXPECT_NE(r.warnings()[0].find("spherized 1 link"), std::string::npos) << r.warnings()[0];
    }
    UrdfLoadOptions allow;
    allow.allowUnspherized = true;
    const RobotModel r = RobotModel::fromUrdf(path, "", {}, allow);
    EXPECT_TRUE(r.links()[r.linkIndex("arm")].spheres.empty());
    ASSERT_EQ(r.warnings().size(), 1u);
    EXPECT_NE(r.warnings()[0].find("'arm'"), std::string::npos) << r.warnings()[0];
  }
  ::unsetenv("JITSTAR_CACHE_DIR");
  // A link with spheres and a mesh: the spheres are its model; the mesh is named.
  const RobotModel mixed = RobotModel::fromUrdf(writeTemp(
      "mixed.urdf", armUrdf(sphere("0.06") + "<collision><geometry><mesh filename=\"a.stl\"/>"
                                             "</geometry></collision>")));
  EXPECT_EQ(mixed.links()[mixed.linkIndex("arm")].spheres.size(), 1u);
  ASSERT_EQ(mixed.warnings().size(), 1u);
  EXPECT_NE(mixed.warnings()[0].find("link 'arm'"), std::string::npos) << mixed.warnings()[0];
}

// The mesh Panda away from its meshes: the first missing mesh is named with its link.
TEST(RobotInputs, MeshPandaWithoutItsMeshesNamesTheMissingFile) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda.urdf");
  const testing::TempDir dir;
  const std::string urdf = dir.file("panda.urdf");
  testing::writeFile(urdf, testing::readFile(testing::sharedData("robots/panda/panda.urdf")));
  expectRobotError([&] { RobotModel::fromUrdf(urdf); },
                   {"panda_link0", "package://meshes/collision/link0.obj", "not found"});
}

TEST(RobotInputs, SrdfPairsNamingUnknownLinksAreWarnedAbout) {
  const std::string urdf = writeTemp("srdf_arm.urdf", armUrdf(sphere("0.06")));
  const std::string srdf = writeTemp("arm.srdf", R"(<robot name="arm">
  <disable_collisions link1="base" link2="tool" reason="Never"/>
  <disable_collisions link1="arm" link2="tol" reason="typo"/>
</robot>
)");
  const RobotModel r = RobotModel::fromUrdf(urdf, srdf);
  EXPECT_TRUE(r.collisionDisabled(r.linkIndex("base"), r.linkIndex("tool")));
  ASSERT_EQ(r.warnings().size(), 1u);
  EXPECT_NE(r.warnings()[0].find("'arm'-'tol'"), std::string::npos) << r.warnings()[0];
  EXPECT_NE(r.warnings()[0].find(srdf), std::string::npos) << r.warnings()[0];
  EXPECT_EQ(r.warnings()[0].find("'base'-'tool'"), std::string::npos) << r.warnings()[0];
}

TEST(RobotInputs, PresetsLoadAsBefore) {
  JITSTAR_REQUIRE_SHARED("robots/baxter/baxter_spherized.urdf");
  const RobotModel panda = RobotModel::panda();
  EXPECT_TRUE(panda.warnings().empty());
  std::size_t spheres = 0;
  for (const auto& l : panda.links()) spheres += l.spheres.size();
  EXPECT_EQ(spheres, 59u);  // the shared data's README
  // Baxter's SRDF is the full robot's: its pairs for the head camera, sonar ring and torso
  // meshes name links the spherized URDF does not have (180 pairs, one warning).
  const RobotModel baxter = RobotModel::baxter();
  ASSERT_EQ(baxter.warnings().size(), 1u);
  EXPECT_NE(baxter.warnings()[0].find("180 <disable_collisions> pairs"), std::string::npos)
      << baxter.warnings()[0];
  EXPECT_NE(baxter.warnings()[0].find("sonar_ring"), std::string::npos);
}

// The frames scene objects may be given in (see docs in Robot.h): the SRDF virtual joint's
// parent `world` and a root link at the origin; not a moved root link of a combination.
TEST(RobotInputs, WorldFramesComeFromTheRootAndTheVirtualJoint) {
  JITSTAR_REQUIRE_SHARED("robots/baxter/baxter_spherized.urdf");
  EXPECT_EQ(RobotModel::panda().worldFrames(), (std::vector<std::string>{"panda_link0", "world"}));
  EXPECT_EQ(RobotModel::baxter().worldFrames(), (std::vector<std::string>{"base", "world"}));
  const RobotModel two = RobotModel::twoPandas();
  EXPECT_EQ(two.worldFrames(), (std::vector<std::string>{"world"}));
  EXPECT_FALSE(two.isWorldFrame("left_panda_link0"));
  EXPECT_EQ(RobotModel::fromDh(testing::repoData("robots/panda_dh.yaml")).worldFrames(),
            (std::vector<std::string>{"base"}));
  const RobotModel noSrdf = RobotModel::fromUrdf(writeTemp("frames.urdf", armUrdf(sphere("0.06"))));
  EXPECT_EQ(noSrdf.worldFrames(), (std::vector<std::string>{"base"}));
}

// `--robot /dev/zero` read without end; a directory or FIFO is no robot file either.
TEST(RobotInputs, OnlyRegularFilesOfBoundedSizeAreRead) {
  const std::string fifo = writeTemp("fifo", "");
  ::unlink(fifo.c_str());
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string urdf = writeTemp("bounded.urdf", armUrdf(sphere("0.06")));
  // One byte over the limit, as a sparse file (a YAML comment if it were read).
  const std::string dh = writeTemp("big_dh.yaml", "#");
  ASSERT_EQ(::truncate(dh.c_str(), static_cast<off_t>(kMaxInputFileBytes + 1)), 0);
  for (const std::string& path : {std::string("/dev/zero"), ::testing::TempDir(), fifo}) {
    expectRobotError([&] { RobotModel::fromUrdf(path); }, {"URDF '" + path + "'"});
    expectRobotError([&] { RobotModel::fromUrdf(urdf, path); }, {"SRDF '" + path + "'"});
    expectRobotError([&] { RobotModel::fromDh(path); }, {"DH file '" + path + "'"});
  }
  expectRobotError([&] { RobotModel::fromDh(dh); }, {"64 MiB"});
  ::unlink(fifo.c_str());
  ::unlink(dh.c_str());
}

}  // namespace
}  // namespace jitstar
