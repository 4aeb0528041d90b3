// Pose goals through the robot pipeline (makeRobotInstance / runRobotPlanner): requests
// with MoveIt pose constraints and joint requests planned with goalAsPose reach the pose
// with a re-validated path, x*_goal never leaves a goal worse conditioned than plain IK,
// and pose goals that cannot be planned are refused with the field named.
#include <gtest/gtest.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "jitstar/Bench.h"
#include "jitstar/MotionRequest.h"
#include "jitstar/Robot.h"
#include "jitstar/RobotProblem.h"
#include "jitstar/RobotRun.h"
#include "jitstar/Scene.h"
#include "robot/RobotData.h"
#include "support/SceneErrors.h"

namespace jitstar {
namespace {

using testing::expectSceneError;

bench::RunRequest runOf(const std::string& planner, std::uint64_t iterations) {
  bench::RunRequest r;
  r.planner = planner;
  r.seed = 1;
  r.timeLimit = 600.0;  // the iteration budget ends the search; refinement stops by itself
  r.maxIterations = iterations;
  return r;
}

/** A MoveIt request with a pose goal for each target (XYZ Euler tolerances). */
std::string poseRequest(const MotionRequest& start, const std::vector<PoseTarget>& targets,
                        const std::string& frame = "") {
  std::string names, positions;
  for (const auto& [name, value] : start.start) {
    names += (names.empty() ? "" : ", ") + name;
    char number[32];
    std::snprintf(number, sizeof number, "%.17g", value);
    positions += (positions.empty() ? "" : ", ") + std::string(number);
  }
  std::string pc, oc;
  char buffer[512];
  for (const PoseTarget& t : targets) {
    std::snprintf(buffer, sizeof buffer,
                  "    - {link_name: %s, header: {frame_id: '%s'}, constraint_region: "
                  "{primitives: [{type: 2, dimensions: [%.17g]}], primitive_poses: [{position: "
                  "[%.17g, %.17g, %.17g]}]}}\n",
                  t.link.c_str(), frame.c_str(), t.positionTolerance, t.position.x(),
                  t.position.y(), t.position.z());
    pc += buffer;
    std::snprintf(buffer, sizeof buffer,
                  "    - {link_name: %s, header: {frame_id: '%s'}, orientation: [%.17g, %.17g, "
                  "%.17g, %.17g], absolute_x_axis_tolerance: %.17g, absolute_y_axis_tolerance: "
                  "%.17g, absolute_z_axis_tolerance: %.17g}\n",
                  t.link.c_str(), frame.c_str(), t.orientation.x(), t.orientation.y(),
                  t.orientation.z(), t.orientation.w(), t.orientationTolerance.x(),
                  t.orientationTolerance.y(), t.orientationTolerance.z());
    oc += buffer;
  }
  return "start_state: {joint_state: {name: [" + names + "], position: [" + positions +
         "]}}\ngoal_constraints:\n  - position_constraints:\n" + pc +
         "    orientation_constraints:\n" + oc;
}

/** The joint goal of a task stage as a pose goal with MoveIt-like tolerances. */
std::vector<PoseTarget> stagePose(const RobotModel& robot, const RobotQuery& q) {
  std::vector<PoseTarget> targets = bench::poseGoalOf(robot, q.goal);
  for (PoseTarget& t : targets) {
    t.positionTolerance = 1e-3;
    t.orientationTolerance = Eigen::Vector3d::Constant(1e-2);
    t.parameterization = OrientationParameterization::XyzEulerAngles;
  }
  return targets;
}

/** MotionBenchMaker Panda box problem 1: its joint request and the pose of its goal. */
struct BoxPose {
  RobotModel robot{RobotModel::panda()};
  Scene scene;
  MotionRequest joint;
  std::vector<PoseTarget> targets;  ///< stagePose of the joint goal
};
BoxPose boxPose() {
  BoxPose b;
  b.scene = loadScene(testing::sharedData("mbm/panda/box/scene0001.yaml"));
  b.joint = loadRequest(testing::sharedData("mbm/panda/box/request0001.yaml"));
  RobotModel copy = b.robot;
  b.targets = stagePose(copy, resolveRequest(copy, b.joint));
  return b;
}

/** A joint-space request: a MotionBenchMaker Panda problem or a two-arm task stage. */
struct Stage {
  const char* name;
  const char* robot;    ///< panda or two-pandas
  const char* scene;    ///< mbm:FILE (shared data) or a data/tasks file
  const char* request;  ///< the same
  unsigned budget;
};
std::string stageFile(const std::string& file) {
  return file.rfind("mbm:", 0) == 0 ? testing::sharedData("mbm/panda/" + file.substr(4))
                                    : testing::repoData("tasks/" + file);
}

class GoalAsPose : public ::testing::TestWithParam<Stage> {};

TEST_P(GoalAsPose, ReachesTheGoalsPoseNoWorseConditioned) {
  JITSTAR_REQUIRE_SHARED("mbm/panda/box/scene0001.yaml");
  const Stage s = GetParam();
  RobotModel robot = RobotModel::preset(s.robot);
  const Scene scene = loadScene(stageFile(s.scene));
  const MotionRequest request = loadRequest(stageFile(s.request));
  ASSERT_TRUE(request.poseGoal.empty());
  bench::RobotPlanOptions options;
  options.goalAsPose = true;
  const bench::RobotInstance instance = bench::makeRobotInstance(robot, scene, request, options);
  const RobotQuery& query = instance.problem.query;
  ASSERT_TRUE(query.hasPoseGoal());
  ASSERT_EQ(query.poseGoal.size(), instance.robot->numArms());
  ASSERT_EQ(instance.jointGoal.size(), static_cast<Eigen::Index>(instance.robot->dof()));

  const bench::RobotRun run = bench::runRobotPlanner(instance, runOf("JITstar", s.budget));
  ASSERT_TRUE(run.record.exact) << run.record.status;
  ASSERT_TRUE(run.check.has_value());
  EXPECT_TRUE(run.check->valid) << run.check->reason;
  EXPECT_TRUE(run.goalOptimisation);
  ASSERT_EQ(run.goalPoseError.size(), query.poseGoal.size());
  for (const PoseError& e : run.goalPoseError) {
    EXPECT_LE(e.position, 1e-4);
    EXPECT_LE(e.orientation, 1e-3);
    EXPECT_TRUE(e.within);
  }
  ASSERT_EQ(run.goalSigmaMin.size(), instance.robot->numArms());
  for (std::size_t a = 0; a < instance.robot->numArms(); ++a) {
    EXPECT_GE(run.goalSigmaMin[a], instance.robot->sigmaMin(a, instance.jointGoal) - 1e-12)
        << "arm " << a;
  }
  // The end is the configuration the metrics report too.
  const nlohmann::json m = instance.instance.metrics(run.record.path);
  ASSERT_TRUE(m.contains("goal_pose_error"));
  EXPECT_EQ(m["goal_pose_error"].size(), query.poseGoal.size());
  EXPECT_DOUBLE_EQ(m["goal_sigma_min"][0].get<double>(), run.goalSigmaMin[0]);
}

INSTANTIATE_TEST_SUITE_P(Requests, GoalAsPose,
                         ::testing::Values(Stage{"panda_box1", "panda", "mbm:box/scene0001.yaml",
                                                 "mbm:box/request0001.yaml", 1500},
                                           Stage{"pwt_request2", "two-pandas", "pwt/scene.yaml",
                                                 "pwt/request2.yaml", 400}),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(PoseGoalRuns, AMoveItPoseRequestIsPlannedToThePose) {
  JITSTAR_REQUIRE_SHARED("mbm/panda/box/scene0001.yaml");
  const BoxPose box = boxPose();
  const MotionRequest pose = requestFromYaml(poseRequest(box.joint, box.targets));
  ASSERT_EQ(pose.poseGoal.size(), 1u);

  const bench::RobotInstance instance = bench::makeRobotInstance(box.robot, box.scene, pose);
  ASSERT_TRUE(instance.problem.query.hasPoseGoal());
  EXPECT_EQ(instance.jointGoal.size(), 0);
  const bench::RobotRun run = bench::runRobotPlanner(instance, runOf("JITstar", 1500));
  ASSERT_TRUE(run.record.exact) << run.record.status;
  ASSERT_TRUE(run.check.has_value());
  EXPECT_TRUE(run.check->valid) << run.check->reason;
  ASSERT_EQ(run.goalPoseError.size(), 1u);
  EXPECT_TRUE(run.goalPoseError[0].within);
  EXPECT_LE(run.goalPoseError[0].position, 1e-3);

  // The re-validation holds the path's end to the pose: moved off it, the path fails.
  std::vector<std::vector<double>> moved = run.record.path;
  moved.back()[6] += 0.05;
  const RobotPathCheck off = validateRobotPath(*instance.problem.checker, instance.problem.query,
                                               moved, instance.problem.resolution);
  EXPECT_FALSE(off.valid);
  EXPECT_NE(off.reason.find("does not end at the pose goal of link"), std::string::npos)
      << off.reason;
}

TEST(PoseGoalRuns, GoalOptimisationNeverLowersTheGoalsSigmaMin) {
  JITSTAR_REQUIRE_SHARED("mbm/panda/box/scene0001.yaml");
  // The pose of a MotionBenchMaker goal: the first goal sample with x*_goal against the
  // same IK solution without it, over several seeds (the seeds change the random IK
  // starts after the start configuration's).
  const BoxPose box = boxPose();
  const MotionRequest pose = requestFromYaml(poseRequest(box.joint, box.targets));
  const bench::RobotInstance instance = bench::makeRobotInstance(box.robot, box.scene, pose);
  PoseGoalRegion& region = *instance.problem.poseGoal;
  const auto si = instance.problem.si;
  ompl::base::State* st = si->allocState();
  const auto first = [&](bool optimise, std::uint32_t seed) {
    region.restart(optimise, seed);
    region.sampleGoal(st);
    const double* v = st->as<ompl::base::RealVectorStateSpace::StateType>()->values;
    return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(v, 7));
  };
  int improved = 0;
  for (std::uint32_t seed = 1; seed <= 4; ++seed) {
    const Eigen::VectorXd plain = first(false, seed);
    const Eigen::VectorXd optimised = first(true, seed);
    EXPECT_TRUE(region.isSatisfied(st));
    EXPECT_TRUE(instance.problem.checker->isValid(optimised));
    EXPECT_GE(box.robot.sigmaMin(0, optimised), box.robot.sigmaMin(0, plain) - 1e-12) << seed;
    if (box.robot.sigmaMin(0, optimised) > box.robot.sigmaMin(0, plain) + 1e-6) ++improved;
  }
  EXPECT_GT(improved, 0) << "x*_goal improved no goal sample";
  si->freeState(st);

  // JITstar-noGoalOpt plans the same request without x*_goal on its goal samples.
  const bench::RobotRun without = bench::runRobotPlanner(instance, runOf("JITstar-noGoalOpt", 600));
  EXPECT_FALSE(without.goalOptimisation);
  ASSERT_TRUE(without.check.has_value());
  EXPECT_TRUE(without.check->valid) << without.check->reason;
  const bench::RobotRun with = bench::runRobotPlanner(instance, runOf("JITstar", 600));
  EXPECT_TRUE(with.goalOptimisation);
  const bench::RobotRun noMp = bench::runRobotPlanner(instance, runOf("JITstar-noMP", 600));
  EXPECT_FALSE(noMp.goalOptimisation);
}

TEST(PoseGoalRuns, PoseGoalsThatCannotBePlannedAreRefusedWithTheFieldNamed) {
  JITSTAR_REQUIRE_SHARED("mbm/panda/box/scene0001.yaml");
  const BoxPose box = boxPose();

  std::vector<PoseTarget> far = box.targets;
  far[0].position = Eigen::Vector3d(3.0, 0.0, 0.5);  // 3 m away: beyond the arm's reach
  expectSceneError(
      [&] {
        bench::makeRobotInstance(box.robot, box.scene,
                                 requestFromYaml(poseRequest(box.joint, far)));
      },
      {"goal", far[0].link, "unreachable"});

  std::vector<PoseTarget> unknown = box.targets;
  unknown[0].link = "panda_link_nowhere";
  expectSceneError(
      [&] {
        bench::makeRobotInstance(box.robot, box.scene,
                                 requestFromYaml(poseRequest(box.joint, unknown)));
      },
      {"goal", "panda_link_nowhere"});

  expectSceneError(
      [&] {
        bench::makeRobotInstance(
            box.robot, box.scene,
            requestFromYaml(poseRequest(box.joint, box.targets, "camera_link")));
      },
      {"goal", "frame 'camera_link'", "world frame"});

  std::vector<PoseTarget> zero = box.targets;
  zero[0].positionTolerance = 0.0;
  expectSceneError([&] { requestFromYaml(poseRequest(box.joint, zero), "r.yaml"); },
                   {"r.yaml", "position_constraints[0]", "dimensions[0]"});

  // --goal-as-pose needs a joint goal.
  bench::RobotPlanOptions asPose;
  asPose.goalAsPose = true;
  expectSceneError(
      [&] {
        bench::makeRobotInstance(box.robot, box.scene,
                                 requestFromYaml(poseRequest(box.joint, box.targets)), asPose);
      },
      {"--goal-as-pose", "pose goal already"});
}

TEST(PoseGoalRuns, CampaignsPlanJointGoalsToTheirPosesWhenAsked) {
  JITSTAR_REQUIRE_SHARED("mbm/panda/box/scene0001.yaml");
  // The config field reads, round-trips and is checked.
  bench::BenchConfig config = bench::configFromJson(nlohmann::json::parse(
      R"({"problems": ["mbm:panda/box"], "planners": ["JITstar"], "runs": 1,
          "max_iterations": 1500, "goal_as_pose": true})"));
  EXPECT_TRUE(config.goalAsPose);
  EXPECT_TRUE(
      bench::configFromJson(nlohmann::json::parse(bench::toJson(config).dump())).goalAsPose);
  EXPECT_FALSE(bench::toJson(bench::BenchConfig{}).contains("goal_as_pose"));
  EXPECT_THROW(bench::configFromJson(nlohmann::json::parse(R"({"goal_as_pose": 1})")),
               bench::BenchError);
  bench::BenchConfig abstract = config;
  abstract.problems = {"np4"};
  try {
    bench::resolveProblems(abstract);
    ADD_FAILURE() << "goal_as_pose without robot problems was accepted";
  } catch (const bench::BenchError& e) {
    EXPECT_NE(std::string(e.what()).find("goal_as_pose"), std::string::npos) << e.what();
  }

  const bench::NamedProblem problem = bench::resolveProblems(config).at(0);
  const bench::Instance instance = problem.make(0);
  bench::RunRequest request = runOf("JITstar", 1500);
  const bench::RunRecord r = bench::runPlanner(instance, request);
  ASSERT_TRUE(r.exact) << r.status;
  ASSERT_TRUE(r.metrics.contains("goal_pose_error")) << r.metrics.dump();
  EXPECT_LE(r.metrics["goal_pose_error"][0]["position"].get<double>(), 1e-4);
  EXPECT_LE(r.metrics["goal_pose_error"][0]["orientation"].get<double>(), 1e-3);
  // Without the field the same instance plans to the joint goal: no pose fields.
  config.goalAsPose = false;
  const bench::RunRecord joint =
      bench::runPlanner(bench::resolveProblems(config).at(0).make(0), request);
  EXPECT_FALSE(joint.metrics.contains("goal_pose_error"));
}

}  // namespace
}  // namespace jitstar
