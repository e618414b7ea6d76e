# flexarm::simulation: the CVODE simulator. Its own target, so that code that only plans never links SUNDIALS.
find_package(SUNDIALS 6.4 REQUIRED COMPONENTS cvode nvecserial sunmatrixdense sunlinsoldense)

add_library(flexarm_simulation STATIC cvode.cpp simulator.cpp stick_slip.cpp residual.cpp laws.cpp sampled_run.cpp
                                      two_link_simulator.cpp two_link_laws.cpp)
add_library(flexarm::simulation ALIAS flexarm_simulation)
set_target_properties(flexarm_simulation PROPERTIES EXPORT_NAME simulation POSITION_INDEPENDENT_CODE ON)
target_compile_features(flexarm_simulation PUBLIC cxx_std_17)
# cvode.hpp includes no SUNDIALS header, but the static library needs SUNDIALS at link time: PUBLIC. In this build
# tree its static archives when FLEXARM_STATIC_DEPENDENCIES (cmake/flexarmStaticArchives.cmake), once installed the
# shared libraries.
set(sundials_shared SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunmatrixdense_shared
                    SUNDIALS::sunlinsoldense_shared)
string(REPLACE "_shared" "_static" sundials_static "${sundials_shared}")
set(sundials_here ${sundials_shared})
if(FLEXARM_STATIC_DEPENDENCIES AND TARGET SUNDIALS::cvode_static)
  set(sundials_here ${sundials_static})
endif()
target_link_libraries(flexarm_simulation
  PUBLIC flexarm::flexarm "$<BUILD_INTERFACE:${sundials_here}>" "$<INSTALL_INTERFACE:${sundials_shared}>"
  PRIVATE $<BUILD_INTERFACE:flexarm_warnings>)  # BUILD_INTERFACE: a static library's private deps are exported

# The top level sets FLEXARM_CMAKE_DIR after add_subdirectory(src/simulation); same value as a fallback.
if(NOT FLEXARM_CMAKE_DIR)
  set(FLEXARM_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/cmake/flexarm)
endif()
install(TARGETS flexarm_simulation EXPORT flexarmSimulationTargets
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/flexarm/simulation DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/flexarm)
install(EXPORT flexarmSimulationTargets NAMESPACE flexarm:: DESTINATION ${FLEXARM_CMAKE_DIR})
