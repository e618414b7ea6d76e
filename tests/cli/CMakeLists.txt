# The command-line tool's tests. Unit tests link flexarm_cli_lib; end-to-end tests run the built binary,
# whose path they get as FLEXARM_CLI_BINARY.
file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source IN LISTS cli_tests)
  get_filename_component(name ${source} NAME_WE)
  flexarm_add_test(${source} flexarm_cli_lib)  # brings nlohmann_json (PUBLIC)
  target_compile_definitions(${name} PRIVATE FLEXARM_CLI_BINARY="$<TARGET_FILE:flexarm_cli>")
  add_dependencies(${name} flexarm_cli)
endforeach()
# The bad-input cases in two sources of one executable (one more link would cost more than the split saves).
target_sources(test_cli_errors PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/cli_errors_optimal_identify.cpp)

# The held-torque outputs read as a controller applies them, beside the optimal plans that make them.
target_sources(test_cli_optimal PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/held_torque_outputs.cpp)

# The plan's end rows, streamed outputs and --plot's names beside the other plan tests.
target_sources(test_cli_plan PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/plan_rows_and_streams.cpp)
