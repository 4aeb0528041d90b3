// Collision checking of graph edges for both searches, with a record per edge of what
// is known: the sparse level checked so far, or that it is fully valid or invalid.
//
// Sparse checks are nested: level L checks the L interior points at i/(L+1); levels grow
// as L -> 2L+1, so the points of a lower level are reused. A full check visits the
// segment's points coarse-to-fine (bisection order) and skips the sparse points done.
// Where the space's motion validator certifies motions (MotionCertification.h), full
// checks and motion checks are its checkMotion instead: the sparse points still reject
// early, acceptance is the certificate's.
#pragma once

#include <ompl/base/SpaceInformation.h>

#include <cstdint>
#include <unordered_map>
#include <vector>

#include "graph/Graph.h"

namespace jitstar {
class BatchValidityChecker;
class CertifyingMotionValidator;
}  // namespace jitstar

namespace jitstar::planner::graph {

class EdgeValidator {
 public:
  struct Counters {
    std::uint64_t stateChecks{0};
    std::uint64_t edgeChecks{0};
  };

  EdgeValidator(ompl::base::SpaceInformationPtr si, Graph& graph);
  ~EdgeValidator();
  EdgeValidator(const EdgeValidator&) = delete;
  EdgeValidator& operator=(const EdgeValidator&) = delete;

  void clear();

  /** Checks a single state (counted). */
  bool isValid(const ompl::base::State* s);
  /** The validity checker's clearance of a state (counted as a state check). */
  double clearance(const ompl::base::State* s);
  /** Counts a motion checked another way (a clearance certificate) as an edge check. */
  void countEdgeCheck() { ++counters_.edgeChecks; }
  /** Lazy check at sparse level L (reverse search). */
  bool sparseValid(VertexId a, VertexId b, std::uint32_t level);
  /** Full check at the space's resolution (forward search); reuses sparse checks. */
  bool fullValid(VertexId a, VertexId b);
  /** Full check of a straight motion between raw states (not recorded). */
  bool motionValid(const ompl::base::State* a, const ompl::base::State* b);
  /** Sparse check of a straight motion between raw states (not recorded). */
  bool sparseMotionValid(const ompl::base::State* a, const ompl::base::State* b,
                         std::uint32_t level);
  /** True when the current motion validator certifies motions (then full checks and
   *  motion checks are its checkMotion). */
  bool certified();
  /** Records that the edge passed the sparse check at this level. */
  void markSparse(VertexId a, VertexId b, std::uint32_t level);

  /** Collision checks still needed to validate the edge (0 when known valid). */
  double effort(VertexId a, VertexId b) const;
  /** Checks on the straight segment between two states, none done (d^ of the keys). */
  double segmentEffort(const ompl::base::State* a, const ompl::base::State* b) const;
  bool knownInvalid(VertexId a, VertexId b) const;
  bool knownValid(VertexId a, VertexId b) const;
  void markValid(VertexId a, VertexId b);

  /** Forgets records of edges that touch a vertex for which dead(id) is true. */
  template <typename Pred>
  void forgetIf(Pred&& dead) {
    for (auto it = records_.begin(); it != records_.end();) {
      const auto a = static_cast<VertexId>(it->first >> 32);
      const auto b = static_cast<VertexId>(it->first & 0xffffffffu);
      it = (dead(a) || dead(b)) ? records_.erase(it) : std::next(it);
    }
  }

  const Counters& counters() const { return counters_; }
  void resetCounters() { counters_ = Counters{}; }

 private:
  struct Record {
    std::uint32_t level{0};  ///< sparse interior points checked: multiples of 1/(level+1)
    bool valid{false};
    bool invalid{false};
  };
  unsigned int segments(const ompl::base::State* a, const ompl::base::State* b) const;
  bool checkPoint(const ompl::base::State* a, const ompl::base::State* b, double t);
  /** The points a + t (b - a) for t in ts_, in that order: one at a time, or in groups of
   *  the checker's batch width where it is a BatchValidityChecker (BatchValidity.h) with
   *  a width above 1 (the same verdict; a group's states are counted as checked). */
  bool checkPoints(const ompl::base::State* a, const ompl::base::State* b);
  /** The same for the points that generate(emit) passes to emit, in that order, without
   *  a list: emit(t) returns false once the motion is invalid, and generate returns false
   *  if it stopped so. A full check visits hundreds of points and usually fails on one
   *  of the first: building the list cost more than checking those. */
  template <typename Generate>
  bool checkGenerated(const ompl::base::State* a, const ompl::base::State* b, Generate&& generate);
  /** The batch checker of the current validity checker (null if it is none). */
  const BatchValidityChecker* batchChecker();
  /** The certified check of a motion (counted as an edge check). */
  bool certifiedMotion(const ompl::base::State* a, const ompl::base::State* b);

  ompl::base::SpaceInformationPtr si_;
  Graph& graph_;
  std::unordered_map<std::uint64_t, Record> records_;
  ompl::base::State* scratch_{nullptr};
  std::vector<double> ts_;                 ///< the points of the check under way
  std::vector<ompl::base::State*> group_;  ///< states of a batch (grown on demand)
  /** The validity checker last seen (held, so that a new one cannot reuse its address),
   *  and it as a BatchValidityChecker (or null). */
  ompl::base::StateValidityCheckerPtr checkerSeen_;
  const BatchValidityChecker* batch_{nullptr};
  /** The same for the motion validator, as a CertifyingMotionValidator (or null). */
  ompl::base::MotionValidatorPtr motionSeen_;
  const CertifyingMotionValidator* certifier_{nullptr};
  Counters counters_;
};

}  // namespace jitstar::planner::graph
