// The motion-performance module's per-sample costs, as JIT* pays them through its hooks:
// the D_tanh state penalty (sigma_min of every arm's Jacobian) in the keys and the
// danger-field filter of new samples, on uniform states of the Panda, two Pandas and
// Baxter. Run on one core:
//   taskset -c 0 build-bench/benchmarks/jitstar_benchmarks --benchmark_filter='Module'
#include <benchmark/benchmark.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <memory>
#include <random>
#include <vector>

#include "jitstar/DangerField.h"
#include "jitstar/MotionPerformance.h"
#include "jitstar/Robot.h"

namespace {

using jitstar::RobotModel;

/** robot 0: Panda, 1: two Pandas, 2: Baxter. */
std::shared_ptr<const RobotModel> robot(std::int64_t index) {
  static std::vector<std::shared_ptr<const RobotModel>> cache(3);
  auto& r = cache.at(static_cast<std::size_t>(index));
  if (!r) {
    r = std::make_shared<const RobotModel>(index == 0   ? RobotModel::panda()
                                           : index == 1 ? RobotModel::twoPandas()
                                                        : RobotModel::baxter());
  }
  return r;
}

const char* robotName(std::int64_t index) {
  return index == 0 ? "panda" : index == 1 ? "two-pandas" : "baxter";
}

/** 1,024 uniform states within the joint limits, as OMPL states of a matching space. */
struct States {
  std::shared_ptr<ompl::base::RealVectorStateSpace> space;
  std::vector<ompl::base::ScopedState<>> states;
  std::vector<Eigen::VectorXd> q;

  explicit States(const RobotModel& model) {
    const auto n = static_cast<unsigned>(model.dof());
    space = std::make_shared<ompl::base::RealVectorStateSpace>(n);
    ompl::base::RealVectorBounds bounds(n);
    for (unsigned i = 0; i < n; ++i) {
      bounds.setLow(i, model.lowerLimits()[i]);
      bounds.setHigh(i, model.upperLimits()[i]);
    }
    space->setBounds(bounds);
    std::mt19937 rng(7);
    for (int k = 0; k < 1024; ++k) {
      Eigen::VectorXd x(n);
      ompl::base::ScopedState<> s(space);
      for (unsigned i = 0; i < n; ++i) {
        x[i] =
            std::uniform_real_distribution<>(model.lowerLimits()[i], model.upperLimits()[i])(rng);
        s[i] = x[i];
      }
      q.push_back(x);
      states.push_back(s);
    }
  }
};

void BM_ModuleSigmaMin(benchmark::State& state) {
  const auto model = robot(state.range(0));
  const States s(*model);
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& q = s.q[k++ & 1023];
    for (std::size_t arm = 0; arm < model->numArms(); ++arm) {
      benchmark::DoNotOptimize(model->sigmaMin(arm, q));
    }
  }
  state.SetLabel(robotName(state.range(0)));
}
BENCHMARK(BM_ModuleSigmaMin)->ArgName("robot")->DenseRange(0, 2);

/** One of the planner's hooks, built by make(model, space), on the uniform states. */
template <typename Make>
void runHook(benchmark::State& state, Make make) {
  const auto model = robot(state.range(0));
  const States s(*model);
  const auto hook = make(model, s.space);
  std::size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(hook(s.states[k++ & 1023].get()));
  state.SetLabel(robotName(state.range(0)));
}

void BM_ModulePenaltyHook(benchmark::State& state) {
  runHook(state, [](const auto& model, const auto& space) {
    return jitstar::makeManipulabilityPenalty(model, space, {});
  });
}
BENCHMARK(BM_ModulePenaltyHook)->ArgName("robot")->DenseRange(0, 2);

void BM_ModuleDangerFilterHook(benchmark::State& state) {
  runHook(state, [](const auto& model, const auto& space) {
    return jitstar::makeDangerFieldFilter(model, space, {});
  });
}
BENCHMARK(BM_ModuleDangerFilterHook)->ArgName("robot")->DenseRange(0, 2);

}  // namespace
