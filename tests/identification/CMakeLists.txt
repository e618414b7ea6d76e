# The identification tests, linked with flexarm::identification, the CVODE simulator (the "real arm" the data come
# from) and flexarm::parameter_file, which reads the model's file.
if(NOT TARGET flexarm_simulation)  # the data come from the CVODE simulator
  return()
endif()
file(GLOB identification_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/test_*.cpp)
flexarm_add_test_area(NAME test_identification SOURCES ${identification_tests}
                      LIBRARIES flexarm::identification flexarm::simulation flexarm::parameter_file)
