# tests/<area>_<unit>_test.cc: one GoogleTest executable each.
# The file-name prefix picks the libraries it links, so one area's work in
# progress does not break another area's tests.
find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB test_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
# the MuJoCo fixture's main, compiled once for every executable that links it
add_library(kubir_mujoco_test_main OBJECT ${CMAKE_CURRENT_SOURCE_DIR}/mujoco_test_main.cc)
target_include_directories(kubir_mujoco_test_main PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
target_link_libraries(kubir_mujoco_test_main PRIVATE kubir_sim GTest::gtest)
kubir_target_defaults(kubir_mujoco_test_main TEST)
foreach(src ${test_srcs})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  if(name MATCHES "^analytic_")
    set(libs kubir_analytic)
  elseif(name MATCHES "^(model|sim)_")
    set(libs kubir_sim)
  elseif(name MATCHES "^compare_")
    set(libs kubir_compare kubir_sim)
  elseif(name MATCHES "^log_")
    set(libs kubir_log)
  elseif(name MATCHES "^report_thesis_")
    set(libs kubir_report kubir_compare kubir_log kubir_sim kubir_analytic)
  elseif(name MATCHES "^render_")
    set(libs kubir_render)
  elseif(name MATCHES "^security_")
    # every command's outputs, the gnuplot escaping and the Slurm script
    set(libs kubir_report kubir_sweep kubir_runner kubir_render kubir_log kubir_sim kubir_analytic)
  elseif(name MATCHES "^viewer_")
    set(libs kubir_viewer kubir_runner kubir_render kubir_log kubir_sim kubir_analytic)
  elseif(name MATCHES "^optimize_")
    set(libs kubir_optimize kubir_sweep kubir_runner kubir_render kubir_log kubir_sim kubir_analytic)
  elseif(name MATCHES "^sweep_")
    set(libs kubir_sweep kubir_runner kubir_render kubir_log kubir_sim kubir_analytic)
  elseif(name STREQUAL "walk_preview_control_test")
    # pure math: compiles its sources itself, Eigen only; Eigen's asserts on
    # (-UNDEBUG) with EIGEN_RUNTIME_NO_MALLOC so the test can forbid the heap
    target_sources(${name} PRIVATE ${PROJECT_SOURCE_DIR}/controllers/walk/preview_control.cc
      ${PROJECT_SOURCE_DIR}/controllers/walk/footstep_plan.cc)
    # footstep_plan.cc's reader includes params.h (sim/error.h: no MuJoCo)
    target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/controllers ${PROJECT_SOURCE_DIR}/src)
    target_compile_definitions(${name} PRIVATE EIGEN_RUNTIME_NO_MALLOC)
    target_compile_options(${name} PRIVATE -UNDEBUG)
    if(KUBIR_SANITIZE)
      # the code under test optimized as in the plugin: the test target's
      # -O0 (kubir_target_defaults) is for the checks only (source options
      # come after the target's on the command line)
      set_source_files_properties(${PROJECT_SOURCE_DIR}/controllers/walk/preview_control.cc
        PROPERTIES COMPILE_OPTIONS -O2)
    endif()
    set(libs Eigen3::Eigen)
  else()
    set(libs kubir_runner kubir_render kubir_log kubir_sim kubir_analytic)
  endif()
  if(name MATCHES "^analytic_" OR name STREQUAL "walk_preview_control_test")
    # pure math: no MuJoCo, gtest's own main
    target_link_libraries(${name} PRIVATE ${libs} GTest::gtest GTest::gtest_main)
  else()
    # the MuJoCo fixture: any MuJoCo warning or error fails the test
    target_link_libraries(${name} PRIVATE kubir_mujoco_test_main ${libs} kubir_sim GTest::gtest)
  endif()
  if(name MATCHES
     "^walk_(footstep_plan|gait|velocity_command|step_adjust|terrain_steps|planner|stabilizer|drive_plan)_test$")
    # the walk controller's parts but its plugin step (controllers/walk/CMakeLists.txt)
    target_link_libraries(${name} PRIVATE walk_core)
  endif()
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    KUBIR_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    KUBIR_BINARY_DIR="${CMAKE_BINARY_DIR}")
  kubir_target_defaults(${name} TEST)
  if(name STREQUAL "viewer_window_test")
    # one X server at a time: `xvfb-run -a` started twice at once can pick
    # the same display number
    gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60
      PROPERTIES TIMEOUT 600 RESOURCE_LOCK xvfb)
  else()
    gtest_discover_tests(${name} TEST_PREFIX "${name}." DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endif()
endforeach()

# ---- runner tests (tests/runner_*_test.cc): tiny controller plugins ------
# Built from tests/plugins/ the way a user builds one (controller.h only, no
# KUBIR library), into their own folder; the tests put it on KUBIR_PLUGIN_PATH.
set(KUBIR_TEST_PLUGIN_DIR ${CMAKE_BINARY_DIR}/test_plugins)
set(kubir_test_plugins "")
foreach(plugin test_hold test_bowl bad_abi not_a_controller faulty other_toolchain)
  add_library(kubir_test_plugin_${plugin} MODULE ${CMAKE_CURRENT_SOURCE_DIR}/plugins/${plugin}.cc)
  target_include_directories(kubir_test_plugin_${plugin} PRIVATE
    ${PROJECT_SOURCE_DIR}/controllers ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(kubir_test_plugin_${plugin} PRIVATE mujoco::mujoco Eigen3::Eigen)
  set_target_properties(kubir_test_plugin_${plugin} PROPERTIES
    PREFIX "" OUTPUT_NAME ${plugin} LIBRARY_OUTPUT_DIRECTORY ${KUBIR_TEST_PLUGIN_DIR}
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  kubir_target_defaults(kubir_test_plugin_${plugin})
  list(APPEND kubir_test_plugins kubir_test_plugin_${plugin})
endforeach()
foreach(t ${test_srcs})
  get_filename_component(t ${t} NAME_WE)
  if(t MATCHES "^(runner|optimize)_")
    target_compile_definitions(${t} PRIVATE KUBIR_TEST_PLUGIN_DIR="${KUBIR_TEST_PLUGIN_DIR}")
    add_dependencies(${t} ${kubir_test_plugins} stand roll_sway kubir)
  endif()
  if(t MATCHES "^viewer_")
    # the live sessions of walk scenarios, and the kubir view program
    add_dependencies(${t} walk stand kubir)
  endif()
endforeach()

# ---- scripts/capability.py's logic (tests/scripts_capability_test.py): the
# bisection on a stub, made-up logs and summaries, one 0.3 s run of `stand`;
# Debian's python3 with python3-yaml (scripts/install-deps.sh)
add_test(NAME scripts_capability
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts_capability_test.py
    $<TARGET_FILE:kubir>
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(scripts_capability PROPERTIES TIMEOUT 60)

# ---- scripts/drive_demand.py's relations (tests/scripts_drive_demand_test.py):
# a screw drive on made-up series by hand, the candidates, the model reader on
# a 0.1 s run of `stand` (docs/CAPABILITIES.md "What KUBIR needs for 0.4 m/s")
add_test(NAME scripts_drive_demand
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/scripts_drive_demand_test.py
    $<TARGET_FILE:kubir>
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(scripts_drive_demand PROPERTIES TIMEOUT 60)

# ---- the capability table's rows hold (scenarios/capability/rows.yaml,
# docs/CAPABILITIES.md): every row with a `short` check run at its recorded
# figure, shortened (fewer steps, a quarter minute of the long walk); the
# walk and stand plugins are the kubir tests' (add_dependencies above)
add_test(NAME capability_rows
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/capability.py check
    ${PROJECT_SOURCE_DIR}/scenarios/capability/rows.yaml
    --out ${CMAKE_BINARY_DIR}/capability_rows_out --jobs 2
    --kubir $<TARGET_FILE:kubir>
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(capability_rows PROPERTIES TIMEOUT 300 PROCESSORS 2)
# every row at full length (the 10-minute walk, the stairs, slopes and the
# turn): minutes, so not in the suite; run it with
#   scripts/capability.py check scenarios/capability/rows.yaml --long --out DIR
add_test(NAME capability_rows_long
  COMMAND /usr/bin/python3 ${PROJECT_SOURCE_DIR}/scripts/capability.py check
    ${PROJECT_SOURCE_DIR}/scenarios/capability/rows.yaml --long
    --out ${CMAKE_BINARY_DIR}/capability_rows_long_out --jobs 2
    --kubir $<TARGET_FILE:kubir>
  WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
set_tests_properties(capability_rows_long PROPERTIES DISABLED TRUE TIMEOUT 1800)
