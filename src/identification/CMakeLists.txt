# flexarm::identification: the excitation and the identification of the modal model from one experiment
# (Eigen's unsupported FFT and Levenberg-Marquardt, both part of the Eigen the core already uses). Its own target,
# so that the header-only core stays as it is. Its model's file is written by flexarm::parameter_file.
if(NOT TARGET flexarm_parameter_file)
  message(STATUS "flexarm: flexarm::identification needs flexarm::parameter_file (FLEXARM_BUILD_PARAMETER_FILE); not built")
  return()
endif()
add_library(flexarm_identification STATIC
  excitation.cpp zoh_response.cpp spectrum.cpp whole_record.cpp modal_fit.cpp tip_fit.cpp mode_search.cpp identify.cpp model_yaml.cpp)
add_library(flexarm::identification ALIAS flexarm_identification)
set_target_properties(flexarm_identification PROPERTIES EXPORT_NAME identification POSITION_INDEPENDENT_CODE ON)
target_compile_features(flexarm_identification PUBLIC cxx_std_17)
target_link_libraries(flexarm_identification
  PUBLIC flexarm::flexarm
  PRIVATE flexarm::parameter_file $<BUILD_INTERFACE:flexarm_warnings>)

if(NOT FLEXARM_CMAKE_DIR)
  set(FLEXARM_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/cmake/flexarm)
endif()
install(TARGETS flexarm_identification EXPORT flexarmIdentificationTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/flexarm/identification
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/flexarm)
install(EXPORT flexarmIdentificationTargets NAMESPACE flexarm:: DESTINATION ${FLEXARM_CMAKE_DIR})
