#include "planner/jit/LensRegion.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "planner/geometry/UnitBall.h"
#include "support/Statistics.h"

namespace jitstar::planner::jit {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using jitstar::testing::binomialTolerance;
using planner::geometry::ballMeasure;
using planner::geometry::unitBallMeasure;

double circularSegment(double r, double h) {
  return r * r * std::acos((r - h) / r) - (r - h) * std::sqrt(2.0 * r * h - h * h);
}

double sphericalCap(double r, double h) { return kPi * h * h * (3.0 * r - h) / 3.0; }

// Two points c apart along a random direction in R^n, in general position.
void makeEdge(ompl::RNG& rng, std::size_t n, double c, std::vector<double>& xs,
              std::vector<double>& xt) {
  xs.resize(n);
  xt.resize(n);
  std::vector<double> dir(n);
  double norm2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    xs[i] = rng.uniformReal(-2.0, 2.0);
    dir[i] = rng.gaussian01();
    norm2 += dir[i] * dir[i];
  }
  const double scale = c / std::sqrt(norm2);
  for (std::size_t i = 0; i < n; ++i) {
    xt[i] = xs[i] + scale * dir[i];
  }
}

TEST(LensRegion, UnitBallMeasureKnownValues) {
  EXPECT_DOUBLE_EQ(unitBallMeasure(0), 1.0);
  EXPECT_DOUBLE_EQ(unitBallMeasure(1), 2.0);
  EXPECT_DOUBLE_EQ(unitBallMeasure(2), kPi);
  EXPECT_DOUBLE_EQ(unitBallMeasure(3), 4.0 * kPi / 3.0);
  EXPECT_DOUBLE_EQ(unitBallMeasure(4), kPi * kPi / 2.0);
  // zeta_n = zeta_{n-2} 2 pi / n.
  for (std::size_t n = 2; n <= 400; ++n) {
    EXPECT_NEAR(unitBallMeasure(n) / (unitBallMeasure(n - 2) * 2.0 * kPi / n), 1.0, 1e-12)
        << "n = " << n;
  }
  EXPECT_DOUBLE_EQ(ballMeasure(3, 2.0), 32.0 * kPi / 3.0);
  EXPECT_EQ(ballMeasure(3, 0.0), 0.0);
  EXPECT_EQ(ballMeasure(3, -1.0), 0.0);
}

TEST(LensRegion, CapMeasureMatchesClosedFormsInTwoAndThreeDimensions) {
  // The spec's check values.
  EXPECT_NEAR(capMeasure(3, 1.0, 0.5), 0.6545, 5e-5);
  EXPECT_NEAR(capMeasure(2, 1.0, 0.5), 0.6142, 5e-5);
  for (double r : {0.3, 1.0, 2.5}) {
    for (double u = 0.0; u <= 2.0; u += 0.05) {
      const double h = u * r;
      EXPECT_NEAR(capMeasure(2, r, h), circularSegment(r, h), 1e-12 * r * r) << r << " " << h;
      EXPECT_NEAR(capMeasure(3, r, h), sphericalCap(r, h), 1e-12 * r * r * r) << r << " " << h;
    }
  }
  // n = 1: the segment [r - h, r] of the interval [-r, r].
  EXPECT_NEAR(capMeasure(1, 2.0, 0.7), 0.7, 1e-14);
  EXPECT_NEAR(capMeasure(1, 2.0, 3.1), 3.1, 1e-14);
}

TEST(LensRegion, CapMeasureLimitsAndClamping) {
  for (std::size_t n : {1, 2, 5, 16}) {
    const double ball = ballMeasure(n, 1.5);
    EXPECT_EQ(capMeasure(n, 1.5, 0.0), 0.0);
    EXPECT_EQ(capMeasure(n, 1.5, -1.0), 0.0);
    EXPECT_NEAR(capMeasure(n, 1.5, 1.5), 0.5 * ball, 1e-12 * ball);
    EXPECT_DOUBLE_EQ(capMeasure(n, 1.5, 3.0), ball);
    EXPECT_DOUBLE_EQ(capMeasure(n, 1.5, 10.0), ball);
    EXPECT_EQ(capMeasure(n, 0.0, 1.0), 0.0);
    // Complementary caps add up to the ball; the cap grows with h.
    double previous = 0.0;
    for (double h = 0.1; h < 3.0; h += 0.1) {
      EXPECT_NEAR(capMeasure(n, 1.5, h) + capMeasure(n, 1.5, 3.0 - h), ball, 1e-12 * ball);
      const double cap = capMeasure(n, 1.5, h);
      EXPECT_GT(cap, previous);
      previous = cap;
    }
  }
  EXPECT_TRUE(std::isnan(capMeasure(3, kNaN, 1.0)));
  EXPECT_TRUE(std::isnan(capMeasure(3, 1.0, kNaN)));
  EXPECT_TRUE(std::isnan(capMeasure(0, 1.0, 0.5)));
}

TEST(LensRegion, CapMeasureMatchesCorrectedHypergeometricForm) {
  for (std::size_t n = 2; n <= 16; ++n) {
    for (double r : {0.5, 1.0, 3.0}) {
      for (double u : {0.01, 0.1, 0.25, 0.5, 0.75, 0.9, 1.0, 1.3, 1.9}) {
        const double h = u * r;
        const double ibetaForm = capMeasure(n, r, h);
        const double hyperForm = capMeasureHypergeometric(n, r, h);
        EXPECT_NEAR(hyperForm, ibetaForm, 1e-10 * ballMeasure(n, r))
            << "n = " << n << " r = " << r << " h = " << h;
      }
    }
  }
  // The paper's check values, via the hypergeometric form.
  EXPECT_NEAR(capMeasureHypergeometric(3, 1.0, 0.5), 0.6545, 5e-5);
  EXPECT_NEAR(capMeasureHypergeometric(2, 1.0, 0.5), 0.6142, 5e-5);
}

TEST(LensRegion, LensMeasureIsTwoCaps) {
  for (std::size_t n = 1; n <= 16; ++n) {
    for (double c : {0.2, 1.0, 4.0}) {
      EXPECT_DOUBLE_EQ(lensMeasure(n, c), 2.0 * capMeasure(n, c, 0.5 * c));
      EXPECT_NEAR(lensMeasure(n, c, c), lensMeasure(n, c), 1e-14 * lensMeasure(n, c));
      // Scales as c^n.
      EXPECT_NEAR(lensMeasure(n, c) / lensMeasure(n, 1.0), std::pow(c, n), 1e-12 * std::pow(c, n));
    }
    EXPECT_EQ(lensMeasure(n, 0.0), 0.0);
    // General lens: coincident balls give the ball, far-apart balls nothing.
    EXPECT_NEAR(lensMeasure(n, 1.0, 0.0), ballMeasure(n, 1.0), 1e-14 * ballMeasure(n, 1.0));
    EXPECT_EQ(lensMeasure(n, 1.0, 2.0), 0.0);
    EXPECT_EQ(lensMeasure(n, 1.0, 3.0), 0.0);
  }
  // n = 2: the lens of two unit circles one apart is 2 pi / 3 - sqrt(3) / 2.
  EXPECT_NEAR(lensMeasure(2, 1.0), 2.0 * kPi / 3.0 - std::sqrt(3.0) / 2.0, 1e-14);
  // n = 3: two caps of height 1/2: 5 pi / 12.
  EXPECT_NEAR(lensMeasure(3, 1.0), 5.0 * kPi / 12.0, 1e-14);
}

TEST(LensRegion, LensMeasureMatchesMonteCarlo) {
  constexpr std::size_t kSamples = 200000;
  ompl::RNG rng(20240611u);
  for (std::size_t n : {2, 3, 4, 8, 12, 16}) {
    const double c = 1.3;
    std::vector<double> xs;
    std::vector<double> xt;
    makeEdge(rng, n, c, xs, xt);
    // Sample the bounding ball directly (independently of drawInLens) and count.
    const double radius = c * std::sqrt(3.0) / 2.0;
    std::vector<double> x(n);
    std::size_t inside = 0;
    for (std::size_t k = 0; k < kSamples; ++k) {
      planner::geometry::sampleUniformInUnitBall(rng, n, x.data());
      for (std::size_t i = 0; i < n; ++i) {
        x[i] = 0.5 * (xs[i] + xt[i]) + radius * x[i];
      }
      inside += inLens(x.data(), xs.data(), xt.data(), c, n) ? 1 : 0;
    }
    const double bounding = ballMeasure(n, radius);
    const double p = lensMeasure(n, c) / bounding;
    EXPECT_NEAR(p, lensAcceptanceRatio(n), 1e-12 * p);
    const double estimate = static_cast<double>(inside) / kSamples;
    EXPECT_NEAR(estimate, p, binomialTolerance(p, kSamples)) << "n = " << n;
  }
}

TEST(LensRegion, LensIsInsideItsBoundingBall) {
  // Every lens point is within c sqrt(3)/2 of the midpoint: sample B(xs, c), keep lens points.
  ompl::RNG rng(7u);
  for (std::size_t n : {2, 3, 8}) {
    std::vector<double> xs;
    std::vector<double> xt;
    makeEdge(rng, n, 1.0, xs, xt);
    std::vector<double> x(n);
    double maxRadius2 = 0.0;
    for (int k = 0; k < 20000; ++k) {
      planner::geometry::sampleUniformInUnitBall(rng, n, x.data());
      for (std::size_t i = 0; i < n; ++i) {
        x[i] = xs[i] + x[i];
      }
      if (!inLens(x.data(), xs.data(), xt.data(), 1.0, n)) {
        continue;
      }
      double r2 = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        const double e = x[i] - 0.5 * (xs[i] + xt[i]);
        r2 += e * e;
      }
      maxRadius2 = std::max(maxRadius2, r2);
    }
    EXPECT_LE(maxRadius2, 0.75);
    EXPECT_GT(maxRadius2, 0.5);  // and the bound is not vacuous
  }
  EXPECT_DOUBLE_EQ(lensBoundingRadius(2.0, 2.0), std::sqrt(3.0));
  EXPECT_DOUBLE_EQ(lensBoundingRadius(2.0, 0.0), 2.0);
  EXPECT_EQ(lensBoundingRadius(2.0, 4.0), 0.0);
  EXPECT_EQ(lensBoundingRadius(0.0, 1.0), 0.0);
}

TEST(LensRegion, InLensIsStrict) {
  const double xs[2] = {0.0, 0.0};
  const double xt[2] = {1.0, 0.0};
  const double mid[2] = {0.5, 0.0};
  const double onBoundary[2] = {0.5, std::sqrt(0.75)};
  const double outside[2] = {-0.1, 0.0};
  EXPECT_TRUE(inLens(mid, xs, xt, 1.0, 2));
  EXPECT_FALSE(inLens(xs, xs, xt, 1.0, 2));  // |xs - xt| = c, not < c
  EXPECT_FALSE(inLens(outside, xs, xt, 1.0, 2));
  EXPECT_FALSE(inLens(onBoundary, xs, xt, 0.99, 2));
  EXPECT_FALSE(inLens(mid, xs, xt, 0.0, 2));
  EXPECT_FALSE(inLens(mid, xs, xt, -1.0, 2));
}

TEST(LensRegion, DrawInLensIsUniformInTheLens) {
  constexpr std::size_t kDraws = 100000;
  ompl::RNG rng(987654321u);
  for (std::size_t n : {2, 3, 4, 8, 16}) {
    const double c = 0.8;
    std::vector<double> xs;
    std::vector<double> xt;
    makeEdge(rng, n, c, xs, xt);
    std::vector<double> axis(n);
    std::vector<double> mid(n);
    for (std::size_t i = 0; i < n; ++i) {
      axis[i] = (xt[i] - xs[i]) / c;
      mid[i] = 0.5 * (xs[i] + xt[i]);
    }
    std::vector<double> x(n);
    std::size_t accepted = 0;
    std::size_t closerToSource = 0;
    std::size_t farFromBisector = 0;  // |axial offset from the midpoint| > c/4
    std::size_t inInnerBall = 0;      // within c sqrt(3)/4 of the midpoint
    for (std::size_t k = 0; k < kDraws; ++k) {
      const bool ok = drawInLens(rng, xs.data(), xt.data(), c, n, x.data());
      ASSERT_EQ(ok, inLens(x.data(), xs.data(), xt.data(), c, n));
      if (!ok) {
        continue;
      }
      ++accepted;
      double ds = 0.0;
      double dt = 0.0;
      double axial = 0.0;
      double r2 = 0.0;
      for (std::size_t i = 0; i < n; ++i) {
        ds += (x[i] - xs[i]) * (x[i] - xs[i]);
        dt += (x[i] - xt[i]) * (x[i] - xt[i]);
        axial += (x[i] - mid[i]) * axis[i];
        r2 += (x[i] - mid[i]) * (x[i] - mid[i]);
      }
      ASSERT_LT(ds, c * c);
      ASSERT_LT(dt, c * c);
      closerToSource += ds < dt ? 1 : 0;
      farFromBisector += std::fabs(axial) > 0.25 * c ? 1 : 0;
      inInnerBall += r2 < 0.1875 * c * c ? 1 : 0;
    }
    const double pAccept = lensAcceptanceRatio(n);
    EXPECT_NEAR(static_cast<double>(accepted) / kDraws, pAccept, binomialTolerance(pAccept, kDraws))
        << "n = " << n;
    ASSERT_GT(accepted, 10000u);
    const double acc = static_cast<double>(accepted);
    EXPECT_NEAR(closerToSource / acc, 0.5, binomialTolerance(0.5, accepted)) << "n = " << n;
    // The lens part beyond |axial| > c/4 is two caps of B(., c) of height c/4.
    const double pFar = capMeasure(n, c, 0.25 * c) / capMeasure(n, c, 0.5 * c);
    EXPECT_NEAR(farFromBisector / acc, pFar, binomialTolerance(pFar, accepted)) << "n = " << n;
    // The ball of radius c sqrt(3)/4 about the midpoint lies inside the lens.
    const double pInner = ballMeasure(n, c * std::sqrt(3.0) / 4.0) / lensMeasure(n, c);
    if (pInner * acc > 100.0) {
      EXPECT_NEAR(inInnerBall / acc, pInner, binomialTolerance(pInner, accepted)) << "n = " << n;
    }
  }
}

TEST(LensRegion, DrawInLensDegenerateInputs) {
  ompl::RNG rng(3u);
  const double xs[3] = {0.0, 0.0, 0.0};
  const double xt[3] = {1.0, 0.0, 0.0};
  double out[3];
  // Balls too far apart: no lens, the draw is the midpoint and is rejected.
  EXPECT_FALSE(drawInLens(rng, xs, xt, 0.5, 3, out));
  EXPECT_DOUBLE_EQ(out[0], 0.5);
  EXPECT_FALSE(drawInLens(rng, xs, xt, 0.0, 3, out));
  // Coincident centres: the lens is the ball, every draw is accepted.
  for (int k = 0; k < 1000; ++k) {
    EXPECT_TRUE(drawInLens(rng, xs, xs, 0.5, 3, out));
  }
}

TEST(LensRegion, AcceptanceRatio) {
  // n = 2: (2 pi / 3 - sqrt(3) / 2) / (3 pi / 4).
  EXPECT_NEAR(lensAcceptanceRatio(2), (2.0 * kPi / 3.0 - std::sqrt(3.0) / 2.0) / (0.75 * kPi),
              1e-14);
  double previous = 1.0;
  for (std::size_t n = 1; n <= 64; ++n) {
    const double p = lensAcceptanceRatio(n);
    EXPECT_GT(p, 0.0);
    EXPECT_LE(p, previous + 1e-15);
    EXPECT_NEAR(p, lensMeasure(n, 1.0) / ballMeasure(n, std::sqrt(3.0) / 2.0), 1e-12 * p);
    previous = p;
  }
  // n = 1: the lens (0, 1) fills its bounding segment of length sqrt(3).
  EXPECT_NEAR(lensAcceptanceRatio(1), 1.0 / std::sqrt(3.0), 1e-14);
}

TEST(LensRegion, SampleCountFormula) {
  // m = ceil(rho * lambda_R * N / lambda_f).
  EXPECT_EQ(lensSampleCount(1.0, 0.5, 100, 10.0, 1000), 5u);
  EXPECT_EQ(lensSampleCount(2.0, 0.5, 100, 10.0, 1000), 10u);
  EXPECT_EQ(lensSampleCount(1.0, 0.51, 100, 10.0, 1000), 6u);
  EXPECT_EQ(lensSampleCount(1.5, 0.3, 7, 2.0, 1000), 2u);  // ceil(1.575)
  // Clamping.
  EXPECT_EQ(lensSampleCount(1.0, 1e-9, 100, 10.0, 1000), 1u);
  EXPECT_EQ(lensSampleCount(1.0, 5.0, 100, 10.0, 20), 20u);
  EXPECT_EQ(lensSampleCount(1.0, 5.0, 100, 10.0, 50), 50u);
  EXPECT_EQ(lensSampleCount(1.0, 5.0, 100, 10.0, 51), 50u);
  EXPECT_EQ(lensSampleCount(1e300, 1e300, 100, 1e-300, 64), 64u);  // overflow
  // Degenerate inputs.
  EXPECT_EQ(lensSampleCount(1.0, 0.5, 100, 10.0, 0), 0u);
  EXPECT_EQ(lensSampleCount(1.0, 0.5, 0, 10.0, 1000), 1u);
  EXPECT_EQ(lensSampleCount(0.0, 0.5, 100, 10.0, 1000), 1u);
  EXPECT_EQ(lensSampleCount(-1.0, 0.5, 100, 10.0, 1000), 1u);
  EXPECT_EQ(lensSampleCount(1.0, 0.0, 100, 10.0, 1000), 1u);
  EXPECT_EQ(lensSampleCount(1.0, 0.5, 100, 0.0, 1000), 1u);
  EXPECT_EQ(lensSampleCount(1.0, 0.5, 100, -3.0, 1000), 1u);
  EXPECT_EQ(lensSampleCount(1.0, 0.5, 100, kInf, 1000), 1u);
  EXPECT_EQ(lensSampleCount(1.0, kInf, 100, kInf, 1000), 1u);
  EXPECT_EQ(lensSampleCount(1.0, kInf, 100, 10.0, 1000), 1000u);
  EXPECT_EQ(lensSampleCount(kInf, 0.5, 100, 10.0, 1000), 1000u);
  EXPECT_EQ(lensSampleCount(kNaN, 0.5, 100, 10.0, 1000), 1u);
  EXPECT_EQ(lensSampleCount(1.0, kNaN, 100, 10.0, 1000), 1u);
  EXPECT_EQ(lensSampleCount(1.0, 0.5, 100, kNaN, 1000), 1u);
  // Typical use: the lens of a short edge in a unit hypercube.
  const std::size_t n = 8;
  EXPECT_EQ(lensSampleCount(1.0, lensMeasure(n, 0.5), 1000, 1.0, 100),
            static_cast<std::size_t>(std::ceil(lensMeasure(n, 0.5) * 1000.0)));
}

}  // namespace
}  // namespace jitstar::planner::jit
