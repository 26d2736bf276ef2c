# Each controllers/<name>/ holds one controller plugin, built as
# build/plugins/<name>.so exactly the way a user's plugin would be.
# Plugins link kubir_analytic (static, PIC) for the four-bar relation and the
# cubic trajectories used by controllers/controller_util.h.
function(kubir_add_controller name)
  add_library(${name} MODULE ${ARGN})
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/controllers ${PROJECT_SOURCE_DIR}/src)
  target_link_libraries(${name} PRIVATE kubir_analytic mujoco::mujoco Eigen3::Eigen)
  # hidden by default, the static libraries' symbols too: only
  # KUBIR_REGISTER_CONTROLLER's entry points are exported (controller.h)
  set_target_properties(${name} PROPERTIES PREFIX "" LIBRARY_OUTPUT_DIRECTORY ${KUBIR_PLUGIN_DIR}
    CXX_VISIBILITY_PRESET hidden VISIBILITY_INLINES_HIDDEN ON)
  target_link_options(${name} PRIVATE -Wl,--exclude-libs,ALL)
  kubir_target_defaults(${name})
endfunction()

file(GLOB children LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(child ${children})
  if(IS_DIRECTORY ${child} AND EXISTS ${child}/CMakeLists.txt)
    add_subdirectory(${child})
  endif()
endforeach()
