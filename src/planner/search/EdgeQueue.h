// An indexed binary heap of directed edges: O(log n) push, pop and key updates, and
// O(n) re-keying of the whole queue. Used by both searches of JIT*.
#pragma once

#include <algorithm>
#include <cstddef>
#include <unordered_map>
#include <utility>
#include <vector>

#include "graph/Vertex.h"

namespace jitstar::planner {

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
      index_.emplace(k, heap_.size() - 1);
      siftUp(heap_.size() - 1);
      return;
    }
    const std::size_t i = it->second;
    const bool better = key < heap_[i].key;
    heap_[i].key = key;
    if (better) {
      siftUp(i);
    } else {
      siftDown(i);
    }
  }

  Entry pop() {
    Entry e = heap_.front();
    removeAt(0);
    return e;
  }

  void clear() {
    heap_.clear();
    index_.clear();
  }

  /** Recomputes every key with keyOf(source, target) and restores the heap. */
  template <typename KeyFn>
  void rekeyAll(KeyFn&& keyOf) {
    for (auto& e : heap_) e.key = keyOf(e.source, e.target);
    std::make_heap(heap_.begin(), heap_.end(),
                   [](const Entry& a, const Entry& b) { return b.key < a.key; });
    for (std::size_t i = 0; i < heap_.size(); ++i)
      index_[directedKey(heap_[i].source, heap_[i].target)] = i;
  }

 private:
  void place(std::size_t i) { index_[directedKey(heap_[i].source, heap_[i].target)] = i; }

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
    index_.erase(directedKey(heap_[i].source, heap_[i].target));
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
  std::unordered_map<std::uint64_t, std::size_t> index_;
};

}  // namespace jitstar::planner
