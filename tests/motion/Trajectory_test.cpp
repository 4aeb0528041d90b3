// Timed trajectories: the limits at every sample, rest at both ends, the deviation from
// the path, the duration against a lower bound and the closed-form profile, degenerate
// paths, the limits file, the YAML writer, bad input.
#include "jitstar/Trajectory.h"

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "jitstar/Robot.h"

namespace jitstar {
namespace {

TrajectoryLimits limitsOf(const std::vector<double>& v, const std::vector<double>& a) {
  TrajectoryLimits l;
  for (std::size_t i = 0; i < v.size(); ++i) l.jointNames.push_back("j" + std::to_string(i));
  l.maxVelocity = Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size()));
  l.maxAcceleration =
      Eigen::Map<const Eigen::VectorXd>(a.data(), static_cast<Eigen::Index>(a.size()));
  return l;
}

Eigen::MatrixXd rows(const std::vector<std::vector<double>>& w) {
  Eigen::MatrixXd m(static_cast<Eigen::Index>(w.size()), static_cast<Eigen::Index>(w[0].size()));
  for (std::size_t r = 0; r < w.size(); ++r) {
    for (std::size_t c = 0; c < w[r].size(); ++c) {
      m(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(c)) = w[r][c];
    }
  }
  return m;
}

/** Every property a trajectory must have; returns its deviation from the path. */
double expectValid(const Eigen::MatrixXd& path, const TrajectoryLimits& limits, const Trajectory& t,
                   double tolerance) {
  const Eigen::Index n = static_cast<Eigen::Index>(t.time.size());
  EXPECT_GE(n, 1);
  EXPECT_EQ(t.positions.rows(), n);
  EXPECT_EQ(t.velocities.rows(), n);
  EXPECT_EQ(t.accelerations.rows(), n);
  EXPECT_EQ(t.positions.cols(), path.cols());
  EXPECT_EQ(t.time.front(), 0.0);
  for (Eigen::Index k = 0; k < n; ++k) {
    if (k > 0) {
      EXPECT_GT(t.time[static_cast<std::size_t>(k)], t.time[static_cast<std::size_t>(k - 1)]);
    }
    for (Eigen::Index i = 0; i < path.cols(); ++i) {
      EXPECT_LE(std::abs(t.velocities(k, i)), limits.maxVelocity[i] * (1 + 1e-6))
          << "sample " << k << " joint " << i;
      EXPECT_LE(std::abs(t.accelerations(k, i)), limits.maxAcceleration[i] * (1 + 1e-6))
          << "sample " << k << " joint " << i;
    }
  }
  // At rest at both ends, exactly at the path's ends.
  EXPECT_EQ(t.velocities.row(0).norm(), 0.0);
  EXPECT_EQ(t.velocities.row(n - 1).norm(), 0.0);
  EXPECT_EQ(t.accelerations.row(n - 1).norm(), 0.0);
  EXPECT_EQ((t.positions.row(0) - path.row(0)).norm(), 0.0);
  EXPECT_EQ((t.positions.row(n - 1) - path.row(path.rows() - 1)).norm(), 0.0);
  // The samples are regular, the last one at the duration.
  for (Eigen::Index k = 0; k + 1 < n; ++k) {
    EXPECT_NEAR(t.time[static_cast<std::size_t>(k)], 0.01 * static_cast<double>(k), 1e-12);
  }
  const double deviation = pathDeviation(path, t.positions);
  EXPECT_LE(deviation, tolerance + 1e-9);
  // Consistent: positions advance as the velocities say (trapezoidal rule, second order).
  for (Eigen::Index k = 0; k + 1 < n; ++k) {
    const double dt = t.time[static_cast<std::size_t>(k + 1)] - t.time[static_cast<std::size_t>(k)];
    const Eigen::VectorXd predicted =
        t.positions.row(k) + 0.5 * dt * (t.velocities.row(k) + t.velocities.row(k + 1));
    const double bound = dt * dt * limits.maxAcceleration.norm() + 1e-9;
    EXPECT_LE((predicted.transpose() - t.positions.row(k + 1)).norm(), bound) << "sample " << k;
  }
  return deviation;
}

TEST(Trajectory, SingleSegmentMatchesTheClosedFormProfile) {
  // Joint 0 moves 2 rad (v 1, a 2: trapezoid, 2/1 + 1/2 = 2.5 s); joint 1 moves 0.5 rad
  // and is not the limiting one.
  const Eigen::MatrixXd path = rows({{0.0, 0.0}, {2.0, 0.5}});
  const TrajectoryLimits limits = limitsOf({1.0, 1.0}, {2.0, 2.0});
  TrajectoryOptions stop;
  stop.blending = TrajectoryBlending::Stop;
  const Trajectory exact = timeParameterize(path, limits, stop);
  EXPECT_NEAR(exact.duration(), 2.5, 1e-12);
  expectValid(path, limits, exact, 0.0);
  // Half way through the cruise at full speed of joint 0.
  const auto mid = static_cast<Eigen::Index>(125);
  EXPECT_NEAR(exact.velocities(mid, 0), 1.0, 1e-12);
  EXPECT_NEAR(exact.velocities(mid, 1), 0.25, 1e-12);
  EXPECT_NEAR(exact.positions(mid, 0), 1.0, 1e-12);
  const Trajectory blended = timeParameterize(path, limits);
  EXPECT_NEAR(blended.duration(), 2.5, 2.5e-3);
  EXPECT_GE(blended.duration(), 2.5 - 1e-9);
  expectValid(path, limits, blended, 0.0);
  // Triangular: 0.5 rad at a = 2 never reaches v = 1: 2 sqrt(0.5 / 2) = 1 s.
  const Eigen::MatrixXd shortPath = rows({{0.0, 0.0}, {0.5, 0.0}});
  EXPECT_NEAR(timeParameterize(shortPath, limits, stop).duration(), 1.0, 1e-12);
  EXPECT_NEAR(timeParameterize(shortPath, limits).duration(), 1.0, 1e-3);
  EXPECT_NEAR(trajectoryLowerBound(path, limits), 2.5, 1e-12);
  EXPECT_NEAR(trajectoryLowerBound(shortPath, limits), 1.0, 1e-12);
}

TEST(Trajectory, OneWaypointAndRepeatedWaypoints) {
  const TrajectoryLimits limits = limitsOf({1.0, 1.0, 1.0}, {1.0, 1.0, 1.0});
  const Eigen::MatrixXd one = rows({{0.1, 0.2, 0.3}});
  for (const auto blending : {TrajectoryBlending::Blend, TrajectoryBlending::Stop}) {
    TrajectoryOptions o;
    o.blending = blending;
    const Trajectory t = timeParameterize(one, limits, o);
    ASSERT_EQ(t.time.size(), 1u);
    EXPECT_EQ(t.duration(), 0.0);
    EXPECT_EQ((t.positions.row(0) - one.row(0)).norm(), 0.0);
    EXPECT_EQ(t.velocities.norm(), 0.0);
    // The same waypoint three times does not move either.
    EXPECT_EQ(timeParameterize(rows({{0.1, 0.2, 0.3}, {0.1, 0.2, 0.3}, {0.1, 0.2, 0.3}}), limits, o)
                  .time.size(),
              1u);
    // Repeated waypoints inside a path change nothing.
    const Eigen::MatrixXd plain = rows({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}});
    const Eigen::MatrixXd repeated =
        rows({{0, 0, 0}, {0, 0, 0}, {1, 0, 0}, {1, 0, 0}, {1, 1, 0}, {1, 1, 0}});
    const Trajectory a = timeParameterize(plain, limits, o);
    const Trajectory b = timeParameterize(repeated, limits, o);
    EXPECT_NEAR(a.duration(), b.duration(), 1e-12);
    expectValid(repeated, limits, b, o.blending == TrajectoryBlending::Stop ? 0.0 : o.maxDeviation);
  }
}

TEST(Trajectory, BlendedCornersStayWithinTheDeviationAndTheLimits) {
  const Eigen::MatrixXd path =
      rows({{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0.2, 1.1, 0.9}, {0.2, 1.1, 0.0}});
  const TrajectoryLimits limits = limitsOf({1.0, 0.7, 1.5}, {2.0, 1.0, 3.0});
  // Stopping at each waypoint: exactly along the path, the closed-form profiles.
  TrajectoryOptions stop;
  stop.blending = TrajectoryBlending::Stop;
  const Trajectory exact = timeParameterize(path, limits, stop);
  expectValid(path, limits, exact, 0.0);
  double previous = exact.duration();
  for (const double deviation : {0.0, 0.001, 0.01, 0.1}) {
    TrajectoryOptions o;
    o.maxDeviation = deviation;
    const Trajectory t = timeParameterize(path, limits, o);
    const double measured = expectValid(path, limits, t, deviation);
    if (deviation > 0.0) {
      EXPECT_GT(measured, 0.2 * deviation) << "the corners are blended";
    }
    EXPECT_GE(t.duration(), trajectoryLowerBound(path, limits, deviation));
    if (deviation == 0.0) {
      // Stopped at every corner too: the grid's timing is the closed form's, nearly.
      EXPECT_NEAR(t.duration(), exact.duration(), 1e-3 * exact.duration());
    } else {
      // A wider blend is faster (these corners are all turns of 60 degrees or more).
      EXPECT_LT(t.duration(), previous) << "deviation " << deviation;
    }
    previous = t.duration();
  }
}

// Planned paths have many waypoints on nearly straight stretches: their corners are
// dropped within half the deviation instead of each slowing the motion down.
TEST(Trajectory, DenseNearlyStraightWaypointsAreNotSlowCorners) {
  const int n = 201;
  Eigen::MatrixXd path(n, 2);
  for (int k = 0; k < n; ++k) {
    // 2 rad along joint 0, waypoints 0.01 rad apart, joint 1 zigzagging by 0.002 rad: each
    // corner turns by some 0.4 rad.
    path(k, 0) = 0.01 * k;
    path(k, 1) = (k % 2 == 1 && k + 1 < n) ? 0.002 : 0.0;
  }
  const TrajectoryLimits limits = limitsOf({1.0, 1.0}, {1.0, 1.0});
  const Trajectory t = timeParameterize(path, limits);
  expectValid(path, limits, t, kDefaultMaxDeviation);
  const double bound = trajectoryLowerBound(path, limits, kDefaultMaxDeviation);
  EXPECT_LE(t.duration(), 1.1 * bound);
}

TEST(Trajectory, ReversalsAndRandomPathsMeetEveryLimit) {
  // A reversal is stopped at, not blended.
  const Eigen::MatrixXd back = rows({{0, 0}, {1, 0}, {0.5, 0}});
  const TrajectoryLimits two = limitsOf({1.0, 1.0}, {1.0, 1.0});
  const Trajectory r = timeParameterize(back, two);
  expectValid(back, two, r, 0.0);
  EXPECT_NEAR(r.duration(), 2.0 + 2.0 * std::sqrt(0.5), 1e-2);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0), limit(0.5, 3.0);
  for (int trial = 0; trial < 20; ++trial) {
    const int dof = 2 + trial % 6;
    const int waypoints = 2 + trial % 9;
    Eigen::MatrixXd path(waypoints, dof);
    for (int r2 = 0; r2 < waypoints; ++r2) {
      for (int c = 0; c < dof; ++c) path(r2, c) = 2.0 * unit(rng);
    }
    std::vector<double> v, a;
    for (int c = 0; c < dof; ++c) {
      v.push_back(limit(rng));
      a.push_back(limit(rng));
    }
    const TrajectoryLimits limits = limitsOf(v, a);
    const Trajectory t = timeParameterize(path, limits);
    expectValid(path, limits, t, kDefaultMaxDeviation);
    const double bound = trajectoryLowerBound(path, limits, kDefaultMaxDeviation);
    EXPECT_GE(t.duration(), bound);
    EXPECT_LE(t.duration(), 2.5 * bound) << "trial " << trial;
    EXPECT_LT(t.timeStretch, 1.01) << "trial " << trial;
    TrajectoryOptions stop;
    stop.blending = TrajectoryBlending::Stop;
    const Trajectory s = timeParameterize(path, limits, stop);
    expectValid(path, limits, s, 0.0);
    EXPECT_GE(s.duration(), trajectoryLowerBound(path, limits));
    EXPECT_EQ(s.timeStretch, 1.0);
  }
}

TEST(Trajectory, BadInputNamesTheFault) {
  const TrajectoryLimits limits = limitsOf({1.0, 1.0}, {1.0, 1.0});
  const auto message = [](const auto& call) {
    try {
      call();
    } catch (const TrajectoryError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(message([&] { timeParameterize(Eigen::MatrixXd(0, 2), limits); }).find("no waypoints"),
            std::string::npos);
  EXPECT_NE(message([&] {
              timeParameterize(rows({{0, 0, 0}}), limits);
            }).find("3 columns"),
            std::string::npos);
  EXPECT_NE(message([&] {
              timeParameterize(rows({{0, 0}, {std::nan(""), 0}}), limits);
            }).find("waypoint 1, joint 'j0'"),
            std::string::npos);
  EXPECT_NE(message([&] {
              timeParameterize(rows({{0, 0}, {1, 0}}), limitsOf({1, -1}, {1, 1}));
            }).find("joint 'j1': the velocity limit"),
            std::string::npos);
  EXPECT_NE(message([&] {
              timeParameterize(rows({{0, 0}, {1, 0}}), limitsOf({1, 1}, {std::nan(""), 1}));
            }).find("joint 'j0': the acceleration limit"),
            std::string::npos);
  TrajectoryOptions o;
  o.samplePeriod = 0.0;
  EXPECT_NE(message([&] {
              timeParameterize(rows({{0, 0}, {1, 0}}), limits, o);
            }).find("sample period"),
            std::string::npos);
  o = {};
  o.maxDeviation = -1.0;
  EXPECT_NE(message([&] {
              timeParameterize(rows({{0, 0}, {1, 0}}), limits, o);
            }).find("deviation"),
            std::string::npos);
}

TrajectoryJoints twoJoints() {
  TrajectoryJoints j;
  j.names = {"a", "b"};
  j.velocityLimits = Eigen::Vector2d(2.0, 0.0);
  j.hasJoint = [](const std::string& n) { return n == "a" || n == "b" || n == "finger"; };
  return j;
}

TEST(TrajectoryLimits, FileModelDefaultsAndScaling) {
  const JointLimitsFile file = parseJointLimits(
      "default_velocity_scaling_factor: 0.5\n"
      "joint_limits:\n"
      "  b: {has_velocity_limits: true, max_velocity: 3, has_acceleration_limits: true,\n"
      "      max_acceleration: 4, has_position_limits: false}\n"
      "  a: {has_velocity_limits: false, max_velocity: 0, has_acceleration_limits: false,\n"
      "      max_acceleration: 0}\n"
      "  finger: {has_velocity_limits: true, max_velocity: 0.1}\n",
      "limits.yaml");
  const TrajectoryLimits l = trajectoryLimits(twoJoints(), file);
  EXPECT_EQ(l.jointNames, (std::vector<std::string>{"a", "b"}));
  EXPECT_DOUBLE_EQ(l.maxVelocity[0], 1.0);  // the model's 2, scaled by the file's 0.5
  EXPECT_DOUBLE_EQ(l.maxVelocity[1], 1.5);
  EXPECT_DOUBLE_EQ(l.maxAcceleration[0], kDefaultMaxAcceleration);
  EXPECT_DOUBLE_EQ(l.maxAcceleration[1], 4.0);
  const TrajectoryLimits scaled = trajectoryLimits(twoJoints(), file, 1.0, 0.25);
  EXPECT_DOUBLE_EQ(scaled.maxVelocity[0], 2.0);
  EXPECT_DOUBLE_EQ(scaled.maxAcceleration[1], 1.0);
}

TEST(TrajectoryLimits, BadInputNamesTheFault) {
  const auto message = [](const auto& call) {
    try {
      call();
    } catch (const TrajectoryError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  const auto parse = [&](const std::string& text) {
    return message([&] { trajectoryLimits(twoJoints(), parseJointLimits(text, "f.yaml")); });
  };
  // Joint b has no velocity limit in the model.
  EXPECT_NE(message([&] { trajectoryLimits(twoJoints()); }).find("joint 'b' has no velocity limit"),
            std::string::npos);
  const std::string vb = "  b: {has_velocity_limits: true, max_velocity: 1}\n";
  EXPECT_NE(
      parse("joint_limits:\n" + vb + "  elbow: {has_velocity_limits: true, max_velocity: 1}\n")
          .find("the robot has no joint 'elbow'"),
      std::string::npos);
  EXPECT_NE(parse("joint_limits:\n  b: {has_velocity_limits: true, max_velocity: -1}\n")
                .find("joint_limits.b.max_velocity must be positive"),
            std::string::npos);
  EXPECT_NE(parse("joint_limits:\n  b: {has_velocity_limits: true, max_velocity: .nan}\n")
                .find("joint_limits.b.max_velocity is not finite"),
            std::string::npos);
  EXPECT_NE(
      parse("joint_limits:\n  b: {has_velocity_limits: true}\n").find("max_velocity is not given"),
      std::string::npos);
  EXPECT_NE(parse("joint_limits:\n  b: {has_velocity_limits: maybe, max_velocity: 1}\n")
                .find("has_velocity_limits must be true or false"),
            std::string::npos);
  EXPECT_NE(
      parse("joint_limits:\n  b: {max_speed: 1}\n").find("joint_limits.b.max_speed: unknown key"),
      std::string::npos);
  EXPECT_NE(parse("joint_limits:\n" + vb + vb).find("'b' is given twice"), std::string::npos);
  EXPECT_NE(parse("limits:\n" + vb).find("unknown key 'limits'"), std::string::npos);
  EXPECT_NE(parse("default_velocity_scaling_factor: 0\njoint_limits:\n" + vb)
                .find("default_velocity_scaling_factor must be in (0, 1]"),
            std::string::npos);
  EXPECT_NE(parse("joint_limits: [\n").find("is not valid YAML"), std::string::npos);
  EXPECT_NE(message([&] {
              loadJointLimits("/nonexistent/limits.yaml");
            }).find("/nonexistent/limits.yaml"),
            std::string::npos);
  const JointLimitsFile ok = parseJointLimits("joint_limits:\n" + vb, "f.yaml");
  for (const double s : {0.0, -0.5, 1.5, std::nan("")}) {
    EXPECT_NE(message([&] { trajectoryLimits(twoJoints(), ok, s); }).find("the velocity scaling"),
              std::string::npos);
    EXPECT_NE(message([&] {
                trajectoryLimits(twoJoints(), ok, 1.0, s);
              }).find("the acceleration scaling"),
              std::string::npos);
  }
}

TEST(TrajectoryLimits, PandaVelocitiesFromTheUrdf) {
  const RobotModel panda = RobotModel::panda();
  const Eigen::VectorXd v = panda.velocityLimits();
  ASSERT_EQ(v.size(), 7);
  EXPECT_DOUBLE_EQ(v[0], 2.3925);
  EXPECT_DOUBLE_EQ(v[6], 2.8710);
  const TrajectoryLimits l = trajectoryLimits(trajectoryJoints(panda));
  EXPECT_EQ(l.jointNames, panda.jointNames());
  // The fingers are joints of the model, not planned: a limits file may name them.
  EXPECT_NO_THROW(trajectoryLimits(
      trajectoryJoints(panda),
      parseJointLimits("joint_limits:\n  panda_finger_joint1: {has_velocity_limits: true, "
                       "max_velocity: 0.2}\n",
                       "f.yaml")));
  // Both arms of two Pandas keep the limits.
  const Eigen::VectorXd two = RobotModel::twoPandas().velocityLimits();
  ASSERT_EQ(two.size(), 14);
  EXPECT_DOUBLE_EQ(two[13], 2.8710);
}

TEST(TrajectoryYaml, ParsesBackAsARobotTrajectory) {
  const Eigen::MatrixXd path = rows({{0.0, 0.0}, {1.0, 0.5}, {1.5, -0.25}});
  TrajectoryLimits limits = limitsOf({1.0, 1.0}, {2.0, 2.0});
  limits.jointNames = {"shoulder", "elbow \"2\""};
  const Trajectory t = timeParameterize(path, limits);
  const YAML::Node root = YAML::Load(trajectoryYaml(t));
  const YAML::Node jt = root["joint_trajectory"];
  ASSERT_TRUE(jt.IsMap());
  EXPECT_EQ(jt["joint_names"].as<std::vector<std::string>>(), limits.jointNames);
  const YAML::Node points = jt["points"];
  ASSERT_EQ(points.size(), t.time.size());
  for (std::size_t k = 0; k < points.size(); ++k) {
    const auto r = static_cast<Eigen::Index>(k);
    const auto positions = points[k]["positions"].as<std::vector<double>>();
    const auto velocities = points[k]["velocities"].as<std::vector<double>>();
    const auto accelerations = points[k]["accelerations"].as<std::vector<double>>();
    ASSERT_EQ(positions.size(), 2u);
    for (Eigen::Index i = 0; i < 2; ++i) {
      const auto c = static_cast<std::size_t>(i);
      EXPECT_EQ(positions[c], t.positions(r, i));  // read back exactly
      EXPECT_EQ(velocities[c], t.velocities(r, i));
      EXPECT_EQ(accelerations[c], t.accelerations(r, i));
    }
    const auto sec = points[k]["time_from_start"]["sec"].as<long long>();
    const auto nanosec = points[k]["time_from_start"]["nanosec"].as<long long>();
    EXPECT_GE(nanosec, 0);
    EXPECT_LT(nanosec, 1000000000);
    EXPECT_NEAR(static_cast<double>(sec) + 1e-9 * static_cast<double>(nanosec), t.time[k], 1e-9);
  }
  EXPECT_EQ(points[points.size() - 1]["positions"].as<std::vector<double>>(),
            (std::vector<double>{1.5, -0.25}));
}

}  // namespace
}  // namespace jitstar
