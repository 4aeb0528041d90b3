// `jitstar srdf`: the self-collision pairs of a URDF written as an SRDF, run as a subprocess.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "jitstar/Robot.h"
#include "robot/RobotData.h"
#include "support/CliRunner.h"

namespace jitstar {
namespace {

using testing::readFile;
using testing::runCli;
using testing::sharedData;
using testing::shellQuote;
using testing::TempDir;

TEST(CliSrdf, WritesAnSrdfThatLoadsAndPrintsCountsPerReason) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  TempDir dir;
  const std::string urdf = sharedData("robots/panda/panda_spherized.urdf");
  const std::string out = dir.file("panda.srdf");
  const auto r =
      runCli("srdf " + shellQuote(urdf) + " --out " + shellQuote(out) + " --samples 500 --seed 3");
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.out.find("Adjacent"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("Never"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("500 (seed 3)"), std::string::npos) << r.out;
  const std::string text = readFile(out);
  EXPECT_NE(text.find("<group name=\"panda_arm\">"), std::string::npos) << text;
  EXPECT_NE(text.find("reason=\"Adjacent\""), std::string::npos) << text;
  const RobotModel robot = RobotModel::fromUrdf(urdf, out);
  EXPECT_TRUE(
      robot.collisionDisabled(robot.linkIndex("panda_link0"), robot.linkIndex("panda_link2")));
  // Without --out the SRDF goes to standard output, the counts to standard error; the
  // same seed writes the same file.
  const auto printed = runCli("srdf " + shellQuote(urdf) + " --samples 500 --seed 3");
  ASSERT_EQ(printed.status, 0) << printed.err;
  EXPECT_EQ(printed.out, text);
  EXPECT_NE(printed.err.find("Adjacent"), std::string::npos) << printed.err;
}

TEST(CliSrdf, BadInputExitsTwo) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  TempDir dir;
  const std::string urdf = shellQuote(sharedData("robots/panda/panda_spherized.urdf"));
  const auto expect2 = [](const testing::CliResult& r, const std::string& text) {
    EXPECT_EQ(r.status, 2) << r.out << r.err;
    EXPECT_NE(r.err.find(text), std::string::npos) << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;  // one line
  };
  expect2(runCli("srdf /nonexistent.urdf --out " + shellQuote(dir.file("x.srdf"))),
          "/nonexistent.urdf");
  expect2(runCli("srdf " + urdf + " --samples 0"), "--samples");
  expect2(runCli("srdf " + urdf + " --samples -3"), "--samples");
  expect2(runCli("srdf " + urdf + " --seed x"), "--seed");
  expect2(runCli("srdf " + urdf + " --out ''"), "--out");
  expect2(runCli("srdf " + urdf + " --out " + shellQuote(dir.file("no/such/folder/x.srdf"))),
          "--out");
  expect2(runCli("srdf"), "robot");
  // A mesh that cannot be found names the link and the file.
  const std::string moved = dir.file("panda.urdf");
  std::filesystem::copy_file(sharedData("robots/panda/panda.urdf"), moved);
  expect2(runCli("srdf " + shellQuote(moved)), "link0.obj");
}

TEST(CliSrdf, AMeshUrdfIsSpherizedFirst) {
  // The mesh Panda's links are spherised (Spherize.h), then its pairs are found on them.
  JITSTAR_REQUIRE_SHARED("robots/panda/panda.urdf");
  TempDir dir;
  const auto r = runCli("srdf " + shellQuote(sharedData("robots/panda/panda.urdf")) +
                        " --samples 2000 --out " + shellQuote(dir.file("p.srdf")));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("spherized 11 links"), std::string::npos) << r.err;
  EXPECT_NE(readFile(dir.file("p.srdf")).find("reason=\"Adjacent\""), std::string::npos);
}

}  // namespace
}  // namespace jitstar
