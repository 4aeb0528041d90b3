// Neighbourhoods of the random geometric graph: after each batch (only additions) the
// k nearest are updated from the previous ones and the new vertices instead of a scan of
// every vertex; right after a batch they must equal the exact k nearest by (distance,
// id), also when vertices were added between batches (addNow), after a removal, and for
// vertices not queried in the previous batch.
#include "graph/Graph.h"

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <utility>
#include <vector>

namespace jitstar {
namespace {

using planner::graph::Graph;
using planner::graph::VertexId;

struct Space {
  explicit Space(unsigned dim) : dim(dim) {
    auto space = std::make_shared<ompl::base::RealVectorStateSpace>(dim);
    space->setBounds(0.0, 1.0);
    si = std::make_shared<ompl::base::SpaceInformation>(space);
    si->setStateValidityChecker([](const ompl::base::State*) { return true; });
    si->setup();
  }
  unsigned dim;
  ompl::base::SpaceInformationPtr si;
};

std::vector<VertexId> exactNearest(Graph& g, const std::vector<std::vector<double>>& x,
                                   VertexId id) {
  std::vector<std::pair<double, VertexId>> ranked;
  for (VertexId other : g.ids()) {
    if (other == id) continue;
    double d2 = 0.0;
    for (std::size_t i = 0; i < x[id].size(); ++i)
      d2 += (x[id][i] - x[other][i]) * (x[id][i] - x[other][i]);
    ranked.emplace_back(d2, other);
  }
  std::sort(ranked.begin(), ranked.end());
  if (ranked.size() > g.k()) ranked.resize(g.k());
  std::vector<VertexId> out;
  for (const auto& r : ranked) out.push_back(r.second);
  return out;
}

TEST(Graph, UpdatedNeighbourhoodsEqualExactOnesAcrossBatches) {
  Space space(8);  // R^8 with few vertices: neighbours are found by scanning
  Graph g(space.si);
  g.setNeighbourhood(true, 1.001, 1.0);
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<std::vector<double>> coords;  // by vertex id
  const auto add = [&](bool now) {
    ompl::base::ScopedState<> s(space.si);
    std::vector<double> x(space.dim);
    for (unsigned i = 0; i < space.dim; ++i) s[i] = x[i] = u(rng);
    const VertexId id = now ? g.addNow(s.get()) : g.add(s.get());
    if (coords.size() <= id) coords.resize(id + 1);
    coords[id] = x;
  };
  std::size_t checked = 0;
  for (int batch = 0; batch < 12; ++batch) {
    for (int i = 0; i < 60; ++i) add(false);
    if (batch == 7) {  // a removal: every cached neighbourhood must be rebuilt
      std::size_t n = 0;
      g.removeIf([&n](VertexId) { return ++n % 5 == 0; });
    }
    g.startBatch(1.0);
    // Right after a batch every neighbourhood is the exact k nearest, in order.
    for (VertexId id : g.ids()) {
      if (batch % 3 == 1 && id % 2 == 1) continue;  // some stay unqueried for a batch
      EXPECT_EQ(g.neighbours(id), exactNearest(g, coords, id))
          << "vertex " << id << " in batch " << batch;
      ++checked;
    }
    // Between batches JIT* adds vertices that join the current neighbourhoods at once.
    for (int i = 0; i < 3; ++i) add(true);
  }
  EXPECT_GT(checked, 3000u);
}

TEST(Graph, GrowingKIsServedByTheReserveWithoutRescans) {
  // k grows with the graph (k = ceil(eta (e + e/n) ln q)); the nearest kept beyond k at a
  // scan let the k nearest be updated after it grows instead of scanning every vertex.
  Space space(8);
  Graph g(space.si);
  g.setNeighbourhood(true, 1.001, 1.0);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  std::vector<std::vector<double>> coords;
  const auto add = [&](int count) {
    for (int i = 0; i < count; ++i) {
      ompl::base::ScopedState<> s(space.si);
      std::vector<double> x(space.dim);
      for (unsigned d = 0; d < space.dim; ++d) s[d] = x[d] = u(rng);
      const VertexId id = g.add(s.get());
      if (coords.size() <= id) coords.resize(id + 1);
      coords[id] = x;
    }
  };
  add(200);
  g.startBatch(1.0);
  const std::size_t k0 = g.k();
  for (VertexId id : g.ids()) g.neighbours(id);
  EXPECT_EQ(g.neighbourScans(), 200u);
  std::vector<VertexId> old = g.ids();
  // Grow by about 3.5x: k rises by a few, fewer than the reserve holds.
  for (int batch = 0; batch < 5; ++batch) {
    add(100);
    g.startBatch(1.0);
    for (VertexId id : g.ids()) {
      EXPECT_EQ(g.neighbours(id), exactNearest(g, coords, id)) << "vertex " << id;
    }
  }
  ASSERT_GT(g.k(), k0);
  ASSERT_LE(g.k() - k0, Graph::kNeighbourReserve);
  // Only the new vertices were scanned.
  EXPECT_EQ(g.neighbourScans(), 700u);
}

TEST(Graph, GroupedSquaredDistancesEqualTheSingleOnesBitForBit) {
  // The scan's distances, four rows at a time, against squaredDistance row by row and an
  // independent sum: equal to the last bit (ties between vertices must break the same way)
  // for every remainder of the row count and in dimensions with and without a multiple of
  // four coordinates; rows in any order, with repeats.
  for (const unsigned dim : {2u, 7u, 14u, 16u}) {
    Space space(dim);
    Graph g(space.si);
    std::mt19937 rng(dim);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<std::vector<double>> coords;
    for (int i = 0; i < 40; ++i) {
      ompl::base::ScopedState<> s(space.si);
      std::vector<double> x(dim);
      for (unsigned j = 0; j < dim; ++j) s[j] = x[j] = u(rng) * std::pow(10.0, 4.0 * u(rng) - 2.0);
      ASSERT_EQ(g.add(s.get()), coords.size());
      coords.push_back(x);
    }
    std::vector<double> target(dim);
    for (double& t : target) t = u(rng);
    for (std::size_t count = 0; count <= 11; ++count) {
      std::vector<VertexId> rows(count);
      for (auto& r : rows) r = static_cast<VertexId>(rng() % coords.size());
      std::vector<double> out(count, -1.0);
      g.squaredDistances(target.data(), rows.data(), count, out.data());
      for (std::size_t i = 0; i < count; ++i) {
        double reference = 0.0;
        for (unsigned j = 0; j < dim; ++j) {
          const double d = target[j] - coords[rows[i]][j];
          reference += d * d;
        }
        EXPECT_EQ(out[i], g.squaredDistance(target.data(), rows[i]))
            << "dim " << dim << ", " << count << " rows, row " << i;
        EXPECT_EQ(out[i], reference) << "dim " << dim << ", " << count << " rows, row " << i;
      }
    }
  }
}

}  // namespace
}  // namespace jitstar
