# libFuzzer targets (-DKUBIR_FUZZ=ON, clang): one executable per parser.
# Run: build-asan/scenario_fuzz fuzz/corpus/scenario (docs/FUZZING.md).
add_executable(scenario_fuzz scenario_fuzz.cc)
target_link_libraries(scenario_fuzz PRIVATE kubir_runner)
target_include_directories(scenario_fuzz PRIVATE ${PROJECT_SOURCE_DIR}/src)
kubir_target_defaults(scenario_fuzz)
target_compile_options(scenario_fuzz PRIVATE -fsanitize=fuzzer)
target_link_options(scenario_fuzz PRIVATE -fsanitize=fuzzer)
