file(GLOB_RECURSE JITSTAR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(jitstar ${JITSTAR_SOURCES})
target_include_directories(jitstar
  PUBLIC ${PROJECT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/planner)
target_link_libraries(jitstar PUBLIC ompl_external Eigen3::Eigen nlohmann_json::nlohmann_json
                              PRIVATE Boost::boost)
target_compile_options(jitstar PRIVATE ${JITSTAR_WARNINGS})
# The benchmark reports render figures with this script (python3 + matplotlib).
target_compile_definitions(jitstar PRIVATE
  JITSTAR_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/plot_benchmark.py")
# Presets find the repository's task scenes here.
target_compile_definitions(jitstar PRIVATE JITSTAR_REPO_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
# OMPL (with Boost), Eigen and nlohmann-json headers dominate compile time: parse them once.
if(JITSTAR_PRECOMPILED_HEADERS)
  target_precompile_headers(jitstar PRIVATE
    <algorithm> <cmath> <memory> <string> <vector>
    <Eigen/Dense> <nlohmann/json.hpp>
    <ompl/base/SpaceInformation.h> <ompl/base/ProblemDefinition.h>
    <ompl/base/spaces/RealVectorStateSpace.h> <ompl/geometric/PathGeometric.h>)
endif()
