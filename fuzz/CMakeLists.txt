# libFuzzer targets (-DKUBIR_FUZZ=ON, clang): one executable per parser.
# Run: build-asan/scenario_fuzz fuzz/corpus/scenario, build-asan/sweep_fuzz
# fuzz/corpus/sweep (docs/FUZZING.md).
function(kubir_add_fuzzer name library)
  add_executable(${name} ${name}.cc)
  target_link_libraries(${name} PRIVATE ${library})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src)
  kubir_target_defaults(${name})
  target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
endfunction()

kubir_add_fuzzer(scenario_fuzz kubir_runner)
kubir_add_fuzzer(sweep_fuzz kubir_sweep)
