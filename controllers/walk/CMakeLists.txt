# The walk controller's parts apart from its plugin step (footstep plan,
# generators, state machine, stabilizer), compiled once: linked into the
# plugin and into the tests that check them without a simulation
# (tests/walk_footstep_plan_test, walk_gait_test, walk_step_adjust_test).
add_library(walk_core STATIC footstep_plan.cc gait.cc pattern_generator.cc
  walk_state.cc preview_gait.cc preview_control.cc stabilizer.cc
  velocity_command.cc step_adjust.cc terrain_steps.cc walk_planner.cc
  walk_planner_params.cc generators.cc drive_plan.cc)
target_include_directories(walk_core PUBLIC ${PROJECT_SOURCE_DIR}/controllers ${PROJECT_SOURCE_DIR}/src)
target_link_libraries(walk_core PUBLIC kubir_analytic mujoco::mujoco Eigen3::Eigen)
# PIC and hidden, as the plugin's own code: only its entry points are exported
set_target_properties(walk_core PROPERTIES POSITION_INDEPENDENT_CODE ON
  CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
kubir_target_defaults(walk_core)

kubir_add_controller(walk walk.cc)
target_link_libraries(walk PRIVATE walk_core)
