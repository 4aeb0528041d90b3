# The libraries, each with its public headers in include/jitstar and one-way
# dependencies (docs/architecture.md, "Libraries"):
#
#   jitstar_core      the planner and the abstract problems          OMPL, Eigen, JSON
#   jitstar_planners  the planner registry (JIT* variants, OMPL's)   core
#   jitstar_robot     robots, scenes, collision, motion performance  core (+ urdfdom,
#                                                                    TinyXML, yaml-cpp)
#   jitstar_bench     timed runs, the robot pipeline, campaigns      core, planners, robot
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
  robot/InputFile.cpp
  robot/Presets.cpp
  robot/RobotBuilder.cpp
  robot/RobotModel.cpp
  robot/SrdfReader.cpp
  robot/UrdfCollisions.cpp
  robot/UrdfLoader.cpp
  scene/PoseConstraints.cpp
  scene/ReferenceCheck.cpp
  scene/RequestLoader.cpp
  scene/RobotProblem.cpp
  scene/SceneLoader.cpp
  scene/YamlTree.cpp)
target_link_libraries(jitstar_robot PUBLIC jitstar_core)
# URDF (urdfdom), SRDF (TinyXML) and MoveIt scene YAML (yaml-cpp) stay private (installed:
# jitstar::RobotFormats, made by jitstarConfig.cmake).
target_include_directories(jitstar_robot SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS}
                                                        ${TINYXML_INCLUDE_DIR})
foreach(dependency IN LISTS urdfdom_LIBRARIES TINYXML_LIBRARY)
  target_link_libraries(jitstar_robot PRIVATE "$<BUILD_INTERFACE:${dependency}>")
endforeach()
target_link_libraries(jitstar_robot PRIVATE $<BUILD_INTERFACE:yaml-cpp>
                                            $<INSTALL_INTERFACE:jitstar::RobotFormats>)

add_library(jitstar_bench
  bench/CampaignOptions.cpp
  bench/Cluster.cpp
  bench/Config.cpp
  bench/CostLogger.cpp
  bench/OmplLog.cpp
  bench/Plan.cpp
  bench/PlannerParams.cpp
  bench/Report.cpp
  bench/Reports.cpp
  bench/RobotProblems.cpp
  bench/RobotRun.cpp
  bench/Run.cpp
  bench/Runner.cpp
  bench/Slurm.cpp
  bench/Statistics.cpp
  bench/StopRule.cpp
  bench/Storage.cpp
  bench/Version.cpp)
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
set_source_files_properties(bench/Version.cpp PROPERTIES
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
