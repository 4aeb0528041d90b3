# A project that uses an installed jitstar: configure with the install prefix on
# CMAKE_PREFIX_PATH, e.g.
#   cmake -S examples/downstream -B build-downstream -DCMAKE_PREFIX_PATH=$HOME/.local
cmake_minimum_required(VERSION 3.16)
project(jitstar_downstream LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)

find_package(jitstar CONFIG REQUIRED)

add_executable(plan_narrow_passage plan_narrow_passage.cpp)
target_link_libraries(plan_narrow_passage PRIVATE jitstar::jitstar)
