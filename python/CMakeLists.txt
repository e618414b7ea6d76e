# The Python module `flexarm` (pybind11): a package python/flexarm/ around the compiled extension `_flexarm`, laid
# out in <build>/python/flexarm/ so that PYTHONPATH=<build>/python imports it from the build tree. The optional
# parts (simulation, optimisation, identification, the parameter file) are bound only when their targets exist; the
# module imports without them. See docs/python.md.

# An instrumented module cannot load into an uninstrumented interpreter (the sanitizer runtime must come first).
if(CMAKE_BUILD_TYPE MATCHES "^(Sanitize|Fuzz)$")
  message(STATUS "flexarm: the Python module is not built in the ${CMAKE_BUILD_TYPE} build")
  return()
endif()

# The system interpreter carries Debian's NumPy and pytest; a `python3` earlier on PATH may lack them.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "The Python interpreter the module is built for")
endif()
find_package(Python3 3.8 QUIET COMPONENTS Interpreter Development.Module NumPy)
if(Python3_FOUND)
  find_package(pybind11 2.6 CONFIG QUIET)  # after Python3: pybind11 then builds for that interpreter
endif()
if(NOT Python3_FOUND OR NOT pybind11_FOUND)
  message(STATUS "flexarm: the Python module needs Python 3 with NumPy and pybind11 (python3-dev, python3-numpy, "
                 "pybind11-dev); not built")
  return()
endif()

set(package_dir ${CMAKE_CURRENT_BINARY_DIR}/flexarm)
# NO_EXTRAS: no link-time optimisation (a long link on two cores, for nothing measurable here).
pybind11_add_module(_flexarm MODULE NO_EXTRAS
  src/module.cpp src/errors.cpp src/model.cpp src/plan.cpp src/shaping.cpp src/torque_batch.cpp src/two_link.cpp)
target_link_libraries(_flexarm PRIVATE flexarm::flexarm flexarm_warnings)
target_compile_definitions(_flexarm PRIVATE FLEXARM_VERSION="${PROJECT_VERSION}")
set_target_properties(_flexarm PROPERTIES LIBRARY_OUTPUT_DIRECTORY ${package_dir})
# pybind11's headers come in as SYSTEM, but its templates instantiate with the project's warnings on.
target_compile_options(_flexarm PRIVATE -Wno-shadow)

# OFF binds the core alone, as a build without the optional libraries would: the module must import without them.
option(FLEXARM_PYTHON_OPTIONAL_PARTS "Bind the simulation, optimisation, identification and parameter files when built" ON)
# flexarm_python_bind(<file.cpp> <definition> <archive target> [<shared libraries>...]): binds an optional part
# when its target exists. The part's archive is linked by file, with the shared libraries of its dependencies: the
# build tree's static archives of CLP and yaml-cpp (cmake/flexarmStaticArchives.cmake) are not position
# independent and cannot go into a shared module.
function(flexarm_python_bind source definition archive)
  if(NOT FLEXARM_PYTHON_OPTIONAL_PARTS OR NOT TARGET ${archive})
    return()
  endif()
  target_sources(_flexarm PRIVATE ${source})
  target_compile_definitions(_flexarm PRIVATE ${definition}=1)
  target_link_libraries(_flexarm PRIVATE $<TARGET_FILE:${archive}> ${ARGN})
  add_dependencies(_flexarm ${archive})
endfunction()

if(TARGET flexarm_simulation)
  find_package(SUNDIALS 6.4 REQUIRED COMPONENTS cvode nvecserial sunmatrixdense sunlinsoldense)
  flexarm_python_bind(src/simulation.cpp FLEXARM_PYTHON_SIMULATION flexarm_simulation
    SUNDIALS::cvode_shared SUNDIALS::nvecserial_shared SUNDIALS::sunmatrixdense_shared
    SUNDIALS::sunlinsoldense_shared)
  if(FLEXARM_PYTHON_OPTIONAL_PARTS)
    target_sources(_flexarm PRIVATE src/two_link_simulation.cpp)
  endif()
endif()
if(TARGET flexarm_optimization)
  find_package(PkgConfig REQUIRED)
  pkg_check_modules(CLP REQUIRED IMPORTED_TARGET clp)
  flexarm_python_bind(src/optimization.cpp FLEXARM_PYTHON_OPTIMIZATION flexarm_optimization PkgConfig::CLP)
  target_sources(_flexarm PRIVATE src/compare.cpp)
endif()
# The identification writes its model's file through flexarm::parameter_file: that archive after its own.
if(TARGET flexarm_parameter_file)
  find_package(yaml-cpp REQUIRED)
  flexarm_python_bind(src/identification.cpp FLEXARM_PYTHON_IDENTIFICATION flexarm_identification
    $<TARGET_FILE:flexarm_parameter_file> yaml-cpp)
  flexarm_python_bind(src/parameters.cpp FLEXARM_PYTHON_PARAMETERS flexarm_parameter_file yaml-cpp)
endif()

# The pure-Python part of the package beside the extension, copied at build time.
set(package_files __init__.py __init__.pyi py.typed)
foreach(file IN LISTS package_files)
  add_custom_command(OUTPUT ${package_dir}/${file}
    COMMAND ${CMAKE_COMMAND} -E copy_if_different ${CMAKE_CURRENT_SOURCE_DIR}/flexarm/${file} ${package_dir}/${file}
    DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/flexarm/${file})
  list(APPEND package_outputs ${package_dir}/${file})
endforeach()
add_custom_target(flexarm_python_package ALL DEPENDS ${package_outputs})
add_dependencies(_flexarm flexarm_python_package)

# Installed into the interpreter's site-packages (its platform-specific part, Python3_SITEARCH) taken relative to the
# interpreter's prefix, so that the install prefix applies: `cmake --install <build> --prefix /usr` for Debian's
# /usr/bin/python3, while an install into a scratch prefix (tests/install) stays there. An absolute
# FLEXARM_PYTHON_INSTALL_DIR is used as it is.
execute_process(COMMAND ${Python3_EXECUTABLE} -c "import sys; print(sys.base_exec_prefix)"
                OUTPUT_VARIABLE python_prefix OUTPUT_STRIP_TRAILING_WHITESPACE)
file(RELATIVE_PATH site_packages "${python_prefix}" "${Python3_SITEARCH}")
set(FLEXARM_PYTHON_INSTALL_DIR "${site_packages}" CACHE PATH
    "Where `cmake --install` puts the flexarm package (relative: under the install prefix)")
install(TARGETS _flexarm LIBRARY DESTINATION ${FLEXARM_PYTHON_INSTALL_DIR}/flexarm)
install(FILES ${package_outputs} DESTINATION ${FLEXARM_PYTHON_INSTALL_DIR}/flexarm)

# The pytest suite through ctest, with the build tree's package; tests that compare with the tool find it here.
if(FLEXARM_BUILD_TESTS)
  set(test_environment PYTHONPATH=${CMAKE_CURRENT_BINARY_DIR} FLEXARM_SOURCE_DIR=${PROJECT_SOURCE_DIR})
  if(TARGET flexarm_cli)
    list(APPEND test_environment FLEXARM_CLI=$<TARGET_FILE:flexarm_cli>)
  endif()
  add_test(NAME python_pytest
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python_pytest PROPERTIES ENVIRONMENT "${test_environment}" TIMEOUT 600 LABELS python)
endif()
