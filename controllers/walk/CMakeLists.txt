kubir_add_controller(walk walk.cc gait.cc footstep_plan.cc pattern_generator.cc walk_state.cc stabilizer.cc preview_gait.cc preview_control.cc)
