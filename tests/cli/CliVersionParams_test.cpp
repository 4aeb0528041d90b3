// `jitstar --version` and `jitstar plan --param NAME=VALUE`.
#include <gtest/gtest.h>
#include <ompl/config.h>

#include <regex>

#include "jitstar/Version.h"
#include "support/CliRunner.h"

namespace jitstar {
namespace {

using testing::runCli;

TEST(CliVersion, PrintsTheProjectVersionCommitAndOmplVersion) {
  const auto r = runCli("--version");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string ompl = std::to_string(OMPL_MAJOR_VERSION) + "." +
                           std::to_string(OMPL_MINOR_VERSION) + "." +
                           std::to_string(OMPL_PATCH_VERSION);
  EXPECT_EQ(omplVersion(), ompl);
  EXPECT_EQ(r.out,
            "jitstar " + projectVersion() + " (commit " + gitCommit() + ", OMPL " + ompl + ")\n");
  EXPECT_TRUE(std::regex_match(projectVersion(), std::regex("[0-9]+\\.[0-9]+\\.[0-9]+")));
  // A commit from the source tree (the build is from a git checkout), or "unknown".
  EXPECT_TRUE(std::regex_match(gitCommit(), std::regex("[0-9a-f]{12}(-dirty)?|unknown")))
      << gitCommit();
}

/** The "samples:" line of a plan's summary. */
std::string samples(const std::string& out) {
  std::smatch m;
  return std::regex_search(out, m, std::regex("samples: +([0-9]+)")) ? m[1].str() : "";
}

TEST(CliParam, SetsThePlannersParameters) {
  const std::string base = "plan --type np --dim 4 --max-iterations 400 --seed 3";
  const auto plain = runCli(base);
  ASSERT_EQ(plain.status, 0) << plain.err;
  const auto set = runCli(base + " --param batch_size=7 --param use_jit_sample=0");
  ASSERT_EQ(set.status, 0) << set.err;
  ASSERT_FALSE(samples(plain.out).empty()) << plain.out;
  // Batches of 7 instead of 100 samples: far fewer samples in the same iterations.
  EXPECT_LT(std::stoul(samples(set.out)), std::stoul(samples(plain.out)));
  // The same parameters give the same run.
  EXPECT_EQ(samples(runCli(base + " --param batch_size=7 --param use_jit_sample=0").out),
            samples(set.out));
}

TEST(CliParam, UnknownNameListsTheValidOnes) {
  const auto r = runCli("plan --type np --dim 2 --time 5 --param batchsize=7");
  EXPECT_EQ(r.status, 2) << r.out << r.err;
  EXPECT_EQ(r.out, "");  // before planning
  EXPECT_NE(r.err.find("planner JITstar has no parameter 'batchsize'"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("batch_size"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("rewire_factor"), std::string::npos) << r.err;
  const auto rrt = runCli("plan --type np --dim 2 --planner RRTConnect --param batch_size=7");
  EXPECT_EQ(rrt.status, 2) << rrt.err;
  EXPECT_NE(rrt.err.find("planner RRTConnect has no parameter 'batch_size'"), std::string::npos)
      << rrt.err;
  EXPECT_NE(rrt.err.find("range"), std::string::npos) << rrt.err;
}

TEST(CliParam, SeedIsTheRunsOwnSettingNotAParameter) {
  // As a parameter it changed the run while the result recorded --seed's value.
  const auto r = runCli("plan --type np --dim 2 --max-iterations 100 --param seed=77");
  EXPECT_EQ(r.status, 2) << r.out << r.err;
  EXPECT_EQ(r.out, "");
  EXPECT_NE(r.err.find("'seed' is not a planner parameter here"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("--seed"), std::string::npos) << r.err;
}

TEST(CliParam, InvalidValueNamesTheParameterAndThePlanner) {
  for (const char* bad : {"batch_size=many", "batch_size=0", "rewire_factor=x"}) {
    const auto r = runCli(std::string("plan --type np --dim 2 --time 5 --param ") + bad);
    EXPECT_EQ(r.status, 2) << bad << ": " << r.out << r.err;
    EXPECT_EQ(r.out, "") << bad;
    const std::string name = std::string(bad).substr(0, std::string(bad).find('='));
    EXPECT_NE(r.err.find("parameter '" + name + "' of planner JITstar"), std::string::npos)
        << r.err;
  }
  for (const char* malformed : {"batch_size", "=7"}) {
    const auto r = runCli(std::string("plan --type np --dim 2 --param ") + malformed);
    EXPECT_EQ(r.status, 2) << malformed;
    EXPECT_NE(r.err.find("--param expects NAME=VALUE"), std::string::npos) << r.err;
  }
}

}  // namespace
}  // namespace jitstar
