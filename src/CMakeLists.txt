file(GLOB_RECURSE JITSTAR_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
add_library(jitstar ${JITSTAR_SOURCES})
target_include_directories(jitstar
  PUBLIC ${PROJECT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_CURRENT_SOURCE_DIR}/planner)
target_link_libraries(jitstar PUBLIC ompl_external Eigen3::Eigen nlohmann_json::nlohmann_json
                              PRIVATE Boost::boost)
target_compile_options(jitstar PRIVATE ${JITSTAR_WARNINGS})
# Paths of the checkout and the build, and the version, go only to the one source that
# reads each: the other sources compile the same in every checkout (ccache shares them).
# The benchmark reports render figures with this script (python3 + matplotlib).
set_source_files_properties(bench/Reports.cpp PROPERTIES COMPILE_DEFINITIONS
  JITSTAR_PLOT_SCRIPT="${PROJECT_SOURCE_DIR}/scripts/plot_benchmark.py")
# Presets find the repository's task scenes here.
set_source_files_properties(bench/Config.cpp PROPERTIES COMPILE_DEFINITIONS
  JITSTAR_REPO_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
# Shared robots and benchmark problems (JITSTAR_SHARED_DATA_DIR overrides at run time).
set_source_files_properties(robot/Presets.cpp PROPERTIES COMPILE_DEFINITIONS
  JITSTAR_SHARED_DATA_DIR="${JITSTAR_SHARED_DATA_DIR}")
# The 3-D views inline three.js from web/node_modules (npm ci in web/; JITSTAR_WEB_DIR
# overrides at run time).
set_source_files_properties(view/Page.cpp PROPERTIES COMPILE_DEFINITIONS
  JITSTAR_WEB_DIR="${PROJECT_SOURCE_DIR}/web")
# `jitstar --version`: the project version and the commit (a header generated at build
# time, see the top-level CMakeLists.txt).
set_source_files_properties(bench/Version.cpp PROPERTIES
  COMPILE_DEFINITIONS JITSTAR_VERSION="${PROJECT_VERSION}"
  INCLUDE_DIRECTORIES ${JITSTAR_GENERATED_DIR})
# OMPL (with Boost), Eigen and nlohmann-json headers dominate compile time: parse them once.
if(JITSTAR_PRECOMPILED_HEADERS)
  target_precompile_headers(jitstar PRIVATE
    <algorithm> <cmath> <memory> <string> <vector>
    <Eigen/Dense> <nlohmann/json.hpp>
    <ompl/base/SpaceInformation.h> <ompl/base/ProblemDefinition.h>
    <ompl/base/spaces/RealVectorStateSpace.h> <ompl/geometric/PathGeometric.h>)
endif()
