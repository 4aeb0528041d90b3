// `jitstar plan --param NAME=VALUE`: values are read strictly, by the parameter's declared
// kind and range, before OMPL sees them (each case below ran before as something else).
#include <gtest/gtest.h>

#include <regex>
#include <string>

#include "support/CliRunner.h"

namespace jitstar {
namespace {

using testing::runCli;

/** Plans with one parameter given; expects the refusal before planning (exit 2) that names
 *  the parameter, the planner, the value and the valid range. */
void expectRefused(const std::string& planner, const std::string& name, const std::string& value,
                   const std::string& range) {
  const auto r = runCli("plan --type np --dim 2 --max-iterations 50 --planner " + planner +
                        " --param " + testing::shellQuote(name + "=" + value));
  EXPECT_EQ(r.status, 2) << name << "=" << value << ": " << r.out << r.err;
  EXPECT_EQ(r.out, "") << name << "=" << value;
  EXPECT_NE(r.err.find("error: invalid value '" + value + "' for parameter '" + name +
                       "' of planner " + planner),
            std::string::npos)
      << r.err;
  EXPECT_NE(r.err.find("(valid: " + range), std::string::npos) << r.err;
}

const std::string kUnsigned = "an integer in [0, 4294967295]";

TEST(CliParamValues, NegativeBatchSizeIsRefused) {
  // Ran with 4294967291 samples per batch.
  expectRefused("JITstar", "batch_size", "-5", "an integer in [1, 4294967295]");
}

TEST(CliParamValues, IntegerInExponentFormIsRefused) {
  // Ran with 1 shortcut attempt.
  expectRefused("JITstar", "shortcut_attempts", "1e9", kUnsigned);
}

TEST(CliParamValues, HugeRealForAnIntegerIsRefused) {
  // Ran with 1 sample per lens.
  expectRefused("JITstar", "max_jit_samples", "1e308", "an integer in [1, 4294967295]");
}

TEST(CliParamValues, IntegerWithTrailingTextIsRefused) {
  // --param splits at the first '=': the value "5=6" ran as 5.
  expectRefused("JITstar", "initial_sparse_checks", "5=6", "an integer in [1, 4294967295]");
}

TEST(CliParamValues, FractionForAnIntegerIsRefused) {
  // Ran as 3.
  expectRefused("JITstar", "expansion_patience", "3.9", kUnsigned);
}

TEST(CliParamValues, NegativeUnsignedIsRefused) {
  // Ran as 4294967295.
  expectRefused("JITstar", "ancestor_threshold", "-1", kUnsigned);
}

TEST(CliParamValues, BooleansAreOnlyZeroOneTrueFalse) {
  // Each ran with the module on: an ablation asked for as "off" ran with it.
  const std::string booleans = "0, 1, true or false";
  expectRefused("JITstar", "use_jit_edge", "off", booleans);
  expectRefused("JITstar", "use_jit_sample", "no", booleans);
  expectRefused("JITstar", "use_graph_pruning", "0.0", booleans);
}

TEST(CliParamValues, GoalBiasIsAProbability) {
  // Both ran.
  expectRefused("InformedRRTstar", "goal_bias", "-3", "a number in [0, 1]");
  expectRefused("RRTsharp", "goal_bias", "5", "a number in [0, 1]");
}

TEST(CliParamValues, NegativeRangeIsRefused) {
  // Quietly became OMPL's automatic range.
  expectRefused("RRTConnect", "range", "-1", "a number in [0, inf)");
}

TEST(CliParamValues, NegativeSamplesPerBatchIsRefused) {
  // Exited 1 with std::bad_alloc.
  expectRefused("BITstar", "samples_per_batch", "-1", "an integer in [1, 4294967295]");
}

/** The "samples:" line of a plan's summary. */
std::string samples(const std::string& out) {
  std::smatch m;
  return std::regex_search(out, m, std::regex("samples: +([0-9]+)")) ? m[1].str() : "";
}

TEST(CliParamValues, TrueAndFalseAreTheOnesAndZeros) {
  const std::string base = "plan --type np --dim 4 --max-iterations 400 --seed 3 --param ";
  const auto word = runCli(base + "use_jit_sample=false --param batch_size=+7");
  const auto digit = runCli(base + "use_jit_sample=0 --param batch_size=7");
  ASSERT_EQ(word.status, 0) << word.err;
  ASSERT_EQ(digit.status, 0) << digit.err;
  ASSERT_FALSE(samples(word.out).empty()) << word.out;
  EXPECT_EQ(samples(word.out), samples(digit.out));
  const auto on = runCli(base + "use_jit_sample=true --param batch_size=7");
  const auto one = runCli(base + "use_jit_sample=1 --param batch_size=7");
  ASSERT_EQ(on.status, 0) << on.err;
  EXPECT_EQ(samples(on.out), samples(one.out));
}

TEST(CliParamValues, ZeroRangeIsOmplsAutomaticRange) {
  const auto r = runCli(
      "plan --type np --dim 2 --max-iterations 50 --planner RRTConnect "
      "--param range=0");
  EXPECT_EQ(r.status, 0) << r.err;
}

}  // namespace
}  // namespace jitstar
