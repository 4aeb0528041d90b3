#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "jitstar/Problem.h"
#include "support/PathAssertions.h"

namespace jitstar {
namespace {

bool boxContains(const Box& b, const std::vector<double>& x) {
  for (std::size_t d = 0; d < x.size(); ++d) {
    if (std::abs(x[d] - b.center[d]) > 0.5 * b.widths[d]) return false;
  }
  return true;
}

bool sameProblem(const Problem& a, const Problem& b) {
  if (a.type != b.type || a.seed != b.seed || a.bounds != b.bounds || a.start != b.start ||
      a.goal != b.goal || a.resolution != b.resolution || a.optimalCost != b.optimalCost ||
      a.boxes.size() != b.boxes.size()) {
    return false;
  }
  for (std::size_t k = 0; k < a.boxes.size(); ++k) {
    if (a.boxes[k].center != b.boxes[k].center || a.boxes[k].widths != b.boxes[k].widths) {
      return false;
    }
  }
  return true;
}

std::vector<double> point(std::size_t n, double x, double y, double rest = 0.0) {
  std::vector<double> p(n, rest);
  p[0] = x;
  p[1] = y;
  return p;
}

class NarrowPassageTest : public ::testing::TestWithParam<std::size_t> {};

TEST_P(NarrowPassageTest, MatchesPdtDefinition) {
  const std::size_t n = GetParam();
  const Problem p = makeNarrowPassage(n);
  EXPECT_EQ(p.type, "np");
  EXPECT_FALSE(p.seed.has_value());
  ASSERT_EQ(p.dimension(), n);
  for (const auto& b : p.bounds) {
    EXPECT_EQ(b.first, -0.5);
    EXPECT_EQ(b.second, 0.5);
  }
  EXPECT_EQ(p.start, point(n, -0.2, 0.0));
  EXPECT_EQ(p.goal, point(n, 0.2, 0.0));
  EXPECT_EQ(p.resolution, 5e-6);
  ASSERT_TRUE(p.optimalCost.has_value());
  EXPECT_NEAR(*p.optimalCost, 0.4236067977499790, 1e-12);
  EXPECT_EQ(p.boxes.size(), 2u);

  // The wall blocks x in [-0.1, 0.1] except for y in (0.05, 0.15), in every other
  // coordinate up to the bounds.
  for (double rest : {0.0, -0.5, 0.5, 0.3}) {
    EXPECT_FALSE(p.isValid(point(n, 0.0, 0.0, rest).data()));
    EXPECT_FALSE(p.isValid(point(n, -0.1, 0.0, rest).data()));
    EXPECT_FALSE(p.isValid(point(n, 0.1, 0.3, rest).data()));
    EXPECT_FALSE(p.isValid(point(n, 0.0, 0.049, rest).data()));
    EXPECT_FALSE(p.isValid(point(n, 0.0, 0.151, rest).data()));
    EXPECT_FALSE(p.isValid(point(n, 0.0, -0.5, rest).data()));
    EXPECT_FALSE(p.isValid(point(n, 0.0, 0.5, rest).data()));
    EXPECT_TRUE(p.isValid(point(n, 0.0, 0.1, rest).data()));
    EXPECT_TRUE(p.isValid(point(n, 0.0, 0.051, rest).data()));
    EXPECT_TRUE(p.isValid(point(n, 0.0, 0.149, rest).data()));
    EXPECT_TRUE(p.isValid(point(n, -0.101, 0.0, rest).data()));
    EXPECT_TRUE(p.isValid(point(n, 0.101, 0.0, rest).data()));
  }
  // Outside the bounds is invalid.
  if (n > 2) {
    EXPECT_FALSE(p.isValid(point(n, -0.3, 0.0, 0.51).data()));
  }
  EXPECT_FALSE(p.isValid(point(n, -0.51, 0.0).data()));
  EXPECT_FALSE(p.isValid(point(n, -0.3, -0.5000001).data()));

  // A path through the passage is valid, and its length is the sum of its segments.
  const std::vector<std::vector<double>> path = {p.start, point(n, -0.1, 0.1), point(n, 0.1, 0.1),
                                                 p.goal};
  const PathCheck check = validatePath(p, path);
  EXPECT_TRUE(check.valid) << check.reason;
  EXPECT_NEAR(check.length, 0.2 + 2.0 * std::sqrt(0.02), 1e-12);
  EXPECT_GT(check.length, *p.optimalCost);
}

INSTANTIATE_TEST_SUITE_P(Dimensions, NarrowPassageTest, ::testing::Values(2, 3, 4, 8, 16));

TEST(NarrowPassage, RejectsDimensionBelowTwo) {
  EXPECT_THROW(makeNarrowPassage(1), ProblemError);
  EXPECT_THROW(makeNarrowPassage(0), ProblemError);
  EXPECT_THROW(makeProblem("np", 1, 1), ProblemError);
}

class RandomRectanglesTest : public ::testing::TestWithParam<std::size_t> {};

TEST_P(RandomRectanglesTest, HasPdtLayoutAndStraddlingBoxes) {
  const std::size_t n = GetParam();
  for (std::uint64_t seed : {1u, 2u, 42u, 12345u}) {
    const Problem rr = makeRandomRectangles(n, seed);
    const Problem pdt = makeRandomRectangles(n, seed, true);
    EXPECT_EQ(rr.type, "rr");
    EXPECT_EQ(pdt.type, "rr-pdt");
    EXPECT_EQ(rr.seed, seed);
    EXPECT_EQ(pdt.seed, seed);
    ASSERT_EQ(rr.boxes.size(), 50u);
    ASSERT_EQ(pdt.boxes.size(), 35u);
    EXPECT_EQ(rr.start, std::vector<double>(n, -0.1));
    EXPECT_EQ(rr.goal, std::vector<double>(n, 0.4));
    EXPECT_EQ(rr.resolution, 5e-6);
    EXPECT_FALSE(rr.optimalCost.has_value());
    EXPECT_TRUE(rr.isValid(rr.start.data()));
    EXPECT_TRUE(rr.isValid(rr.goal.data()));
    EXPECT_NO_THROW(rr.validate());

    for (std::size_t k = 0; k < rr.boxes.size(); ++k) {
      const Box& b = rr.boxes[k];
      ASSERT_EQ(b.center.size(), n);
      ASSERT_EQ(b.widths.size(), n);
      EXPECT_FALSE(boxContains(b, rr.start)) << "box " << k;
      EXPECT_FALSE(boxContains(b, rr.goal)) << "box " << k;
      for (std::size_t d = 0; d < n; ++d) {
        EXPECT_GE(b.widths[d], 0.1);
        EXPECT_LE(b.widths[d], 0.2);
      }
      if (k < 35) {
        // PDT's uniform boxes: the same draws with and without the extra boxes.
        EXPECT_EQ(b.center, pdt.boxes[k].center);
        EXPECT_EQ(b.widths, pdt.boxes[k].widths);
        for (std::size_t d = 0; d < n; ++d) {
          EXPECT_GE(b.center[d], -0.5);
          EXPECT_LE(b.center[d], 0.5);
        }
      } else {
        // Centre = start + s (goal - start) + offset in [-0.05, 0.05]^n; here every
        // coordinate of start (goal) is the same, so coordinates differ by at most 0.1.
        const auto [lo, hi] = std::minmax_element(b.center.begin(), b.center.end());
        EXPECT_LE(*hi - *lo, 0.1 + 1e-12) << "box " << k;
        EXPECT_GE(*lo, -0.15 - 1e-12);
        EXPECT_LE(*hi, 0.45 + 1e-12);
      }
    }
  }
}

TEST_P(RandomRectanglesTest, DeterministicPerSeedAndDifferentAcrossSeeds) {
  const std::size_t n = GetParam();
  EXPECT_TRUE(sameProblem(makeRandomRectangles(n, 7), makeRandomRectangles(n, 7)));
  EXPECT_TRUE(sameProblem(makeProblem("rr", n, 7), makeRandomRectangles(n, 7)));
  EXPECT_TRUE(sameProblem(makeProblem("rr-pdt", n, 7), makeRandomRectangles(n, 7, true)));
  EXPECT_FALSE(sameProblem(makeRandomRectangles(n, 7), makeRandomRectangles(n, 8)));
  EXPECT_FALSE(sameProblem(makeRandomRectangles(n, 7, true), makeRandomRectangles(n, 8, true)));
  EXPECT_NE(makeRandomRectangles(n, 1).boxes[0].center, makeRandomRectangles(n, 2).boxes[0].center);
}

INSTANTIATE_TEST_SUITE_P(Dimensions, RandomRectanglesTest, ::testing::Values(2, 4, 8, 16));

TEST(RandomRectangles, StraddlingBoxesBlockTheStraightLineInHighDimensions) {
  // The reason for the extra boxes: in R^16 PDT's uniform boxes leave the straight line
  // free, the straddling ones (almost always) do not.
  int blockedRr = 0, blockedPdt = 0;
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    const Problem rr = makeRandomRectangles(16, seed);
    const Problem pdt = makeRandomRectangles(16, seed, true);
    blockedRr += validatePath(rr, {rr.start, rr.goal}).valid ? 0 : 1;
    blockedPdt += validatePath(pdt, {pdt.start, pdt.goal}).valid ? 0 : 1;
  }
  EXPECT_GE(blockedRr, 9);
  EXPECT_LE(blockedPdt, 2);
}

TEST(RandomRectangles, GoldenValuesPinTheGenerator) {
  // The generator is part of the problem definition: these values must not change on
  // any platform or standard library (std::mt19937_64 is fully specified, and the
  // uniform numbers are computed from its raw output).
  std::mt19937_64 reference(5489u);
  reference.discard(9999);
  ASSERT_EQ(reference(), 9981545732273789042ull);  // the standard's required value

  const Problem p = makeRandomRectangles(4, 1);
  const std::uint64_t raw = std::mt19937_64(1)();
  const double u = static_cast<double>(raw >> 11) * 0x1.0p-53;
  EXPECT_EQ(p.boxes[0].center[0], -0.5 + u);
  EXPECT_EQ(p.boxes[0].center[0], -0.36612335598746737);
  EXPECT_EQ(p.boxes[0].widths[3], 0.10744250400711668);
  EXPECT_EQ(p.boxes[49].center[0], 0.3254672072129532);  // a straddling box
  EXPECT_EQ(p.boxes[49].widths[3], 0.12671824626195777);
}

TEST(MakeProblem, UnknownTypeNamesTheValidOnes) {
  try {
    makeProblem("maze", 4, 1);
    FAIL() << "expected ProblemError";
  } catch (const ProblemError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("maze"), std::string::npos) << what;
    EXPECT_NE(what.find("np, rr, rr-pdt"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace jitstar
