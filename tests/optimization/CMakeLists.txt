# The optimisation tests, linked with flexarm::optimization. Those that check plans on an independent integration
# (CVODE) need the simulator too, and are left out without it.
file(GLOB optimization_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
if(TARGET flexarm_simulation)
  flexarm_add_test_area(NAME test_optimization SOURCES ${optimization_tests}
                        LIBRARIES flexarm::optimization flexarm::simulation)
else()
  list(FILTER optimization_tests EXCLUDE REGEX "test_(bang_coast_bang_simulated|minimum_peak)\\.cpp$")
  flexarm_add_test_area(NAME test_optimization SOURCES ${optimization_tests} LIBRARIES flexarm::optimization)
endif()
