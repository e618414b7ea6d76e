# ctest driver: compiles ${SOURCE} with -DFLEXARM_CASE_${CASE} and passes only when the compiler refuses it with the
# static_assert message of flexarm/embedded/table_format.hpp for that case.
# CASE current: the same table of the current format, which must compile.
# -D CXX, INCLUDE, SOURCE, CASE (format_1, other_version or current).
if(CASE STREQUAL "current")
  set(expected "")
elseif(CASE STREQUAL "format_1")
  set(expected "written by an older flexarm \\(table format 1")
elseif(CASE STREQUAL "other_version")
  set(expected "written for another table format than this flexarm reads")
else()
  message(FATAL_ERROR "CASE = \"${CASE}\" is invalid: allowed format_1, other_version or current")
endif()
execute_process(COMMAND ${CXX} -std=c++17 -fsyntax-only -I${INCLUDE} -DFLEXARM_CASE_${CASE} ${SOURCE}
                RESULT_VARIABLE status OUTPUT_VARIABLE output ERROR_VARIABLE output)
if(CASE STREQUAL "current")
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "current: the header of the current format does not compile:\n${output}")
  endif()
  return()
endif()
if(status EQUAL 0)
  message(FATAL_ERROR "${CASE}: the header compiled; it must fail with \"${expected}\"")
endif()
if(NOT output MATCHES "static assertion failed|static_assert failed|static assertion" OR NOT output MATCHES "${expected}")
  message(FATAL_ERROR "${CASE}: the compiler refused the header, but not with \"${expected}\":\n${output}")
endif()
