# The simulator's tests, linked with flexarm::simulation.
file(GLOB simulation_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
flexarm_add_test_area(NAME test_simulation SOURCES ${simulation_tests} LIBRARIES flexarm::simulation)
