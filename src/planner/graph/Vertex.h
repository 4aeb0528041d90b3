// A state of JIT*'s random geometric graph, with its place in both search trees.
#pragma once

#include <ompl/base/State.h>

#include <cstdint>
#include <limits>
#include <vector>

namespace jitstar::planner::graph {

using VertexId = std::uint32_t;
inline constexpr VertexId kNoVertex = std::numeric_limits<VertexId>::max();
inline constexpr double kInf = std::numeric_limits<double>::infinity();

/** Packs an ordered edge (source, target) into one key. */
inline std::uint64_t directedKey(VertexId s, VertexId t) {
  return (static_cast<std::uint64_t>(s) << 32) | t;
}
/** Packs an undirected edge into one key (validity does not depend on direction). */
inline std::uint64_t undirectedKey(VertexId a, VertexId b) {
  return a < b ? directedKey(a, b) : directedKey(b, a);
}

struct Vertex {
  ompl::base::State* state{nullptr};
  bool alive{false};
  bool isStart{false};
  bool isGoal{false};
  bool isSurrogate{false};             ///< placed on a tree edge by JIT Edge
  double costToComeHeuristic{kInf};    ///< g^: admissible cost from the start
  double costToGoHeuristic{kInf};      ///< h^: admissible cost to the nearest goal
  double effortToComeHeuristic{kInf};  ///< d^: checks on the straight line from the start
  /** Motion-performance term of the keys; computed when a key first needs it (NaN until
   *  then), as most samples never enter a search. */
  mutable double penalty{std::numeric_limits<double>::quiet_NaN()};

  // Forward tree (valid only while forwardTag matches the search's tag).
  std::uint64_t forwardTag{0};
  VertexId forwardParent{kNoVertex};
  double costToCome{kInf};       ///< g: true cost from the start through the forward tree
  double forwardEdgeCost{kInf};  ///< true cost of the edge from forwardParent
  std::vector<VertexId> forwardChildren;
  /** Sources of forward-queue edges into this vertex; valid while queuedTag matches the
   *  forward search's tag (cleared on first use after a restart, not by a scan). */
  std::vector<VertexId> queuedIncoming;
  std::uint64_t queuedTag{0};

  // Reverse tree (valid only while reverseTag matches the search's tag).
  std::uint64_t reverseTag{0};
  VertexId reverseParent{kNoVertex};
  double costToGo{kInf};          ///< h: admissible cost-to-go through the lazy reverse tree
  double costToGoEstimate{kInf};  ///< h~: inadmissible estimate
  double effortToGo{kInf};        ///< e: collision checks still needed to reach the goal

  // Cached RGG neighbours (valid while neighboursVersion matches the graph's version).
  std::uint64_t neighboursVersion{0};
  std::vector<VertexId> neighbours;
  // How the cached k nearest were found, for updating them after a batch (Graph::neighbours).
  std::uint64_t neighboursEpoch{0};  ///< the graph's epoch (no removal since) at the scan
  std::size_t neighboursSerial{0};   ///< vertices added before it (Graph's addition log)
  /** How many nearest vertices neighbours and then neighbourReserve hold exactly, at the
   *  scan or update (0: not a k-nearest scan; SIZE_MAX: every other vertex). */
  std::size_t neighboursK{0};
  /** The next nearest after the k of neighbours (Graph::kNeighbourReserve of them at a
   *  scan): k grows with the graph, and they let the k nearest be updated, not rescanned. */
  std::vector<VertexId> neighbourReserve;
};

}  // namespace jitstar::planner::graph
