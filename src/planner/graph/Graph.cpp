#include "graph/Graph.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>

#include <algorithm>
#include <boost/math/constants/constants.hpp>
#include <cmath>
#include <limits>

namespace jitstar::planner::graph {

namespace {
// When a scan of packed coordinates beats GNAT (benchmarks/planner_benchmarks.cpp,
// BM_NeighbourQuery, k-nearest): from R^8 up at every graph size measured (1,000 to
// 200,000 vertices; 3.6x faster at 10,000 in R^16, 19x at 50,000), in R^4 only up to
// about 1,500 vertices (GNAT is 3.7x faster at 50,000).
constexpr std::size_t kScanFromDimension = 6;
constexpr std::size_t kScanUpToVertices = 1500;
}  // namespace

Graph::Graph(ompl::base::SpaceInformationPtr si) : si_(std::move(si)) {
  realVector_ = si_->getStateSpace()->getType() == ompl::base::STATE_SPACE_REAL_VECTOR;
  dimension_ = si_->getStateDimension();
  nn_ = std::make_unique<ompl::NearestNeighborsGNATNoThreadSafety<VertexId>>();
  nn_->setDistanceFunction([this](const VertexId& a, const VertexId& b) { return distance(a, b); });
}

Graph::~Graph() { clear(); }

void Graph::clear() {
  for (auto& v : vertices_)
    if (v.state != nullptr) si_->freeState(v.state);
  vertices_.clear();
  coords_.clear();
  free_.clear();
  ids_.clear();
  idsDirty_ = true;
  alive_ = 0;
  nn_->clear();
  ++version_;
  ++epoch_;
  added_.clear();
}

VertexId Graph::add(const ompl::base::State* state) {
  VertexId id;
  if (!free_.empty()) {
    id = free_.back();
    free_.pop_back();
  } else {
    id = static_cast<VertexId>(vertices_.size());
    vertices_.emplace_back();
  }
  Vertex& v = vertices_[id];
  v = Vertex{};
  v.state = si_->cloneState(state);
  v.alive = true;
  ++alive_;
  if (!idsDirty_) ids_.push_back(id);
  added_.push_back(id);
  if (usesGnat()) nn_->add(id);
  if (realVector_) {
    if (coords_.size() < vertices_.size() * dimension_)
      coords_.resize(vertices_.size() * dimension_);
    const auto* values = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
    std::copy(values, values + dimension_,
              coords_.begin() + static_cast<std::ptrdiff_t>(id * dimension_));
  }
  return id;
}

VertexId Graph::addNow(const ompl::base::State* state) {
  const VertexId id = add(state);
  const auto& mine = neighbours(id);
  for (VertexId n : mine) {
    Vertex& u = vertices_[n];
    if (u.neighboursVersion == version_) u.neighbours.push_back(id);
  }
  return id;
}

const std::vector<VertexId>& Graph::ids() const {
  if (idsDirty_) {
    ids_.clear();
    for (VertexId id = 0; id < vertices_.size(); ++id)
      if (vertices_[id].alive) ids_.push_back(id);
    idsDirty_ = false;
  }
  return ids_;
}

void Graph::setNeighbourhood(bool useKNearest, double rewireFactor, double informedMeasure) {
  useKNearest_ = useKNearest;
  rewireFactor_ = rewireFactor;
  startBatch(informedMeasure);
}

void Graph::startBatch(double informedMeasure) {
  ++version_;
  computeNeighbourhoodSize(informedMeasure);
}

void Graph::computeNeighbourhoodSize(double informedMeasure) {
  const double n = static_cast<double>(si_->getStateDimension());
  const double q = std::max<double>(2.0, static_cast<double>(alive_));
  const double e = boost::math::constants::e<double>();
  // EIT*'s k-nearest RGG: k = ceil(eta * (e + e/n) * ln q).
  k_ = static_cast<std::size_t>(std::ceil(rewireFactor_ * (e + e / n) * std::log(q)));
  // r-disc: r = eta * (2 (1 + 1/n) lambda(X_f) / zeta_n * ln q / q)^(1/n).
  const double zeta =
      std::pow(boost::math::constants::pi<double>(), n / 2.0) / std::tgamma(n / 2.0 + 1.0);
  const double measure = std::isfinite(informedMeasure) ? informedMeasure : si_->getSpaceMeasure();
  radius_ =
      rewireFactor_ * std::pow(2.0 * (1.0 + 1.0 / n) * (measure / zeta) * std::log(q) / q, 1.0 / n);
}

const std::vector<VertexId>& Graph::neighbours(VertexId id) {
  Vertex& v = vertices_[id];
  if (v.neighboursVersion == version_) return v.neighbours;
  auto& out = v.neighbours;
  if (scanning()) {
    const bool update =
        useKNearest_ && v.neighboursEpoch == epoch_ && v.neighboursK >= k_ && v.neighboursK > 0;
    if (update) {
      updateNeighbours(id);
    } else {
      scanNeighbours(id);
    }
    v.neighboursVersion = version_;
    v.neighboursEpoch = epoch_;
    v.neighboursSerial = added_.size();
    return out;
  }
  v.neighbourReserve.clear();
  v.neighboursK = 0;
  out.clear();
  if (useKNearest_) {
    nn_->nearestK(id, k_ + 2, out);
    // Exact distance ties (collinear JIT Edge surrogates make them) would let the
    // neighbour structure's internal randomness pick the set: take the whole tie group.
    if (out.size() == k_ + 2 && distance(id, out[k_]) == distance(id, out[k_ + 1]))
      nn_->nearestR(id, distance(id, out[k_ + 1]), out);
  } else {
    nn_->nearestR(id, radius_, out);
  }
  out.erase(std::remove(out.begin(), out.end(), id), out.end());
  std::vector<std::pair<double, VertexId>> ranked;
  ranked.reserve(out.size());
  for (VertexId n : out) ranked.emplace_back(distance(id, n), n);
  std::sort(ranked.begin(), ranked.end());
  if (useKNearest_ && ranked.size() > k_) ranked.resize(k_);
  out.clear();
  for (const auto& r : ranked) out.push_back(r.second);
  v.neighboursVersion = version_;
  return out;
}

bool Graph::usesGnat() const {
  // GNAT is only kept up to date where a query may need it.
  return !realVector_ || search_ == Search::Gnat ||
         (search_ == Search::Auto && dimension_ < kScanFromDimension);
}

void Graph::setSearch(Search s) {
  search_ = s;
  rebuildIndex();
}

bool Graph::scanning() const {
  if (!realVector_ || search_ == Search::Gnat) return false;
  return search_ == Search::Scan || dimension_ >= kScanFromDimension || alive_ <= kScanUpToVertices;
}

void Graph::scanNeighbours(VertexId id) {
  // Squared distances to every other vertex, then the k + kNeighbourReserve smallest (or
  // those within r), ordered by (distance, id): exact and independent of any randomness.
  // (Measured with BM_NeighbourQuery: a partial-distance search, stopping each sum at the
  // k-th best so far, was 1.5-1.7x slower in R^8 and R^16; its branches cost more than
  // the additions they save.) The k-nearest keep the smallest pairs in a max-heap: after
  // the first few hundred rows hardly any row enters it, so a row costs one comparison
  // instead of a place in a list of every vertex that a selection then reorders.
  ++scans_;
  Vertex& v = vertices_[id];
  const double* x = coords_.data() + id * dimension_;
  ranked_.clear();
  const std::vector<VertexId>& all = ids();
  squared_.resize(all.size());
  squaredDistances(x, all.data(), all.size(), squared_.data());
  if (!useKNearest_) {
    const double r2 = radius_ * radius_;
    for (std::size_t i = 0; i < all.size(); ++i) {
      if (all[i] != id && squared_[i] <= r2) ranked_.emplace_back(squared_[i], all[i]);
    }
    v.neighboursK = 0;
    std::sort(ranked_.begin(), ranked_.end());
    keepNearest(v, ranked_.size());
    return;
  }
  const std::size_t wanted = k_ + kNeighbourReserve;
  std::size_t others = 0;
  for (std::size_t i = 0; i < all.size(); ++i) {
    if (all[i] == id) continue;
    ++others;
    const std::pair<double, VertexId> candidate(squared_[i], all[i]);
    if (ranked_.size() < wanted) {
      ranked_.push_back(candidate);
      if (ranked_.size() == wanted) std::make_heap(ranked_.begin(), ranked_.end());
    } else if (candidate < ranked_.front()) {
      std::pop_heap(ranked_.begin(), ranked_.end());
      ranked_.back() = candidate;
      std::push_heap(ranked_.begin(), ranked_.end());
    }
  }
  // Every other vertex is a candidate when there are no more than wanted of them.
  v.neighboursK = others > wanted ? wanted : std::numeric_limits<std::size_t>::max();
  std::sort(ranked_.begin(), ranked_.end());
  keepNearest(v, k_);
}

void Graph::squaredDistances(const double* x, const VertexId* rows, std::size_t count,
                             double* out) const {
  const std::size_t n = dimension_;
  const double* c = coords_.data();
  std::size_t r = 0;
  for (; r + 4 <= count; r += 4) {
    const double* y0 = c + static_cast<std::size_t>(rows[r]) * n;
    const double* y1 = c + static_cast<std::size_t>(rows[r + 1]) * n;
    const double* y2 = c + static_cast<std::size_t>(rows[r + 2]) * n;
    const double* y3 = c + static_cast<std::size_t>(rows[r + 3]) * n;
    double s0 = 0.0, s1 = 0.0, s2 = 0.0, s3 = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double d0 = x[i] - y0[i], d1 = x[i] - y1[i];
      const double d2 = x[i] - y2[i], d3 = x[i] - y3[i];
      s0 += d0 * d0;
      s1 += d1 * d1;
      s2 += d2 * d2;
      s3 += d3 * d3;
    }
    out[r] = s0;
    out[r + 1] = s1;
    out[r + 2] = s2;
    out[r + 3] = s3;
  }
  for (; r < count; ++r) out[r] = squaredDistance(x, rows[r]);
}

void Graph::keepNearest(Vertex& v, std::size_t k) {
  // ranked_ is sorted: its first k are the neighbours, the rest the reserve.
  const std::size_t split = std::min(k, ranked_.size());
  v.neighbours.clear();
  v.neighbourReserve.clear();
  for (std::size_t i = 0; i < split; ++i) v.neighbours.push_back(ranked_[i].second);
  for (std::size_t i = split; i < ranked_.size(); ++i)
    v.neighbourReserve.push_back(ranked_[i].second);
}

void Graph::updateNeighbours(VertexId id) {
  // The previous neighbours and reserve hold the exact `known` nearest of the vertices
  // then (addNow may have appended more to the neighbours); with every vertex added since
  // they hold the `known` nearest of all: a vertex beyond the known-th nearest then stays
  // beyond it. An added vertex farther than the known-th candidate cannot be among them.
  Vertex& v = vertices_[id];
  const double* x = coords_.data() + id * dimension_;
  ranked_.clear();
  for (VertexId n : v.neighbours) ranked_.emplace_back(squaredDistance(x, n), n);
  for (VertexId n : v.neighbourReserve) ranked_.emplace_back(squaredDistance(x, n), n);
  const std::size_t known = v.neighboursK;
  double bound = kInf;
  if (known != std::numeric_limits<std::size_t>::max() && ranked_.size() >= known) {
    std::nth_element(ranked_.begin(), ranked_.begin() + static_cast<std::ptrdiff_t>(known - 1),
                     ranked_.end());
    bound = ranked_[known - 1].first;
  }
  for (std::size_t i = v.neighboursSerial; i < added_.size(); ++i) {
    const VertexId other = added_[i];
    if (other == id) continue;
    const double d2 = squaredDistance(x, other);
    if (d2 <= bound) ranked_.emplace_back(d2, other);
  }
  std::sort(ranked_.begin(), ranked_.end());
  ranked_.erase(std::unique(ranked_.begin(), ranked_.end()), ranked_.end());
  if (known == std::numeric_limits<std::size_t>::max()) {
    // Every vertex is a candidate: keep k + kNeighbourReserve as a scan would.
    const std::size_t wanted = k_ + kNeighbourReserve;
    if (ranked_.size() > wanted) {
      ranked_.resize(wanted);
      v.neighboursK = wanted;
    }
  } else if (ranked_.size() > known) {
    ranked_.resize(known);
  }
  keepNearest(v, k_);
}

void Graph::rebuildIndex() {
  nn_->clear();
  if (usesGnat()) nn_->add(ids());
  ++version_;
  ++epoch_;
  added_.clear();
}

}  // namespace jitstar::planner::graph
