# The identification tests: one Catch2 executable per test_*.cpp, linked with flexarm::identification and the
# CVODE simulator (the "real arm" the data come from); the parameter-file test also with the CLI's reader.
if(NOT TARGET flexarm_simulation)  # the data come from the CVODE simulator
  return()
endif()
file(GLOB identification_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
foreach(source IN LISTS identification_tests)
  get_filename_component(name ${source} NAME_WE)
  if(name STREQUAL "test_identified_yaml")
    if(TARGET flexarm_cli_lib)
      flexarm_add_test(${source} flexarm::identification flexarm_cli_lib)
    endif()
  else()
    flexarm_add_test(${source} flexarm::identification flexarm::simulation)
  endif()
endforeach()
