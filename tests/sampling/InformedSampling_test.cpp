#include "planner/sampling/InformedSampling.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <stdexcept>
#include <vector>

#include "planner/geometry/UnitBall.h"
#include "support/Statistics.h"

namespace jitstar::planner::sampling {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

using jitstar::testing::binomialTolerance;

std::vector<double> randomPoint(ompl::RNG& rng, std::size_t n, double lo, double hi) {
  std::vector<double> x(n);
  for (double& v : x) {
    v = rng.uniformReal(lo, hi);
  }
  return x;
}

// Normalised radius of x in the PHS frame: <= 1 iff x is in the ellipsoid with semi-axes
// cbest/2 (along the focal axis) and sqrt(cbest^2 - cmin^2)/2.
double normalisedRadius(const PhsSampler& phs, double cbest, const double* x) {
  const std::size_t n = phs.dimension();
  const double a1 = 0.5 * cbest;
  const double a2 = 0.5 * std::sqrt(cbest * cbest - phs.minCost() * phs.minCost());
  double axial = 0.0;
  double r2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double e = x[i] - phs.centre()[i];
    axial += e * phs.axis()[i];
    r2 += e * e;
  }
  const double perp2 = std::max(0.0, r2 - axial * axial);
  return std::sqrt(axial * axial / (a1 * a1) + perp2 / (a2 * a2));
}

TEST(InformedSampling, MeasureKnownValues) {
  // Ellipse: pi a b with a = cbest/2, b = sqrt(cbest^2 - cmin^2)/2.
  EXPECT_NEAR(prolateHyperspheroidMeasure(2, 3.0, 5.0), kPi * 2.5 * 2.0, 1e-12);
  // Prolate spheroid: 4/3 pi a b^2.
  EXPECT_NEAR(prolateHyperspheroidMeasure(3, 3.0, 5.0), 4.0 / 3.0 * kPi * 2.5 * 4.0, 1e-12);
  // cmin = 0: the ball of radius cbest / 2.
  for (std::size_t n = 1; n <= 16; ++n) {
    EXPECT_NEAR(prolateHyperspheroidMeasure(n, 0.0, 3.0), planner::geometry::ballMeasure(n, 1.5),
                1e-13 * planner::geometry::ballMeasure(n, 1.5));
  }
  // n = 1: the segment [a - (cbest - cmin)/2, b + (cbest - cmin)/2] has length cbest.
  EXPECT_NEAR(prolateHyperspheroidMeasure(1, 1.0, 2.5), 2.5, 1e-14);
  EXPECT_EQ(prolateHyperspheroidMeasure(4, 2.0, 2.0), 0.0);
  EXPECT_EQ(prolateHyperspheroidMeasure(4, 2.0, 1.0), 0.0);
  EXPECT_EQ(prolateHyperspheroidMeasure(4, 2.0, kInf), kInf);
  EXPECT_TRUE(std::isnan(prolateHyperspheroidMeasure(4, 2.0, kNaN)));
  EXPECT_TRUE(std::isnan(prolateHyperspheroidMeasure(4, kNaN, 3.0)));
  // Monotone in cbest.
  double previous = 0.0;
  for (double cbest = 2.05; cbest < 6.0; cbest += 0.1) {
    const double m = prolateHyperspheroidMeasure(6, 2.0, cbest);
    EXPECT_GT(m, previous);
    previous = m;
  }
}

TEST(InformedSampling, MeasureMatchesMonteCarlo) {
  // Foci on the first axis; sample the axis-aligned box around the PHS and count.
  constexpr std::size_t kSamples = 400000;
  ompl::RNG rng(1357911u);
  for (std::size_t n : {2, 4, 8}) {
    const double cmin = 2.0;
    const double cbest = 2.6;
    std::vector<double> a(n, 0.0);
    std::vector<double> b(n, 0.0);
    a[0] = -0.5 * cmin;
    b[0] = 0.5 * cmin;
    const PhsSampler phs(a, b);
    const double a1 = 0.5 * cbest;
    const double a2 = 0.5 * std::sqrt(cbest * cbest - cmin * cmin);
    std::vector<double> x(n);
    std::size_t inside = 0;
    for (std::size_t k = 0; k < kSamples; ++k) {
      x[0] = rng.uniformReal(-a1, a1);
      for (std::size_t i = 1; i < n; ++i) {
        x[i] = rng.uniformReal(-a2, a2);
      }
      inside += phs.focalSum(x.data()) <= cbest ? 1 : 0;
    }
    const double box = 2.0 * a1 * std::pow(2.0 * a2, static_cast<double>(n) - 1.0);
    const double p = prolateHyperspheroidMeasure(n, cmin, cbest) / box;
    EXPECT_DOUBLE_EQ(phs.measure(cbest), prolateHyperspheroidMeasure(n, cmin, cbest));
    EXPECT_NEAR(static_cast<double>(inside) / kSamples, p, binomialTolerance(p, kSamples))
        << "n = " << n;
  }
}

TEST(InformedSampling, UnitBallSamplerIsUniform) {
  constexpr std::size_t kSamples = 100000;
  ompl::RNG rng(42u);
  for (std::size_t n : {1, 2, 3, 8, 16}) {
    std::vector<double> x(n);
    std::size_t innerHalf = 0;  // radius^n < 1/2
    std::size_t positiveFirst = 0;
    for (std::size_t k = 0; k < kSamples; ++k) {
      planner::geometry::sampleUniformInUnitBall(rng, n, x.data());
      double r2 = 0.0;
      for (double v : x) {
        r2 += v * v;
      }
      ASSERT_LE(r2, 1.0 + 1e-12);
      innerHalf += std::pow(std::sqrt(r2), static_cast<double>(n)) < 0.5 ? 1 : 0;
      positiveFirst += x[0] > 0.0 ? 1 : 0;
    }
    EXPECT_NEAR(static_cast<double>(innerHalf) / kSamples, 0.5, binomialTolerance(0.5, kSamples));
    EXPECT_NEAR(static_cast<double>(positiveFirst) / kSamples, 0.5,
                binomialTolerance(0.5, kSamples));
  }
}

TEST(InformedSampling, SamplesAreInsideAndUniform) {
  constexpr std::size_t kSamples = 50000;
  ompl::RNG rng(24680u);
  for (std::size_t n : {2, 3, 4, 8, 16}) {
    const std::vector<double> a = randomPoint(rng, n, -3.0, 3.0);
    const std::vector<double> b = randomPoint(rng, n, -3.0, 3.0);
    const PhsSampler phs(a, b);
    ASSERT_EQ(phs.dimension(), n);
    for (double stretch : {1.01, 1.3, 3.0}) {
      const double cbest = stretch * phs.minCost();
      // A sub-volume: the PHS of a smaller cbest' has measure ratio m(cbest')/m(cbest).
      const double cinner = 0.5 * (phs.minCost() + cbest);
      const double pInner = phs.measure(cinner) / phs.measure(cbest);
      std::vector<double> x(n);
      std::vector<double> mean(n, 0.0);
      std::size_t inInner = 0;
      std::size_t inHalfScaled = 0;  // within the PHS scaled by 0.5^(1/n) about its centre
      std::size_t closerToA = 0;
      for (std::size_t k = 0; k < kSamples; ++k) {
        phs.sample(rng, cbest, x.data());
        const double sum = phs.focalSum(x.data());
        ASSERT_LE(sum, cbest + 1e-12 * std::max(1.0, cbest)) << "n = " << n;
        inInner += sum <= cinner ? 1 : 0;
        const double rho = normalisedRadius(phs, cbest, x.data());
        ASSERT_LE(rho, 1.0 + 1e-9);
        inHalfScaled += std::pow(rho, static_cast<double>(n)) < 0.5 ? 1 : 0;
        double da = 0.0;
        double db = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
          mean[i] += x[i];
          da += (x[i] - a[i]) * (x[i] - a[i]);
          db += (x[i] - b[i]) * (x[i] - b[i]);
        }
        closerToA += da < db ? 1 : 0;
      }
      EXPECT_NEAR(static_cast<double>(inInner) / kSamples, pInner,
                  binomialTolerance(pInner, kSamples))
          << "n = " << n << " stretch = " << stretch;
      EXPECT_NEAR(static_cast<double>(inHalfScaled) / kSamples, 0.5,
                  binomialTolerance(0.5, kSamples))
          << "n = " << n << " stretch = " << stretch;
      EXPECT_NEAR(static_cast<double>(closerToA) / kSamples, 0.5, binomialTolerance(0.5, kSamples))
          << "n = " << n << " stretch = " << stretch;
      // The mean is the centre: each coordinate's spread is at most the transverse semi-axis.
      for (std::size_t i = 0; i < n; ++i) {
        EXPECT_NEAR(mean[i] / kSamples, phs.centre()[i],
                    5.0 * 0.5 * cbest / std::sqrt(static_cast<double>(kSamples)));
      }
    }
  }
}

TEST(InformedSampling, SpecialOrientations) {
  // Focal axis along +e1, -e1, almost e1 and along another axis; also n = 1.
  const std::vector<std::vector<double>> directions = {
      {1.0, 0.0, 0.0}, {-1.0, 0.0, 0.0}, {1.0, 1e-12, -1e-12}, {0.0, 0.0, 1.0}, {0.0, -1.0, 0.0}};
  ompl::RNG rng(11u);
  for (const auto& dir : directions) {
    const std::vector<double> a = {0.3, -0.2, 0.1};
    std::vector<double> b(3);
    for (std::size_t i = 0; i < 3; ++i) {
      b[i] = a[i] + 2.0 * dir[i];
    }
    const PhsSampler phs(a, b);
    EXPECT_NEAR(phs.minCost(), 2.0, 1e-12);
    const double cbest = 2.2;
    double x[3];
    double maxAxial = 0.0;
    for (int k = 0; k < 20000; ++k) {
      phs.sample(rng, cbest, x);
      ASSERT_LE(phs.focalSum(x), cbest + 1e-12);
      double axial = 0.0;
      for (std::size_t i = 0; i < 3; ++i) {
        axial += (x[i] - phs.centre()[i]) * phs.axis()[i];
      }
      maxAxial = std::max(maxAxial, std::fabs(axial));
    }
    // The long axis really is the focal axis: samples reach far along it.
    EXPECT_GT(maxAxial, 0.9);
    EXPECT_LE(maxAxial, 1.1 + 1e-12);
  }
  {
    const PhsSampler phs({1.0}, {3.0});
    double x;
    for (int k = 0; k < 1000; ++k) {
      phs.sample(rng, 3.0, &x);
      ASSERT_GE(x, 0.5);
      ASSERT_LE(x, 3.5);
    }
  }
}

TEST(InformedSampling, CoincidentFociGiveABall) {
  const std::vector<double> a = {1.0, 2.0, 3.0, 4.0};
  const PhsSampler phs(a, a);
  EXPECT_EQ(phs.minCost(), 0.0);
  ompl::RNG rng(5u);
  double x[4];
  for (int k = 0; k < 10000; ++k) {
    phs.sample(rng, 2.0, x);
    double r2 = 0.0;
    for (std::size_t i = 0; i < 4; ++i) {
      r2 += (x[i] - a[i]) * (x[i] - a[i]);
    }
    ASSERT_LE(r2, 1.0 + 1e-12);
  }
  EXPECT_NEAR(phs.measure(2.0), planner::geometry::unitBallMeasure(4), 1e-14);
}

TEST(InformedSampling, DegenerateAndInvalidArguments) {
  const std::vector<double> a = {0.0, 0.0};
  const std::vector<double> b = {3.0, 4.0};
  const PhsSampler phs(a, b);
  EXPECT_DOUBLE_EQ(phs.minCost(), 5.0);
  EXPECT_DOUBLE_EQ(phs.centre()[0], 1.5);
  EXPECT_DOUBLE_EQ(phs.centre()[1], 2.0);
  EXPECT_DOUBLE_EQ(phs.focalSum(a.data()), 5.0);
  ompl::RNG rng(1u);
  double x[2] = {-9.0, -9.0};
  // cbest <= cmin: the centre.
  phs.sample(rng, 5.0, x);
  EXPECT_DOUBLE_EQ(x[0], 1.5);
  EXPECT_DOUBLE_EQ(x[1], 2.0);
  x[0] = x[1] = -9.0;
  phs.sample(rng, 4.0, x);
  EXPECT_DOUBLE_EQ(x[0], 1.5);
  EXPECT_DOUBLE_EQ(x[1], 2.0);
  EXPECT_THROW(phs.sample(rng, kInf, x), std::invalid_argument);
  EXPECT_THROW(phs.sample(rng, kNaN, x), std::invalid_argument);
  EXPECT_THROW(PhsSampler({}, {}), std::invalid_argument);
  EXPECT_THROW(PhsSampler({0.0, 1.0}, {0.0}), std::invalid_argument);
  EXPECT_THROW(PhsSampler({0.0, kNaN}, {0.0, 1.0}), std::invalid_argument);
  EXPECT_THROW(PhsSampler({0.0, 1.0}, {kInf, 1.0}), std::invalid_argument);
}

}  // namespace
}  // namespace jitstar::planner::sampling
