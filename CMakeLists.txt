cmake_minimum_required(VERSION 3.16)
project(jitstar VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(JITSTAR_BUILD_TESTS "Build the GoogleTest suite" ON)
option(JITSTAR_BUILD_BENCHMARKS "Build the Google Benchmark micro-benchmarks" OFF)
option(JITSTAR_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

if(JITSTAR_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Debian's OMPL config exports variables, not an imported target.
find_package(ompl REQUIRED)
find_package(Eigen3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3.9 REQUIRED)
find_package(Boost REQUIRED)
find_package(Threads REQUIRED)

# Debian's OMPL 1.5 exports variables only; newer OMPL (1.7, 2.0) exports ompl::ompl.
add_library(ompl_external INTERFACE)
if(TARGET ompl::ompl)
  target_link_libraries(ompl_external INTERFACE ompl::ompl Threads::Threads)
else()
  target_include_directories(ompl_external SYSTEM INTERFACE ${OMPL_INCLUDE_DIRS})
  target_link_libraries(ompl_external INTERFACE ${OMPL_LIBRARIES} Threads::Threads)
endif()
message(STATUS "Building against OMPL ${OMPL_VERSION}")

set(JITSTAR_WARNINGS -Wall -Wextra -Wpedantic)

add_subdirectory(src)
add_subdirectory(apps/jitstar)

if(JITSTAR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(JITSTAR_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()
