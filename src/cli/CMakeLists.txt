# The flexarm command-line tool: a small static library (the arm from its parameter file and flags, tables, atomic
# output, gnuplot, the subcommands, and run_cli(), the whole tool as a function) and the executable `flexarm`, which
# calls it. Needs flexarm::simulation, flexarm::parameter_file and flexarm::identification (excite and identify).
if(NOT TARGET flexarm_simulation)
  message(STATUS "flexarm: the command-line tool needs flexarm::simulation (FLEXARM_BUILD_SIMULATION); not built")
  return()
endif()
if(NOT TARGET flexarm_identification)
  message(STATUS "flexarm: the command-line tool needs flexarm::identification (FLEXARM_BUILD_IDENTIFICATION); not built")
  return()
endif()

find_package(CLI11 CONFIG REQUIRED)
find_package(nlohmann_json 3.2 REQUIRED)

add_library(flexarm_cli_lib STATIC
  parameters.cpp arm_model.cpp instantiations.cpp sink.cpp table.cpp output.cpp gnuplot.cpp report.cpp plan_sampling.cpp optimal_plan.cpp
  commands.cpp modes.cpp plan.cpp simulate.cpp figures.cpp run_cli.cpp
  csv_input.cpp identification_flags.cpp excite.cpp identify.cpp identify_report.cpp two_link_command.cpp)
target_include_directories(flexarm_cli_lib PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(flexarm_cli_lib
  PUBLIC flexarm::flexarm flexarm::simulation flexarm::parameter_file flexarm::identification
         nlohmann_json::nlohmann_json
  PRIVATE CLI11::CLI11 flexarm_warnings)
# `compare` only with flexarm::optimization, whose FLEXARM_OPTIMIZATION_HAS_COMPARE puts it in run_cli.cpp's table.
if(TARGET flexarm_optimization)
  target_sources(flexarm_cli_lib PRIVATE compare_command.cpp)
  target_link_libraries(flexarm_cli_lib PUBLIC flexarm::optimization)  # PUBLIC: its FLEXARM_OPTIMIZATION_HAS_COMPARE too
endif()
# The default arm: the source tree's file if it is there at run time, else flexarm::paper_arm().
target_compile_definitions(flexarm_cli_lib PRIVATE
  FLEXARM_DEFAULT_PARAMS="${FLEXARM_DATA_DIR}/paper_arm.yaml"
  FLEXARM_VERSION="${PROJECT_VERSION}")

add_executable(flexarm_cli main.cpp)
set_target_properties(flexarm_cli PROPERTIES OUTPUT_NAME flexarm)
target_link_libraries(flexarm_cli PRIVATE flexarm_cli_lib flexarm_warnings)
# Start-up (bench/bench_cli.cpp): with the dependencies from their archives, the C++ runtime is the one shared
# library left whose symbol lookups cost time at every start (a third of `flexarm --version`): linked statically too,
# but not in the sanitizer and fuzz builds, which keep the runtime their sanitizers are used with. --as-needed drops a
# shared library that a dependency's CMake file names although its archive resolved everything (Debian's SUNDIALS
# does); GCC passes it by default, clang does not.
# Not position independent either: the loader then has a few hundred relocations to apply at start instead of
# thousands (a third less CPU for `flexarm --version`).
if(FLEXARM_STATIC_DEPENDENCIES)
  target_link_options(flexarm_cli PRIVATE LINKER:--as-needed
                      "$<$<NOT:$<CONFIG:Sanitize,Fuzz>>:-static-libstdc++;-static-libgcc;-no-pie>")
endif()

install(TARGETS flexarm_cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
