// The planner registry used by the CLI and the benchmarks.
#include "jitstar/Planners.h"

#include <gtest/gtest.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "jitstar/JITstar.h"
#include "jitstar/Problem.h"

namespace jitstar {
namespace {

namespace og = ompl::geometric;

ompl::base::SpaceInformationPtr space(std::size_t n) { return makeSetup(makeNarrowPassage(n)).si; }

TEST(Planners, NamesIncludeJitVariantsAndBaselines) {
  const auto names = plannerNames();
  for (const char* name :
       {"JITstar", "JITstar-noJIT", "JITstar-edge", "JITstar-sample", "RRTConnect", "RRTsharp",
        "InformedRRTstar", "BITstar", "ABITstar", "AITstar"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), name), names.end()) << name;
  }
  EXPECT_EQ(names.front(), "JITstar");
}

TEST(Planners, EveryNameMakesAPlanner) {
  const auto si = space(4);
  for (const auto& name : plannerNames()) {
    const auto planner = makePlanner(name, si);
    ASSERT_TRUE(planner) << name;
    EXPECT_FALSE(planner->getName().empty());
    if (name.rfind("JITstar", 0) == 0) {
      EXPECT_EQ(planner->getName(), name);
    }
    EXPECT_EQ(planner->getSpaceInformation(), si);
  }
  // OMPL's own names for its planners (k-nearest BIT* is "kBITstar" in OMPL).
  EXPECT_EQ(makePlanner("BITstar", si)->getName(), "kBITstar");
  EXPECT_EQ(makePlanner("ABITstar", si)->getName(), "kABITstar");
}

TEST(Planners, UnknownNameListsTheValidOnes) {
  try {
    makePlanner("RRTstarstar", space(4));
    FAIL() << "expected std::invalid_argument";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("RRTstarstar"), std::string::npos) << what;
    for (const auto& name : plannerNames()) {
      EXPECT_NE(what.find(name), std::string::npos) << what;
    }
  }
}

TEST(Planners, JitVariantsSwitchTheModules) {
  const auto si = space(4);
  struct Case {
    const char* name;
    bool edge, sample;
  };
  for (const Case& c : {Case{"JITstar", true, true}, Case{"JITstar-noJIT", false, false},
                        Case{"JITstar-edge", true, false}, Case{"JITstar-sample", false, true}}) {
    const auto planner = std::dynamic_pointer_cast<JITstar>(makePlanner(c.name, si, 17));
    ASSERT_TRUE(planner) << c.name;
    EXPECT_EQ(planner->getUseJitEdge(), c.edge) << c.name;
    EXPECT_EQ(planner->getUseJitSample(), c.sample) << c.name;
    EXPECT_EQ(planner->getSeed(), 17u) << c.name;
  }
  const auto unseeded = std::dynamic_pointer_cast<JITstar>(makePlanner("JITstar", si, 0));
  ASSERT_TRUE(unseeded);
  EXPECT_EQ(unseeded->getSeed(), 0u);
}

TEST(Planners, ShortcutVariantsSetTheirAttempts) {
  const auto si = space(4);
  const auto attempts = [&](const char* name) {
    const auto planner = std::dynamic_pointer_cast<JITstar>(makePlanner(name, si));
    return planner ? planner->getShortcutAttempts() : 12345u;
  };
  EXPECT_EQ(attempts("JITstar"), 1000u);
  EXPECT_EQ(attempts("JITstar-fewShortcuts"), 100u);
  EXPECT_EQ(attempts("JITstar-noShortcut"), 0u);
  EXPECT_EQ(attempts("JITstar-paper"), 0u);
  EXPECT_EQ(attempts("JITstar-noPartial"), 1000u);
}

TEST(Planners, RrtRangesFollowPdtAndInterpolate) {
  auto range = [](std::size_t n) {
    return std::dynamic_pointer_cast<og::RRTConnect>(makePlanner("RRTConnect", space(n)))
        ->getRange();
  };
  EXPECT_NEAR(range(4), 0.5, 1e-12);
  EXPECT_NEAR(range(8), 1.25, 1e-12);
  EXPECT_NEAR(range(16), 3.0, 1e-12);
  EXPECT_NEAR(range(2), 0.2, 1e-12);
  EXPECT_GT(range(6), 0.5);
  EXPECT_LT(range(6), 1.25);
  EXPECT_GT(range(12), 1.25);
  EXPECT_LT(range(12), 3.0);
  EXPECT_NEAR(range(32), std::sqrt(32.0), 1e-12);  // capped at the space's extent

  const auto si = space(8);
  EXPECT_NEAR(std::dynamic_pointer_cast<og::RRTsharp>(makePlanner("RRTsharp", si))->getRange(),
              1.25, 1e-12);
  EXPECT_NEAR(std::dynamic_pointer_cast<og::InformedRRTstar>(makePlanner("InformedRRTstar", si))
                  ->getRange(),
              1.25, 1e-12);
}

TEST(Planners, BaselinesHavePdtParameters) {
  const auto si = space(4);
  const auto rrtSharp = std::dynamic_pointer_cast<og::RRTsharp>(makePlanner("RRTsharp", si));
  ASSERT_TRUE(rrtSharp);
  EXPECT_DOUBLE_EQ(rrtSharp->getGoalBias(), 0.05);
  EXPECT_TRUE(rrtSharp->getSampleRejection());

  const auto irrt =
      std::dynamic_pointer_cast<og::InformedRRTstar>(makePlanner("InformedRRTstar", si));
  ASSERT_TRUE(irrt);
  EXPECT_DOUBLE_EQ(irrt->getGoalBias(), 0.05);
  EXPECT_DOUBLE_EQ(irrt->getRewireFactor(), 1.001);
  EXPECT_FALSE(irrt->getKNearest());

  for (const char* name : {"BITstar", "ABITstar"}) {
    const auto bit = std::dynamic_pointer_cast<og::BITstar>(makePlanner(name, si));
    ASSERT_TRUE(bit) << name;
    EXPECT_TRUE(bit->getUseKNearest());
    EXPECT_DOUBLE_EQ(bit->getRewireFactor(), 1.001);
    EXPECT_EQ(bit->getSamplesPerBatch(), 100u);
    EXPECT_TRUE(bit->getPruning());
  }
  const auto abit = std::dynamic_pointer_cast<og::ABITstar>(makePlanner("ABITstar", si));
  ASSERT_TRUE(abit);
  EXPECT_DOUBLE_EQ(abit->getInitialInflationFactor(), 1e6);
  EXPECT_DOUBLE_EQ(abit->getInflationScalingParameter(), 10.0);
  EXPECT_DOUBLE_EQ(abit->getTruncationScalingParameter(), 5.0);

  const auto ait = std::dynamic_pointer_cast<og::AITstar>(makePlanner("AITstar", si));
  ASSERT_TRUE(ait);
  EXPECT_EQ(ait->getBatchSize(), 100u);
  EXPECT_DOUBLE_EQ(ait->getRewireFactor(), 1.001);
  EXPECT_TRUE(ait->getUseKNearest());
  EXPECT_TRUE(ait->isPruningEnabled());
}

TEST(Planners, EveryParameterHasASpecAndItsDefaultIsValid) {
  const auto si = space(4);
  for (const auto& name : plannerNames()) {
    const auto planner = makePlanner(name, si);
    const auto specs = plannerParamSpecs(*planner);
    std::vector<std::string> declared, specified;
    planner->params().getParamNames(declared);
    for (const auto& s : specs) specified.push_back(s.name);
    EXPECT_EQ(specified, declared) << name;
    for (const auto& s : specs) {
      const std::string value = planner->params().getParam(s.name)->getValue();
      EXPECT_NO_THROW(canonicalParamValue(s, value)) << name << " " << s.name << "=" << value;
    }
  }
}

TEST(Planners, OmplParametersTakeTheirTypesAndRanges) {
  const auto spec = [](const std::string& planner, const std::string& param) {
    for (const auto& s : plannerParamSpecs(*makePlanner(planner, space(2))))
      if (s.name == param) return describeParamRange(s);
    return std::string("none");
  };
  // OMPL's suggestions where they are the valid values.
  EXPECT_EQ(spec("RRTsharp", "rejection_variant"), "an integer in [0, 3]");
  EXPECT_EQ(spec("RRTsharp", "rejection_variant_alpha"), "a number in [0, 1]");
  EXPECT_EQ(spec("BITstar", "use_k_nearest"), "0, 1, true or false");
  // Ours where a suggestion is narrower than values in use (range 0:10000, AIT*'s
  // samples_per_batch 1:1000, rewire_factor 1:2).
  EXPECT_EQ(spec("RRTConnect", "range"), "a number in [0, inf); 0: automatic");
  EXPECT_EQ(spec("AITstar", "samples_per_batch"), "an integer in [1, 9223372036854775807]");
  EXPECT_EQ(spec("BITstar", "samples_per_batch"), "an integer in [1, 4294967295]");
  EXPECT_EQ(spec("InformedRRTstar", "rewire_factor"), "a number in (0, inf)");
  EXPECT_EQ(spec("InformedRRTstar", "goal_bias"), "a number in [0, 1]");
  EXPECT_EQ(spec("ABITstar", "initial_inflation_factor"), "a number in [1, inf)");
}

}  // namespace
}  // namespace jitstar
