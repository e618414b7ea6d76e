cmake_minimum_required(VERSION 3.25)
project(flexarm VERSION 0.1.0 DESCRIPTION "Rest-to-rest motion planning for a one-link flexible arm" LANGUAGES CXX)

option(FLEXARM_BUILD_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(FLEXARM_BUILD_BENCHMARKS "Build the Google Benchmark programs in bench/" ${PROJECT_IS_TOP_LEVEL})
option(FLEXARM_BUILD_SIMULATION "Build flexarm::simulation (links SUNDIALS CVODE)" ${PROJECT_IS_TOP_LEVEL})
option(FLEXARM_BUILD_CLI "Build the flexarm command-line tool (needs the simulation)" ${PROJECT_IS_TOP_LEVEL})
option(FLEXARM_BUILD_OPTIMIZATION "Build flexarm::optimization (links COIN-OR CLP)" ${PROJECT_IS_TOP_LEVEL})
option(FLEXARM_BUILD_PARAMETER_FILE "Build flexarm::parameter_file (the YAML parameter file; links yaml-cpp)"
  ${PROJECT_IS_TOP_LEVEL})
option(FLEXARM_BUILD_IDENTIFICATION "Build flexarm::identification (excitation and modal identification; needs the parameter file)"
  ${PROJECT_IS_TOP_LEVEL})
option(FLEXARM_BUILD_PYTHON "Build the Python module flexarm (pybind11; skipped when pybind11 or NumPy is missing)"
  ${PROJECT_IS_TOP_LEVEL})
option(FLEXARM_BUILD_FUZZERS "Build the libFuzzer targets in fuzz/ (clang; the `fuzz` preset)" OFF)
# The firmware proof (embedded/): a Cortex-M4F image of an exported plan, run in QEMU by the test suite.
find_program(FLEXARM_ARM_CXX arm-none-eabi-g++)
find_program(FLEXARM_ARM_NM arm-none-eabi-nm)
find_program(FLEXARM_ARM_SIZE arm-none-eabi-size)
find_program(FLEXARM_QEMU_ARM qemu-system-arm)
set(firmware_tools_found OFF)
if(PROJECT_IS_TOP_LEVEL AND FLEXARM_ARM_CXX AND FLEXARM_ARM_NM AND FLEXARM_ARM_SIZE AND FLEXARM_QEMU_ARM)
  set(firmware_tools_found ON)
endif()
option(FLEXARM_BUILD_FIRMWARE "Cross-compile the firmware test in embedded/ and run it in QEMU (needs the tests)"
  ${firmware_tools_found})

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(Boost 1.74 REQUIRED)

# The core: header-only, Eigen and Boost headers only, so that embedded code takes nothing else.
add_library(flexarm INTERFACE)
add_library(flexarm::flexarm ALIAS flexarm)
target_include_directories(flexarm INTERFACE
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(flexarm INTERFACE Eigen3::Eigen Boost::headers)
target_compile_features(flexarm INTERFACE cxx_std_17)

# The project's own code is built with this warning policy; third-party headers come in as SYSTEM (Eigen, Boost,
# Catch2, CLI11, yaml-cpp, nlohmann_json and SUNDIALS are imported targets). -Wconversion as GCC means it: clang's
# also turns on -Wsign-conversion, which is left off so that both compilers apply the same policy.
option(FLEXARM_WARNINGS_AS_ERRORS "Build the project's own code with -Werror" OFF)
add_library(flexarm_warnings INTERFACE)
target_compile_options(flexarm_warnings INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wnon-virtual-dtor -Woverloaded-virtual
  "$<$<CXX_COMPILER_ID:Clang>:-Wno-sign-conversion>"
  "$<$<BOOL:${FLEXARM_WARNINGS_AS_ERRORS}>:-Werror>")

include(cmake/flexarmStaticArchives.cmake)

set(FLEXARM_DATA_DIR "${CMAKE_CURRENT_SOURCE_DIR}/data")
set(FLEXARM_CMAKE_DIR ${CMAKE_INSTALL_DATADIR}/cmake/flexarm)

if(FLEXARM_BUILD_SIMULATION AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/src/simulation/CMakeLists.txt")
  add_subdirectory(src/simulation)
endif()
if(FLEXARM_BUILD_OPTIMIZATION AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/src/optimization/CMakeLists.txt")
  add_subdirectory(src/optimization)
endif()
if(FLEXARM_BUILD_PARAMETER_FILE AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/src/parameter_file/CMakeLists.txt")
  add_subdirectory(src/parameter_file)
endif()
if(FLEXARM_BUILD_IDENTIFICATION AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/src/identification/CMakeLists.txt")
  add_subdirectory(src/identification)
endif()
if(FLEXARM_BUILD_CLI AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/src/cli/CMakeLists.txt")
  add_subdirectory(src/cli)
endif()

install(TARGETS flexarm EXPORT flexarmTargets)
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}
  PATTERN "simulation" EXCLUDE PATTERN "optimization" EXCLUDE PATTERN "identification" EXCLUDE
  PATTERN "parameter_file" EXCLUDE)
install(EXPORT flexarmTargets NAMESPACE flexarm:: DESTINATION ${FLEXARM_CMAKE_DIR})
configure_package_config_file(cmake/flexarmConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/flexarmConfig.cmake
  INSTALL_DESTINATION ${FLEXARM_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/flexarmConfigVersion.cmake
  COMPATIBILITY SameMinorVersion ARCH_INDEPENDENT)
install(FILES
  ${CMAKE_CURRENT_BINARY_DIR}/flexarmConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/flexarmConfigVersion.cmake
  DESTINATION ${FLEXARM_CMAKE_DIR})

if(FLEXARM_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  if(FLEXARM_BUILD_FIRMWARE)
    add_subdirectory(embedded)
  endif()
endif()
# After the optional libraries, whose targets it binds when they exist, and after the tests (its pytest suite).
if(FLEXARM_BUILD_PYTHON AND EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/python/CMakeLists.txt")
  add_subdirectory(python)
endif()
if(FLEXARM_BUILD_BENCHMARKS)
  add_subdirectory(bench)
endif()
if(FLEXARM_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
