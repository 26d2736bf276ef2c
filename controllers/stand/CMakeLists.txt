kubir_add_controller(stand stand.cc)
