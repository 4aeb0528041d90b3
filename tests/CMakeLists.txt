find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB_RECURSE JITSTAR_TEST_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_executable(jitstar_tests ${JITSTAR_TEST_SOURCES})
target_include_directories(jitstar_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/src/planner)
target_link_libraries(jitstar_tests PRIVATE jitstar GTest::gtest GTest::gtest_main Boost::boost yaml-cpp)
target_compile_options(jitstar_tests PRIVATE ${JITSTAR_WARNINGS})
target_compile_definitions(jitstar_tests PRIVATE JITSTAR_CLI_PATH="$<TARGET_FILE:jitstar_cli>")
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
