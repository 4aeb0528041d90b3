// `jitstar plan --robot ... --view FILE.html`, run as a subprocess.
#include <gtest/gtest.h>

#include <filesystem>

#include "robot/RobotData.h"
#include "support/CliRunner.h"

namespace jitstar {
namespace {

using jitstar::testing::readFile;
using jitstar::testing::runCli;
using jitstar::testing::shellQuote;
using jitstar::testing::TempDir;

std::string gpit(const std::string& file) { return testing::repoData("tasks/gpit/" + file); }

TEST(CliView, PlanWritesASelfContainedView) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  TempDir dir;
  const std::string view = dir.file("gpit.html");
  const auto r = runCli("plan --robot panda --scene " + shellQuote(gpit("scene.yaml")) +
                        " --request " + shellQuote(gpit("request.yaml")) +
                        " --max-iterations 300 --seed 1 --view " + shellQuote(view));
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  ASSERT_NE(r.out.find("VALID"), std::string::npos) << r.out;
  const std::string html = readFile(view);
  EXPECT_NE(html.find("<svg"), std::string::npos);
  EXPECT_NE(html.find("panda_joint7"), std::string::npos);
  EXPECT_EQ(html.find("http"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(view + ".tmp"));
}

TEST(CliView, UnwritableViewIsAUsageError) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  TempDir dir;
  const auto r =
      runCli("plan --robot panda --scene " + shellQuote(gpit("scene.yaml")) + " --request " +
             shellQuote(gpit("request.yaml")) + " --max-iterations 300 --seed 1 --view " +
             shellQuote(dir.file("no/such/dir/v.html")));
  EXPECT_EQ(r.status, 2) << r.out << r.err;
  // Checked before planning: the folder is named.
  EXPECT_NE(r.err.find("error: --view"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("does not exist"), std::string::npos) << r.err;
}

TEST(CliView, ViewNeedsRobot) {
  const auto r = runCli("plan --view x.html");
  EXPECT_EQ(r.status, 2) << r.out << r.err;
}

}  // namespace
}  // namespace jitstar
