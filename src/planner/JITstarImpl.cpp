#include "JITstarImpl.h"

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <time.h>

#include <algorithm>
#include <typeinfo>

namespace jitstar {

using planner::graph::kInf;
using planner::graph::kNoVertex;

namespace {
constexpr std::size_t kMaxGoals = 100;
/** Relative slack of the optimality proof: a solution within this of the straight-line
 *  heuristic cannot improve (rounding in the sum of its edge costs). */
constexpr double kProvenOptimalTolerance = 1e-12;

ompl::RNG makeRng(std::uint32_t seed) { return seed == 0 ? ompl::RNG() : ompl::RNG(seed); }
}  // namespace

JITstar::Impl::Impl(JITstarSettings settings, ompl::base::SpaceInformationPtr si,
                    ompl::base::ProblemDefinitionPtr pdef, SolutionFn onSolution)
    : settings_(std::move(settings)),
      si_(std::move(si)),
      pdef_(std::move(pdef)),
      onSolution_(std::move(onSolution)),
      dimension_(si_->getStateDimension()),
      graph_(si_),
      validator_(si_, graph_),
      rng_(makeRng(settings_.seed)) {
  objective_ = pdef_->getOptimizationObjective();
  realVector_ = si_->getStateSpace()->getType() == ompl::base::STATE_SPACE_REAL_VECTOR;
  uniformSampler_ = si_->allocStateSampler();
  scratch_ = si_->allocState();
  point_.assign(dimension_, 0.0);
  sparseLevel_ = settings_.initialSparseChecks;
  hooksActive_ = !settings_.motionPerformanceAfterSolution;
  // Mixed keys do not order the queues by cost bound: their stop rules then need the
  // smallest bound of any queued edge, kept by a second heap.
  trackCostBounds();
  makeShortcut();
}

JITstar::Impl::~Impl() {
  for (auto* s : bestPath_) si_->freeState(s);
  si_->freeState(scratch_);
  if (certificateScratch_) si_->freeState(certificateScratch_);
}

bool JITstar::Impl::lengthBounded(const ompl::base::OptimizationObjective& objective) {
  // Exactly OMPL's path length: a subclass may well change the cost.
  return typeid(objective) == typeid(ompl::base::PathLengthOptimizationObjective) ||
         dynamic_cast<const LengthBoundedObjective*>(&objective) != nullptr;
}

double JITstar::Impl::costHeuristic(VertexId a, VertexId b) const {
  return objective_->motionCostHeuristic(graph_[a].state, graph_[b].state).value();
}

double JITstar::Impl::cost(VertexId a, VertexId b) const {
  return objective_->motionCost(graph_[a].state, graph_[b].state).value();
}

double JITstar::Impl::informedMeasure() const {
  const double space = si_->getSpaceMeasure();
  if (!(bestCost_ < kInf) || !phs_) return space;
  return std::min(space, planner::sampling::prolateHyperspheroidMeasure(dimension_, phs_->minCost(),
                                                                        bestCost_));
}

bool JITstar::Impl::inInformedSet(const ompl::base::State* s) const {
  if (!(bestCost_ < kInf)) return true;
  double toGoal = kInf;
  for (VertexId goal : goals_)
    toGoal = std::min(toGoal, objective_->motionCostHeuristic(s, graph_[goal].state).value());
  const double fromStart =
      objective_->motionCostHeuristic(graph_[starts_.front()].state, s).value();
  return fromStart + toGoal < bestCost_;
}

JITstar::Impl::VertexId JITstar::Impl::addVertex(const ompl::base::State* s, bool linkNow) {
  const VertexId id = linkNow ? graph_.addNow(s) : graph_.add(s);
  auto& v = graph_[id];
  if (!starts_.empty()) {
    const auto* start = graph_[starts_.front()].state;
    v.costToComeHeuristic = objective_->motionCostHeuristic(start, v.state).value();
    v.effortToComeHeuristic = validator_.segmentEffort(start, v.state);
  }
  for (VertexId goal : goals_)
    v.costToGoHeuristic = std::min(
        v.costToGoHeuristic, objective_->motionCostHeuristic(v.state, graph_[goal].state).value());
  ++counters_.samples;
  return id;
}

bool JITstar::Impl::initialise(ompl::base::PlannerInputStates& pis,
                               const ompl::base::PlannerTerminationCondition& ptc,
                               ompl::base::PlannerStatus& status) {
  // One start: the first valid one.
  if (const ompl::base::State* start = pis.nextStart()) {
    const VertexId id = graph_.add(start);
    graph_[id].isStart = true;
    starts_.push_back(id);
  }
  if (starts_.empty()) {
    status = ompl::base::PlannerStatus::INVALID_START;
    return false;
  }
  if (!pdef_->getGoal()->hasType(ompl::base::GOAL_SAMPLEABLE_REGION)) {
    status = ompl::base::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
    return false;
  }
  pis_ = &pis;
  // Every state of a set of goal states; one sample of any other region (more follow at
  // each batch: sampling a region, e.g. solving IK, costs time before a first solution).
  const bool goalStates = pdef_->getGoal()->hasType(ompl::base::GOAL_STATES);
  for (const ompl::base::State* goal = pis.nextGoal(ptc); goal != nullptr;
       goal = goalStates && goals_.size() < kMaxGoals ? pis.nextGoal() : nullptr) {
    const VertexId id = graph_.add(goal);
    graph_[id].isGoal = true;
    goals_.push_back(id);
  }
  if (goals_.empty()) {
    status = ompl::base::PlannerStatus::INVALID_GOAL;
    return false;
  }
  // Heuristics of the start and goals themselves.
  for (VertexId id : starts_) {
    auto& v = graph_[id];
    v.costToComeHeuristic = 0.0;
    v.effortToComeHeuristic = 0.0;
    for (VertexId goal : goals_)
      v.costToGoHeuristic = std::min(v.costToGoHeuristic, costHeuristic(id, goal));
  }
  for (VertexId id : goals_) {
    auto& v = graph_[id];
    v.costToComeHeuristic = costHeuristic(starts_.front(), id);
    v.effortToComeHeuristic = validator_.segmentEffort(graph_[starts_.front()].state, v.state);
    v.costToGoHeuristic = 0.0;
  }
  // Direct PHS sampling holds only where the informed set lies in the hyperspheroid.
  if (realVector_ && goals_.size() == 1 && lengthBounded(*objective_)) {
    using RV = ompl::base::RealVectorStateSpace::StateType;
    const auto* a = graph_[starts_.front()].state->as<RV>()->values;
    const auto* b = graph_[goals_.front()].state->as<RV>()->values;
    const std::vector<double> fa(a, a + dimension_), fb(b, b + dimension_);
    if (si_->distance(graph_[starts_.front()].state, graph_[goals_.front()].state) > 0.0)
      phs_ = std::make_unique<planner::sampling::PhsSampler>(fa, fb);
  }
  graph_.setNeighbourhood(settings_.useKNearest, settings_.rewireFactor, informedMeasure());
  // A start that already satisfies the goal is a solution of zero length.
  for (VertexId goal : goals_) {
    if (si_->distance(graph_[starts_.front()].state, graph_[goal].state) == 0.0) {
      restartForwardSearch();
      connectForward(goal, starts_.front(), 0.0);
    }
  }
  initialised_ = true;
  return true;
}

JITstar::Impl::VertexId JITstar::Impl::addGoal(const ompl::base::State* goal) {
  const VertexId id = graph_.add(goal);
  graph_[id].isGoal = true;
  goals_.push_back(id);
  auto& g = graph_[id];
  g.costToComeHeuristic = costHeuristic(starts_.front(), id);
  g.effortToComeHeuristic = validator_.segmentEffort(graph_[starts_.front()].state, g.state);
  g.costToGoHeuristic = 0.0;
  for (VertexId v : graph_.ids()) {
    if (v == id) continue;
    auto& x = graph_[v];
    if (!x.isGoal) x.costToGoHeuristic = std::min(x.costToGoHeuristic, costHeuristic(v, id));
  }
  // The hyperspheroid of one start and one goal no longer holds the informed set.
  phs_.reset();
  return id;
}

std::size_t JITstar::Impl::takeNewGoals() {
  if (pis_ == nullptr || goals_.size() >= kMaxGoals) return 0;
  const bool goalStates = pdef_->getGoal()->hasType(ompl::base::GOAL_STATES);
  const std::size_t draws = goalStates ? kMaxGoals : settings_.goalSamplesPerBatch;
  std::size_t added = 0;
  for (std::size_t i = 0; i < draws && goals_.size() < kMaxGoals; ++i) {
    if (!pis_->haveMoreGoalStates()) break;
    // One draw without waiting: a sample of a region that is invalid yields nothing.
    const ompl::base::State* goal = pis_->nextGoal();
    if (goal == nullptr) continue;
    addGoal(goal);
    ++added;
  }
  return added;
}

bool JITstar::Impl::provenOptimal() const {
  return hasExactSolution() &&
         bestCost_ <= graph_[starts_.front()].costToGoHeuristic * (1.0 + kProvenOptimalTolerance);
}

void JITstar::Impl::iterate(const ompl::base::PlannerTerminationCondition& ptc) {
  ++counters_.iterations;
  // Held for the work of this iteration only (the condition is the caller's).
  ptc_ = &ptc;
  lastTerminationLook_ = planner::threadCpuSeconds();
  terminationFired_ = false;
  struct Release {
    const ompl::base::PlannerTerminationCondition*& slot;
    ~Release() { slot = nullptr; }
  } release{ptc_};
  // A solution as short as the admissible heuristic cannot be improved: no more work
  // (and no batches of samples in a degenerate informed set).
  if (provenOptimal()) return;
  if (continueReverseSearch()) {
    iterateReverseSearch();
  } else if (continueForwardSearch()) {
    iterateForwardSearch();
  } else {
    improveApproximation(ptc);
  }
}

namespace planner {

double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace planner

bool JITstar::Impl::terminating() {
  if (terminationFired_) return true;
  if (ptc_ == nullptr) return false;
  // The caller's loop looked at it before this iteration: another look only after
  // kInIterationTerminationPeriod (a look can count as an iteration).
  const double now = planner::threadCpuSeconds();
  if (now - lastTerminationLook_ < planner::kInIterationTerminationPeriod) return false;
  lastTerminationLook_ = now;
  terminationFired_ = (*ptc_)();
  return terminationFired_;
}

JITstarStatistics JITstar::Impl::statistics() const {
  JITstarStatistics s = counters_;
  s.stateCollisionChecks = validator_.counters().stateChecks;
  s.edgeCollisionChecks = validator_.counters().edgeChecks;
  s.vertices = graph_.size();
  s.goalStates = goals_.size();
  s.bestCost = bestCost_;
  return s;
}

std::vector<const ompl::base::State*> JITstar::Impl::approximatePath(double& distanceToGoal) const {
  std::vector<const ompl::base::State*> path;
  distanceToGoal = kInf;
  if (closestToGoal_ == kNoVertex || !forwardValid(closestToGoal_)) return path;
  for (VertexId v = closestToGoal_; v != kNoVertex; v = graph_[v].forwardParent)
    path.push_back(graph_[v].state);
  std::reverse(path.begin(), path.end());
  pdef_->getGoal()->isSatisfied(path.back(), &distanceToGoal);
  return path;
}

std::vector<JITstar::Impl::KeptEdge> JITstar::Impl::currentTrees() const {
  std::vector<KeptEdge> edges;
  for (VertexId id : graph_.ids()) {
    const auto& v = graph_[id];
    if (forwardValid(id) && v.forwardParent != kNoVertex)
      edges.push_back({v.forwardParent, id, false});
  }
  for (VertexId id : graph_.ids()) {
    const auto& v = graph_[id];
    if (reverseValid(id) && v.reverseParent != kNoVertex)
      edges.push_back({v.reverseParent, id, true});
  }
  return edges;
}

void JITstar::Impl::keepSolvedTrees() {
  if (!solvedInBatch_) return;
  solvedInBatch_ = false;
  solvedTrees_ = currentTrees();
}

void JITstar::Impl::fillPlannerData(ompl::base::PlannerData& data) const {
  const auto dataVertex = [this](VertexId id) {
    return ompl::base::PlannerDataVertex(graph_[id].state, static_cast<int>(id));
  };
  for (VertexId id : graph_.ids()) {
    const auto& v = graph_[id];
    const ompl::base::PlannerDataVertex vertex = dataVertex(id);
    if (v.isStart) {
      data.addStartVertex(vertex);
    } else if (v.isGoal) {
      data.addGoalVertex(vertex);
    } else {
      data.addVertex(vertex);
    }
  }
  // The trees that found the best path: the running batch's when they did (or when there
  // is no solution yet), else those kept at the end of the batch that did. A run that
  // ends early in a batch would otherwise hand over the batch's unfinished (often empty)
  // forward tree.
  const std::vector<KeptEdge> edges =
      solvedInBatch_ || solvedTrees_.empty() ? currentTrees() : solvedTrees_;
  // The forward tree first, then the reverse tree, from the goal: reverse parent -> child.
  // An edge already in the forward tree with that direction is in both.
  for (const KeptEdge& e : edges) {
    if (e.reverse) continue;
    data.addEdge(dataVertex(e.parent), dataVertex(e.child), TreeEdge(TreeEdge::kForward));
  }
  for (const KeptEdge& e : edges) {
    if (!e.reverse) continue;
    const unsigned from = data.vertexIndex(dataVertex(e.parent));
    const unsigned to = data.vertexIndex(dataVertex(e.child));
    unsigned trees = TreeEdge::kReverse;
    if (from != ompl::base::PlannerData::INVALID_INDEX &&
        to != ompl::base::PlannerData::INVALID_INDEX && data.edgeExists(from, to)) {
      trees |= TreeEdge::kForward;
      data.removeEdge(from, to);
    }
    data.addEdge(dataVertex(e.parent), dataVertex(e.child), TreeEdge(trees));
  }
}

}  // namespace jitstar
