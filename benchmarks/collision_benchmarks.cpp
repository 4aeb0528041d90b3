// Micro-benchmarks of the robot collision checker: one Panda state in MotionBenchMaker's
// bookshelf_tall scene 0001 (15 primitives), random and collision-free states, motion
// checks of short segments, and Baxter (14 DOF). Run on one core:
//   taskset -c 0 build/benchmarks/jitstar_benchmarks --benchmark_filter='Panda|Baxter'
#include <benchmark/benchmark.h>
#include <ompl/base/ScopedState.h>

#include <random>

#include "jitstar/Robot.h"
#include "jitstar/Scene.h"

namespace {

struct Setup {
  jitstar::RobotModel robot;
  jitstar::Scene scene;
  std::unique_ptr<jitstar::CollisionChecker> checker;
};

Setup load(jitstar::RobotModel robot, const std::string& scene) {
  Setup s{std::move(robot), jitstar::loadScene(jitstar::RobotModel::dataDirectory() + scene), {}};
  s.checker = std::make_unique<jitstar::CollisionChecker>(s.robot, s.scene);
  return s;
}

/** 1024 states uniform within the joint limits; only collision-free ones if asked. */
std::vector<Eigen::VectorXd> states(const Setup& s, bool freeOnly, std::uint32_t seed = 1) {
  std::mt19937 rng(seed);
  std::vector<Eigen::VectorXd> out;
  while (out.size() < 1024) {
    Eigen::VectorXd q(static_cast<Eigen::Index>(s.robot.dof()));
    for (Eigen::Index i = 0; i < q.size(); ++i) {
      q[i] = std::uniform_real_distribution<double>(s.robot.lowerLimits()[i],
                                                    s.robot.upperLimits()[i])(rng);
    }
    if (!freeOnly || !s.checker->inCollision(q)) out.push_back(q);
  }
  return out;
}

void stateChecks(benchmark::State& state, const Setup& s, bool freeOnly) {
  const auto qs = states(s, freeOnly);
  std::size_t i = 0, hits = 0;
  for (auto _ : state) {
    const bool c = s.checker->inCollision(qs[i++ & 1023].data());
    hits += c;
    benchmark::DoNotOptimize(c);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["collision_fraction"] =
      static_cast<double>(hits) / static_cast<double>(state.iterations());
}

void BM_PandaStateCheck(benchmark::State& state) {
  static const Setup s =
      load(jitstar::RobotModel::panda(), "/mbm/panda/bookshelf_tall/scene0001.yaml");
  stateChecks(state, s, state.range(0) != 0);
}
BENCHMARK(BM_PandaStateCheck)->ArgName("free_only")->Arg(0)->Arg(1);

void BM_BaxterStateCheck(benchmark::State& state) {
  static const Setup s = load(jitstar::RobotModel::baxter(),
                              "/mbm/baxter/bookshelf_tall_both_arms_easy/scene0001.yaml");
  stateChecks(state, s, state.range(0) != 0);
}
BENCHMARK(BM_BaxterStateCheck)->ArgName("free_only")->Arg(0)->Arg(1);

/** Motions of length 0.3 rad from a free state at resolution 0.03 (10 steps each). */
void BM_PandaMotionCheck(benchmark::State& state) {
  static const Setup s =
      load(jitstar::RobotModel::panda(), "/mbm/panda/bookshelf_tall/scene0001.yaml");
  jitstar::RobotQuery query{states(s, true)[0], states(s, true)[1]};
  const auto problem = jitstar::makeRobotProblem(s.robot, s.scene, query, 0.03);
  const auto starts = states(s, true, 2);
  std::mt19937 rng(3);
  std::vector<ompl::base::ScopedState<>> a, b;
  for (const auto& q : starts) {
    Eigen::VectorXd dir =
        Eigen::VectorXd::NullaryExpr(7, [&] { return std::normal_distribution<double>()(rng); });
    const Eigen::VectorXd end = (q + 0.3 * dir.normalized())
                                    .cwiseMax(s.robot.lowerLimits())
                                    .cwiseMin(s.robot.upperLimits());
    a.emplace_back(problem.si);
    b.emplace_back(problem.si);
    for (unsigned d = 0; d < 7; ++d) {
      a.back()[d] = q[d];
      b.back()[d] = end[d];
    }
  }
  std::size_t i = 0, valid = 0;
  for (auto _ : state) {
    const std::size_t k = i++ & 1023;
    const bool ok = problem.si->checkMotion(a[k].get(), b[k].get());
    valid += ok;
    benchmark::DoNotOptimize(ok);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["valid_fraction"] =
      static_cast<double>(valid) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_PandaMotionCheck);

}  // namespace
