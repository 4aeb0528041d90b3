# One fuzz target per input parser. With -DJITSTAR_BUILD_FUZZERS=ON (clang; see
# scripts/fuzz.sh) they link libFuzzer's main and the library is instrumented by the
# top-level options. Otherwise they link ReplayMain.cpp. Either way each target replays
# its seed corpus (fuzz/corpus/<name>/: real files and past crashes) as a test.
if(NOT JITSTAR_BUILD_FUZZERS)
  add_library(jitstar_fuzz_replay OBJECT ReplayMain.cpp)
  target_compile_options(jitstar_fuzz_replay PRIVATE ${JITSTAR_WARNINGS})
endif()

function(jitstar_add_fuzzer name)
  add_executable(fuzz_${name} ${name}.cpp)
  target_link_libraries(fuzz_${name} PRIVATE jitstar)
  target_compile_options(fuzz_${name} PRIVATE ${JITSTAR_WARNINGS})
  if(JITSTAR_BUILD_FUZZERS)
    target_link_options(fuzz_${name} PRIVATE -fsanitize=fuzzer)
  else()
    target_link_libraries(fuzz_${name} PRIVATE jitstar_fuzz_replay)
  endif()
  set_target_properties(fuzz_${name} PROPERTIES RUNTIME_OUTPUT_DIRECTORY
                                                ${PROJECT_BINARY_DIR}/fuzz)
  if(JITSTAR_BUILD_TESTS)
    add_test(NAME fuzz_corpus.${name}
             COMMAND fuzz_${name} -runs=0 ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
    set_tests_properties(fuzz_corpus.${name} PROPERTIES TIMEOUT 600)
  endif()
endfunction()

jitstar_add_fuzzer(problem_json)
jitstar_add_fuzzer(robot_urdf)
jitstar_add_fuzzer(robot_srdf)
jitstar_add_fuzzer(robot_dh)
jitstar_add_fuzzer(bench_config)
jitstar_add_fuzzer(scene_yaml)
jitstar_add_fuzzer(request_yaml)
