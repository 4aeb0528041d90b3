// Bench configs and problem files say each thing once: a JSON key given twice and a
// problem listed twice under two spellings are refused, naming both.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "jitstar/Bench.h"
#include "jitstar/JsonInput.h"
#include "jitstar/Problem.h"
#include "support/CliRunner.h"

namespace jitstar::bench {
namespace {

using testing::TempDir;
using testing::writeFile;

std::string loadError(const std::string& path) {
  try {
    loadConfig(path);
  } catch (const BenchError& e) {
    return e.what();
  }
  return "accepted";
}

std::string resolveError(const std::vector<std::string>& problems) {
  BenchConfig c;
  c.problems = problems;
  c.planners = {"JITstar"};
  c.runs = 1;
  c.time = 0.1;
  try {
    resolveProblems(c);
  } catch (const BenchError& e) {
    return e.what();
  } catch (const ProblemError& e) {
    return e.what();
  }
  return "accepted";
}

TEST(JsonInput, DuplicateKeysAreRefusedNamingTheKey) {
  EXPECT_EQ(parseJsonInput(R"({"a": 1, "b": {"a": 2}})").at("b").at("a"), 2);
  try {
    parseJsonInput(R"({"runs": 1, "runs": 2})");
    FAIL() << "accepted";
  } catch (const JsonInputError& e) {
    EXPECT_STREQ(e.what(), "duplicate key 'runs'");
  }
  try {
    parseJsonInput(R"({"params": {"JITstar": {"batch_size": 1, "batch_size": 2}}})");
    FAIL() << "accepted";
  } catch (const JsonInputError& e) {
    EXPECT_STREQ(e.what(), "duplicate key 'batch_size' in 'params.JITstar'");
  }
  try {
    parseJsonInput(
        R"({"boxes": [{"center": [0], "widths": [1]}, {"center": [0], "center": [1]}]})");
    FAIL() << "accepted";
  } catch (const JsonInputError& e) {
    EXPECT_STREQ(e.what(), "duplicate key 'center' in 'boxes[]'");
  }
  // The same key in two sibling objects is fine; syntax errors stay JSON errors.
  EXPECT_NO_THROW(parseJsonInput(R"([{"a": 1}, {"a": 2}])"));
  EXPECT_THROW(parseJsonInput("{\"a\": "), nlohmann::json::exception);
}

TEST(StrictConfig, AConfigWithAKeyTwiceIsRefused) {
  TempDir dir;
  const auto path = dir.file("c.json");
  writeFile(path, R"({"problems": ["np4"], "planners": ["JITstar"], "runs": 1, "runs": 2})");
  const std::string e = loadError(path);
  EXPECT_NE(e.find("duplicate key 'runs'"), std::string::npos) << e;
  EXPECT_NE(e.find("c.json"), std::string::npos) << e;
  writeFile(path, R"({"problems": ["np4"], "planners": ["JITstar"], "runs": 2})");
  EXPECT_EQ(loadConfig(path).runs, 2u);
}

TEST(StrictConfig, AProblemFileWithAKeyTwiceIsRefused) {
  TempDir dir;
  const auto path = dir.file("p.json");
  const std::string body =
      R"("bounds": [[0, 1], [0, 1]], "start": [0.1, 0.1], "goal": [0.9, 0.9], "boxes": [], )"
      R"("resolution": 0.01)";
  writeFile(path, "{" + body + "}");
  EXPECT_NO_THROW(loadProblem(path));
  writeFile(path, "{" + body + R"(, "goal": [0.8, 0.8]})");
  try {
    loadProblem(path);
    FAIL() << "accepted";
  } catch (const ProblemError& e) {
    EXPECT_NE(std::string(e.what()).find("duplicate key 'goal'"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("p.json"), std::string::npos) << e.what();
  }
}

TEST(StrictConfig, AProblemListedTwiceUnderTwoSpellingsIsRefused) {
  const std::string e = resolveError({"np4", "np4@1"});
  EXPECT_NE(e.find("problems 'np4' and 'np4@1' are the same problem"), std::string::npos) << e;
  EXPECT_NE(resolveError({"rr8@03", "rr8@3"}).find("'rr8@03' and 'rr8@3'"), std::string::npos);
  EXPECT_NE(resolveError({"np4", "np4"}).find("'np4' is listed twice"), std::string::npos);
  // Other seeds and dimensions are other problems.
  EXPECT_EQ(resolveError({"np4", "np4@2", "np8", "rr4"}), "accepted");
  // One file by two paths.
  TempDir dir;
  const auto path = dir.file("p.json");
  saveProblem(makeProblem("np", 2, 1), path);
  const std::string twice = dir.file(".") + "/p.json";
  const std::string f = resolveError({path, twice});
  EXPECT_NE(f.find("are the same problem"), std::string::npos) << f;
  EXPECT_NE(f.find(twice), std::string::npos) << f;
}

TEST(StrictConfig, TheCliRefusesBothWithExitTwo) {
  TempDir dir;
  const auto config = dir.file("c.json");
  writeFile(config, R"({"problems": ["np4"], "planners": ["RRTConnect"], "runs": 1, "runs": 2})");
  const auto r = testing::runCli("bench --config " + config + " --out " + dir.file("out"));
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("duplicate key 'runs'"), std::string::npos) << r.err;
  const auto p = testing::runCli(
      "bench --problems np4,np4@1 --planners RRTConnect --runs 1 "
      "--out " +
      dir.file("out2"));
  EXPECT_EQ(p.status, 2);
  EXPECT_NE(p.err.find("'np4' and 'np4@1'"), std::string::npos) << p.err;
}

}  // namespace
}  // namespace jitstar::bench
