// checkPlannerParams and setPlannerParams: values are read strictly, by the parameter's
// declared kind and range, and OMPL is given the canonical text of what was checked.
#include <gtest/gtest.h>

#include <string>

#include "jitstar/Bench.h"
#include "jitstar/JITstar.h"
#include "jitstar/Planners.h"
#include "jitstar/Problem.h"
#include "jitstar/Run.h"

namespace jitstar::bench {
namespace {

/** checkPlannerParams' refusal of one parameter, or "accepted". */
std::string refusal(const std::string& planner, const std::string& name, const std::string& value) {
  try {
    checkPlannerParams(planner, {{name, value}});
  } catch (const BenchError& e) {
    return e.what();
  }
  return "accepted";
}

/** The refusal names the parameter, the planner, the value and the valid range. */
void expectRefused(const std::string& planner, const std::string& name, const std::string& value,
                   const std::string& range) {
  const std::string why = refusal(planner, name, value);
  EXPECT_NE(
      why.find("invalid value '" + value + "' for parameter '" + name + "' of planner " + planner),
      std::string::npos)
      << why;
  EXPECT_NE(why.find("(valid: " + range), std::string::npos) << why;
}

const std::string kCount = "an integer in [1, 4294967295]";
const std::string kUnsigned = "an integer in [0, 4294967295]";
const std::string kBoolean = "0, 1, true or false";

TEST(PlannerParams, NegativeBatchSizeIsRefused) {
  expectRefused("JITstar", "batch_size", "-5", kCount);  // was 4294967291
}

TEST(PlannerParams, ExponentForAnIntegerIsRefused) {
  expectRefused("JITstar", "shortcut_attempts", "1e9", kUnsigned);  // was 1
  expectRefused("JITstar", "max_jit_samples", "1e308", kCount);     // was 1
}

TEST(PlannerParams, TrailingTextIsRefused) {
  expectRefused("JITstar", "initial_sparse_checks", "5=6", kCount);  // was 5
  expectRefused("JITstar", "batch_size", "7 ", kCount);
  expectRefused("JITstar", "rewire_factor", "1.5x", "a number in (0, inf)");
}

TEST(PlannerParams, FractionForAnIntegerIsRefused) {
  expectRefused("JITstar", "expansion_patience", "3.9", kUnsigned);  // was 3
}

TEST(PlannerParams, NegativeUnsignedIsRefused) {
  expectRefused("JITstar", "ancestor_threshold", "-1", kUnsigned);  // was 4294967295
}

TEST(PlannerParams, BooleansAreOnlyZeroOneTrueFalse) {
  // Each ran with the module on.
  expectRefused("JITstar", "use_jit_edge", "off", kBoolean);
  expectRefused("JITstar", "use_jit_sample", "no", kBoolean);
  expectRefused("JITstar", "use_graph_pruning", "0.0", kBoolean);
  for (const char* ok : {"0", "1", "true", "false"})
    EXPECT_EQ(refusal("JITstar", "use_jit_edge", ok), "accepted") << ok;
}

TEST(PlannerParams, OmplPlannersUseTheirDeclaredTypesAndRanges) {
  expectRefused("InformedRRTstar", "goal_bias", "-3", "a number in [0, 1]");  // ran
  expectRefused("RRTsharp", "goal_bias", "5", "a number in [0, 1]");          // ran
  expectRefused("RRTConnect", "range", "-1", "a number in [0, inf)");         // was automatic
  expectRefused("BITstar", "samples_per_batch", "-1", kCount);                // bad_alloc
  expectRefused("RRTsharp", "rejection_variant", "4", "an integer in [0, 3]");
  expectRefused("RRTConnect", "range", "nan", "a number in [0, inf)");
  expectRefused("RRTConnect", "range", "1e400", "a number in [0, inf)");
  expectRefused("BITstar", "use_k_nearest", "yes", kBoolean);
  // Our ranges where OMPL's suggestion is narrower than values in use.
  EXPECT_EQ(refusal("RRTConnect", "range", "20000"), "accepted");
  EXPECT_EQ(refusal("RRTConnect", "range", "0"), "accepted");
  EXPECT_EQ(refusal("AITstar", "samples_per_batch", "5000"), "accepted");
}

ompl::base::SpaceInformationPtr space() { return makeSetup(makeNarrowPassage(2)).si; }

TEST(PlannerParams, OmplIsGivenTheCanonicalText) {
  const auto planner = makePlanner("JITstar", space());
  setPlannerParams(*planner, "JITstar",
                   {{"use_jit_edge", "false"},
                    {"use_jit_sample", "true"},
                    {"batch_size", "+0070"},
                    {"jit_sample_density", "1.5e1"},
                    {"rewire_factor", "2."}});
  const auto& jit = dynamic_cast<const JITstar&>(*planner);
  EXPECT_FALSE(jit.getUseJitEdge());
  EXPECT_TRUE(jit.getUseJitSample());
  EXPECT_EQ(jit.getBatchSize(), 70u);
  EXPECT_EQ(jit.getJitSampleDensity(), 15.0);
  EXPECT_EQ(jit.getRewireFactor(), 2.0);
  const auto values = plannerParamValues(*planner);
  EXPECT_EQ(values.at("use_jit_edge"), "0");
  EXPECT_EQ(values.at("batch_size"), "70");
}

TEST(PlannerParams, ARefusedValueLeavesTheParameterAsItWas) {
  const auto planner = makePlanner("RRTConnect", space());
  const std::string before = plannerParamValues(*planner).at("range");
  EXPECT_THROW(setPlannerParams(*planner, "RRTConnect", {{"range", "-1"}}), BenchError);
  EXPECT_EQ(plannerParamValues(*planner).at("range"), before);
}

}  // namespace
}  // namespace jitstar::bench
