// JIT Sample: states added around a blocked edge lie in the lens X_R, in the informed
// set, inside the bounds, and are collision-free.
#include <gtest/gtest.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <cmath>

#include "PlannerInternals.h"
#include "jit/LensRegion.h"
#include "jitstar/Problem.h"

namespace jitstar {
namespace {

TEST(JitSample, AddsValidStatesInsideTheLensAndTheInformedSet) {
  for (std::size_t dim : {2u, 4u, 8u}) {
    SCOPED_TRACE("dimension " + std::to_string(dim));
    const Problem problem = makeNarrowPassage(dim);
    auto setup = makeSetup(problem);
    JITstar planner(setup.si);
    planner.setSeed(3);
    planner.setJitSampleDensity(50.0);
    planner.setMaxJitSamples(200);
    planner.setProblemDefinition(setup.pdef);
    planner.setup();
    JITstar::Impl::TestAccess impl(planner);
    ASSERT_TRUE(impl.started());
    // A pretend solution makes the informed set a proper subset of the space.
    impl.setBestCost(0.6);
    // An edge that crosses the wall near the passage.
    ompl::base::ScopedState<> a(setup.si), b(setup.si);
    for (std::size_t i = 0; i < dim; ++i) a[i] = b[i] = 0.0;
    a[0] = -0.15;
    b[0] = 0.15;
    a[1] = b[1] = 0.02;
    const auto s = impl.addVertex(a.get(), false);
    const auto t = impl.addVertex(b.get(), false);
    impl.graph().startBatch(impl.informedMeasure());
    const std::size_t before = impl.graph().size();
    const std::size_t added = impl.jitSample(s, t);
    ASSERT_GT(added, 0u);
    EXPECT_EQ(impl.graph().size(), before + added);
    const auto* xs = a->as<ompl::base::RealVectorStateSpace::StateType>()->values;
    const auto* xt = b->as<ompl::base::RealVectorStateSpace::StateType>()->values;
    const double c = setup.si->distance(a.get(), b.get());
    std::size_t checked = 0;
    for (auto id : impl.graph().ids()) {
      if (id == s || id == t || impl.graph()[id].isStart || impl.graph()[id].isGoal) continue;
      const auto* x =
          impl.graph()[id].state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
      EXPECT_TRUE(planner::jit::inLens(x, xs, xt, c, dim));
      const std::vector<double> p(x, x + dim);
      EXPECT_TRUE(problem.isValid(p.data()));
      double g = 0, h = 0;
      for (std::size_t i = 0; i < dim; ++i) {
        g += (p[i] - problem.start[i]) * (p[i] - problem.start[i]);
        h += (p[i] - problem.goal[i]) * (p[i] - problem.goal[i]);
      }
      EXPECT_LT(std::sqrt(g) + std::sqrt(h), 0.6);
      ++checked;
    }
    EXPECT_EQ(checked, added);
  }
}

}  // namespace
}  // namespace jitstar
