// `jitstar plan` on degenerate queries and scenes: start equal to goal, a goal walled
// off, an empty scene, the smallest and a large dimension, time limits beyond OMPL's
// clock, and NaN spelled in problem files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "jitstar/Problem.h"
#include "support/CliRunner.h"
#include "support/PathAssertions.h"

namespace jitstar {
namespace {

using nlohmann::json;
using testing::CliResult;
using testing::readFile;
using testing::runCli;
using testing::shellQuote;
using testing::TempDir;
using testing::writeFile;

void expectUsageError(const CliResult& r, const std::string& needle) {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << "'" << needle << "' not in: " << r.err;
}

/** Runs `jitstar plan ARGS --out FILE` and returns the result file (exit status 0). */
json planResult(const TempDir& dir, const std::string& args, int status = 0) {
  const std::string out = dir.file("result.json");
  const CliResult r = runCli("plan " + args + " --out " + shellQuote(out));
  EXPECT_EQ(r.status, status) << r.err;
  if (status == 0) {
    EXPECT_EQ(r.err, "");
  }
  if (r.status != status) return json::object();
  return json::parse(readFile(out));
}

std::string problemFile(const TempDir& dir, const Problem& p) {
  const std::string path = dir.file("problem.json");
  saveProblem(p, path);
  return shellQuote(path);
}

Problem walledOff(std::size_t dim) {
  Problem p = makeNarrowPassage(dim);
  p.type = "custom";
  p.optimalCost.reset();
  std::vector<double> widths(dim, 1.0);
  widths[0] = 0.2;
  p.boxes = {{std::vector<double>(dim, 0.0), widths}};  // the NP wall without its passage
  return p;
}

TEST(CliEdgeCases, StartEqualToGoalIsAnExactZeroLengthPath) {
  TempDir dir;
  Problem p = makeNarrowPassage(4);
  p.type = "custom";
  p.optimalCost.reset();
  p.goal = p.start;
  const json r = planResult(dir, "--problem " + problemFile(dir, p) + " --max-iterations 100");
  ASSERT_TRUE(r.value("exact", false)) << r.dump();
  EXPECT_EQ(r["final_cost"].get<double>(), 0.0);
  const auto path = testing::pathFromJson(r["path"]);
  EXPECT_TRUE(testing::pathIsValid(p, path));
  EXPECT_EQ(validatePath(p, path).length, 0.0);
}

TEST(CliEdgeCases, WalledOffGoalEndsAtTheBudgetWithoutAnExactPath) {
  TempDir dir;
  const Problem p = walledOff(4);
  for (const std::string budget : {"--time 0.2", "--max-iterations 5000"}) {
    SCOPED_TRACE(budget);
    // Not solved: exit 3, and the result says so.
    const json r = planResult(dir, "--problem " + problemFile(dir, p) + " " + budget, 3);
    EXPECT_FALSE(r.value("exact", true)) << r.dump();
    EXPECT_FALSE(r.value("solved", true)) << r.dump();
    EXPECT_EQ(r.value("outcome", ""), "not solved") << r.dump();
    EXPECT_EQ(r.value("exit_status", -1), 3) << r.dump();
    EXPECT_TRUE(r["final_cost"].is_null());
    EXPECT_TRUE(r["cost_history"].empty());
    if (r.value("approximate", false)) {  // an approximate path: valid up to its own end
      EXPECT_GT(r.value("goal_distance", 0.0), 0.0) << r.dump();
      Problem toEnd = p;
      const auto path = testing::pathFromJson(r["path"]);
      toEnd.goal = path.back();
      EXPECT_TRUE(testing::pathIsValid(toEnd, path));
    }
  }
}

TEST(CliEdgeCases, EmptySceneGivesTheStraightLine) {
  TempDir dir;
  Problem p = makeNarrowPassage(8);
  p.type = "custom";
  p.optimalCost.reset();
  p.boxes.clear();
  const json r = planResult(dir, "--problem " + problemFile(dir, p) + " --max-iterations 50");
  ASSERT_TRUE(r.value("exact", false)) << r.dump();
  const auto path = testing::pathFromJson(r["path"]);
  EXPECT_TRUE(testing::pathIsValid(p, path));
  EXPECT_NEAR(r["final_cost"].get<double>(), 0.4, 1e-9);
}

TEST(CliEdgeCases, SmallestAndLargeDimensions) {
  for (const int dim : {2, 32}) {
    SCOPED_TRACE("R^" + std::to_string(dim));
    TempDir dir;
    const json r = planResult(dir, "--dim " + std::to_string(dim) + " --max-iterations 1500");
    ASSERT_TRUE(r.value("exact", false)) << r.dump();
    const Problem p = problemFromJson(r["problem"]);
    ASSERT_EQ(p.dimension(), static_cast<std::size_t>(dim));
    EXPECT_TRUE(testing::pathIsValid(p, testing::pathFromJson(r["path"])));
  }
}

TEST(CliEdgeCases, TimeLimitsBeyondOmplsClockAreRejected) {
  // Beyond about 7e9 s OMPL's deadline overflows and the planner would stop at once.
  for (const char* t : {"1e7", "1e10", "1e300"}) {
    SCOPED_TRACE(t);
    expectUsageError(runCli(std::string("plan --planner RRTConnect --time ") + t), "--time");
  }
  const CliResult longest = runCli("plan --time 1e6 --max-iterations 300");
  EXPECT_EQ(longest.status, 0) << longest.err;
  EXPECT_NE(longest.out.find("Exact solution"), std::string::npos) << longest.out;
}

TEST(CliEdgeCases, NaNSpelledInAProblemFileIsRejected) {
  TempDir dir;
  const std::string np = toJson(makeNarrowPassage(2)).dump();
  const auto withStart = [&np](const std::string& start) {
    json j = json::parse(np);
    const std::string marker = "\"START\"";
    j["start"] = "START";
    std::string text = j.dump();
    text.replace(text.find(marker), marker.size(), start);
    return text;
  };
  // Bare NaN and Infinity are not JSON; quoted ones are strings, not numbers.
  for (const std::string start : {"[NaN, 0]", "[-0.2, Infinity]", "[-0.2, -nan]"}) {
    SCOPED_TRACE(start);
    const std::string path = dir.file("bare.json");
    writeFile(path, withStart(start));
    expectUsageError(runCli("plan --problem " + shellQuote(path)), "not valid JSON");
  }
  for (const std::string start : {"[\"nan\", 0]", "[-0.2, \"inf\"]", "[\"-0.2\", 0]"}) {
    SCOPED_TRACE(start);
    const std::string path = dir.file("quoted.json");
    writeFile(path, withStart(start));
    expectUsageError(runCli("plan --problem " + shellQuote(path)), "expected a number");
  }
}

/** Runs `jitstar plan ARGS --out FILE` for a run whose path must be rejected: exit 3 (not
 *  solved), the summary says why, and the result does not count it as solved. */
json rejectedResult(const TempDir& dir, const std::string& args, const std::string& reason) {
  const std::string out = dir.file("rejected.json");
  const CliResult r = runCli("plan " + args + " --out " + shellQuote(out));
  EXPECT_EQ(r.status, 3) << r.out << r.err;
  EXPECT_NE(r.err.find("invalid path"), std::string::npos) << r.err;
  EXPECT_EQ(r.out.find("VALID ("), std::string::npos) << r.out;
  EXPECT_NE(r.out.find(reason), std::string::npos) << r.out;
  const json j = json::parse(readFile(out));
  EXPECT_FALSE(j.value("solved", true)) << j.dump();
  EXPECT_FALSE(j.value("exact", true)) << j.dump();
  EXPECT_EQ(j.value("outcome", ""), "not solved") << j.dump();
  EXPECT_EQ(j.value("exit_status", -1), 3) << j.dump();
  return j;
}

TEST(CliEdgeCases, CoarseResolutionStraightLineThroughTheWallIsNotValid) {
  // At resolution 0.5 OMPL's checks test segment end points only: RRT-Connect joins
  // start and goal straight through the NP wall, which was printed VALID with a cost
  // below the optimum, and counted as solved.
  TempDir dir;
  Problem p = makeNarrowPassage(4);
  p.type = "custom";
  p.resolution = 0.5;
  rejectedResult(dir,
                 "--problem " + problemFile(dir, p) + " --planner RRTConnect --max-iterations 200",
                 "INVALID: segment 0 (waypoint 0 to 1) is in collision");
}

TEST(CliEdgeCases, CostBelowTheKnownOptimumIsAnError) {
  // The file claims an optimum that any path beats: the claim or the check is wrong.
  TempDir dir;
  Problem p = makeNarrowPassage(4);
  p.type = "custom";
  p.boxes.clear();
  p.optimalCost = 10.0;
  rejectedResult(dir,
                 "--problem " + problemFile(dir, p) + " --planner RRTConnect --max-iterations 200",
                 "below the problem's known optimum 10");
}

TEST(CliEdgeCases, BoundsAndResolutionAreValidatedUpFront) {
  TempDir dir;
  const auto write = [&](const std::string& name, const std::function<void(json&)>& change) {
    json j = toJson(makeNarrowPassage(2));
    change(j);
    const std::string path = dir.file(name);
    writeFile(path, j.dump());
    return "plan --problem " + shellQuote(path);
  };
  // Width overflowing a double ran to the timeout with 0 samples.
  expectUsageError(runCli(write("wide.json",
                                [](json& j) {
                                  j["bounds"][1] = json::array({-1e308, 1.7e308});
                                })),
                   "bounds[1]");
  // A denormal width reached an OMPL error, exit 1.
  expectUsageError(runCli(write("thin.json",
                                [](json& j) {
                                  j["bounds"][1] = json::array({0.0, 1e-310});
                                  j["start"][1] = 0.0;
                                  j["goal"][1] = 0.0;
                                  j["boxes"] = json::array();
                                })),
                   "bounds[1]: the width");
  expectUsageError(runCli(write("res.json", [](json& j) { j["resolution"] = 100; })),
                   "resolution: must be in [1e-7, 0.5]");
}

TEST(CliEdgeCases, ProblemFileDimensionIsCappedLikeGeneratedOnes) {
  // R^10000 with --time 0.2 ran 31 s and took 2.3 GB; `problem` caps at 1000.
  TempDir dir;
  const std::string path = dir.file("r1001.json");
  json bounds = json::array();
  for (int d = 0; d < 1001; ++d) bounds.push_back(json::array({-1, 1}));
  writeFile(path, json{{"bounds", bounds}}.dump());
  expectUsageError(runCli("plan --time 0.2 --problem " + shellQuote(path)),
                   "the dimension must be between 2 and 1000 (got 1001)");
  expectUsageError(runCli("plan --time 0.2 --dim 1001"), "between 2 and 1000");
}

TEST(CliEdgeCases, ProblemFileMustBeARegularFile) {
  // --problem /dev/zero read without end.
  expectUsageError(runCli("plan --problem /dev/zero"), "problem file '/dev/zero' is a device");
  TempDir dir;
  expectUsageError(runCli("plan --problem " + shellQuote(dir.path().string())), "is a folder");
}

TEST(CliEdgeCases, UnknownProblemTypeIsAnError) {
  TempDir dir;
  Problem p = makeNarrowPassage(2);
  json j = toJson(p);
  j["type"] = "maze";
  const std::string path = dir.file("maze.json");
  writeFile(path, j.dump());
  expectUsageError(runCli("plan --problem " + shellQuote(path)),
                   "type: unknown problem type 'maze' (valid types: np, rr, rr-pdt, custom)");
}

TEST(CliEdgeCases, LimitMessagesShowTheValueAsTyped) {
  // Printed with 6 digits, 1000001 read "at most 1e+06 (got 1e+06)".
  expectUsageError(runCli("plan --planner RRTConnect --time 1000001"),
                   "at most 1000000 (got 1000001)");
  expectUsageError(runCli("plan --planner RRTConnect --time 1000000.5"), "(got 1000000.5)");
}

TEST(CliEdgeCases, RobotResolutionHasDocumentedLimits) {
  // 1e-9 rad on the Panda did not finish in 20 s; 100 rad checks nothing between.
  TempDir dir;
  const std::string files =
      " --scene " + shellQuote(dir.file("s.yaml")) + " --request " + shellQuote(dir.file("r.yaml"));
  for (const char* res : {"100", "1e-9", "0.6", "0"}) {
    SCOPED_TRACE(res);
    expectUsageError(runCli(std::string("plan --robot panda") + files + " --resolution " + res),
                     "--resolution must be between 0.0001 and 0.5 radians (got " +
                         std::string(res == std::string("1e-9") ? "1e-09" : res) + ")");
  }
}

TEST(CliEdgeCases, RobotOutputsMustNotBeInputsOrEachOther) {
  TempDir dir;
  const std::string scene = dir.file("s.yaml"), request = dir.file("r.yaml");
  writeFile(scene, "name: s\n");
  writeFile(request, "start_state: {}\n");
  const std::string robot =
      "plan --robot panda --scene " + shellQuote(scene) + " --request " + shellQuote(request);
  expectUsageError(runCli(robot + " --view " + shellQuote(scene)), "is the --scene file");
  expectUsageError(runCli(robot + " --out " + shellQuote(request)), "is the --request file");
  const std::string x = shellQuote(dir.file("x.json"));
  expectUsageError(runCli(robot + " --out " + x + " --view " + x),
                   "--out and --view name the same file");
  EXPECT_EQ(readFile(scene), "name: s\n");
}

}  // namespace
}  // namespace jitstar
