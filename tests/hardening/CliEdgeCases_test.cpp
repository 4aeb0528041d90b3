// `jitstar plan` on degenerate queries and scenes: start equal to goal, a goal walled
// off, an empty scene, the smallest and a large dimension, time limits beyond OMPL's
// clock, and NaN spelled in problem files.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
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
json planResult(const TempDir& dir, const std::string& args) {
  const std::string out = dir.file("result.json");
  const CliResult r = runCli("plan " + args + " --out " + shellQuote(out));
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err, "");
  if (r.status != 0) return json::object();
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
    const json r = planResult(dir, "--problem " + problemFile(dir, p) + " " + budget);
    EXPECT_FALSE(r.value("exact", true)) << r.dump();
    EXPECT_TRUE(r["final_cost"].is_null());
    EXPECT_TRUE(r["cost_history"].empty());
    if (r.value("solved", false)) {  // an approximate path: valid up to its own end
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

}  // namespace
}  // namespace jitstar
