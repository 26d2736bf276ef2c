# tests/<area>_<unit>_test.cc: one GoogleTest executable each.
# The file-name prefix picks the libraries it links, so one area's work in
# progress does not break another area's tests.
find_package(GTest REQUIRED)
include(GoogleTest)
file(GLOB test_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*_test.cc)
foreach(src ${test_srcs})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  if(name MATCHES "^analytic_")
    set(libs kubir_analytic)
  elseif(name MATCHES "^(model|sim)_")
    set(libs kubir_sim)
  elseif(name MATCHES "^render_")
    set(libs kubir_render)
  else()
    set(libs kubir_runner kubir_render kubir_sim kubir_analytic)
  endif()
  target_link_libraries(${name} PRIVATE ${libs} GTest::gtest GTest::gtest_main)
  target_include_directories(${name} PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR}/tests)
  target_compile_definitions(${name} PRIVATE
    KUBIR_TEST_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
    KUBIR_BINARY_DIR="${CMAKE_BINARY_DIR}")
  kubir_target_defaults(${name})
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
endforeach()
