cmake_minimum_required(VERSION 3.25)
project(kubir_sim VERSION 0.1.0 LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(KUBIR_SANITIZE "Build with address and undefined-behaviour sanitizers" OFF)
option(KUBIR_BUILD_TESTS "Build the GoogleTest suite" ON)
option(KUBIR_PYTHON "Build the Python module kubir (python/)" ON)
option(KUBIR_FUZZ "Build the libFuzzer targets in fuzz/ (needs clang)" OFF)
# warnings are errors in CI and for developers (scripts/run-sanitized-tests.sh
# turns it on); off for a user's build, so that a newer compiler's new warning
# does not stop the main job
option(KUBIR_WERROR "Treat compiler warnings as errors" OFF)

# third-party packages: Debian 12 only (scripts/install-deps.sh installs them)
find_package(mujoco 2.2.2 REQUIRED)
# Debian's mujocoConfig names /usr/include/libqhull_r/, which exists only with
# libqhull-dev; MuJoCo's public headers do not need it, so drop missing paths.
get_target_property(_mj_inc mujoco::mujoco INTERFACE_INCLUDE_DIRECTORIES)
set(_mj_inc_kept "")
foreach(_dir ${_mj_inc})
  if(EXISTS ${_dir})
    list(APPEND _mj_inc_kept ${_dir})
  endif()
endforeach()
set_target_properties(mujoco::mujoco PROPERTIES INTERFACE_INCLUDE_DIRECTORIES "${_mj_inc_kept}")
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(yaml-cpp REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
# kubir view's window (Debian libglfw3-dev; Xlib shows the frames)
pkg_check_modules(GLFW3 REQUIRED IMPORTED_TARGET glfw3)
find_package(X11 REQUIRED)
find_package(Threads REQUIRED)
# kubir optimize's evolutionary algorithms (Debian libpagmo-dev 2.18; its
# headers are included by one translation unit, src/optimize/pagmo_evolve.cc)
find_package(Pagmo REQUIRED)

# where things land: build/kubir, build/plugins/<name>.so
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
set(KUBIR_PLUGIN_DIR ${CMAKE_BINARY_DIR}/plugins)

# warnings on our own targets only (third-party headers are SYSTEM), as
# errors with KUBIR_WERROR. A test executable's own code (gtest's macros,
# the checks) is built without the sanitizers' and the fuzzer's
# instrumentation: it is linked with the sanitizer runtime, and everything it
# tests (the libraries, plugins and `kubir`) is instrumented. That more than
# halves the sanitized build's test compile.
function(kubir_target_defaults target)
  cmake_parse_arguments(arg "TEST" "" "" ${ARGN})
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
  if(KUBIR_WERROR)
    target_compile_options(${target} PRIVATE -Werror)
  endif()
  if(KUBIR_SANITIZE)
    if(arg_TEST)
      # the checks' own code unoptimized: it compiles in 60 % of the time
      # and the work it checks runs in the optimized, instrumented libraries
      target_compile_options(${target} PRIVATE -O0)
    else()
      target_compile_options(${target} PRIVATE -fsanitize=address,undefined -fno-omit-frame-pointer)
      # under ASan clang leaves Eigen's small fixed-size kernels out of line
      # (the walk then spends most of its time in their calls): inline them
      # as an uninstrumented build does (the same arithmetic, no FMA on
      # x86-64, so the logs stay those of the gcc build)
      target_compile_definitions(${target} PRIVATE
        "EIGEN_STRONG_INLINE=inline __attribute__((always_inline))")
    endif()
    target_link_options(${target} PRIVATE -fsanitize=address,undefined)
  endif()
  if(KUBIR_FUZZ AND NOT arg_TEST AND target MATCHES "^kubir_")
    # coverage for the fuzzer's guidance in every library it links (the
    # area libraries kubir_*; not the plugins, executables or the module)
    target_compile_options(${target} PRIVATE -fsanitize=fuzzer-no-link)
  endif()
endfunction()

add_subdirectory(src)
add_subdirectory(controllers)

if(KUBIR_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "KUBIR_FUZZ needs clang (libFuzzer): configure with CXX=clang++")
  endif()
  add_subdirectory(fuzz)
endif()

if(KUBIR_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# after enable_testing: its pytest suite is a ctest test
if(KUBIR_PYTHON)
  add_subdirectory(python)
endif()
