cmake_minimum_required(VERSION 3.16)
project(jitstar VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
# The libraries are static with position-independent code, so that they link into shared
# objects too (a MoveIt plugin, a Python module).
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
# An installed CLI keeps the RPATH of libraries outside the system folders (an OMPL
# under CMAKE_PREFIX_PATH).
set(CMAKE_INSTALL_RPATH_USE_LINK_PATH ON)
include(GNUInstallDirs)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

# Rebuilds (CI, sanitizer trees, several checkouts) reuse compiled objects through ccache
# when it is installed. Paths are made relative to the source tree so that clones in other
# folders share the cache; the sloppiness lets precompiled headers be cached.
option(JITSTAR_CCACHE "Compile through ccache when it is installed" ON)
find_program(JITSTAR_CCACHE_PROGRAM ccache)
if(JITSTAR_CCACHE AND JITSTAR_CCACHE_PROGRAM AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER
      ${CMAKE_COMMAND} -E env CCACHE_BASEDIR=${PROJECT_SOURCE_DIR}
      CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime
      CCACHE_NOHASHDIR=1 ${JITSTAR_CCACHE_PROGRAM})
endif()

option(JITSTAR_BUILD_TESTS "Build the GoogleTest suite" ON)
option(JITSTAR_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks" OFF)
option(JITSTAR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(JITSTAR_TSAN "Build with ThreadSanitizer (target jitstar_tsan_tests: the concurrent tests)"
       OFF)
option(JITSTAR_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang only)" OFF)
option(JITSTAR_WERROR "Treat compiler warnings in the project's own targets as errors (CI)" OFF)
# The Python module (python/): with Debian's pybind11 and python3 (whose NumPy and pytest
# it uses), not in the sanitizer and fuzzing builds (an instrumented module would need
# the sanitizer runtime preloaded into python3).
set(JITSTAR_PYTHON_EXECUTABLE /usr/bin/python3 CACHE FILEPATH
    "Python interpreter the module is built for and tested with")
set(JITSTAR_PYTHON_DEFAULT OFF)
if(NOT (JITSTAR_SANITIZE OR JITSTAR_TSAN OR JITSTAR_BUILD_FUZZERS)
   AND EXISTS ${JITSTAR_PYTHON_EXECUTABLE})
  set(PYBIND11_FINDPYTHON ON)
  set(Python_EXECUTABLE ${JITSTAR_PYTHON_EXECUTABLE})
  find_package(pybind11 CONFIG QUIET)
  if(pybind11_FOUND)
    set(JITSTAR_PYTHON_DEFAULT ON)
  endif()
endif()
option(JITSTAR_BUILD_PYTHON "Build the Python module (needs pybind11)" ${JITSTAR_PYTHON_DEFAULT})
option(JITSTAR_PRECOMPILED_HEADERS "Precompile the heavy third-party headers (OMPL, Eigen, JSON)"
       ON)

if(JITSTAR_SANITIZE AND JITSTAR_TSAN)
  message(FATAL_ERROR "JITSTAR_SANITIZE and JITSTAR_TSAN cannot be combined")
endif()
# Eigen assumes glibc's malloc is 16-byte aligned except under AddressSanitizer, where it
# switches to its own offset allocation. Our ASan-built instantiations of Eigen templates
# (JacobiSVD<MatrixXd>) would then replace OMPL's uninstrumented ones at link time and
# OMPL would free() a pointer Eigen had offset: keep Eigen's allocation the same as OMPL's.
if(JITSTAR_SANITIZE OR JITSTAR_BUILD_FUZZERS)
  add_compile_definitions(EIGEN_MALLOC_ALREADY_ALIGNED=1)
endif()
if(JITSTAR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()
if(JITSTAR_TSAN)
  add_compile_options(-fsanitize=thread -fno-omit-frame-pointer)
  add_link_options(-fsanitize=thread)
endif()
if(JITSTAR_BUILD_FUZZERS)
  if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "JITSTAR_BUILD_FUZZERS needs clang (-DCMAKE_CXX_COMPILER=clang++)")
  endif()
  # Everything is instrumented for coverage; only the fuzz targets link libFuzzer's main.
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Debian's OMPL config exports variables, not an imported target.
find_package(ompl REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.9 REQUIRED)
find_package(Boost REQUIRED COMPONENTS serialization)
find_package(Threads REQUIRED)
# Robots and scenes: URDF (urdfdom), SRDF (TinyXML), MoveIt scene YAML (yaml-cpp); FCL
# for the mesh check (MeshCheck.h) and the collision checker's cross-check in the tests.
find_package(urdfdom REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(fcl REQUIRED)
# Collision meshes (STL, OBJ, COLLADA) of a URDF, for spherisation.
find_package(assimp REQUIRED)
find_path(TINYXML_INCLUDE_DIR tinyxml.h REQUIRED)
find_library(TINYXML_LIBRARY tinyxml REQUIRED)
# Shared robots and benchmark problems (not part of the repository), beside the clone.
set(JITSTAR_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/../shared/data" CACHE PATH
    "Directory of the shared robot and MotionBenchMaker data")

# Debian's OMPL 1.5 exports variables only; newer OMPL (1.7, 2.0) exports ompl::ompl.
# (Installed, the libraries link jitstar::OMPL instead, which jitstarConfig.cmake makes
# the same way on the user's machine.)
add_library(ompl_external INTERFACE)
if(TARGET ompl::ompl)
  target_link_libraries(ompl_external INTERFACE ompl::ompl Threads::Threads)
else()
  target_include_directories(ompl_external SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(ompl_external INTERFACE ${OMPL_LIBRARIES} Threads::Threads)
endif()
message(STATUS "Building against OMPL ${OMPL_VERSION}")

set(JITSTAR_WARNINGS -Wall -Wextra -Wpedantic)
if(JITSTAR_WERROR)
  list(APPEND JITSTAR_WARNINGS -Werror)
endif()

# Generated headers (src/CMakeLists.txt gives this folder to the source that reads them).
set(JITSTAR_GENERATED_DIR ${PROJECT_BINARY_DIR}/generated)
add_subdirectory(src)
# `jitstar --version`: the project version and the commit, refreshed at every build
# (cmake/GitCommit.cmake rewrites the header only when the commit changes).
find_package(Git QUIET)
add_custom_target(jitstar_git_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DGIT=${GIT_EXECUTABLE}
          -DOUT=${JITSTAR_GENERATED_DIR}/jitstar/GitCommit.h -P ${PROJECT_SOURCE_DIR}/cmake/GitCommit.cmake
  BYPRODUCTS ${JITSTAR_GENERATED_DIR}/jitstar/GitCommit.h
  COMMENT "Recording the git commit" VERBATIM)
add_dependencies(jitstar_bench jitstar_git_commit)
add_subdirectory(apps/jitstar)
include(cmake/Install.cmake)

if(JITSTAR_BUILD_TESTS)
  enable_testing()
endif()
if(JITSTAR_BUILD_PYTHON AND (JITSTAR_SANITIZE OR JITSTAR_TSAN OR JITSTAR_BUILD_FUZZERS))
  message(STATUS "The Python module is not built with sanitizers or fuzzers")
elseif(JITSTAR_BUILD_PYTHON)
  if(NOT pybind11_FOUND)
    set(PYBIND11_FINDPYTHON ON)
    set(Python_EXECUTABLE ${JITSTAR_PYTHON_EXECUTABLE})
    find_package(pybind11 CONFIG REQUIRED)
  endif()
  add_subdirectory(python)
endif()
if(JITSTAR_BUILD_TESTS)
  add_subdirectory(tests)
  target_link_libraries(jitstar_tests PRIVATE fcl)
  # The browser test reads chromium's PNG screenshots.
  find_package(ZLIB REQUIRED)
  target_link_libraries(jitstar_tests PRIVATE ZLIB::ZLIB)
  target_compile_definitions(jitstar_tests PRIVATE
    JITSTAR_SHARED_DATA_DIR="${JITSTAR_SHARED_DATA_DIR}"
    JITSTAR_REPO_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  if(TARGET jitstar_kdl_tests)
    target_compile_definitions(jitstar_kdl_tests PRIVATE
      JITSTAR_SHARED_DATA_DIR="${JITSTAR_SHARED_DATA_DIR}"
      JITSTAR_REPO_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
  endif()
endif()
if(JITSTAR_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
if(JITSTAR_TSAN)
  add_subdirectory(tests/hardening)
endif()
if(JITSTAR_BUILD_FUZZERS OR JITSTAR_BUILD_TESTS)
  add_subdirectory(fuzz)
endif()
