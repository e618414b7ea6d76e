# The two-link arm's tests (model, simulator, planner and, with the tool, its commands), linked with
# flexarm::simulation.
set(two_link_tests test_two_link_model.cpp test_two_link_plan.cpp)
if(TARGET flexarm_cli)
  list(APPEND two_link_tests test_two_link_cli.cpp)  # end to end, on the built binary as tests/cli's are
endif()
flexarm_add_test_area(NAME test_two_link SOURCES ${two_link_tests} LIBRARIES flexarm::simulation)
target_sources(test_two_link PRIVATE two_link_long_double.cpp)
if(TARGET flexarm_cli)
  target_compile_definitions(test_two_link PRIVATE FLEXARM_CLI_BINARY="$<TARGET_FILE:flexarm_cli>")
  add_dependencies(test_two_link flexarm_cli)
endif()
