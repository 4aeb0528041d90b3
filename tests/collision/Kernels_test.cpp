// The generic collision kernels (Kernels.h) on the vector interface (Vector.h): known
// distances, the NaN and signed-zero rules of the scalar checker, every LaneDouble lane
// equal to the double result bit for bit, and the forward kinematics kernels against
// Eigen's products.
#include "collision/Kernels.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>

#include "collision/SphereRobot.h"

namespace jitstar {
namespace {

using collision::LaneDouble;
using collision::LaneMask;
using VL = collision::VectorOps<LaneDouble>;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

/** Equal bit for bit (so +0 and -0 differ, and a NaN equals a NaN of the same bits). */
bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

TEST(Kernels, KnownDistances) {
  EXPECT_EQ(collision::boxDistanceSq(2.0, 0.5, -0.5, 1.0, 1.0, 1.0), 1.0);
  EXPECT_EQ(collision::boxDistanceSq(-3.0, 3.0, 0.0, 1.0, 1.0, 1.0), 8.0);
  EXPECT_EQ(collision::boxDistanceSq(0.5, -0.5, 0.9, 1.0, 1.0, 1.0), 0.0);  // inside
  EXPECT_EQ(collision::cylinderDistanceSq(3.0, 4.0, 0.0, 1.0, 2.0), 9.0);
  EXPECT_EQ(collision::cylinderDistanceSq(0.0, 0.0, -3.0, 1.0, 2.0), 4.0);
  EXPECT_EQ(collision::lengthSq(1.0, -2.0, 2.0), 9.0);
  EXPECT_TRUE(collision::spheresTouch(0.0, 0.0, 0.0, 3.0, 0.0, 0.0, 3.0));  // <= r: touches
  EXPECT_FALSE(collision::spheresTouch(0.0, 0.0, 0.0, 3.0, 0.0, 0.0, 2.999));
  EXPECT_TRUE(collision::outsideBox(2.5, 0.0, 0.0, 0.0, 0.0, 0.0, 2.0, 2.0, 2.0));
  EXPECT_FALSE(collision::outsideBox(2.0, -2.0, 2.0, 0.0, 0.0, 0.0, 2.0, 2.0, 2.0));
}

TEST(Kernels, NanNeitherTouchesNorIsOutsideInDouble) {
  // The double checkers' rules: a NaN distance touches nothing, and a NaN point is never
  // outside a box (the pre-test does not clear it; the exact test decides).
  EXPECT_FALSE(collision::spheresTouch(kNaN, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0));
  EXPECT_FALSE(collision::outsideBox(kNaN, 0.0, 0.0, 0.0, 0.0, 0.0, 1.0, 1.0, 1.0));
  EXPECT_TRUE(std::isnan(collision::boxDistanceSq(kNaN, 0.0, 0.0, 1.0, 1.0, 1.0)));
  EXPECT_TRUE(std::isnan(collision::cylinderDistanceSq(0.0, kNaN, 0.0, 1.0, 1.0)));
  // std::max semantics: max(-0, +0) keeps -0, as std::max does.
  EXPECT_TRUE(sameBits(collision::VectorOps<double>::max(-0.0, 0.0), std::max(-0.0, 0.0)));
  EXPECT_TRUE(sameBits(VL::broadcast(-0.0)[2], -0.0));  // a splat keeps the sign of zero
}

TEST(Kernels, EveryLaneEqualsTheScalarKernelBitForBit) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(-2.0, 2.0);
  const auto value = [&](int i) {
    switch (i % 17) {
      case 0:
        return kNaN;
      case 1:
        return -0.0;
      case 2:
        return 0.0;
      default:
        return u(rng);
    }
  };
  for (int round = 0; round < 20000; ++round) {
    double in[7][collision::kLanes];
    for (auto& row : in)
      for (double& x : row) x = value(static_cast<int>(rng() % 1000));
    LaneDouble v[7];
    for (int k = 0; k < 7; ++k)
      for (std::size_t l = 0; l < collision::kLanes; ++l) v[k][l] = in[k][l];
    const LaneDouble box = collision::boxDistanceSq(v[0], v[1], v[2], v[3], v[4], v[5]);
    const LaneDouble cyl = collision::cylinderDistanceSq(v[0], v[1], v[2], v[3], v[4]);
    const LaneMask touch = collision::spheresTouch(v[0], v[1], v[2], v[3], v[4], v[5], v[6]);
    const LaneMask out =
        collision::outsideBox(v[0], v[1], v[2], v[3], v[4], v[5], v[6], v[6], v[6]);
    for (std::size_t l = 0; l < collision::kLanes; ++l) {
      double a[7];
      for (int k = 0; k < 7; ++k) a[k] = in[k][l];
      ASSERT_TRUE(sameBits(box[l], collision::boxDistanceSq(a[0], a[1], a[2], a[3], a[4], a[5])))
          << round;
      ASSERT_TRUE(sameBits(cyl[l], collision::cylinderDistanceSq(a[0], a[1], a[2], a[3], a[4])))
          << round;
      ASSERT_EQ(touch[l] != 0, collision::spheresTouch(a[0], a[1], a[2], a[3], a[4], a[5], a[6]))
          << round;
      ASSERT_EQ(out[l] != 0,
                collision::outsideBox(a[0], a[1], a[2], a[3], a[4], a[5], a[6], a[6], a[6]))
          << round;
    }
  }
}

TEST(Kernels, ForwardKinematicsKernelsMatchEigen) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (int round = 0; round < 1000; ++round) {
    const Eigen::Matrix3d Rp =
        Eigen::AngleAxisd(u(rng), Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized())
            .toRotationMatrix();
    const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> R0 =
        Eigen::AngleAxisd(u(rng), Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized())
            .toRotationMatrix();
    const Eigen::Vector3d tp(u(rng), u(rng), u(rng)), t0(u(rng), u(rng), u(rng));
    const Eigen::Vector3d axis = Eigen::Vector3d(u(rng), u(rng), u(rng)).normalized();
    const Eigen::Vector3d point(u(rng), u(rng), u(rng));
    const double angle = u(rng), travel = u(rng);
    const collision::Frame parent{Rp, tp};
    collision::Frame f{}, g{};
    collision::composeFrame(parent, R0.data(), t0.data(), f);
    g = f;
    collision::rotateAboutZ(f, std::sin(angle), std::cos(angle));
    collision::translateAlong(g, travel, axis.data());
    // Revolute: Rp R0 Rz(angle), tp + Rp t0; prismatic: Rp R0, tp + Rp (t0 + R0 axis v).
    const Eigen::Matrix3d R = Rp * R0 * Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ());
    const Eigen::Vector3d t = tp + Rp * t0;
    EXPECT_LT((f.R - R).norm(), 1e-13);
    EXPECT_LT((f.t - t).norm(), 1e-13);
    EXPECT_LT((g.R - Rp * R0).norm(), 1e-13);
    EXPECT_LT((g.t - (t + Rp * R0 * axis * travel)).norm(), 1e-13);
    double x = 0.0, y = 0.0, z = 0.0;
    collision::placePoint(f, point.x(), point.y(), point.z(), x, y, z);
    EXPECT_LT((Eigen::Vector3d(x, y, z) - (R * point + t)).norm(), 1e-13);
  }
}

}  // namespace
}  // namespace jitstar
