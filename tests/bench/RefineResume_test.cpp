// A run with a refinement step (a robot's null-space refinement) reserves a share of the
// budget for it; refinement is anytime and mostly needs a small part of that share, so
// the search resumes in the time left, and a better solution is refined in place of the
// first. A refinement that uses its whole share leaves no time and no resumed search.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "jitstar/Bench.h"
#include "jitstar/JITstar.h"
#include "jitstar/Problem.h"

namespace jitstar::bench {
namespace {

double length(const RunRequest::Path& path) {
  double sum = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i) {
    double d = 0.0;
    for (std::size_t k = 0; k < path[i].size(); ++k)
      d += (path[i][k] - path[i - 1][k]) * (path[i][k] - path[i - 1][k]);
    sum += std::sqrt(d);
  }
  return sum;
}

struct Call {
  double cost;
  std::size_t waypoints;
  std::uint64_t iterations;  ///< the planner's, when refinement was called
};

struct Probe {
  const ompl::base::Planner* planner{nullptr};
  std::vector<Call> calls;
  std::uint64_t finalIterations{0};
  std::uint64_t iterations() const {
    return dynamic_cast<const JITstar&>(*planner).statistics().iterations;
  }
};

RunRequest request(Probe& probe, bool useWholeShare) {
  RunRequest r;
  r.planner = "JITstar";
  r.seed = 3;
  r.timeLimit = 2.0;  // a first solution well within the first second, also under the sanitizers
  r.refineShare = 0.5;
  r.configure = [&probe](ompl::base::Planner& p) { probe.planner = &p; };
  r.inspect = [&probe](const ompl::base::Planner&) { probe.finalIterations = probe.iterations(); };
  // Marks its output (the midpoint of the first segment added: the same cost, one more
  // waypoint), so that the reported path shows which input it came from.
  r.refine = [&probe, useWholeShare](const RunRequest::Path& path,
                                     const std::function<bool()>& stop) {
    probe.calls.push_back({length(path), path.size(), probe.iterations()});
    while (useWholeShare && !stop()) {
    }
    RunRequest::Path out = path;
    std::vector<double> mid(path[0].size());
    for (std::size_t k = 0; k < mid.size(); ++k) mid[k] = 0.5 * (path[0][k] + path[1][k]);
    out.insert(out.begin() + 1, mid);
    return out;
  };
  return r;
}

/** A run on RR R^4 (seed 1) in 2 s, half of it kept for refinement. */
RunRecord run(Probe& probe, bool useWholeShare) {
  return runPlanner(makeRandomRectangles(4, 1), request(probe, useWholeShare));
}

TEST(RefineResume, TheSearchResumesInTheTimeRefinementLeavesAndABetterPathIsRefined) {
  Probe probe;
  const RunRecord r = run(probe, false);
  ASSERT_TRUE(r.exact) << r.status;
  ASSERT_GE(probe.calls.size(), 1u);
  ASSERT_LE(probe.calls.size(), 2u);
  // The search went on after the first refinement.
  EXPECT_GT(probe.finalIterations, probe.calls[0].iterations);
  const Call& last = probe.calls.back();
  if (probe.calls.size() == 2) {
    EXPECT_LT(last.cost, probe.calls[0].cost);
  }
  // The reported path is the refinement of the last input, and its costs say so.
  EXPECT_EQ(r.path.size(), last.waypoints + 1);
  ASSERT_TRUE(r.unrefinedCost && r.finalCost);
  EXPECT_NEAR(*r.unrefinedCost, last.cost, 1e-9 * last.cost);
  EXPECT_NEAR(*r.finalCost, last.cost, 1e-9 * last.cost);
  EXPECT_LE(*r.finalCost, probe.calls[0].cost);
}

TEST(RefineResume, ARefinementThatUsesItsWholeShareLeavesNoResumedSearch) {
  Probe probe;
  const RunRecord r = run(probe, true);
  ASSERT_TRUE(r.exact) << r.status;
  ASSERT_EQ(probe.calls.size(), 1u);
  EXPECT_EQ(probe.finalIterations, probe.calls[0].iterations);
  EXPECT_EQ(r.path.size(), probe.calls[0].waypoints + 1);
}

}  // namespace
}  // namespace jitstar::bench
