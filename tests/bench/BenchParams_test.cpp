// Planner parameters in benchmark configs ("params"), and what a campaign records of its
// build: benchmark.json and results.json name the version, commit and OMPL version, and the
// OMPL logs carry the OMPL version and each planner's parameters.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>

#include "bench/report/OmplLog.h"
#include "jitstar/Bench.h"
#include "jitstar/Version.h"
#include "support/CliRunner.h"

namespace jitstar::bench {
namespace {

using jitstar::testing::readFile;
using jitstar::testing::runCli;
using jitstar::testing::shellQuote;
using jitstar::testing::TempDir;
using jitstar::testing::writeFile;

nlohmann::json config(const nlohmann::json& params) {
  return {{"problems", {"np4"}}, {"planners", {"JITstar", "RRTConnect"}},
          {"runs", 1},           {"max_iterations", 300},
          {"time", 30},          {"warmup_time", 0},
          {"params", params}};
}

TEST(BenchParams, ConfigParsesChecksAndRoundTrips) {
  const BenchConfig c = configFromJson(
      config({{"JITstar", {{"batch_size", 50}, {"use_jit_edge", false}, {"rewire_factor", 1.5}}},
              {"RRTConnect", {{"range", "0.2"}}}}));
  ASSERT_EQ(c.params.size(), 2u);
  // A JSON object's members have no order: they come (and are set) in name order.
  const PlannerParams expected = {
      {"batch_size", "50"}, {"rewire_factor", "1.5"}, {"use_jit_edge", "0"}};
  EXPECT_EQ(c.params.at("JITstar"), expected);
  EXPECT_EQ(c.params.at("RRTConnect"), (PlannerParams{{"range", "0.2"}}));
  EXPECT_NO_THROW(resolveProblems(c));
  EXPECT_EQ(toJson(configFromJson(nlohmann::json::parse(toJson(c).dump()))), toJson(c));
  // Without params the config's JSON is what it was (campaign identities stay the same).
  EXPECT_FALSE(toJson(configFromJson(config(nlohmann::json::object()))).contains("params"));
}

std::string resolveError(const nlohmann::json& params) {
  try {
    resolveProblems(configFromJson(config(params)));
  } catch (const BenchError& e) {
    return e.what();
  }
  return "no error";
}

TEST(BenchParams, BadParamsNameTheParameterAndThePlanner) {
  const std::string unknown = resolveError({{"JITstar", {{"batchsize", 5}}}});
  EXPECT_NE(unknown.find("planner JITstar has no parameter 'batchsize'"), std::string::npos)
      << unknown;
  EXPECT_NE(unknown.find("batch_size"), std::string::npos) << unknown;
  const std::string invalid = resolveError({{"JITstar", {{"batch_size", 0}}}});
  EXPECT_NE(invalid.find("invalid value '0' for parameter 'batch_size' of planner JITstar"),
            std::string::npos)
      << invalid;
  const std::string seed = resolveError({{"RRTConnect", {{"seed", 77}}}});
  EXPECT_NE(seed.find("planner RRTConnect: 'seed' is not a planner parameter here"),
            std::string::npos)
      << seed;
  const std::string format = resolveError({{"RRTConnect", {{"range", "far"}}}});
  EXPECT_NE(format.find("parameter 'range' of planner RRTConnect"), std::string::npos) << format;
  const std::string absent = resolveError({{"BITstar", {{"samples_per_batch", 10}}}});
  EXPECT_NE(absent.find("does not run"), std::string::npos) << absent;
  EXPECT_THROW(configFromJson(config({{"JITstar", 5}})), BenchError);
  EXPECT_THROW(configFromJson(config({{"JITstar", {{"batch_size", {1, 2}}}}})), BenchError);
  EXPECT_THROW(configFromJson(config(5)), BenchError);
}

TEST(BenchParams, ValuesAreReadAsTheCliReadsThem) {
  // Both ran: batches of 4294967291 samples, and JIT Edge on.
  const std::string negative = resolveError({{"JITstar", {{"batch_size", -5}}}});
  EXPECT_NE(negative.find("invalid value '-5' for parameter 'batch_size' of planner JITstar"),
            std::string::npos)
      << negative;
  EXPECT_NE(negative.find("(valid: an integer in [1, 4294967295])"), std::string::npos) << negative;
  const std::string off = resolveError({{"JITstar", {{"use_jit_edge", "off"}}}});
  EXPECT_NE(off.find("invalid value 'off' for parameter 'use_jit_edge' of planner JITstar"),
            std::string::npos)
      << off;
  // A JSON number with a fraction is not an integer.
  const std::string fraction = resolveError({{"JITstar", {{"expansion_patience", 3.9}}}});
  EXPECT_NE(fraction.find("invalid value '3.9' for parameter 'expansion_patience'"),
            std::string::npos)
      << fraction;
  EXPECT_EQ(resolveError({{"JITstar", {{"use_jit_edge", "false"}, {"rewire_factor", 2}}}}),
            "no error");
}

TEST(BenchParams, RunsUseThemAndTheRecordsAndLogsShowThem) {
  TempDir dir;
  const std::string file = dir.file("config.json"), out = dir.file("out");
  writeFile(file, config({{"JITstar", {{"batch_size", 7}}}}).dump());
  const auto r =
      runCli("bench --config " + shellQuote(file) + " --no-figures --out " + shellQuote(out));
  ASSERT_EQ(r.status, 0) << r.out << r.err;
  const auto results = nlohmann::json::parse(readFile(out + "/results.json"));
  for (const auto& run : results.at("runs")) {
    if (run.at("planner") == "JITstar") {
      EXPECT_EQ(run.at("params").at("batch_size"), "7");
    } else {
      EXPECT_TRUE(run.at("params").contains("range")) << run.dump();
    }
  }
  const nlohmann::json build = {
      {"jitstar", projectVersion()}, {"commit", gitCommit()}, {"ompl", omplVersion()}};
  EXPECT_EQ(results.at("build"), build);
  EXPECT_EQ(nlohmann::json::parse(readFile(out + "/benchmark.json")).at("build"), build);

  const OmplLogData log = parseOmplLog(readFile(out + "/ompl/np4.log"));
  EXPECT_EQ(log.omplVersion, omplVersion());
  ASSERT_EQ(log.planners.size(), 2u);
  for (const auto& p : log.planners) {
    EXPECT_FALSE(p.common.empty()) << p.name;
    EXPECT_EQ(p.common.count("seed"), 0u) << p.name;  // a property of each run instead
    if (p.name == "geometric_JITstar") {
      EXPECT_EQ(p.common.at("batch_size"), "7");
      EXPECT_EQ(p.common.at("rewire_factor"), "1.001");
    } else {
      EXPECT_EQ(p.name, "geometric_RRTConnect");
      EXPECT_TRUE(p.common.count("range"));
    }
  }
}

}  // namespace
}  // namespace jitstar::bench
