# flexarm::optimization: optimised profiles (minimum peak, minimum time, robust) as linear programs solved by
# COIN-OR CLP (EPL; Debian's coinor-libclp-dev), and the comparison with input shaping. Its own target, so that the
# header-only core keeps its two dependencies; it needs the core and CLP only.
find_package(PkgConfig REQUIRED)
pkg_check_modules(CLP REQUIRED IMPORTED_TARGET clp)

add_library(flexarm_optimization STATIC
  linear_program.cpp validation.cpp spline_problem.cpp minimum_peak.cpp minimum_time.cpp piecewise_constant.cpp
  compare.cpp sparse_lp.cpp steps_problem.cpp steps_plans.cpp refined_spline.cpp)
add_library(flexarm::optimization ALIAS flexarm_optimization)
set_target_properties(flexarm_optimization PROPERTIES EXPORT_NAME optimization POSITION_INDEPENDENT_CODE ON)
target_compile_features(flexarm_optimization PUBLIC cxx_std_17)
# CLP appears in no installed header, but the static library needs it at link time.
target_link_libraries(flexarm_optimization
  PUBLIC flexarm::flexarm
  PRIVATE $<BUILD_INTERFACE:flexarm_warnings>)
# In this build tree CLP and what CoinUtils needs (LAPACK, BLAS and their gfortran runtime) from their static
# archives when FLEXARM_STATIC_DEPENDENCIES (cmake/flexarmStaticArchives.cmake), once installed the shared libraries.
flexarm_static_archives(clp_archives ClpSolver Clp CoinUtils bz2 z lapack blas gfortran quadmath)
if(clp_archives)
  target_include_directories(flexarm_optimization SYSTEM PRIVATE ${CLP_INCLUDE_DIRS})
  target_link_libraries(flexarm_optimization PUBLIC "$<BUILD_INTERFACE:${clp_archives};m>")
else()
  target_link_libraries(flexarm_optimization PUBLIC $<BUILD_INTERFACE:PkgConfig::CLP>)
endif()
target_link_libraries(flexarm_optimization PUBLIC $<INSTALL_INTERFACE:${CLP_LINK_LIBRARIES}>)
# The command-line tool builds `flexarm compare` when it finds this.
target_compile_definitions(flexarm_optimization PUBLIC FLEXARM_OPTIMIZATION_HAS_COMPARE=1)

if(NOT FLEXARM_CMAKE_DIR)
  set(FLEXARM_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/cmake/flexarm)
endif()
install(TARGETS flexarm_optimization EXPORT flexarmOptimizationTargets ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/include/flexarm/optimization DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/flexarm)
install(EXPORT flexarmOptimizationTargets NAMESPACE flexarm:: DESTINATION ${FLEXARM_CMAKE_DIR})
