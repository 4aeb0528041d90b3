find_package(benchmark REQUIRED)
add_executable(jitstar_benchmarks planner_benchmarks.cpp collision_benchmarks.cpp
                                  robot_benchmarks.cpp
                                  module_benchmarks.cpp)
target_include_directories(jitstar_benchmarks PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/src/planner)
target_link_libraries(jitstar_benchmarks PRIVATE jitstar benchmark::benchmark)
target_compile_options(jitstar_benchmarks PRIVATE ${JITSTAR_WARNINGS})
target_compile_definitions(jitstar_benchmarks PRIVATE JITSTAR_REPO_DATA_DIR="${PROJECT_SOURCE_DIR}/data")
