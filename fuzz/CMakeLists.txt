# libFuzzer targets (-DKUBIR_FUZZ=ON, clang): one executable per parser.
# Run: build-asan/scenario_fuzz fuzz/corpus/scenario, build-asan/sweep_fuzz
# fuzz/corpus/sweep (docs/FUZZING.md).
add_executable(scenario_fuzz scenario_fuzz.cc)
target_link_libraries(scenario_fuzz PRIVATE kubir_runner)
target_include_directories(scenario_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/src)
kubir_target_defaults(scenario_fuzz)
target_compile_options(scenario_fuzz PRIVATE -fsanitize=fuzzer)
target_link_options(scenario_fuzz PRIVATE -fsanitize=fuzzer)

add_executable(sweep_fuzz sweep_fuzz.cc)
target_link_libraries(sweep_fuzz PRIVATE kubir_sweep)
target_include_directories(sweep_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/src)
kubir_target_defaults(sweep_fuzz)
target_compile_options(sweep_fuzz PRIVATE -fsanitize=fuzzer)
target_link_options(sweep_fuzz PRIVATE -fsanitize=fuzzer)
