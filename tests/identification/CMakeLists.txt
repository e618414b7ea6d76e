# The identification tests, linked with flexarm::identification and the CVODE simulator (the "real arm" the data
# come from); the parameter-file test also with the CLI's reader.
if(NOT TARGET flexarm_simulation)  # the data come from the CVODE simulator
  return()
endif()
file(GLOB identification_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
set(libraries flexarm::identification flexarm::simulation)
if(TARGET flexarm_cli_lib)
  list(APPEND libraries flexarm_cli_lib)
else()
  list(FILTER identification_tests EXCLUDE REGEX "test_identified_yaml\\.cpp$")
endif()
flexarm_add_test_area(NAME test_identification SOURCES ${identification_tests} LIBRARIES ${libraries})
