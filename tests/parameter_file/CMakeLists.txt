# The parameter file's tests: one Catch2 executable per test_*.cpp, linked with flexarm::parameter_file alone.
file(GLOB parameter_file_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source IN LISTS parameter_file_tests)
  flexarm_add_test(${source} flexarm::parameter_file)
endforeach()
