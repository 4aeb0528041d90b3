// Closest distance of two segments against brute force and hand-made cases.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "jitstar/DangerField.h"

namespace jitstar {
namespace {

using Eigen::Vector3d;

/** Exact distance of a point to a segment (projection clamped to the segment). */
double pointSegment(const Vector3d& p, const Segment& seg) {
  const Vector3d d = seg.b - seg.a;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - seg.a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return (seg.a + t * d - p).norm();
}

/** Brute force: a fine grid over the first segment, exact on the second. The grid
 *  minimum overestimates the truth by at most half a grid step times |b1 - a1|. */
double bruteForce(const Segment& first, const Segment& second, int steps = 4000) {
  double best = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= steps; ++i) {
    const double s = static_cast<double>(i) / steps;
    best = std::min(best, pointSegment(first.a + s * (first.b - first.a), second));
  }
  return best;
}

void expectConsistent(const Segment& p, const Segment& q) {
  const SegmentClosestPoints c = closestPoints(p, q);
  ASSERT_GE(c.s, 0.0);
  ASSERT_LE(c.s, 1.0);
  ASSERT_GE(c.t, 0.0);
  ASSERT_LE(c.t, 1.0);
  const Vector3d x = p.a + c.s * (p.b - p.a);
  const Vector3d y = q.a + c.t * (q.b - q.a);
  EXPECT_NEAR(c.distance, (x - y).norm(), 1e-12);
  const double brute = bruteForce(p, q);
  const double slack = 0.5 * (p.b - p.a).norm() / 4000.0 + 1e-12;
  EXPECT_LE(c.distance, brute + 1e-12) << "not the minimum";
  EXPECT_GE(c.distance, brute - slack) << "below the true minimum";
  // Symmetric.
  EXPECT_NEAR(segmentDistance(q, p), c.distance, 1e-12);
}

TEST(SegmentDistance, HandMadeCases) {
  const Segment xAxis{Vector3d(0, 0, 0), Vector3d(1, 0, 0)};
  // Crossing above: interior closest points, distance 1.
  const Segment above{Vector3d(0.5, -1, 1), Vector3d(0.5, 1, 1)};
  const auto c = closestPoints(xAxis, above);
  EXPECT_NEAR(c.distance, 1.0, 1e-15);
  EXPECT_NEAR(c.s, 0.5, 1e-15);
  EXPECT_NEAR(c.t, 0.5, 1e-15);
  // Parallel, overlapping in x: distance 2.
  EXPECT_NEAR(segmentDistance(xAxis, {Vector3d(0.3, 2, 0), Vector3d(3, 2, 0)}), 2.0, 1e-15);
  // Parallel, disjoint in x: corner to corner, sqrt(1 + 1).
  EXPECT_NEAR(segmentDistance(xAxis, {Vector3d(2, 1, 0), Vector3d(3, 1, 0)}), std::sqrt(2.0),
              1e-15);
  // Collinear, apart by 0.5.
  EXPECT_NEAR(segmentDistance(xAxis, {Vector3d(1.5, 0, 0), Vector3d(4, 0, 0)}), 0.5, 1e-15);
  // Anti-parallel collinear overlap: touching.
  EXPECT_NEAR(segmentDistance(xAxis, {Vector3d(2, 0, 0), Vector3d(0.5, 0, 0)}), 0.0, 1e-15);
  // Sharing an endpoint.
  EXPECT_NEAR(segmentDistance(xAxis, {Vector3d(1, 0, 0), Vector3d(1, 5, 3)}), 0.0, 1e-15);
  // Edge-interior case the four-corners rule misses: the endpoint (0.5, 1, 0.5) of the
  // second segment is closest to the interior of the first. Corners give > 1.
  const Segment tee{Vector3d(0.5, 1, 0.5), Vector3d(0.5, 3, 0.5)};
  EXPECT_NEAR(segmentDistance(xAxis, tee), std::sqrt(1.25), 1e-15);
  // Zero-length segments: point to segment and point to point.
  EXPECT_NEAR(segmentDistance(xAxis, {Vector3d(0.25, 0, 3), Vector3d(0.25, 0, 3)}), 3.0, 1e-15);
  EXPECT_NEAR(segmentDistance({Vector3d(1, 1, 1), Vector3d(1, 1, 1)},
                              {Vector3d(1, 1, 4), Vector3d(1, 1, 4)}),
              3.0, 1e-15);
  EXPECT_NEAR(segmentDistance({Vector3d(-2, 0, 0), Vector3d(-2, 0, 0)}, xAxis), 2.0, 1e-15);
}

TEST(SegmentDistance, MatchesBruteForceOnRandomSegments) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto point = [&] { return Vector3d(u(rng), u(rng), u(rng)); };
  for (int i = 0; i < 300; ++i) {
    SCOPED_TRACE(i);
    expectConsistent({point(), point()}, {point(), point()});
  }
}

TEST(SegmentDistance, MatchesBruteForceOnDegenerateSegments) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  const auto point = [&] { return Vector3d(u(rng), u(rng), u(rng)); };
  for (int i = 0; i < 100; ++i) {
    SCOPED_TRACE(i);
    const Vector3d a = point(), b = point(), offset = point();
    const Vector3d dir = b - a;
    // Parallel (and anti-parallel), shifted along and across.
    expectConsistent({a, b}, {a + offset, b + offset});
    expectConsistent({a, b}, {b + offset, a + 0.3 * dir + offset});
    // Nearly parallel.
    expectConsistent({a, b}, {a + offset, b + offset + 1e-9 * point()});
    // Collinear.
    expectConsistent({a, b}, {a + 1.2 * dir, a + 2.0 * dir});
    expectConsistent({a, b}, {a + 0.5 * dir, a - 0.5 * dir});
    // Touching at a point, zero-length, and tiny segments.
    expectConsistent({a, b}, {b, offset});
    expectConsistent({a, b}, {offset, offset});
    expectConsistent({offset, offset}, {a, b});
    expectConsistent({a, a}, {offset, offset});
    expectConsistent({a, a + 1e-13 * dir}, {offset, b});
  }
}

}  // namespace
}  // namespace jitstar
