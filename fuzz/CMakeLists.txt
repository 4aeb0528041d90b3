# libFuzzer targets, one per input parser (-DJITSTAR_BUILD_FUZZERS=ON with clang; see
# scripts/fuzz.sh). The library is instrumented by the top-level options; only the
# targets link libFuzzer's main.
function(jitstar_add_fuzzer name)
  add_executable(fuzz_${name} ${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE jitstar)
  target_compile_options(fuzz_${name} PRIVATE ${JITSTAR_WARNINGS})
  target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                ${PROJECT_BINARY_DIR}/fuzz)
endfunction()

jitstar_add_fuzzer(problem_json)
jitstar_add_fuzzer(robot_urdf)
jitstar_add_fuzzer(robot_srdf)
jitstar_add_fuzzer(robot_dh)
jitstar_add_fuzzer(bench_config)
jitstar_add_fuzzer(scene_yaml)
jitstar_add_fuzzer(request_yaml)
