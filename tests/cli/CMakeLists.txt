# The command-line tool's tests. Unit tests link flexarm_cli_lib; end-to-end tests run the built binary,
# whose path they get as FLEXARM_CLI_BINARY.
file(GLOB cli_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
flexarm_add_test_area(NAME test_cli SOURCES ${cli_tests} LIBRARIES flexarm_cli_lib)  # brings nlohmann_json (PUBLIC)
target_compile_definitions(test_cli PRIVATE FLEXARM_CLI_BINARY="$<TARGET_FILE:flexarm_cli>")
add_dependencies(test_cli flexarm_cli)
