// Benchmark campaign budgets beyond what OMPL's clock can count down are bad input.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "jitstar/Bench.h"

namespace jitstar::bench {
namespace {

void expectRejected(const nlohmann::json& j, const std::string& needle) {
  const BenchConfig config = configFromJson(j);
  try {
    resolveProblems(config);
    ADD_FAILURE() << "accepted: " << j.dump();
  } catch (const BenchError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

TEST(BenchLimits, TimeAndWarmUpBeyondOmplsClockAreRejected) {
  const nlohmann::json base = {{"problems", {"np4"}}, {"planners", {"JITstar"}}, {"runs", 1}};
  for (const double t : {1e7, 1e10, 1e300}) {
    SCOPED_TRACE(t);
    nlohmann::json j = base;
    j["time"] = t;
    expectRejected(j, "time budget");
    j = base;
    j["warmup_time"] = t;
    expectRejected(j, "warm-up time");
  }
  nlohmann::json longest = base;
  longest["time"] = 1e6;
  longest["warmup_time"] = 1e6;
  const auto problems = resolveProblems(configFromJson(longest));
  ASSERT_EQ(problems.size(), 1u);
  EXPECT_EQ(problems.front().timeLimit, 1e6);
}

}  // namespace
}  // namespace jitstar::bench
