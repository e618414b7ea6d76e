# One Catch2 executable per area of tests (core, simulation, ...), its files compiled in batches: each batch is one
# translation unit that includes its files, so the core's templates are instantiated and optimised once a batch rather
# than once a file (a third of the build time of three files compiled apart). Each file's body sits in a namespace
# named after the file, so that file-local helpers of the same name do not meet; every header the files include is
# included first, at global scope, so that the files' own includes are no-ops inside their namespace.

set(FLEXARM_TEST_BATCH_SIZE 5 CACHE STRING "Test files compiled as one translation unit (1: each file alone)")

# flexarm_test_batch(OUTPUT out SOURCES files...): writes the batch's translation unit.
function(flexarm_test_batch output)
  set(includes "")
  set(bodies "")
  foreach(source IN LISTS ARGN)
    file(STRINGS ${source} lines REGEX "^#include ")
    list(APPEND includes ${lines})
    get_filename_component(stem ${source} NAME_WE)
    string(APPEND bodies "namespace ${stem} {\n#include \"${source}\"\n}  // namespace ${stem}\n")
  endforeach()
  list(REMOVE_DUPLICATES includes)
  list(JOIN includes "\n" includes)
  set(content "// Written by tests/test_area.cmake: a batch of test files compiled together.\n${includes}\n\n${bodies}")
  # Written only when it changes, so that a configure run does not rebuild the tests.
  if(EXISTS ${output})
    file(READ ${output} previous)
  endif()
  if(NOT previous STREQUAL content)
    file(WRITE ${output} "${content}")
  endif()
  set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${ARGN})
endfunction()

# flexarm_add_test_area(NAME name SOURCES files... [LIBRARIES libs...]): the executable `name` from the files (those
# in FLEXARM_TEST_EXCLUDE left out), its cases registered with ctest one by one as "name: case", labelled `slow` when
# tagged [slow] in Catch2 and `fast` otherwise.
function(flexarm_add_test_area)
  cmake_parse_arguments(PARSE_ARGV 0 arg "" "NAME" "SOURCES;LIBRARIES")
  set(sources "")
  foreach(source IN LISTS arg_SOURCES)
    get_filename_component(stem ${source} NAME_WE)
    get_filename_component(absolute ${source} ABSOLUTE)
    if(NOT stem IN_LIST FLEXARM_TEST_EXCLUDE)
      list(APPEND sources ${absolute})
    endif()
  endforeach()
  list(SORT sources)
  set(batches "")
  set(batch "")
  set(index 0)
  foreach(source IN LISTS sources)
    list(APPEND batch ${source})
    list(LENGTH batch count)
    if(count GREATER_EQUAL FLEXARM_TEST_BATCH_SIZE)
      math(EXPR index "${index} + 1")
      flexarm_test_batch(${CMAKE_CURRENT_BINARY_DIR}/${arg_NAME}_${index}.cpp ${batch})
      list(APPEND batches ${CMAKE_CURRENT_BINARY_DIR}/${arg_NAME}_${index}.cpp)
      set(batch "")
    endif()
  endforeach()
  if(batch)
    math(EXPR index "${index} + 1")
    flexarm_test_batch(${CMAKE_CURRENT_BINARY_DIR}/${arg_NAME}_${index}.cpp ${batch})
    list(APPEND batches ${CMAKE_CURRENT_BINARY_DIR}/${arg_NAME}_${index}.cpp)
  endif()
  add_executable(${arg_NAME} ${batches})
  target_link_libraries(${arg_NAME} PRIVATE flexarm_test_main flexarm::flexarm flexarm_warnings Catch2::Catch2
                                            ${arg_LIBRARIES})
  target_include_directories(${arg_NAME} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support ${CMAKE_CURRENT_SOURCE_DIR})
  target_compile_definitions(${arg_NAME} PRIVATE FLEXARM_DATA_DIR="${FLEXARM_DATA_DIR}")
  catch_discover_tests(${arg_NAME} TEST_SPEC "~[slow]" TEST_PREFIX "${arg_NAME}: " DISCOVERY_TIMEOUT 60
                       PROPERTIES LABELS fast)
  set(slow_cases "")
  foreach(source IN LISTS sources)
    file(STRINGS ${source} tagged REGEX "\\[slow\\]")
    list(APPEND slow_cases ${tagged})
  endforeach()
  if(slow_cases)  # a discovery that finds no case warns
    catch_discover_tests(${arg_NAME} TEST_SPEC "[slow]" TEST_PREFIX "${arg_NAME}: " DISCOVERY_TIMEOUT 60
                         PROPERTIES LABELS slow)
  endif()
endfunction()
