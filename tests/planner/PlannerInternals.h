// The tests' one way into a JIT* problem's internals: JITstar::Impl keeps its graph,
// queues and search steps private; tests that lay out trees by hand or call one step
// at a time go through this accessor.
#pragma once

#include <ompl/base/PlannerTerminationCondition.h>

#include <memory>

#include "JITstarImpl.h"

namespace jitstar {

class JITstar::Impl::TestAccess {
 public:
  /** A problem of the planner's space and problem definition with its current settings,
   *  started (start and goals added) but not solved. */
  explicit TestAccess(JITstar& planner)
      : impl_(std::make_unique<Impl>(planner.settings(), planner.getSpaceInformation(),
                                     planner.getProblemDefinition())) {
    ompl::base::PlannerStatus status;
    started_ =
        impl_->initialise(planner.pis_, ompl::base::plannerNonTerminatingCondition(), status);
    planner.pis_.restart();  // the planner's own problem sees the same start and goals
  }
  bool started() const { return started_; }
  Impl& impl() { return *impl_; }

  // State.
  planner::graph::Graph& graph() { return impl_->graph_; }
  planner::graph::EdgeValidator& validator() { return impl_->validator_; }
  planner::search::EdgeQueue& forwardQueue() { return impl_->forwardQueue_; }
  VertexId start() const { return impl_->starts_.front(); }
  VertexId goal() const { return impl_->goals_.front(); }
  double bestCost() const { return impl_->bestCost_; }
  /** Pretends a solution of this cost is known (the informed set shrinks to it). */
  /** A solution of cost c is known (and no dearer graph path is a candidate). */
  void setBestCost(double c) { impl_->bestCost_ = impl_->searchBound_ = c; }
  bool usesHyperspheroid() const { return impl_->phs_ != nullptr; }
  double informedMeasure() const { return impl_->informedMeasure(); }
  std::uint32_t sparseLevel() const { return impl_->sparseLevel_; }

  // Costs and search values.
  double cost(VertexId a, VertexId b) const { return impl_->cost(a, b); }
  double costHeuristic(VertexId a, VertexId b) const { return impl_->costHeuristic(a, b); }
  double g(VertexId v) const { return impl_->g(v); }
  double h(VertexId v) const { return impl_->h(v); }
  bool reverseValid(VertexId v) const { return impl_->reverseValid(v); }

  // Steps.
  VertexId addVertex(const ompl::base::State* s, bool linkNow) {
    return impl_->addVertex(s, linkNow);
  }
  void restartForwardSearch() { impl_->restartForwardSearch(); }
  void restartReverseSearch() { impl_->restartReverseSearch(); }
  void connectForward(VertexId child, VertexId parent, double edgeCost) {
    impl_->connectForward(child, parent, edgeCost);
  }
  void setReverseParent(VertexId child, VertexId parent, double costToGo) {
    impl_->setReverseParent(child, parent, costToGo);
  }
  void iterateForwardSearch() { impl_->iterateForwardSearch(); }
  void iterateReverseSearch() { impl_->iterateReverseSearch(); }
  bool continueForwardSearch() const { return impl_->continueForwardSearch(); }
  bool continueReverseSearch() const { return impl_->continueReverseSearch(); }
  /** Orders the forward search by cost (as after a first solution). */
  void setCostOrdered(bool on) { impl_->setCostOrdered(on); }
  planner::search::EdgeQueue& reverseQueue() { return impl_->reverseQueue_; }
  void jitEdgeForward(VertexId s, VertexId t) { impl_->jitEdgeForward(s, t); }
  void jitEdgeReverse(VertexId s, VertexId t) { impl_->jitEdgeReverse(s, t); }
  std::size_t jitSample(VertexId s, VertexId t) { return impl_->jitSample(s, t); }
  /** One iteration of the planner's loop (a search step or a new batch). */
  void iterate() { impl_->iterate(ompl::base::plannerNonTerminatingCondition()); }
  JITstarStatistics statistics() const { return impl_->statistics(); }
  bool hasExactSolution() const { return impl_->hasExactSolution(); }
  const std::vector<VertexId>& goals() const { return impl_->goals_; }
  unsigned int sampleExpansion(unsigned int count) {
    return impl_->sampleExpansion(count, ompl::base::plannerNonTerminatingCondition());
  }

 private:
  std::unique_ptr<Impl> impl_;
  bool started_{false};
};

}  // namespace jitstar
