// The random geometric graph of JIT*: vertices with reusable ids, a nearest-neighbour
// structure, and cached k-nearest or r-disc neighbourhoods.
#pragma once

#include <ompl/base/SpaceInformation.h>
#include <ompl/datastructures/NearestNeighbors.h>

#include <algorithm>
#include <memory>
#include <utility>
#include <vector>

#include "graph/Vertex.h"

namespace jitstar::planner::graph {

class Graph {
 public:
  explicit Graph(ompl::base::SpaceInformationPtr si);
  ~Graph();
  Graph(const Graph&) = delete;
  Graph& operator=(const Graph&) = delete;

  /** Frees every state and forgets every vertex. */
  void clear();

  /** Adds a vertex owning a copy of the state (the graph frees it). */
  VertexId add(const ompl::base::State* state);
  /** Adds a vertex and links it into the current neighbourhoods at once (used for
   *  states added between batches: JIT Edge surrogates and JIT Sample states). */
  VertexId addNow(const ompl::base::State* state);
  /** Removes vertices for which drop(id) is true and rebuilds the neighbour structure. */
  template <typename Pred>
  std::size_t removeIf(Pred&& drop);

  Vertex& operator[](VertexId id) { return vertices_[id]; }
  const Vertex& operator[](VertexId id) const { return vertices_[id]; }
  std::size_t size() const { return alive_; }
  const std::vector<VertexId>& ids() const;

  /** Neighbour parameters; call startBatch() after changing the sample set. */
  void setNeighbourhood(bool useKNearest, double rewireFactor, double informedMeasure);
  /** Invalidates cached neighbourhoods and recomputes k or r for the current size. */
  void startBatch(double informedMeasure);
  const std::vector<VertexId>& neighbours(VertexId id);

  double distance(VertexId a, VertexId b) const {
    return si_->distance(vertices_[a].state, vertices_[b].state);
  }
  std::size_t k() const { return k_; }
  /** Neighbourhoods found by a scan of every vertex (not updated from a previous one). */
  std::size_t neighbourScans() const { return scans_; }
  double radius() const { return radius_; }

  /** Squared Euclidean distance from coordinates x to a vertex's (R^n spaces only:
   *  packedCoordinates()), summed in coordinate order as RealVectorStateSpace::distance
   *  sums before its square root. */
  double squaredDistance(const double* x, VertexId other) const {
    const double* y = coords_.data() + static_cast<std::size_t>(other) * dimension_;
    double s = 0.0;
    for (std::size_t i = 0; i < dimension_; ++i) {
      const double d = x[i] - y[i];
      s += d * d;
    }
    return s;
  }
  /** squaredDistance(x, rows[i]) into out[i] for i < count, each summed exactly as
   *  squaredDistance sums (the same values, bit for bit); four rows at a time, so that
   *  their four sums are independent chains instead of one chain of dependent additions
   *  per row. */
  void squaredDistances(const double* x, const VertexId* rows, std::size_t count,
                        double* out) const;
  /** Whether the graph keeps packed coordinates (real vector state spaces). */
  bool packedCoordinates() const { return realVector_; }

  /** Nearest vertices found beyond k by a scan and kept for updates (Vertex::neighbourReserve). */
  static constexpr std::size_t kNeighbourReserve = 8;

  /** How neighbours are found: GNAT, or a scan of packed coordinates (R^n only). */
  enum class Search { Auto, Gnat, Scan };
  void setSearch(Search s);

 private:
  bool scanning() const;
  bool usesGnat() const;
  /** The k nearest into v.neighbours and the next kNeighbourReserve into
   *  v.neighbourReserve (k-nearest; r-disc: all within r into v.neighbours). */
  void scanNeighbours(VertexId id);
  /** The k nearest from the vertex's previous exact nearest (neighbours and reserve, at
   *  least k of them) and the vertices added since (exact: nothing was removed between). */
  void updateNeighbours(VertexId id);
  /** Splits the sorted ranked_ into v.neighbours (its first k) and v.neighbourReserve. */
  void keepNearest(Vertex& v, std::size_t k);
  void rebuildIndex();
  void computeNeighbourhoodSize(double informedMeasure);

  ompl::base::SpaceInformationPtr si_;
  std::vector<Vertex> vertices_;
  std::vector<VertexId> free_;
  mutable std::vector<VertexId> ids_;
  mutable bool idsDirty_{true};
  std::size_t alive_{0};
  std::unique_ptr<ompl::NearestNeighbors<VertexId>> nn_;
  // Packed coordinates (id-major) of real vector states, for scanning.
  bool realVector_{false};
  std::size_t dimension_{0};
  std::vector<double> coords_;
  std::vector<std::pair<double, VertexId>> ranked_;
  std::vector<double> squared_;  ///< a scan's squared distances, in the order of ids()
  std::size_t scans_{0};
  Search search_{Search::Auto};
  std::uint64_t version_{1};
  // Vertices added since the last removal (epoch), in order: a batch only adds vertices,
  // so a vertex's k nearest change only by those (see updateNeighbours).
  std::uint64_t epoch_{1};
  std::vector<VertexId> added_;
  bool useKNearest_{true};
  double rewireFactor_{1.001};
  std::size_t k_{1};
  double radius_{kInf};
};

template <typename Pred>
std::size_t Graph::removeIf(Pred&& drop) {
  std::size_t removed = 0;
  for (VertexId id = 0; id < vertices_.size(); ++id) {
    Vertex& v = vertices_[id];
    if (!v.alive || !drop(id)) continue;
    si_->freeState(v.state);
    v = Vertex{};
    if (realVector_)
      std::fill_n(coords_.begin() + static_cast<std::ptrdiff_t>(id * dimension_), dimension_, 0.0);
    free_.push_back(id);
    --alive_;
    ++removed;
  }
  if (removed > 0) {
    idsDirty_ = true;
    rebuildIndex();
  }
  return removed;
}

}  // namespace jitstar::planner::graph
