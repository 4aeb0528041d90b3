// Robot planning performance on the MotionBenchMaker Panda families (scene and request
// 0001 of each): the cost of one state check and of one 0.3 rad motion check, JIT*'s
// planning throughput (state checks and samples per second of planning), and how JIT*'s
// time to first solution grows from 7 to 14 DOF. For the last, the 14-DOF problem is two
// copies of a 7-DOF box problem side by side: two Pandas 4 m apart, each with its own copy
// of the scene in its base frame and the same start and goal, so the only change is the
// dimension (and the doubled scene). Run on one core:
//   taskset -c 0 build-bench/benchmarks/jitstar_benchmarks --benchmark_filter='Family|Dof'
#include <benchmark/benchmark.h>
#include <ompl/base/ScopedState.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

#include "jitstar/Bench.h"
#include "jitstar/MotionRequest.h"
#include "jitstar/Robot.h"
#include "jitstar/RobotProblem.h"
#include "jitstar/RobotRun.h"
#include "jitstar/Scene.h"

namespace {

using jitstar::RobotModel;

const std::vector<std::string> kFamilies = {
    "bookshelf_small", "bookshelf_tall",  "bookshelf_thin", "box", "cage",
    "table_pick",      "table_under_pick"};

std::string familyFile(const std::string& family, const std::string& file) {
  return RobotModel::dataDirectory() + "/mbm/panda/" + family + "/" + file;
}

struct Family {
  RobotModel robot{RobotModel::panda()};
  jitstar::Scene scene;
  jitstar::RobotProblem problem;
};

const Family& family(std::size_t index) {
  static std::vector<std::unique_ptr<Family>> cache(kFamilies.size());
  auto& f = cache.at(index);
  if (!f) {
    f = std::make_unique<Family>();
    f->scene = jitstar::loadScene(familyFile(kFamilies[index], "scene0001.yaml"));
    const auto query = jitstar::resolveRequest(
        f->robot, jitstar::loadRequest(familyFile(kFamilies[index], "request0001.yaml")));
    f->problem = jitstar::makeRobotProblem(f->robot, f->scene, query);
  }
  return *f;
}

Eigen::VectorXd uniform(const RobotModel& robot, std::mt19937& rng) {
  Eigen::VectorXd q(static_cast<Eigen::Index>(robot.dof()));
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    q[i] =
        std::uniform_real_distribution<double>(robot.lowerLimits()[i], robot.upperLimits()[i])(rng);
  }
  return q;
}

void BM_FamilyStateCheck(benchmark::State& state) {
  const Family& f = family(static_cast<std::size_t>(state.range(0)));
  std::mt19937 rng(1);
  std::vector<Eigen::VectorXd> qs;
  for (int i = 0; i < 1024; ++i) qs.push_back(uniform(f.robot, rng));
  std::size_t i = 0, hits = 0;
  for (auto _ : state) {
    const bool c = f.problem.checker->inCollision(qs[i++ & 1023].data());
    hits += c;
    benchmark::DoNotOptimize(c);
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(kFamilies[static_cast<std::size_t>(state.range(0))]);
  state.counters["collision_fraction"] =
      static_cast<double>(hits) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_FamilyStateCheck)->DenseRange(0, 6);

/** Motions of 0.3 rad (10 steps at 0.03 rad) from collision-free states. */
void BM_FamilyMotionCheck(benchmark::State& state) {
  const Family& f = family(static_cast<std::size_t>(state.range(0)));
  const auto& si = f.problem.si;
  std::mt19937 rng(2);
  std::vector<ompl::base::ScopedState<>> a, b;
  while (a.size() < 1024) {
    const Eigen::VectorXd q = uniform(f.robot, rng);
    if (f.problem.checker->inCollision(q)) continue;
    const Eigen::VectorXd dir =
        Eigen::VectorXd::NullaryExpr(q.size(), [&] { return std::normal_distribution<>()(rng); });
    const Eigen::VectorXd end = (q + 0.3 * dir.normalized())
                                    .cwiseMax(f.robot.lowerLimits())
                                    .cwiseMin(f.robot.upperLimits());
    a.emplace_back(si);
    b.emplace_back(si);
    for (unsigned d = 0; d < f.robot.dof(); ++d) {
      a.back()[d] = q[d];
      b.back()[d] = end[d];
    }
  }
  std::size_t i = 0, valid = 0;
  for (auto _ : state) {
    const std::size_t k = i++ & 1023;
    const bool ok = si->checkMotion(a[k].get(), b[k].get());
    valid += ok;
    benchmark::DoNotOptimize(ok);
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(kFamilies[static_cast<std::size_t>(state.range(0))]);
  state.counters["valid_fraction"] =
      static_cast<double>(valid) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_FamilyMotionCheck)->DenseRange(0, 6);

/** One 1 s JIT* run per iteration on problem 0001 of the family, a new seed each. */
void BM_FamilyPlanning(benchmark::State& state) {
  const auto index = static_cast<std::size_t>(state.range(0));
  jitstar::bench::BenchConfig config;
  config.problems = {"mbm:panda/" + kFamilies[index]};
  config.planners = {"JITstar"};
  config.runs = 1;
  config.time = 1.0;
  const auto problem = jitstar::bench::resolveProblems(config).at(0);
  double checks = 0.0, samples = 0.0, seconds = 0.0, solved = 0.0, tInit = 0.0;
  std::uint32_t seed = 1;
  for (auto _ : state) {
    const jitstar::bench::Instance instance = problem.make(0);
    jitstar::bench::RunRequest request;
    request.planner = "JITstar";
    request.seed = seed++;
    request.timeLimit = 1.0;
    const auto r = jitstar::bench::runPlanner(instance, request);
    checks += static_cast<double>(r.stateChecks.value_or(0));
    samples += static_cast<double>(r.samples.value_or(0));
    seconds += r.elapsed;
    if (r.exact && r.initialTime) {
      solved += 1.0;
      tInit += *r.initialTime;
    }
  }
  state.SetLabel(kFamilies[index]);
  state.counters["state_checks_per_s"] = checks / seconds;
  state.counters["samples_per_s"] = samples / seconds;
  state.counters["success"] = solved / static_cast<double>(state.iterations());
  state.counters["t_init_mean_s"] = solved > 0.0 ? tInit / solved : -1.0;
}
BENCHMARK(BM_FamilyPlanning)->DenseRange(0, 6)->Iterations(5)->Unit(benchmark::kSecond);

/** The box problem k (1-based) for one Panda, or for two Pandas each solving it. */
jitstar::RobotProblem boxProblem(int problem, bool twoArms, RobotModel& robot,
                                 jitstar::Scene& scene) {
  char name[32];
  std::snprintf(name, sizeof(name), "%04d.yaml", problem);
  RobotModel panda = RobotModel::panda();
  const jitstar::Scene single = jitstar::loadScene(familyFile("box", std::string("scene") + name));
  const auto query = jitstar::resolveRequest(
      panda, jitstar::loadRequest(familyFile("box", std::string("request") + name)));
  if (!twoArms) {
    robot = panda;
    scene = single;
    return jitstar::makeRobotProblem(robot, scene, query);
  }
  Eigen::Isometry3d left = Eigen::Isometry3d::Identity();
  left.translation().x() = -2.0;
  Eigen::Isometry3d right = Eigen::Isometry3d::Identity();
  right.translation().x() = 2.0;
  robot = RobotModel::combine({panda, panda}, {left, right}, {"left_", "right_"});
  scene.primitives.clear();
  for (const auto& base : {left, right}) {
    for (auto p : single.primitives) {
      p.pose = base * p.pose;
      scene.primitives.push_back(p);
    }
  }
  jitstar::RobotQuery doubled;
  doubled.start.resize(14);
  doubled.goal.resize(14);
  doubled.start << query.start, query.start;
  doubled.goal << query.goal, query.goal;
  return jitstar::makeRobotProblem(robot, scene, doubled);
}

const std::vector<std::string> kScalingPlanners = {"JITstar", "JITstar-noMP", "RRTConnect"};

/** Time to first solution on box problems 1..5 (one per iteration, seed = problem), 7 DOF
 *  (one Panda) against 14 DOF (two Pandas, each the same problem); 10 s budget. Second
 *  argument: the planner (kScalingPlanners). */
void BM_DofScaling(benchmark::State& state) {
  const bool twoArms = state.range(0) == 14;
  const std::string& planner = kScalingPlanners.at(static_cast<std::size_t>(state.range(1)));
  double solved = 0.0, tInit = 0.0, checks = 0.0;
  std::vector<double> times;
  int problem = 1;
  for (auto _ : state) {
    RobotModel robot;
    jitstar::Scene scene;
    const jitstar::RobotProblem p = boxProblem(problem, twoArms, robot, scene);
    jitstar::bench::RunRequest request;
    request.planner = planner;
    request.seed = static_cast<std::uint32_t>(problem);
    request.timeLimit = 10.0;
    // As in campaigns: JIT* with the motion-performance module, JITstar-noMP without.
    jitstar::bench::addRobotMotionPerformance(request, std::make_shared<RobotModel>(robot),
                                              p.checker, p.motionCheck);
    const auto checker = p.checker;
    const auto query = p.query;
    const auto check = p.motionCheck;
    const auto r = jitstar::bench::runPlanner(p.si, p.pdef, request, [&](const auto& path) {
      const auto c = jitstar::validateRobotPath(*checker, query, path, check);
      return c.valid ? std::string() : c.reason;
    });
    if (r.exact && r.initialTime) {
      solved += 1.0;
      tInit += *r.initialTime;
      times.push_back(*r.initialTime);
    }
    checks += static_cast<double>(r.stateChecks.value_or(0));
    ++problem;
  }
  std::sort(times.begin(), times.end());
  state.SetLabel(planner);
  state.counters["dof"] = twoArms ? 14 : 7;
  state.counters["success"] = solved / static_cast<double>(state.iterations());
  state.counters["t_init_mean_s"] = solved > 0.0 ? tInit / solved : -1.0;
  state.counters["t_init_median_s"] = times.empty() ? -1.0 : times[times.size() / 2];
  state.counters["state_checks_per_run"] = checks / static_cast<double>(state.iterations());
}
BENCHMARK(BM_DofScaling)
    ->ArgsProduct({{7, 14}, {0, 1, 2}})
    ->Iterations(5)
    ->Unit(benchmark::kSecond);

}  // namespace
