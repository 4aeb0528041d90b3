# The ThreadSanitizer test binary (-DJITSTAR_TSAN=ON): only the tests that read progress
# properties from other threads while planners solve. scripts/test.sh (JITSTAR_TSAN=1)
# builds and runs it; the full suite stays in tests/CMakeLists.txt.
find_package(GTest REQUIRED)
add_executable(jitstar_tsan_tests
  Concurrency_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/planner/Benchmark_test.cpp
  ${PROJECT_SOURCE_DIR}/tests/planner/Robustness_test.cpp)
target_include_directories(jitstar_tsan_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(jitstar_tsan_tests PRIVATE jitstar GTest::gtest GTest::gtest_main)
target_compile_options(jitstar_tsan_tests PRIVATE ${JITSTAR_WARNINGS})
