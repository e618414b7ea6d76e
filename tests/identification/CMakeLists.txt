# The identification tests: one Catch2 executable per test_*.cpp, linked with flexarm::identification and the
# CVODE simulator (the "real arm" the data come from), and flexarm::parameter_file, which reads the model's file.
if(NOT TARGET flexarm_simulation)  # the data come from the CVODE simulator
  return()
endif()
file(GLOB identification_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source IN LISTS identification_tests)
  flexarm_add_test(${source} flexarm::identification flexarm::simulation flexarm::parameter_file)
endforeach()
