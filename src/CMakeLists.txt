# The libraries, each with its public headers in include/jitstar and one-way
# dependencies (docs/architecture.md, "Libraries"):
#
#   jitstar_core      the planner and the abstract problems          OMPL, Eigen, JSON
#   jitstar_planners  the planner registry (JIT* variants, OMPL's)   core
#   jitstar_robot     robots, scenes, collision, motion performance  core (+ urdfdom,
#                                                                    TinyXML, yaml-cpp,
#                                                                    assimp)
#   jitstar_bench     timed runs, the robot pipeline, campaigns      core, planners, robot
#                     (folders run <- campaign <- report <- runner <- cluster)
#   jitstar_view      the HTML path view                             robot
#
# `jitstar` links them all (apps, tests and downstream projects link that one name).
# tests/include_direction.cmake checks that no source includes a header of a layer above.

add_library(jitstar_core
  planner/JITstar.cpp
  planner/JITstarImpl.cpp
  planner/ParamSpec.cpp
  planner/geometry/UnitBall.cpp
  planner/graph/EdgeValidator.cpp
  planner/graph/Graph.cpp
  planner/jit/JitEdge.cpp
  planner/jit/JitSample.cpp
  planner/jit/LensRegion.cpp
  planner/refine/ClearanceCertificate.cpp
  planner/refine/PathShortcut.cpp
  planner/refine/SolutionShortcut.cpp
  planner/sampling/Batch.cpp
  planner/sampling/CentreWindow.cpp
  planner/sampling/ExpansionSampling.cpp
  planner/sampling/InformedSampling.cpp
  planner/search/ForwardSearch.cpp
  planner/search/ReverseSearch.cpp
  problems/DataFiles.cpp
  problems/Files.cpp
  problems/JsonInput.cpp
  problems/Log.cpp
  problems/Problem.cpp
  problems/ProblemJson.cpp
  problems/ProblemSetup.cpp)
target_include_directories(jitstar_core PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/planner)
target_link_libraries(jitstar_core PUBLIC $<BUILD_INTERFACE:ompl_external> $<INSTALL_INTERFACE:jitstar::OMPL>
                                          Eigen3::Eigen nlohmann_json::nlohmann_json)

add_library(jitstar_planners planners/Planners.cpp planners/PlannerParamSpecs.cpp)
target_link_libraries(jitstar_planners PUBLIC jitstar_core)

add_library(jitstar_robot
  collision/Avx2Lanes.cpp
  collision/CollisionChecker.cpp
  collision/FloatLanes.cpp
  collision/LaneChecker.cpp
  collision/MeshCheck.cpp
  collision/MotionCertificate.cpp
  collision/OmplCheckers.cpp
  collision/SceneGroups.cpp
  collision/SphereRobot.cpp
  motion/DangerField.cpp
  motion/DangerFieldRobot.cpp
  motion/Manipulability.cpp
  motion/ManipulabilityObjective.cpp
  motion/NullSpaceGoal.cpp
  motion/PathRefinement.cpp
  motion/PlannerSetup.cpp
  motion/PoseGoal.cpp
  motion/RobotManipulability.cpp
  motion/SegmentDistance.cpp
  motion/Trajectory.cpp
  motion/TrajectoryLimits.cpp
  motion/TrajectoryYaml.cpp
  robot/ArmKinematics.cpp
  robot/DhLoader.cpp
  robot/GeneratedSrdf.cpp
  robot/InputFile.cpp
  robot/Presets.cpp
  robot/RobotBuilder.cpp
  robot/RobotGeometry.cpp
  robot/RobotModel.cpp
  robot/SelfCollisionPairs.cpp
  robot/SphereCache.cpp
  robot/Spherize.cpp
  robot/SpherizedUrdf.cpp
  robot/SrdfReader.cpp
  robot/UrdfCollisions.cpp
  robot/UrdfLoader.cpp
  scene/PoseConstraints.cpp
  scene/ReferenceCheck.cpp
  scene/RequestLoader.cpp
  scene/RobotProblem.cpp
  scene/SceneEdit.cpp
  scene/SceneLoader.cpp
  scene/YamlTree.cpp)
target_link_libraries(jitstar_robot PUBLIC jitstar_core)
# URDF (urdfdom), SRDF (TinyXML), MoveIt scene YAML (yaml-cpp), meshes (assimp) and the
# mesh check's FCL stay private (installed: jitstar::RobotFormats, made by jitstarConfig.cmake).
target_include_directories(jitstar_robot SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS}
                                                        ${TINYXML_INCLUDE_DIR})
foreach(dependency IN LISTS urdfdom_LIBRARIES TINYXML_LIBRARY)
  target_link_libraries(jitstar_robot PRIVATE "$<BUILD_INTERFACE:${dependency}>")
endforeach()
target_link_libraries(jitstar_robot PRIVATE $<BUILD_INTERFACE:yaml-cpp>
                                            $<BUILD_INTERFACE:assimp::assimp>
                                            $<BUILD_INTERFACE:fcl>
                                            $<INSTALL_INTERFACE:jitstar::RobotFormats>)

add_library(jitstar_bench
  # One run and one plan: the timed run, the robot pipeline, stop rules, parameters.
  bench/run/CostLogger.cpp
  bench/run/Plan.cpp
  bench/run/Planning.cpp
  bench/run/PlannerParams.cpp
  bench/run/RobotRun.cpp
  bench/run/Run.cpp
  bench/run/StopRule.cpp
  bench/run/Version.cpp
  # What a campaign is: its config and options, its robot problems, its folder.
  bench/campaign/CampaignOptions.cpp
  bench/campaign/Config.cpp
  bench/campaign/RobotProblems.cpp
  bench/campaign/Storage.cpp
  # A campaign's reports: tables, statistics, figures, OMPL logs, merges.
  bench/report/OmplLog.cpp
  bench/report/Report.cpp
  bench/report/Reports.cpp
  bench/report/Statistics.cpp
  # Running a campaign: the fork pool, signals, progress.
  bench/runner/Runner.cpp
  bench/runner/SignalGuard.cpp
  # Sharded campaigns and Slurm.
  bench/cluster/Cluster.cpp
  bench/cluster/Slurm.cpp)
target_link_libraries(jitstar_bench PUBLIC jitstar_core jitstar_planners jitstar_robot)

add_library(jitstar_view
  view/Geometry.cpp
  view/Page.cpp
  view/PathView.cpp
  view/ProblemView.cpp
  view/Script.cpp)
target_link_libraries(jitstar_view PUBLIC jitstar_robot)

set(JITSTAR_LIBRARIES jitstar_core jitstar_planners jitstar_robot jitstar_bench jitstar_view)
foreach(lib IN LISTS JITSTAR_LIBRARIES)
  target_include_directories(${lib}
    PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
           $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
    PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_options(${lib} PRIVATE ${JITSTAR_WARNINGS})
  # Boost's header-only libraries (OMPL's headers use them) and Boost.Serialization (JIT*'s
  # tree-tagged PlannerData edges are exported for OMPL's PlannerDataStorage); the same
  # definitions in every library keep the core's precompiled header usable in all of them.
  target_link_libraries(${lib} PRIVATE Boost::boost Boost::serialization)
endforeach()

add_library(jitstar INTERFACE)
target_link_libraries(jitstar INTERFACE ${JITSTAR_LIBRARIES})
add_library(jitstar::jitstar ALIAS jitstar)

# Where the build tree finds its data and the figure script (jitstar/DataFiles.h); an
# installed jitstar finds them relative to its executable instead.
set_source_files_properties(problems/DataFiles.cpp PROPERTIES COMPILE_DEFINITIONS
  "JITSTAR_SHARED_DATA_DIR=\"${JITSTAR_SHARED_DATA_DIR}\";JITSTAR_REPO_DATA_DIR=\"${PROJECT_SOURCE_DIR}/data\";JITSTAR_PLOT_SCRIPT=\"${PROJECT_SOURCE_DIR}/scripts/plot_benchmark.py\"")

# The 3-D views inline three.js from web/node_modules (npm ci in web/; JITSTAR_WEB_DIR
# overrides at run time).
set_source_files_properties(view/Page.cpp PROPERTIES COMPILE_DEFINITIONS
  JITSTAR_WEB_DIR="${PROJECT_SOURCE_DIR}/web")
# `jitstar --version`: the project version and the commit (a header generated at build
# time by the jitstar_git_commit target, see the top-level CMakeLists.txt).
set_source_files_properties(bench/run/Version.cpp PROPERTIES
  COMPILE_DEFINITIONS JITSTAR_VERSION="${PROJECT_VERSION}"
  INCLUDE_DIRECTORIES ${JITSTAR_GENERATED_DIR})

# The AVX2 collision filter: the only file built for AVX2 and FMA (called after a runtime
# check of the CPU). It includes no Eigen (whose layout depends on the target flags) and so
# no precompiled header either (built without those flags).
set_source_files_properties(collision/Avx2Lanes.cpp PROPERTIES COMPILE_OPTIONS "-mavx2;-mfma"
                                                               SKIP_PRECOMPILE_HEADERS ON)

# OMPL (with Boost), Eigen and nlohmann-json headers dominate compile time: parse them
# once, in the core, and reuse that in the other libraries.
if(JITSTAR_PRECOMPILED_HEADERS)
  target_precompile_headers(jitstar_core PRIVATE
    <algorithm> <cmath> <memory> <string> <vector>
    <Eigen/Dense> <nlohmann/json.hpp>
    <ompl/base/SpaceInformation.h> <ompl/base/ProblemDefinition.h>
    <ompl/base/spaces/RealVectorStateSpace.h> <ompl/geometric/PathGeometric.h>)
  foreach(lib jitstar_robot jitstar_bench jitstar_view)
    target_precompile_headers(${lib} REUSE_FROM jitstar_core)
  endforeach()
endif()
