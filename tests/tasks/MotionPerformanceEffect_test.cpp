// The motion-performance module's effect on the paper-style tasks, as a property of seeded
// runs with an iteration budget (no timing): over six runs, JIT* with the module finds
// paths whose median smallest sigma_min (over the arms and along the path) is higher than
// without it, on GPIT (one arm) and PWT (two arms, five stages). It is not so on every
// task: on DOPOT the same runs give a lower median (0.101 against 0.130), which the
// manipulation results report.
#include <gtest/gtest.h>

#include <algorithm>
#include <string>
#include <vector>

#include "hardening/Sanitizers.h"
#include "jitstar/Bench.h"
#include "robot/RobotData.h"

namespace jitstar::testing {
namespace {

double medianMinSigma(const std::string& spec, const std::string& planner) {
  bench::BenchConfig config;
  config.problems = {spec};
  config.planners = {planner};
  config.runs = 6;
  const bench::NamedProblem problem = bench::resolveProblems(config).at(0);
  std::vector<double> sigma;
  for (std::size_t run = 0; run < config.runs; ++run) {
    const bench::Instance instance = problem.make(run % problem.instances);
    bench::RunRequest request;
    request.planner = planner;
    request.seed = static_cast<std::uint32_t>(config.seed + run);
    request.timeLimit = 600.0;
    request.maxIterations = 2000;
    const bench::RunRecord r = bench::runPlanner(instance, request);
    EXPECT_TRUE(r.exact) << spec << " " << planner << " run " << run << ": " << r.status;
    if (!r.exact) continue;  // the path re-validated: runPlanner checks it
    const auto perArm = r.metrics.at("min_sigma_min").get<std::vector<double>>();
    sigma.push_back(*std::min_element(perArm.begin(), perArm.end()));
  }
  if (sigma.empty()) return 0.0;
  std::sort(sigma.begin(), sigma.end());
  return 0.5 * (sigma[(sigma.size() - 1) / 2] + sigma[sigma.size() / 2]);
}

TEST(MotionPerformanceEffect, RaisesTheMedianMinSigmaOnGpitAndPwt) {
  // A property of the planner's choices, not of memory safety (RobotBench and
  // CliRobotPlan run the same code under the sanitizers): 4.5 s in a Release build,
  // 3.5 minutes under ASan. It held in both when measured.
  if (kUnderSanitizer) GTEST_SKIP() << "statistical planner property; slow under sanitizers";
  for (const std::string& spec :
       {"panda:" + repoData("tasks/gpit"), "two-pandas:" + repoData("tasks/pwt")}) {
    SCOPED_TRACE(spec);
    const double with = medianMinSigma(spec, "JITstar");
    const double without = medianMinSigma(spec, "JITstar-noMP");
    EXPECT_GT(with, without);
  }
}

}  // namespace
}  // namespace jitstar::testing
