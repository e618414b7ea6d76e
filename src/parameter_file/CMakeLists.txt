# flexarm::parameter_file: the parameter file (YAML) read and written, for the tool, the identification and Python
# alike. Its own target, so that the header-only core takes no YAML parser.
find_package(yaml-cpp REQUIRED)

add_library(flexarm_parameter_file STATIC keys.cpp yaml_text.cpp read.cpp arm_model.cpp write.cpp two_link.cpp)
add_library(flexarm::parameter_file ALIAS flexarm_parameter_file)
set_target_properties(flexarm_parameter_file PROPERTIES EXPORT_NAME parameter_file POSITION_INDEPENDENT_CODE ON)
target_compile_features(flexarm_parameter_file PUBLIC cxx_std_17)
target_link_libraries(flexarm_parameter_file
  PUBLIC flexarm::flexarm
  PRIVATE $<BUILD_INTERFACE:flexarm_warnings>)
# yaml-cpp appears in no installed header, but the static library needs it at link time. In this build tree its
# static archive when FLEXARM_STATIC_DEPENDENCIES (cmake/flexarmStaticArchives.cmake), once installed the shared
# library (yaml-cpp 0.7's target is plain `yaml-cpp`).
target_include_directories(flexarm_parameter_file SYSTEM PRIVATE
  $<BUILD_INTERFACE:$<TARGET_PROPERTY:yaml-cpp,INTERFACE_INCLUDE_DIRECTORIES>>)
flexarm_static_archives(yaml_archive yaml-cpp)
if(yaml_archive)
  target_link_libraries(flexarm_parameter_file PUBLIC "$<BUILD_INTERFACE:${yaml_archive}>")
else()
  target_link_libraries(flexarm_parameter_file PUBLIC "$<BUILD_INTERFACE:yaml-cpp>")
endif()
target_link_libraries(flexarm_parameter_file PUBLIC $<INSTALL_INTERFACE:yaml-cpp>)

if(NOT FLEXARM_CMAKE_DIR)
  set(FLEXARM_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/cmake/flexarm)
endif()
install(TARGETS flexarm_parameter_file EXPORT flexarmParameterFileTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/flexarm/parameter_file DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/flexarm)
install(EXPORT flexarmParameterFileTargets NAMESPACE flexarm:: DESTINATION ${FLEXARM_CMAKE_DIR})
