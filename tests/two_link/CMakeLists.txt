# The two-link arm's tests, one executable (model, simulator, planner and, with the tool, its commands), linked with
# flexarm::simulation.
add_executable(test_two_link test_two_link_model.cpp test_two_link_plan.cpp)
target_link_libraries(test_two_link PRIVATE flexarm_test_main flexarm::flexarm flexarm::simulation flexarm_warnings
                                            Catch2::Catch2)
if(TARGET flexarm_cli)
  # The commands' end-to-end tests run the built binary, as tests/cli's do.
  target_sources(test_two_link PRIVATE test_two_link_cli.cpp)
  target_compile_definitions(test_two_link PRIVATE FLEXARM_CLI_BINARY="$<TARGET_FILE:flexarm_cli>")
  add_dependencies(test_two_link flexarm_cli)
endif()
target_include_directories(test_two_link PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(test_two_link PRIVATE FLEXARM_DATA_DIR="${FLEXARM_DATA_DIR}")
catch_discover_tests(test_two_link TEST_PREFIX "test_two_link: " DISCOVERY_TIMEOUT 60)
