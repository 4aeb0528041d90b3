// Micro-benchmarks of JIT*'s hot paths: state checks, full edge checks, neighbour
// queries, expansion sampling's centre candidates, and whole solves with an iteration
// budget.
//   cmake -S . -B build -DJITSTAR_BUILD_BENCHMARKS=ON && cmake --build build -j2
//   build/benchmarks/jitstar_benchmarks
#include <benchmark/benchmark.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <limits>
#include <vector>

#include "graph/EdgeValidator.h"
#include "graph/Graph.h"
#include "jitstar/JITstar.h"
#include "jitstar/Problem.h"
#include "sampling/CentreWindow.h"

namespace {

jitstar::Problem problemFor(const benchmark::State& state) {
  const auto dim = static_cast<std::size_t>(state.range(0));
  return state.range(1) == 0 ? jitstar::makeNarrowPassage(dim)
                             : jitstar::makeRandomRectangles(dim, 1);
}

void BM_StateCheck(benchmark::State& state) {
  const auto setup = jitstar::makeSetup(problemFor(state));
  ompl::RNG rng(3);
  std::vector<ompl::base::ScopedState<>> states;
  for (int i = 0; i < 1024; ++i) {
    states.emplace_back(setup.si);
    states.back().random();
  }
  std::size_t i = 0;
  for (auto _ : state) benchmark::DoNotOptimize(setup.si->isValid(states[i++ & 1023].get()));
  state.SetItemsProcessed(state.iterations());
}
BENCHMARK(BM_StateCheck)->Args({4, 0})->Args({16, 0})->Args({4, 1})->Args({16, 1});

void BM_FullEdgeCheck(benchmark::State& state) {
  const auto setup = jitstar::makeSetup(problemFor(state));
  jitstar::planner::graph::Graph graph(setup.si);
  ompl::base::ScopedState<> a(setup.si), b(setup.si);
  for (std::size_t d = 0; d < setup.si->getStateDimension(); ++d) {
    a[d] = -0.4;
    b[d] = -0.3;  // a short free edge of length 0.1 sqrt(n)
  }
  const auto ia = graph.add(a.get());
  const auto ib = graph.add(b.get());
  std::uint64_t checks = 0;
  for (auto _ : state) {
    jitstar::planner::graph::EdgeValidator validator(setup.si, graph);  // no cached records
    benchmark::DoNotOptimize(validator.fullValid(ia, ib));
    checks += validator.counters().stateChecks;
  }
  state.counters["states/edge"] =
      static_cast<double>(checks) / static_cast<double>(state.iterations());
}
BENCHMARK(BM_FullEdgeCheck)->Args({4, 0})->Args({16, 0});

void BM_NeighbourQuery(benchmark::State& state) {
  const auto setup =
      jitstar::makeSetup(jitstar::makeNarrowPassage(static_cast<std::size_t>(state.range(0))));
  jitstar::planner::graph::Graph graph(setup.si);
  graph.setSearch(state.range(2) == 0 ? jitstar::planner::graph::Graph::Search::Gnat
                                      : jitstar::planner::graph::Graph::Search::Scan);
  ompl::base::ScopedState<> s(setup.si);
  const auto n = static_cast<std::size_t>(state.range(1));
  for (std::size_t i = 0; i < n; ++i) {
    s.random();
    graph.add(s.get());
  }
  graph.setNeighbourhood(true, 1.001, setup.si->getSpaceMeasure());
  const auto search = state.range(2) == 0 ? jitstar::planner::graph::Graph::Search::Gnat
                                          : jitstar::planner::graph::Graph::Search::Scan;
  jitstar::planner::graph::VertexId id = 0;
  for (auto _ : state) {
    // Drop the cache: a real query each time. After startBatch alone a scanned vertex's k
    // nearest would be updated from its cached ones, not found again; setSearch (cheap for
    // the scan, which keeps no index) forgets those too.
    if (search == jitstar::planner::graph::Graph::Search::Scan) graph.setSearch(search);
    graph.startBatch(setup.si->getSpaceMeasure());
    benchmark::DoNotOptimize(graph.neighbours(id));
    id = static_cast<jitstar::planner::graph::VertexId>((id + 1) % n);
  }
}
// Args: dimension, vertices, search (0 = GNAT, 1 = scan of packed coordinates).
BENCHMARK(BM_NeighbourQuery)->ArgsProduct({{4, 8, 14, 16}, {1000, 10000, 50000, 200000}, {0, 1}});

void BM_CentreCandidates(benchmark::State& state) {
  // Expansion sampling's centre choice: the nearest of 64 tree points to a target, either
  // 64 random rows of row-major double coordinates (a random number each, as before
  // planner::sampling::CentreWindow) or one window of the shuffled points packed by coordinate.
  constexpr std::size_t kDim = 14, kCandidates = 64;
  const auto rows = static_cast<std::size_t>(state.range(0));
  ompl::RNG rng(3);
  std::vector<double> points(rows * kDim);
  for (double& x : points) x = rng.uniformReal(-3.0, 3.0);
  jitstar::planner::sampling::CentreWindow window;
  window.reset(rows, kDim);
  for (std::size_t r = 0; r < rows; ++r) window.setRow(r, points.data() + r * kDim);
  std::vector<double> target(kDim);
  const bool windowed = state.range(1) == 1;
  for (auto _ : state) {
    for (double& x : target) x = rng.uniformReal(-3.0, 3.0);
    std::size_t nearest = 0;
    if (windowed) {
      nearest = window.nearest(
          target.data(), static_cast<std::size_t>(rng.uniformInt(0, static_cast<int>(rows) - 1)),
          kCandidates);
    } else {
      double best = std::numeric_limits<double>::infinity();
      for (std::size_t k = 0; k < kCandidates; ++k) {
        const auto r = static_cast<std::size_t>(rng.uniformInt(0, static_cast<int>(rows) - 1));
        const double* p = points.data() + r * kDim;
        double d = 0.0;
        for (std::size_t i = 0; i < kDim; ++i) d += (target[i] - p[i]) * (target[i] - p[i]);
        if (d < best) {
          best = d;
          nearest = r;
        }
      }
    }
    benchmark::DoNotOptimize(nearest);
  }
}
// Args: tree points (R^14), method (0 = 64 random rows, 1 = a window of CentreWindow).
BENCHMARK(BM_CentreCandidates)->ArgsProduct({{1000, 5000, 20000}, {0, 1}});

void BM_Solve(benchmark::State& state) {
  ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
  const auto problem = problemFor(state);
  for (auto _ : state) {
    auto setup = jitstar::makeSetup(problem);
    jitstar::JITstar planner(setup.si);
    planner.setSeed(1);
    planner.setProblemDefinition(setup.pdef);
    planner.setup();
    benchmark::DoNotOptimize(planner.solve(ompl::base::IterationTerminationCondition(20000)));
    state.counters["cost"] = planner.bestCost();
  }
}
BENCHMARK(BM_Solve)->Args({4, 0})->Args({8, 1})->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
