# The two-link arm's tests, one executable (model, simulator and planner), linked with flexarm::simulation.
add_executable(test_two_link test_two_link_model.cpp test_two_link_plan.cpp)
target_link_libraries(test_two_link PRIVATE flexarm_test_main flexarm::flexarm flexarm::simulation flexarm_warnings
                                            Catch2::Catch2)
target_include_directories(test_two_link PRIVATE ${PROJECT_SOURCE_DIR}/tests/support)
target_compile_definitions(test_two_link PRIVATE FLEXARM_DATA_DIR="${FLEXARM_DATA_DIR}")
catch_discover_tests(test_two_link TEST_PREFIX "test_two_link: " DISCOVERY_TIMEOUT 60)
