kubir_add_controller(roll_sway roll_sway.cc)
