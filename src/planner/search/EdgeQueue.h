// An indexed binary heap of directed edges: O(log n) push, pop and key updates, and
// O(n) re-keying of the whole queue. Used by both searches of JIT*.
//
// When the keys are not ordered by the admissible cost bound (the motion-performance keys
// alpha C + (1 - alpha) D with alpha < 1), the queue can also keep its edges in a second
// heap ordered by cost bound, so that minCostBound() is the smallest bound of any queued
// edge and not the top's: the searches stop by it.
#pragma once

#include <algorithm>
#include <cstddef>
#include <unordered_map>
#include <utility>
#include <vector>

#include "graph/Vertex.h"

namespace jitstar::planner::search {

using graph::directedKey;
using graph::kInf;
using graph::VertexId;

/** A lexicographic key of up to three entries; smaller is better. */
struct EdgeKey {
  double primary{kInf};
  double secondary{kInf};
  double tertiary{kInf};
  double costBound{kInf};  ///< admissible cost bound of a path through the edge (not compared)
  bool operator<(const EdgeKey& o) const {
    if (primary != o.primary) return primary < o.primary;
    if (secondary != o.secondary) return secondary < o.secondary;
    return tertiary < o.tertiary;
  }
};

class EdgeQueue {
 public:
  struct Entry {
    VertexId source;
    VertexId target;
    EdgeKey key;
  };

  /** Keeps the second heap ordered by cost bound (set while the queue is empty). */
  void trackCostBound(bool on) {
    trackBound_ = on;
    rebuildBoundHeap();
  }
  bool tracksCostBound() const { return trackBound_; }

  /** The smallest cost bound of a queued edge (infinity when empty). Without tracking
   *  the top's bound, which is the smallest when the keys are ordered by it. */
  double minCostBound() const {
    if (heap_.empty()) return kInf;
    return trackBound_ ? bound_.front().costBound : heap_.front().key.costBound;
  }

  bool empty() const { return heap_.empty(); }
  std::size_t size() const { return heap_.size(); }
  const Entry& top() const { return heap_.front(); }
  bool contains(VertexId s, VertexId t) const { return index_.count(directedKey(s, t)) != 0; }

  /** Inserts the edge, or sets its key if it is queued already. */
  void pushOrUpdate(VertexId s, VertexId t, const EdgeKey& key) {
    const auto k = directedKey(s, t);
    auto it = index_.find(k);
    if (it == index_.end()) {
      heap_.push_back({s, t, key});
      index_.emplace(k, Slot{heap_.size() - 1, 0});
      siftUp(heap_.size() - 1);
      if (trackBound_) {
        bound_.push_back({key.costBound, k});
        boundSiftUp(bound_.size() - 1);
      }
      return;
    }
    const std::size_t i = it->second.heap;
    const bool better = key < heap_[i].key;
    heap_[i].key = key;
    if (better) {
      siftUp(i);
    } else {
      siftDown(i);
    }
    if (trackBound_) {
      const std::size_t b = it->second.bound;
      const bool lower = key.costBound < bound_[b].costBound;
      bound_[b].costBound = key.costBound;
      if (lower) {
        boundSiftUp(b);
      } else {
        boundSiftDown(b);
      }
    }
  }

  Entry pop() {
    Entry e = heap_.front();
    removeAt(0);
    return e;
  }

  void clear() {
    heap_.clear();
    bound_.clear();
    index_.clear();
  }

  /** Recomputes every key with keyOf(source, target) and restores the heap. */
  template <typename KeyFn>
  void rekeyAll(KeyFn&& keyOf) {
    for (auto& e : heap_) e.key = keyOf(e.source, e.target);
    std::make_heap(heap_.begin(), heap_.end(),
                   [](const Entry& a, const Entry& b) { return b.key < a.key; });
    for (std::size_t i = 0; i < heap_.size(); ++i)
      index_[directedKey(heap_[i].source, heap_[i].target)].heap = i;
    rebuildBoundHeap();
  }

 private:
  struct Slot {
    std::size_t heap;   ///< position in heap_
    std::size_t bound;  ///< position in bound_ (while tracking)
  };
  struct BoundEntry {
    double costBound;
    std::uint64_t edge;  ///< directedKey of the edge
  };

  void place(std::size_t i) { index_[directedKey(heap_[i].source, heap_[i].target)].heap = i; }
  void placeBound(std::size_t b) { index_[bound_[b].edge].bound = b; }

  void rebuildBoundHeap() {
    bound_.clear();
    if (!trackBound_) return;
    bound_.reserve(heap_.size());
    for (const auto& e : heap_)
      bound_.push_back({e.key.costBound, directedKey(e.source, e.target)});
    std::make_heap(bound_.begin(), bound_.end(), [](const BoundEntry& a, const BoundEntry& b) {
      return b.costBound < a.costBound;
    });
    for (std::size_t b = 0; b < bound_.size(); ++b) placeBound(b);
  }

  void boundSiftUp(std::size_t b) {
    while (b > 0) {
      const std::size_t p = (b - 1) / 2;
      if (!(bound_[b].costBound < bound_[p].costBound)) break;
      std::swap(bound_[b], bound_[p]);
      placeBound(b);
      b = p;
    }
    placeBound(b);
  }

  void boundSiftDown(std::size_t b) {
    const std::size_t n = bound_.size();
    while (true) {
      const std::size_t l = 2 * b + 1, r = l + 1;
      std::size_t m = b;
      if (l < n && bound_[l].costBound < bound_[m].costBound) m = l;
      if (r < n && bound_[r].costBound < bound_[m].costBound) m = r;
      if (m == b) break;
      std::swap(bound_[b], bound_[m]);
      placeBound(b);
      b = m;
    }
    placeBound(b);
  }

  void boundRemoveAt(std::size_t b) {
    const std::size_t last = bound_.size() - 1;
    if (b != last) {
      bound_[b] = bound_[last];
      bound_.pop_back();
      placeBound(b);
      boundSiftDown(b);
      boundSiftUp(b);
    } else {
      bound_.pop_back();
    }
  }

  void siftUp(std::size_t i) {
    while (i > 0) {
      const std::size_t p = (i - 1) / 2;
      if (!(heap_[i].key < heap_[p].key)) break;
      std::swap(heap_[i], heap_[p]);
      place(i);
      i = p;
    }
    place(i);
  }

  void siftDown(std::size_t i) {
    const std::size_t n = heap_.size();
    while (true) {
      const std::size_t l = 2 * i + 1, r = l + 1;
      std::size_t m = i;
      if (l < n && heap_[l].key < heap_[m].key) m = l;
      if (r < n && heap_[r].key < heap_[m].key) m = r;
      if (m == i) break;
      std::swap(heap_[i], heap_[m]);
      place(i);
      i = m;
    }
    place(i);
  }

  void removeAt(std::size_t i) {
    const auto k = directedKey(heap_[i].source, heap_[i].target);
    if (trackBound_) boundRemoveAt(index_[k].bound);
    index_.erase(k);
    const std::size_t last = heap_.size() - 1;
    if (i != last) {
      heap_[i] = heap_[last];
      heap_.pop_back();
      place(i);
      siftDown(i);
      siftUp(i);
    } else {
      heap_.pop_back();
    }
  }

  std::vector<Entry> heap_;
  std::vector<BoundEntry> bound_;  ///< the same edges ordered by cost bound (while tracking)
  bool trackBound_{false};
  std::unordered_map<std::uint64_t, Slot> index_;
};

}  // namespace jitstar::planner::search
