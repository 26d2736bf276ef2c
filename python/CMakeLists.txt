# The Python module `kubir` (docs/PYTHON.md): the pybind11 extension
# _kubir and the package's Python files, both into build/python/kubir/
# (importable with PYTHONPATH=build/python). Built for Debian's
# interpreter, /usr/bin/python3, whose numpy, pytest and matplotlib
# scripts/install-deps.sh installs (a `python3` first on PATH may be
# another one).
set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH
    "the interpreter the kubir module is built for")
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 REQUIRED CONFIG)  # Debian's pybind11-dev

set(KUBIR_PYTHON_DIR ${CMAKE_BINARY_DIR}/python)
pybind11_add_module(_kubir kubir_module.cc)
target_link_libraries(_kubir PRIVATE kubir_sweep kubir_runner kubir_render
  kubir_log kubir_sim kubir_analytic nlohmann_json::nlohmann_json)
target_include_directories(_kubir PRIVATE ${PROJECT_SOURCE_DIR}/src ${PROJECT_SOURCE_DIR})
# kubir.sweep runs its points as `kubir run` processes of this build
target_compile_definitions(_kubir PRIVATE KUBIR_EXE="$<TARGET_FILE:kubir>")
set_target_properties(_kubir PROPERTIES
  LIBRARY_OUTPUT_DIRECTORY ${KUBIR_PYTHON_DIR}/kubir)
kubir_target_defaults(_kubir)
add_dependencies(_kubir kubir)  # the program kubir.sweep starts

# the package's Python files (a copy: an edit re-runs the configure step)
file(GLOB py_files CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/kubir/*.py)
foreach(f ${py_files})
  get_filename_component(n ${f} NAME)
  configure_file(${f} ${KUBIR_PYTHON_DIR}/kubir/${n} COPYONLY)
endforeach()

# the pytest suite (python/tests/) as one ctest test, on Debian's python
if(KUBIR_BUILD_TESTS)
  set(py_env
    "PYTHONPATH=${KUBIR_PYTHON_DIR}"
    "KUBIR_BUILD_DIR=${CMAKE_BINARY_DIR}"
    "MPLBACKEND=Agg"
    "PYTHONDONTWRITEBYTECODE=1")
  if(KUBIR_SANITIZE)
    # an instrumented extension in an uninstrumented interpreter: the ASan
    # runtime (UBSan's handlers with it) preloaded; no leak check, the
    # interpreter keeps its objects on purpose at exit
    execute_process(
      COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=libclang_rt.asan-x86_64.so
      OUTPUT_VARIABLE asan_rt OUTPUT_STRIP_TRAILING_WHITESPACE)
    if(NOT EXISTS "${asan_rt}")
      message(FATAL_ERROR "KUBIR_SANITIZE: no ASan runtime '${asan_rt}' for the Python tests")
    endif()
    list(APPEND py_env "LD_PRELOAD=${asan_rt}"
      "ASAN_OPTIONS=detect_leaks=0:abort_on_error=1")
  endif()
  add_test(NAME python_pytest
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
      ${CMAKE_CURRENT_SOURCE_DIR}/tests
    WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
  set_tests_properties(python_pytest PROPERTIES ENVIRONMENT "${py_env}"
    TIMEOUT 600)
endif()
