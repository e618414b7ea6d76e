# The heavy dependencies from their static archives, where Debian ships them (its -dev packages do: SUNDIALS, CLP,
# CoinUtils, LAPACK, BLAS, yaml-cpp; gfortran's runtime comes with GCC). Each shared library costs the dynamic loader
# time at every start (mapping, relocations, symbol lookups): the flexarm tool loaded about fifteen, most through CLP.
# From the archives, the build tree's programs load the C++ runtime only (bench/bench_cli.cpp measures the start-up).
# The installed package still names the shared libraries: a downstream shared library could not take all of these
# archives (CLP's and yaml-cpp's are built without -fPIC).
option(FLEXARM_STATIC_DEPENDENCIES
  "Link SUNDIALS, CLP (with CoinUtils, LAPACK, BLAS, gfortran) and yaml-cpp from their static archives in this build" ON)

# flexarm_static_archives(<variable> <name>...): the paths of lib<name>.a for each name, in the order given (the
# link order), or nothing when FLEXARM_STATIC_DEPENDENCIES is off or one archive is missing: the caller then links
# the shared libraries.
function(flexarm_static_archives variable)
  set(${variable} "" PARENT_SCOPE)
  if(NOT FLEXARM_STATIC_DEPENDENCIES)
    return()
  endif()
  set(archives "")
  foreach(name IN LISTS ARGN)
    find_library(FLEXARM_STATIC_${name} NAMES lib${name}.a)
    if(NOT FLEXARM_STATIC_${name})  # the compiler's own runtime (gfortran, quadmath) is in its folder
      execute_process(COMMAND ${CMAKE_CXX_COMPILER} -print-file-name=lib${name}.a
                      OUTPUT_VARIABLE path OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
      if(IS_ABSOLUTE "${path}" AND EXISTS "${path}")
        set(FLEXARM_STATIC_${name} "${path}" CACHE FILEPATH "lib${name}.a" FORCE)
      else()
        message(STATUS "flexarm: no lib${name}.a; linking the shared libraries instead of ${ARGN}")
        return()
      endif()
    endif()
    list(APPEND archives ${FLEXARM_STATIC_${name}})
  endforeach()
  set(${variable} ${archives} PARENT_SCOPE)
endfunction()
