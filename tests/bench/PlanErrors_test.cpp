// A plan's errors are in the library's own terms: PlanError names the option at fault by
// its field name ("scene", "max_iterations", "dimension"), and its message names options
// that way, for each caller to spell them its way (the CLI as flags, Python as keywords).
#include <gtest/gtest.h>

#include <cstdint>
#include <string>

#include "jitstar/Plan.h"

namespace jitstar::testing {
namespace {

using bench::PlanError;
using bench::PlanOptions;

/** The PlanError of a plan with these options. */
PlanError planError(const PlanOptions& o) {
  try {
    bench::plan(o);
  } catch (const PlanError& e) {
    return e;
  }
  ADD_FAILURE() << "no PlanError";
  return PlanError("");
}

std::string flags(const PlanError& e) {
  return e.message([](const std::string& name) { return "<" + name + ">"; });
}

TEST(PlanErrors, NameTheOptionByItsFieldNameNotByAFlag) {
  PlanOptions o;
  o.robot = "panda";
  PlanError e = planError(o);
  EXPECT_EQ(e.field(), "scene");
  EXPECT_EQ(std::string(e.what()), "robot needs scene");
  EXPECT_EQ(flags(e), "<robot> needs <scene>");

  o = PlanOptions();
  o.maxIterations = 0;
  e = planError(o);
  EXPECT_EQ(e.field(), "max_iterations");
  EXPECT_EQ(std::string(e.what()).rfind("max_iterations must be between 1 and ", 0), 0u)
      << e.what();
  EXPECT_EQ(flags(e).rfind("<max_iterations> must be", 0), 0u) << flags(e);

  o = PlanOptions();
  o.dimension = 1;
  e = planError(o);
  EXPECT_EQ(e.field(), "dimension");
  EXPECT_EQ(std::string(e.what()), "dimension must be at least 2 (got 1)");
}

TEST(PlanErrors, StopRuleErrorsNameTheirField) {
  PlanOptions o;
  o.stop = "fast";
  PlanError e = planError(o);
  EXPECT_EQ(e.field(), "stop");
  EXPECT_EQ(std::string(e.what()).rfind("stop must be 'budget', 'first' or 'converged'", 0), 0u)
      << e.what();

  o = PlanOptions();
  o.costThreshold = -1.0;
  e = planError(o);
  EXPECT_EQ(e.field(), "cost_threshold");
  EXPECT_EQ(flags(e).rfind("<cost_threshold> must be a finite positive cost", 0), 0u) << flags(e);

  o = PlanOptions();
  o.convergeWindow = 0.5;
  e = planError(o);
  EXPECT_EQ(e.field(), "converge_fraction");
  EXPECT_EQ(flags(e), "<converge_fraction> and <converge_window> go with <stop> converged");
}

TEST(PlanErrors, SeedsAndProblems) {
  try {
    bench::parseSeed("12x", 100);
    ADD_FAILURE() << "no PlanError";
  } catch (const PlanError& e) {
    EXPECT_EQ(e.field(), "seed");
    EXPECT_EQ(std::string(e.what()), "seed must be an integer between 0 and 100 (got '12x')");
  }
  try {
    bench::generateProblem("np", 1, "1");
    ADD_FAILURE() << "no PlanError";
  } catch (const PlanError& e) {
    EXPECT_EQ(e.field(), "dimension");
  }
}

TEST(PlanErrors, GivenValuesAreNeverReadAsOptionNames) {
  PlanOptions o;
  o.robot = "panda";
  o.scene = "s.yaml";
  o.request = "r.yaml";
  o.motionCheck = "robot";
  const PlanError e = planError(o);
  EXPECT_EQ(e.field(), "motion_check");
  EXPECT_EQ(flags(e), "<motion_check> must be 'certified' or 'resolution' (got 'robot')");
}

TEST(PlanErrors, AnErrorAboutNoOptionIsItsMessage) {
  const PlanError e("a scene file's own error");
  EXPECT_EQ(e.field(), "");
  EXPECT_EQ(flags(e), "a scene file's own error");
}

}  // namespace
}  // namespace jitstar::testing
