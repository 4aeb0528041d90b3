find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB_RECURSE JITSTAR_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(jitstar_tests ${JITSTAR_TEST_SOURCES})
target_include_directories(jitstar_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/src/planner)
target_link_libraries(jitstar_tests PRIVATE jitstar GTest::gtest GTest::gtest_main Boost::boost yaml-cpp)
# urdfdom and Orocos KDL (a test-only dependency: scripts/deps.sh installs it; without it
# the KDL test skips) for the independent forward kinematics of bench/Planning_test.cpp.
target_include_directories(jitstar_tests SYSTEM PRIVATE ${urdfdom_INCLUDE_DIRS})
target_link_libraries(jitstar_tests PRIVATE ${urdfdom_LIBRARIES})
find_package(orocos_kdl QUIET)
if(orocos_kdl_FOUND)
  target_include_directories(jitstar_tests SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  target_link_libraries(jitstar_tests PRIVATE ${orocos_kdl_LIBRARIES})
  target_compile_definitions(jitstar_tests PRIVATE JITSTAR_HAVE_KDL=1)
else()
  message(STATUS "Orocos KDL not found: the forward-kinematics test against KDL skips")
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
