# Installs this build into a scratch prefix, then builds and runs a downstream project that
# finds the package with find_package(flexarm CONFIG REQUIRED): the installed package works as shipped.
add_test(NAME install_downstream_project
  COMMAND ${CMAKE_COMMAND}
    -DBUILD_DIR=${PROJECT_BINARY_DIR}
    -DCONSUMER_DIR=${CMAKE_CURRENT_SOURCE_DIR}/consumer
    -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/downstream
    -P ${CMAKE_CURRENT_SOURCE_DIR}/run_downstream.cmake)
set_tests_properties(install_downstream_project PROPERTIES TIMEOUT 300 LABELS slow)
