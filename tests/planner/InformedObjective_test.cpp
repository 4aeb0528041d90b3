// JIT* samples the prolate hyperspheroid only for objectives whose cost is never below
// the Euclidean path length (path length, length plus a penalty); for any other
// objective it samples uniformly and keeps what the objective's heuristic admits, so
// that no cheaper path is left out of the informed set.
#include <gtest/gtest.h>
#include <ompl/base/OptimizationObjective.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/terminationconditions/IterationTerminationCondition.h>

#include <memory>

#include "PlannerInternals.h"
#include "jitstar/JITstar.h"
#include "jitstar/ManipulabilityObjective.h"
#include "jitstar/Problem.h"

namespace jitstar {
namespace {

namespace ob = ompl::base;
using RV = ob::RealVectorStateSpace::StateType;

/** Half the Euclidean length: every path costs less than its length. */
class HalfLengthObjective : public ob::OptimizationObjective {
 public:
  explicit HalfLengthObjective(const ob::SpaceInformationPtr& si) : ob::OptimizationObjective(si) {
    description_ = "Half path length";
  }
  ob::Cost stateCost(const ob::State*) const override { return identityCost(); }
  ob::Cost motionCost(const ob::State* a, const ob::State* b) const override {
    return ob::Cost(0.5 * si_->distance(a, b));
  }
  ob::Cost motionCostHeuristic(const ob::State* a, const ob::State* b) const override {
    return motionCost(a, b);
  }
};

/** A box between start and goal that leaves their midpoint (the PHS centre) free. */
Problem offCentreWall() {
  Problem p;
  p.bounds = {{-1.0, 1.0}, {-1.0, 1.0}};
  p.start = {-0.8, 0.0};
  p.goal = {0.8, 0.0};
  p.boxes = {{{-0.3, 0.0}, {0.1, 0.6}}};
  p.resolution = 1e-3;
  return p;
}

/** Vertices of the planner's graph at exactly the point (x, y). */
std::size_t verticesAt(const JITstar& planner, const ob::SpaceInformationPtr& si, double x,
                       double y) {
  ob::PlannerData data(si);
  planner.getPlannerData(data);
  std::size_t n = 0;
  for (unsigned int i = 0; i < data.numVertices(); ++i) {
    const double* v = data.getVertex(i).getState()->as<RV>()->values;
    if (v[0] == x && v[1] == y) ++n;
  }
  return n;
}

TEST(JITstarInformedSampling, AnObjectiveBelowPathLengthSamplesItsWholeInformedSet) {
  const Problem problem = offCentreWall();
  auto setup = makeSetup(problem);
  setup.pdef->setOptimizationObjective(std::make_shared<HalfLengthObjective>(setup.si));
  JITstar planner(setup.si);
  planner.setSeed(4);
  planner.setProblemDefinition(setup.pdef);
  planner.setup();
  ASSERT_EQ(planner.solve(ob::IterationTerminationCondition(4000)),
            ob::PlannerStatus::EXACT_SOLUTION);
  const auto stats = planner.statistics();
  EXPECT_GE(stats.batches, 2u);  // at least one drawn after the first solution
  // The hyperspheroid of diameter c_best (a cost, half a length) is smaller than the
  // focal segment: its draws all land on its centre, and the search stops improving.
  EXPECT_LE(verticesAt(planner, setup.si, 0.0, 0.0), 1u);
  // Uniform draws filtered by the heuristic keep improving toward the optimum (half
  // the length of the shortest path, about 0.5 * 1.78).
  EXPECT_LT(planner.bestCost(), 0.5 * 1.85);
}

TEST(JITstarInformedSampling, PathLengthAndTheManipulabilityObjectiveKeepTheHyperspheroid) {
  // Both are bounded below by the length, so the PHS holds their informed sets: every
  // batch sample after the first solution lies inside it.
  const Problem problem = offCentreWall();
  for (const bool manipulability : {false, true}) {
    SCOPED_TRACE(manipulability ? "manipulability objective" : "path length");
    auto setup = makeSetup(problem);
    if (manipulability)
      setup.pdef->setOptimizationObjective(std::make_shared<ManipulabilityObjective>(
          setup.si, [](const ob::State*) { return 0.1; }, 1.0, 0.05));
    JITstar planner(setup.si);
    planner.setSeed(4);
    planner.setProblemDefinition(setup.pdef);
    planner.setup();
    EXPECT_TRUE(JITstar::Impl::TestAccess(planner).usesHyperspheroid());
    ASSERT_EQ(planner.solve(ob::IterationTerminationCondition(3000)),
              ob::PlannerStatus::EXACT_SOLUTION);
  }
}

}  // namespace
}  // namespace jitstar
