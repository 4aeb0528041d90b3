// The OMPL problem of a robot request in a scene, and independent path re-validation.
#include "jitstar/RobotProblem.h"

#include <ompl/base/ScopedState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <cmath>
#include <sstream>

namespace ob = ompl::base;

namespace jitstar {

namespace {

void requireValid(const CollisionChecker& checker, const Eigen::VectorXd& q, const char* what) {
  const RobotModel& robot = checker.robot();
  if (static_cast<std::size_t>(q.size()) != robot.dof()) {
    throw SceneError(std::string(what) + " has " + std::to_string(q.size()) +
                     " coordinates, the robot " + std::to_string(robot.dof()));
  }
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    if (!(q[i] >= robot.lowerLimits()[i] && q[i] <= robot.upperLimits()[i])) {
      std::ostringstream os;
      // Full precision: a value just past a limit must not print as the limit itself.
      os.precision(17);
      os << what << ": joint '" << robot.jointNames()[static_cast<std::size_t>(i)] << "' = " << q[i]
         << " is outside its limits [" << robot.lowerLimits()[i] << ", " << robot.upperLimits()[i]
         << "]";
      throw SceneError(os.str());
    }
  }
  const std::string contact = checker.describeCollision(q);
  if (!contact.empty()) throw SceneError(std::string(what) + " is in collision: " + contact);
}

}  // namespace

void requireWorldFrame(const RobotModel& robot, const Scene& scene) {
  for (const ScenePrimitive& p : scene.primitives) {
    if (p.frame.empty() || robot.isWorldFrame(p.frame)) continue;
    std::string frames;
    for (const std::string& f : robot.worldFrames()) frames += ", '" + f + "'";
    throw SceneError((scene.source.empty() ? std::string("scene") : scene.source) +
                     ": collision object '" + p.object + "' is in frame '" + p.frame +
                     "', not in the world frame of robot '" + robot.name() + "' (empty" + frames +
                     "); objects in other frames are not supported");
  }
}

RobotProblem makeRobotProblem(const RobotModel& robot, const Scene& scene, const RobotQuery& query,
                              double resolution, const PoseGoalOptions& poseGoalOptions,
                              const std::vector<Eigen::VectorXd>& poseGoalSeeds) {
  MotionCheck check;
  check.resolution = resolution;
  return makeRobotProblem(robot, scene, query, check, poseGoalOptions, poseGoalSeeds);
}

RobotProblem makeRobotProblem(const RobotModel& robot, const Scene& scene, const RobotQuery& query,
                              const MotionCheck& motionCheck,
                              const PoseGoalOptions& poseGoalOptions,
                              const std::vector<Eigen::VectorXd>& poseGoalSeeds,
                              std::shared_ptr<const CollisionChecker> checker) {
  const double resolution = motionCheck.resolution;
  if (!(std::isfinite(resolution) && resolution > 0.0)) {
    throw SceneError("motion resolution must be a positive number of radians");
  }
  requireWorldFrame(robot, scene);
  RobotProblem p;
  p.checker = checker ? std::move(checker) : std::make_shared<const CollisionChecker>(robot, scene);
  p.query = query;
  p.resolution = resolution;
  p.motionCheck = motionCheck;
  requireValid(*p.checker, query.start, "start state");
  if (!query.hasPoseGoal()) requireValid(*p.checker, query.goal, "goal state");

  const auto n = static_cast<unsigned int>(robot.dof());
  auto space = std::make_shared<ob::RealVectorStateSpace>(n);
  ob::RealVectorBounds bounds(n);
  for (unsigned int i = 0; i < n; ++i) {
    bounds.setLow(i, robot.lowerLimits()[i]);
    bounds.setHigh(i, robot.upperLimits()[i]);
  }
  space->setBounds(bounds);
  p.si = std::make_shared<ob::SpaceInformation>(space);
  p.si->setStateValidityChecker(std::make_shared<RobotValidityChecker>(p.si, p.checker));
  p.si->setMotionValidator(std::make_shared<RobotMotionValidator>(p.si, p.checker, motionCheck));
  // Planners that discretise edges themselves use the space's resolution: the same steps.
  p.si->setStateValidityCheckingResolution(resolution / space->getMaximumExtent());
  p.si->setup();

  ob::ScopedState<ob::RealVectorStateSpace> start(space);
  for (unsigned int i = 0; i < n; ++i) start[i] = query.start[i];
  p.pdef = std::make_shared<ob::ProblemDefinition>(p.si);
  bool startReachesPose = query.hasPoseGoal() && query.poseArms.size() == query.poseGoal.size();
  for (std::size_t i = 0; i < query.poseGoal.size(); ++i) {
    startReachesPose =
        startReachesPose &&
        poseError(robot, query.poseArms.at(i), query.poseGoal[i], query.start).within;
  }
  if (startReachesPose) {
    // The start is within every pose tolerance: it is the goal (a path of length 0).
    p.pdef->setStartAndGoalStates(start, start);
  } else if (query.hasPoseGoal()) {
    std::vector<Eigen::VectorXd> seeds = poseGoalSeeds;
    seeds.push_back(query.start);
    const auto checker = p.checker;
    const ConfigurationValidityFn valid = [checker](const Eigen::VectorXd& q) {
      return !checker->inCollision(q.data());
    };
    try {
      p.poseGoal = std::make_shared<PoseGoalRegion>(p.si, std::make_shared<const RobotModel>(robot),
                                                    query.poseGoal, valid, poseGoalOptions, seeds);
    } catch (const std::exception& e) {
      // A goal configuration given as a seed (--goal-as-pose: the joint goal) that
      // collides is the likely cause: named.
      std::string contact;
      for (const Eigen::VectorXd& s : poseGoalSeeds) {
        if (static_cast<std::size_t>(s.size()) != robot.dof()) continue;
        contact = p.checker->describeCollision(s);
        if (!contact.empty()) break;
      }
      if (!contact.empty()) {
        throw SceneError(std::string("goal: the goal configuration is in collision: ") + contact +
                         " (" + e.what() + ")");
      }
      throw SceneError(std::string("goal: ") + e.what());
    }
    p.pdef->addStartState(start);
    p.pdef->setGoal(p.poseGoal);
  } else {
    ob::ScopedState<ob::RealVectorStateSpace> goal(space);
    for (unsigned int i = 0; i < n; ++i) goal[i] = query.goal[i];
    p.pdef->setStartAndGoalStates(start, goal);
  }
  p.pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(p.si));
  return p;
}

RobotPathCheck validateRobotPath(const CollisionChecker& checker, const RobotQuery& query,
                                 const std::vector<std::vector<double>>& path, double resolution,
                                 double tol) {
  MotionCheck check;
  check.mode = MotionCheckMode::Resolution;
  check.resolution = resolution;
  return validateRobotPath(checker, query, path, check, tol);
}

RobotPathCheck validateRobotPath(const CollisionChecker& checker, const RobotQuery& query,
                                 const std::vector<std::vector<double>>& path,
                                 const MotionCheck& motionCheck, double tol) {
  const double resolution = motionCheck.resolution;
  RobotPathCheck out;
  const RobotModel& robot = checker.robot();
  const std::size_t n = robot.dof();
  const auto fail = [&](const std::string& why) {
    out.valid = false;
    out.reason = why;
    return out;
  };
  if (path.empty()) return fail("the path is empty");
  if (!(resolution > 0.0)) return fail("the resolution is not positive");
  for (std::size_t i = 0; i < path.size(); ++i) {
    if (path[i].size() != n) {
      return fail("waypoint " + std::to_string(i) + " has " + std::to_string(path[i].size()) +
                  " coordinates, the robot " + std::to_string(n));
    }
    const Eigen::Map<const Eigen::VectorXd> q(path[i].data(), static_cast<Eigen::Index>(n));
    if (!robot.withinLimits(q)) {
      return fail("waypoint " + std::to_string(i) + " is outside the joint limits");
    }
  }
  const auto far = [&](const std::vector<double>& x, const Eigen::VectorXd& y) {
    for (std::size_t d = 0; d < n; ++d) {
      if (std::abs(x[d] - y[static_cast<Eigen::Index>(d)]) > tol) return true;
    }
    return false;
  };
  if (far(path.front(), query.start)) return fail("the path does not begin at the start");
  if (query.hasPoseGoal()) {
    const Eigen::Map<const Eigen::VectorXd> end(path.back().data(), static_cast<Eigen::Index>(n));
    for (std::size_t i = 0; i < query.poseGoal.size(); ++i) {
      const PoseTarget& t = query.poseGoal[i];
      const PoseError e = poseError(robot, query.poseArms.at(i), t, end);
      if (!e.within) {
        std::ostringstream os;
        os << "the path does not end at the pose goal of link '" << t.link << "' (position error "
           << e.position << " m, tolerance " << t.positionTolerance << "; axis errors "
           << e.axes.transpose() << " rad, tolerances " << t.orientationTolerance.transpose()
           << ")";
        return fail(os.str());
      }
    }
  } else if (far(path.back(), query.goal)) {
    return fail("the path does not end at the goal");
  }
  std::vector<double> q(n);
  if (checker.inCollision(path.front().data())) return fail("waypoint 0 is in collision");
  for (std::size_t i = 0; i + 1 < path.size(); ++i) {
    const auto& a = path[i];
    const auto& b = path[i + 1];
    double d2 = 0.0;
    for (std::size_t k = 0; k < n; ++k) d2 += (b[k] - a[k]) * (b[k] - a[k]);
    const double len = std::sqrt(d2);
    out.length += len;
    const bool certified = motionCheck.mode == MotionCheckMode::Certified;
    if (certified && checker.motionCertified(a.data(), b.data(), motionCheck.certificate)) continue;
    // Resolution mode: these points are the check. Certified mode: the motion was not
    // proven free; ten times finer points name a contact if they find one.
    const std::size_t steps = segmentSteps(len, certified ? 0.1 * resolution : resolution);
    for (std::size_t s = 1; s <= steps; ++s) {
      const double t = static_cast<double>(s) / static_cast<double>(steps);
      for (std::size_t k = 0; k < n; ++k) q[k] = a[k] + t * (b[k] - a[k]);
      if (checker.inCollision(q.data())) {
        std::ostringstream os;
        os << "segment " << i << " collides at t = " << t << ": "
           << checker.describeCollision(
                  Eigen::Map<Eigen::VectorXd>(q.data(), static_cast<Eigen::Index>(n)));
        return fail(os.str());
      }
    }
    if (certified) {
      return fail("segment " + std::to_string(i) +
                  " is not proven free: no sampled point collides, but it passes too close to "
                  "a contact for the motion certificate");
    }
  }
  out.valid = true;
  return out;
}

}  // namespace jitstar
