// `jitstar problem`, run as a subprocess.
#include <gtest/gtest.h>

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "jitstar/Problem.h"
#include "support/CliRunner.h"

namespace jitstar {
namespace {

using jitstar::testing::CliResult;
using jitstar::testing::runCli;
using jitstar::testing::shellQuote;
using jitstar::testing::TempDir;

void expectUsageError(const CliResult& r, const std::string& needle) {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.err.rfind("error: ", 0), 0u) << r.err;
  EXPECT_NE(r.err.find(needle), std::string::npos) << r.err;
}

TEST(CliProblem, WritesGeneratedProblem) {
  TempDir dir;
  const std::string out = dir.file("rr.json");
  const CliResult r = runCli("problem --type rr --dim 8 --seed 7 --out " + shellQuote(out));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out + ".tmp"));
  const Problem loaded = loadProblem(out);
  const Problem expected = makeRandomRectangles(8, 7);
  EXPECT_EQ(loaded.type, "rr");
  EXPECT_EQ(loaded.seed, 7u);
  ASSERT_EQ(loaded.boxes.size(), expected.boxes.size());
  for (std::size_t k = 0; k < loaded.boxes.size(); ++k) {
    EXPECT_EQ(loaded.boxes[k].center, expected.boxes[k].center);
    EXPECT_EQ(loaded.boxes[k].widths, expected.boxes[k].widths);
  }
}

TEST(CliProblem, PrintsToStdoutWithoutOut) {
  const CliResult r = runCli("problem --type np --dim 3");
  ASSERT_EQ(r.status, 0) << r.err;
  const Problem p = problemFromJson(nlohmann::json::parse(r.out));
  EXPECT_EQ(p.type, "np");
  EXPECT_EQ(p.dimension(), 3u);
  const CliResult pdt = runCli("problem --type rr-pdt --dim 4");
  ASSERT_EQ(pdt.status, 0) << pdt.err;
  EXPECT_EQ(problemFromJson(nlohmann::json::parse(pdt.out)).boxes.size(), 35u);
}

TEST(CliProblem, RejectsBadInput) {
  expectUsageError(runCli("problem --type maze --dim 4"), "unknown problem type 'maze'");
  expectUsageError(runCli("problem --type np --dim 1"), "--dim");
  expectUsageError(runCli("problem --type np --dim -3"), "--dim");
  expectUsageError(runCli("problem --type np --dim four"), "dim");
  expectUsageError(runCli("problem --dim 4"), "--type");
  expectUsageError(runCli("problem --type np --dim 4 --out /nonexistent-dir/x.json"),
                   "/nonexistent-dir/x.json");
}

TEST(Cli, UnknownSubcommandOrOptionIsAUsageError) {
  expectUsageError(runCli("frobnicate"), "frobnicate");
  expectUsageError(runCli("plan --colour blue"), "--colour");
}

TEST(Cli, HelpExitsZero) {
  const CliResult r = runCli("--help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("plan"), std::string::npos);
  EXPECT_NE(r.out.find("problem"), std::string::npos);
  const CliResult plan = runCli("plan --help");
  EXPECT_EQ(plan.status, 0);
  EXPECT_NE(plan.out.find("--max-iterations"), std::string::npos);
}

}  // namespace
}  // namespace jitstar
