find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB_RECURSE JITSTAR_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
list(FILTER JITSTAR_TEST_SOURCES EXCLUDE REGEX "/kdl/")
add_executable(jitstar_tests ${JITSTAR_TEST_SOURCES})
target_include_directories(jitstar_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/src/planner)
target_link_libraries(jitstar_tests PRIVATE jitstar GTest::gtest GTest::gtest_main Boost::boost yaml-cpp)
# urdfdom for the independent forward kinematics of bench/Planning_test.cpp.
target_include_directories(jitstar_tests SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(jitstar_tests PRIVATE ${urdfdom_LIBRARIES})
# Forward kinematics against Orocos KDL (a test-only dependency; scripts/deps.sh installs
# it) in a binary of its own: KDL's exported Eigen instances must not replace OMPL's.
find_package(orocos_kdl QUIET)
if(orocos_kdl_FOUND)
  add_executable(jitstar_kdl_tests kdl/KdlForwardKinematics_test.cpp)
  target_include_directories(jitstar_kdl_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}
                                                       ${PROJECT_SOURCE_DIR}/src)
  target_include_directories(jitstar_kdl_tests SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS}
                                                              ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(jitstar_kdl_tests PRIVATE jitstar GTest::gtest GTest::gtest_main
                                                  ${urdfdom_LIBRARIES} ${orocos_kdl_LIBRARIES})
  target_compile_options(jitstar_kdl_tests PRIVATE ${JITSTAR_WARNINGS})
  gtest_discover_tests(jitstar_kdl_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
else()
  message(STATUS "Orocos KDL not found: the forward-kinematics test against KDL is not built")
endif()
target_compile_options(jitstar_tests PRIVATE ${JITSTAR_WARNINGS})
target_compile_definitions(jitstar_tests PRIVATE JITSTAR_CLI_PATH="$<TARGET_FILE:jitstar_cli>")
# The tests that read the repository's documentation.
set_source_files_properties(planners/PlannerVariants_test.cpp docs/Docs_test.cpp PROPERTIES
                            COMPILE_DEFINITIONS JITSTAR_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
add_dependencies(jitstar_tests jitstar_cli)
if(JITSTAR_PRECOMPILED_HEADERS)
  target_precompile_headers(jitstar_tests PRIVATE
    <algorithm> <cmath> <memory> <string> <vector> <gtest/gtest.h>
    <Eigen/Dense> <nlohmann/json.hpp>
    <ompl/base/SpaceInformation.h> <ompl/base/ProblemDefinition.h>
    <ompl/base/spaces/RealVectorStateSpace.h> <ompl/geometric/PathGeometric.h>)
endif()
gtest_discover_tests(jitstar_tests DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
# The libraries' include direction (src/CMakeLists.txt, docs/architecture.md).
add_test(NAME include_direction
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/include_direction.cmake)
# Namespaces follow folders (docs/architecture.md, "Namespaces").
add_test(NAME namespaces
         COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/namespaces.cmake)
