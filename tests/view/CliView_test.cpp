// `jitstar plan ... --view FILE.html`, run as a subprocess: robots, abstract problems in
// R^2 and R^3 (with the final trees), and the errors reported before planning.
#include <gtest/gtest.h>

#include <filesystem>

#include "robot/RobotData.h"
#include "support/CliRunner.h"
#include "view/ViewTesting.h"

namespace jitstar {
namespace {

using jitstar::testing::readFile;
using jitstar::testing::runCli;
using jitstar::testing::shellQuote;
using jitstar::testing::TempDir;

std::string gpit(const std::string& file) { return testing::repoData("tasks/gpit/" + file); }

TEST(CliView, RobotPlanWritesASelfContainedView) {
  JITSTAR_REQUIRE_SHARED("robots/panda/panda_spherized.urdf");
  JITSTAR_REQUIRE_THREE();
  TempDir dir;
  const std::string view = dir.file("gpit.html");
  const auto r = runCli("plan --robot panda --scene " + shellQuote(gpit("scene.yaml")) +
                        " --request " + shellQuote(gpit("request.yaml")) +
                        " --max-iterations 300 --seed 1 --view " + shellQuote(view));
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  ASSERT_NE(r.out.find("VALID"), std::string::npos) << r.out;
  const std::string html = readFile(view);
  EXPECT_NE(html.find("<script type=\"module\">"), std::string::npos);
  EXPECT_NE(html.find("panda_joint7"), std::string::npos);
  const std::string own = testing::withoutThree(html);
  ASSERT_FALSE(own.empty()) << "three.js is not inlined once";
  EXPECT_EQ(own.find("src="), std::string::npos);
  const auto data = testing::viewData(html);
  EXPECT_EQ(data["kind"], "robot");
  EXPECT_GT(data["primitives"].size(), 0u);
  EXPECT_GE(data["waypoints"].size(), 2u);
  EXPECT_FALSE(std::filesystem::exists(view + ".tmp"));
}

TEST(CliView, AbstractPlanInR2WritesTheObstaclesPathAndBothTrees) {
  JITSTAR_REQUIRE_THREE();
  TempDir dir;
  const std::string view = dir.file("np2.html"), out = dir.file("np2.json");
  // The paper's JIT*: the default's shortcuts prune and restart both searches at almost
  // every batch, so that its trees at the last iteration can be empty.
  const auto r = runCli(
      "plan --type np --dim 2 --planner JITstar-paper --max-iterations 2000 --seed 2 --out " +
      shellQuote(out) + " --view " + shellQuote(view));
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const auto data = testing::viewData(readFile(view));
  ASSERT_TRUE(data.is_object());
  EXPECT_EQ(data["kind"], "problem");
  EXPECT_EQ(data["dimension"], 2);
  EXPECT_EQ(data["boxes"].size(), 2u);  // the narrow passage's wall
  const auto result = nlohmann::json::parse(readFile(out));
  EXPECT_EQ(data["path"].size(), result["path"].size());
  EXPECT_GT(data["forward"].size(), 0u);
  EXPECT_GT(data["reverse"].size(), 0u);  // JIT*'s reverse tree
  EXPECT_TRUE(data["other"].empty());
}

TEST(CliView, AbstractPlanInR3WithRrtConnect) {
  JITSTAR_REQUIRE_THREE();
  TempDir dir;
  const std::string view = dir.file("rr3.html");
  const auto r = runCli(
      "plan --type rr --dim 3 --planner RRTConnect --max-iterations 3000 "
      "--seed 3 --view " +
      shellQuote(view));
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const auto data = testing::viewData(readFile(view));
  EXPECT_EQ(data["dimension"], 3);
  EXPECT_GT(data["forward"].size(), 0u);
  EXPECT_GT(data["reverse"].size(), 0u);
}

TEST(CliView, ProblemOutsideR2AndR3IsAUsageErrorBeforePlanning) {
  TempDir dir;
  const std::string view = dir.file("v.html"), out = dir.file("r.json");
  const auto r = runCli("plan --type np --dim 7 --time 5 --out " + shellQuote(out) + " --view " +
                        shellQuote(view));
  EXPECT_EQ(r.status, 2) << r.out << r.err;
  EXPECT_NE(r.err.find("R^7"), std::string::npos) << r.err;
  EXPECT_EQ(r.out, "");  // no summary: nothing was planned
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
  // The default problem is in R^4.
  EXPECT_EQ(runCli("plan --view " + shellQuote(view)).status, 2);
}

TEST(CliView, MissingThreeIsAUsageErrorBeforePlanning) {
  TempDir dir;
  const std::string view = dir.file("v.html");
  const std::string cmd = "env JITSTAR_WEB_DIR=" + shellQuote(dir.file("web")) + " " +
                          shellQuote(JITSTAR_CLI_PATH) + " plan --type np --dim 2 --time 5 " +
                          "--view " + shellQuote(view) + " >" + shellQuote(dir.file("o")) + " 2>" +
                          shellQuote(dir.file("e"));
  const int raw = std::system(cmd.c_str());
  ASSERT_TRUE(WIFEXITED(raw));
  EXPECT_EQ(WEXITSTATUS(raw), 2);
  const std::string err = readFile(dir.file("e"));
  EXPECT_NE(err.find("three.js not found"), std::string::npos) << err;
  EXPECT_NE(err.find("npm ci"), std::string::npos) << err;
  EXPECT_EQ(readFile(dir.file("o")), "");
  EXPECT_FALSE(std::filesystem::exists(view));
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

}  // namespace
}  // namespace jitstar
