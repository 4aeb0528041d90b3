// Micro-benchmarks of the robot collision checker: one Panda state in MotionBenchMaker's
// bookshelf_tall scene 0001 (15 primitives), random and collision-free states, motion
// checks of short segments, and Baxter (14 DOF). Run on one core:
//   taskset -c 0 build/benchmarks/jitstar_benchmarks --benchmark_filter='Panda|Baxter'
// Scalar against SIMD lanes (lanes 1: 4 double lanes; lanes 2: the AVX2 float filter with
// the scalar checker deciding what it cannot clear, where the CPU has AVX2), per state and
// per 0.3 rad motion, for the Panda, two Pandas and Baxter in one run (read the CPU time;
// items are states or motions):
//   taskset -c 0 build/benchmarks/jitstar_benchmarks --benchmark_filter='Lanes|Rake'
// Certified against resolution motion checks (Panda, Baxter; free space and a scene):
//   taskset -c 0 build/benchmarks/jitstar_benchmarks --benchmark_filter=MotionCheckMode
#include <benchmark/benchmark.h>
#include <ompl/base/ScopedState.h>

#include <random>

#include "collision/FloatLanes.h"
#include "jitstar/CollisionChecker.h"
#include "jitstar/MotionRequest.h"
#include "jitstar/OmplCheckers.h"
#include "jitstar/Robot.h"
#include "jitstar/RobotProblem.h"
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
  jitstar::MotionCheck check;
  check.mode = jitstar::MotionCheckMode::Resolution;
  const auto problem = jitstar::makeRobotProblem(s.robot, s.scene, query, check);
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

/** The robots of the scalar-vs-lanes comparisons: Panda (bookshelf_tall 0001), two
 *  Pandas (the PWT task scene), Baxter (bookshelf_tall_both_arms_easy 0001). */
const Setup& robotSetup(std::int64_t index) {
  static const Setup panda =
      load(jitstar::RobotModel::panda(), "/mbm/panda/bookshelf_tall/scene0001.yaml");
  static const Setup baxter = load(jitstar::RobotModel::baxter(),
                                   "/mbm/baxter/bookshelf_tall_both_arms_easy/scene0001.yaml");
  static const Setup twoPandas = [] {
    Setup s{jitstar::RobotModel::twoPandas(0.8),
            jitstar::loadScene(JITSTAR_REPO_DATA_DIR "/tasks/pwt/scene.yaml"),
            {}};
    s.checker = std::make_unique<jitstar::CollisionChecker>(s.robot, s.scene);
    return s;
  }();
  return index == 0 ? panda : index == 1 ? twoPandas : baxter;
}
const char* kRobotNames[] = {"panda", "two-pandas", "baxter"};

/** Selects the lanes of a variant (1: 4 double lanes, 2: AVX2) for one benchmark; skips
 *  the AVX2 variant where the CPU lacks it. Restores the setting before it at the end. */
struct LaneVariant {
  explicit LaneVariant(benchmark::State& state, std::int64_t variant) {
    if (variant == 2 && !jitstar::collision::avx2Supported()) {
      state.SkipWithError("this CPU has no AVX2 and FMA");
      skipped = true;
    }
    jitstar::collision::setAvx2Lanes(variant == 2);
  }
  ~LaneVariant() { jitstar::collision::setAvx2Lanes(was); }
  bool was{jitstar::collision::avx2LanesActive()};
  bool skipped{false};
};
const char* kLaneNames[] = {" scalar", " lanes4", " avx2"};

/** Per-state cost: inCollision one state at a time (lanes 0) or anyInCollision on groups
 *  of laneWidth() states (lanes 1: 4 double lanes, 2: AVX2, 8 lanes); free states only,
 *  so that no group stops early. */
void BM_StateCheckLanes(benchmark::State& state) {
  const Setup& s = robotSetup(state.range(0));
  const bool lanes = state.range(1) != 0;
  const LaneVariant variant(state, state.range(1));
  if (variant.skipped) return;
  const auto qs = states(s, true);
  const std::size_t n = s.robot.dof(), w = jitstar::CollisionChecker::laneWidth();
  std::vector<double> packed;
  for (const auto& q : qs) packed.insert(packed.end(), q.data(), q.data() + n);
  std::size_t i = 0;
  for (auto _ : state) {
    if (lanes) {
      const bool c = s.checker->anyInCollision(packed.data() + (i & 1023) * n, w);
      benchmark::DoNotOptimize(c);
      i += w;
    } else {
      for (std::size_t l = 0; l < w; ++l, ++i) {
        const bool c = s.checker->inCollision(packed.data() + (i & 1023) * n);
        benchmark::DoNotOptimize(c);
      }
    }
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * w));
  state.SetLabel(std::string(kRobotNames[state.range(0)]) + kLaneNames[state.range(1)]);
}
BENCHMARK(BM_StateCheckLanes)->ArgNames({"robot", "lanes"})->ArgsProduct({{0, 1, 2}, {0, 1, 2}});

/** Per-state cost of validMany (lanes 1: without AVX2, state by state; 2: the AVX2 float
 *  filter, 8 states at a time) on 10,000 uniform states (colliding ones too), against
 *  isValid one state at a time (lanes 0): the Python module's Scene.valid(robot, Q). */
void BM_ValidMany(benchmark::State& state) {
  const Setup& s = robotSetup(state.range(0));
  const LaneVariant variant(state, state.range(1));
  if (variant.skipped) return;
  const std::size_t n = s.robot.dof(), count = 10000;
  std::vector<double> packed;
  for (std::uint32_t seed = 1; packed.size() < count * n; ++seed) {
    for (const auto& q : states(s, false, seed))
      packed.insert(packed.end(), q.data(), q.data() + n);
  }
  packed.resize(count * n);
  std::unique_ptr<bool[]> out(new bool[count]);
  for (auto _ : state) {
    if (state.range(1) == 0) {
      for (std::size_t k = 0; k < count; ++k) out[k] = s.checker->isValid(packed.data() + k * n);
    } else {
      s.checker->validMany(packed.data(), count, out.get());
    }
    benchmark::DoNotOptimize(out.get());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * count));
  state.SetLabel(std::string(kRobotNames[state.range(0)]) + kLaneNames[state.range(1)]);
}
BENCHMARK(BM_ValidMany)->ArgNames({"robot", "lanes"})->ArgsProduct({{0, 1, 2}, {0, 1, 2}});

/** 0.3 rad motions (10 steps at 0.03 rad) from free states, the scalar validator (rake 0)
 *  against the rake (rake 1: 4 double lanes, 2: AVX2, 8 lanes) on the same 1024 motions. */
void BM_MotionCheckRake(benchmark::State& state) {
  const Setup& s = robotSetup(state.range(0));
  const LaneVariant variant(state, state.range(1));
  if (variant.skipped) return;
  const auto order =
      state.range(1) != 0 ? jitstar::MotionCheckOrder::Rake : jitstar::MotionCheckOrder::Scalar;
  const auto free = states(s, true);
  jitstar::RobotQuery query{free[0], free[1]};
  const auto problem = jitstar::makeRobotProblem(s.robot, s.scene, query, 0.03);
  jitstar::RobotMotionValidator validator(problem.si, problem.checker, 0.03, order);
  const auto starts = states(s, true, 2);
  const auto dof = static_cast<Eigen::Index>(s.robot.dof());
  std::mt19937 rng(3);
  std::vector<ompl::base::ScopedState<>> a, b;
  for (const auto& q : starts) {
    Eigen::VectorXd dir =
        Eigen::VectorXd::NullaryExpr(dof, [&] { return std::normal_distribution<double>()(rng); });
    const Eigen::VectorXd end = (q + 0.3 * dir.normalized())
                                    .cwiseMax(s.robot.lowerLimits())
                                    .cwiseMin(s.robot.upperLimits());
    a.emplace_back(problem.si);
    b.emplace_back(problem.si);
    for (unsigned d = 0; d < s.robot.dof(); ++d) {
      a.back()[d] = q[d];
      b.back()[d] = end[d];
    }
  }
  std::size_t i = 0, valid = 0;
  for (auto _ : state) {
    const std::size_t k = i++ & 1023;
    const bool ok = validator.checkMotion(a[k].get(), b[k].get());
    valid += ok;
    benchmark::DoNotOptimize(ok);
  }
  state.SetItemsProcessed(state.iterations());
  state.SetLabel(std::string(kRobotNames[state.range(0)]) +
                 (state.range(1) ? std::string(" rake") + kLaneNames[state.range(1)] : " scalar"));
  state.counters["valid_fraction"] =
      static_cast<double>(valid) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_MotionCheckRake)->ArgNames({"robot", "rake"})->ArgsProduct({{0, 1, 2}, {0, 1, 2}});

/** Motions checked by the resolution rule (mode 0: 0.03 rad, the faster order on this
 *  machine) or certified (mode 1), per radian of motion (the rate "rad/s"): 1024
 *  motions of 0.3 rad between free states, in free space (scene 0: no obstacles, so
 *  that every motion is free unless the robot meets itself) or in the robot's
 *  MotionBenchMaker scene (scene 1: near contact, many motions collide). Robot 0: Panda
 *  (bookshelf_tall 0001), 1: Baxter (bookshelf_tall_both_arms_easy 0001). */
void BM_MotionCheckMode(benchmark::State& state) {
  static const Setup pandaFree{jitstar::RobotModel::panda(), jitstar::Scene{}, {}};
  static const Setup baxterFree{jitstar::RobotModel::baxter(), jitstar::Scene{}, {}};
  const bool baxter = state.range(0) == 1, inScene = state.range(2) == 1;
  const Setup& withScene = robotSetup(baxter ? 2 : 0);
  const Setup& base = inScene ? withScene : baxter ? baxterFree : pandaFree;
  const jitstar::CollisionChecker checker(base.robot, base.scene);
  jitstar::MotionCheck check;
  check.mode = state.range(1) == 1 ? jitstar::MotionCheckMode::Certified
                                   : jitstar::MotionCheckMode::Resolution;
  const auto free = states(withScene, true);  // free in the scene, so free without it too
  const auto dof = static_cast<Eigen::Index>(base.robot.dof());
  std::mt19937 rng(3);
  std::vector<Eigen::VectorXd> a, b;
  for (const auto& q : free) {
    Eigen::VectorXd dir =
        Eigen::VectorXd::NullaryExpr(dof, [&] { return std::normal_distribution<double>()(rng); });
    a.push_back(q);
    b.push_back((q + 0.3 * dir.normalized())
                    .cwiseMax(base.robot.lowerLimits())
                    .cwiseMin(base.robot.upperLimits()));
  }
  jitstar::RobotQuery query{a[0], a[1]};
  const auto problem = jitstar::makeRobotProblem(base.robot, base.scene, query, check);
  const jitstar::RobotMotionValidator validator(problem.si, problem.checker, check);
  std::vector<ompl::base::ScopedState<>> sa, sb;
  double radians = 0.0;
  for (std::size_t k = 0; k < a.size(); ++k) {
    sa.emplace_back(problem.si);
    sb.emplace_back(problem.si);
    for (unsigned d = 0; d < base.robot.dof(); ++d) {
      sa.back()[d] = a[k][d];
      sb.back()[d] = b[k][d];
    }
    radians += (b[k] - a[k]).norm();
  }
  std::size_t i = 0, valid = 0;
  for (auto _ : state) {
    const std::size_t k = i++ & 1023;
    const bool ok = validator.checkMotion(sa[k].get(), sb[k].get());
    valid += ok;
    benchmark::DoNotOptimize(ok);
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["rad"] = benchmark::Counter(
      radians / 1024.0 * static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.SetLabel(std::string(baxter ? "baxter" : "panda") + (inScene ? " scene" : " free space") +
                 (state.range(1) == 1 ? " certified" : " resolution"));
  state.counters["valid_fraction"] =
      static_cast<double>(valid) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_MotionCheckMode)
    ->ArgNames({"robot", "certified", "scene"})
    ->ArgsProduct({{0, 1}, {0, 1}, {0, 1}});

}  // namespace
