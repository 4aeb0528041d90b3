// The clearance certificate of straight motions against an independent exact reference:
// segments against balls (the closest point of a segment to a centre) in R^2 and R^3.
#include "refine/ClearanceCertificate.h"

#include <gtest/gtest.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <random>
#include <vector>

namespace ob = ompl::base;

namespace {

using Point = std::vector<double>;
using jitstar::planner::refine::CertificateLimits;
using jitstar::planner::refine::certifyMotion;

struct Ball {
  Point centre;
  double radius;
};

double distance(const Point& a, const Point& b) {
  double s = 0.0;
  for (std::size_t d = 0; d < a.size(); ++d) s += (a[d] - b[d]) * (a[d] - b[d]);
  return std::sqrt(s);
}

/** The distance from the segment a-b to the point c (exact up to rounding). */
double segmentDistance(const Point& a, const Point& b, const Point& c) {
  double ab2 = 0.0, t = 0.0;
  for (std::size_t d = 0; d < a.size(); ++d) {
    ab2 += (b[d] - a[d]) * (b[d] - a[d]);
    t += (c[d] - a[d]) * (b[d] - a[d]);
  }
  t = ab2 > 0.0 ? std::clamp(t / ab2, 0.0, 1.0) : 0.0;
  Point x(a.size());
  for (std::size_t d = 0; d < a.size(); ++d) x[d] = a[d] + t * (b[d] - a[d]);
  return distance(x, c);
}

class CertificateTest : public ::testing::TestWithParam<std::size_t> {
 protected:
  void SetUp() override {
    n_ = GetParam();
    auto space = std::make_shared<ob::RealVectorStateSpace>(n_);
    space->setBounds(-10.0, 10.0);
    si_ = std::make_shared<ob::SpaceInformation>(space);
    si_->setStateValidityChecker([](const ob::State*) { return true; });
    si_->setup();
    a_ = si_->allocState();
    b_ = si_->allocState();
    scratch_ = si_->allocState();
  }
  void TearDown() override {
    si_->freeState(a_);
    si_->freeState(b_);
    si_->freeState(scratch_);
  }
  Point point(const ob::State* s) const {
    const auto* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
    return Point(v, v + n_);
  }
  static void set(ob::State* s, const Point& p) {
    auto* v = s->as<ob::RealVectorStateSpace::StateType>()->values;
    std::copy(p.begin(), p.end(), v);
  }
  /** Exact clearance among the balls: the distance to the nearest ball (0 inside one). */
  jitstar::planner::refine::ClearanceFn clearance(const std::vector<Ball>& balls) const {
    return [this, balls](const ob::State* s) {
      const Point x = point(s);
      double best = std::numeric_limits<double>::infinity();
      for (const Ball& b : balls) best = std::min(best, distance(x, b.centre) - b.radius);
      return std::max(best, 0.0);
    };
  }
  std::size_t n_{0};
  ob::SpaceInformationPtr si_;
  ob::State* a_{nullptr};
  ob::State* b_{nullptr};
  ob::State* scratch_{nullptr};
};

TEST_P(CertificateTest, NeverCertifiesAMotionThatMeetsAnObstacle) {
  std::mt19937 rng(static_cast<unsigned>(n_));
  std::uniform_real_distribution<double> u(-5.0, 5.0), r(0.3, 1.5);
  std::vector<Ball> balls;
  for (int k = 0; k < 12; ++k) {
    Point c(n_);
    for (auto& v : c) v = u(rng);
    balls.push_back({c, r(rng)});
  }
  const auto fn = clearance(balls);
  CertificateLimits limits;
  limits.minClearance = 1e-9;
  limits.maxEvaluations = 1000000;
  int free = 0, blocked = 0;
  for (int i = 0; i < 4000; ++i) {
    Point a(n_), b(n_);
    for (auto& v : a) v = u(rng);
    for (auto& v : b) v = u(rng);
    set(a_, a);
    set(b_, b);
    double gap = std::numeric_limits<double>::infinity();  // the segment's clearance
    for (const Ball& ball : balls)
      gap = std::min(gap, segmentDistance(a, b, ball.centre) - ball.radius);
    const auto c = certifyMotion(*si_, fn, a_, b_, limits, scratch_);
    if (gap <= 0.0) {
      ++blocked;
      EXPECT_FALSE(c.free) << "motion " << i << " meets a ball (gap " << gap << ")";
    } else if (gap > 1e-6) {
      // Free with a margin: the certificate finds it (its balls shrink to the gap, not
      // below it).
      ++free;
      EXPECT_TRUE(c.free) << "motion " << i << " is free by " << gap;
    }
  }
  EXPECT_GT(blocked, 100);
  EXPECT_GT(free, 100);
}

TEST_P(CertificateTest, CertifiesAMotionThatGrazesACornerOnlyOutsideIt) {
  // Balls shrunk to points of a corner: a motion passing at distance e of the point (e
  // from 1e-3 down to -1e-12, through it) is certified exactly when e > 0 and e is above
  // the minimum clearance.
  const Point centre(n_, 0.0);
  const auto fn = clearance({{centre, 0.0}});
  CertificateLimits limits;
  limits.minClearance = 1e-10;
  limits.maxEvaluations = 100000;
  for (double e : {1e-3, 1e-6, 1e-9, 1e-11, 0.0, -1e-12}) {
    Point a(n_, 0.0), b(n_, 0.0);
    a[0] = -3.0;
    b[0] = 2.0;
    a[1] = b[1] = e;
    set(a_, a);
    set(b_, b);
    const auto c = certifyMotion(*si_, fn, a_, b_, limits, scratch_);
    EXPECT_EQ(c.free, std::abs(e) >= 1e-9) << "offset " << e;
    // Steps grow geometrically away from the corner: few evaluations even at 1e-9.
    if (c.free) {
      EXPECT_LT(c.evaluations, 200u) << "offset " << e;
    }
  }
}

TEST_P(CertificateTest, GivesUpAtItsEvaluationLimit) {
  // Along a wall at a small distance (a ball so large that its surface is nearly flat):
  // many small steps. Not certified within 10 evaluations; certified with enough.
  Point centre(n_, 0.0);
  centre[1] = -1000.0;
  const auto fn = clearance({{centre, 1000.0 - 0.01}});
  Point a(n_, 0.0), b(n_, 0.0);
  a[0] = -1.0;
  b[0] = 1.0;
  set(a_, a);
  set(b_, b);
  CertificateLimits limits;
  limits.minClearance = 1e-9;
  limits.maxEvaluations = 10;
  const auto few = certifyMotion(*si_, fn, a_, b_, limits, scratch_);
  EXPECT_FALSE(few.free);
  EXPECT_LE(few.evaluations, 10u);
  limits.maxEvaluations = 1000;
  const auto many = certifyMotion(*si_, fn, a_, b_, limits, scratch_);
  EXPECT_TRUE(many.free);
  EXPECT_GT(many.evaluations, 10u);
  // An end state in an obstacle, or closer than the minimum: never certified.
  limits.minClearance = 0.02;
  EXPECT_FALSE(certifyMotion(*si_, fn, a_, b_, limits, scratch_).free);
}

INSTANTIATE_TEST_SUITE_P(Dimensions, CertificateTest, ::testing::Values(2, 3));

}  // namespace
