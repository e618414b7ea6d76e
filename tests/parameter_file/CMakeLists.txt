# The parameter file's tests, linked with flexarm::parameter_file alone.
file(GLOB parameter_file_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
flexarm_add_test_area(NAME test_parameter_file SOURCES ${parameter_file_tests} LIBRARIES flexarm::parameter_file)
