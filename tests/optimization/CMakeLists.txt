# The optimisation tests: one Catch2 executable per test_*.cpp, linked with flexarm::optimization. Those that check
# plans on an independent integration (CVODE) need the simulator too, and are left out without it.
set(simulated_tests test_bang_coast_bang_simulated test_minimum_peak)
file(GLOB optimization_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source IN LISTS optimization_tests)
  get_filename_component(name ${source} NAME_WE)
  if(NOT name IN_LIST simulated_tests)
    flexarm_add_test(${source} flexarm::optimization)
  elseif(TARGET flexarm_simulation)
    flexarm_add_test(${source} flexarm::optimization flexarm::simulation)
  endif()
endforeach()
