kubir_add_controller(walk walk.cc gait.cc)
