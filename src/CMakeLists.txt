# src/: one static library per area, then the `kubir` executable.
# Files are globbed per area so adding a source file needs no edit here.
set(KUBIR_SOURCE_ROOT ${PROJECT_SOURCE_DIR})

function(kubir_area_library name dir)
  file(GLOB srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/${dir}/*.cc)
  if(NOT srcs)  # an area with no sources yet still links
    set(srcs ${CMAKE_CURRENT_BINARY_DIR}/${name}_empty.cc)
    file(WRITE ${srcs} "// ${name}: no sources yet\n")
  endif()
  add_library(${name} STATIC ${srcs})
  target_include_directories(${name} PUBLIC ${CMAKE_CURRENT_SOURCE_DIR} ${PROJECT_SOURCE_DIR})
  kubir_target_defaults(${name})
endfunction()

# pure math of the thesis: no MuJoCo in the formulas
kubir_area_library(kubir_analytic analytic)
target_link_libraries(kubir_analytic PUBLIC Eigen3::Eigen)

# model loading, error/warning handlers, linkage and sensor read-outs
kubir_area_library(kubir_sim sim)
target_link_libraries(kubir_sim PUBLIC kubir_analytic mujoco::mujoco Eigen3::Eigen)
target_compile_definitions(kubir_sim PUBLIC
  KUBIR_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  KUBIR_PLUGIN_DIR="${KUBIR_PLUGIN_DIR}")

# the run log: log.csv writer and reader, the progress line (kubir::Error
# is its only use of sim)
kubir_area_library(kubir_log log)
target_link_libraries(kubir_log PUBLIC kubir_sim Threads::Threads)

# tools that serve only the sim-vs-analytic comparisons (tests, kubir thesis):
# the rigid model variant, closed-chain inverse dynamics, the 7-link map
kubir_area_library(kubir_compare compare)
target_link_libraries(kubir_compare PUBLIC kubir_sim kubir_analytic)

# offscreen rendering (OSMesa), video encoding (ffmpeg pipe), log replay
kubir_area_library(kubir_render render)
target_link_libraries(kubir_render PUBLIC kubir_log kubir_sim PkgConfig::OSMESA Threads::Threads nlohmann_json::nlohmann_json)

# scenarios, controller plugins, runner, the live video observer
kubir_area_library(kubir_runner runner)
target_link_libraries(kubir_runner PUBLIC kubir_log kubir_sim kubir_render yaml-cpp nlohmann_json::nlohmann_json ${CMAKE_DL_LIBS})

# sweeps: sweep files, points run as `kubir run` processes, the table,
# the Slurm job-array backend
kubir_area_library(kubir_sweep sweep)
target_link_libraries(kubir_sweep PUBLIC kubir_runner kubir_log kubir_sim yaml-cpp nlohmann_json::nlohmann_json)

# kubir optimize: optimisation files, each generation's candidates run as a
# sweep (local or Slurm), the history, the best design; pagmo2's algorithms
# (one translation unit, pagmo_evolve.cc)
kubir_area_library(kubir_optimize optimize)
target_link_libraries(kubir_optimize PUBLIC kubir_sweep kubir_runner kubir_log kubir_sim yaml-cpp nlohmann_json::nlohmann_json PRIVATE Pagmo::pagmo)

# HTML pages and gnuplot plots of `kubir report` and `kubir thesis`
kubir_area_library(kubir_report report)
target_link_libraries(kubir_report PUBLIC kubir_compare kubir_log kubir_sim nlohmann_json::nlohmann_json)

# kubir view: the live session and its recording into a scenario, input,
# pacing, the replay timeline (no OpenGL), and the window (GLFW without a GL
# context: frames drawn offscreen by MuJoCo, shown through Xlib)
kubir_area_library(kubir_viewer viewer)
target_link_libraries(kubir_viewer PUBLIC kubir_runner kubir_render kubir_log kubir_sim yaml-cpp PkgConfig::GLFW3 X11::X11)

# the command line
file(GLOB cli_srcs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cli/*.cc)
add_executable(kubir ${cli_srcs})
target_link_libraries(kubir PRIVATE kubir_viewer kubir_optimize kubir_sweep kubir_report kubir_compare kubir_runner kubir_render kubir_log kubir_sim kubir_analytic CLI11::CLI11 nlohmann_json::nlohmann_json)
set_target_properties(kubir PROPERTIES ENABLE_EXPORTS ON)
kubir_target_defaults(kubir)
