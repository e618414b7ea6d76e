# The plan table for targets without the core (flexarm/embedded/plan_table.hpp).

# Compile-only: with nothing but include/ on the path (no Eigen, no Boost), as freestanding code without exceptions
# or RTTI; a warning is an error, so a float expression promoted to double fails the build.
add_library(flexarm_freestanding_check OBJECT freestanding_check.cpp)
target_include_directories(flexarm_freestanding_check PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_compile_features(flexarm_freestanding_check PRIVATE cxx_std_17)
target_compile_options(flexarm_freestanding_check PRIVATE
  -ffreestanding -fno-exceptions -fno-rtti -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wdouble-promotion -Werror)
# And every header of include/flexarm/embedded/, so that nothing host-side moves in there (table_export/ holds that).
file(GLOB embedded_headers RELATIVE ${PROJECT_SOURCE_DIR}/include CONFIGURE_DEPENDS
     ${PROJECT_SOURCE_DIR}/include/flexarm/embedded/*.hpp)
list(TRANSFORM embedded_headers REPLACE "(.+)" "#include <\\1>")
list(JOIN embedded_headers "\n" embedded_includes)
file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/every_embedded_header.cpp CONTENT "${embedded_includes}\n")
target_sources(flexarm_freestanding_check PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/every_embedded_header.cpp)

# The host tool: writes the paper's plan as a header for the target, checks what the target printed.
add_executable(flexarm_plan_tool plan_tool.cpp)
target_link_libraries(flexarm_plan_tool PRIVATE flexarm::flexarm flexarm_warnings)

# Headers written by the tool at build time, compiled by the round-trip test below (and by the firmware).
set(FLEXARM_GENERATED_DIR ${CMAKE_CURRENT_BINARY_DIR}/generated CACHE INTERNAL "Generated plan headers")
set(generated_headers "")
# arm: paper (the paper's arm, 90 deg in 2 s) or elastic (data/elastic_joint_arm.yaml, 90 deg in 1 s).
function(flexarm_plan_header arm modes scalar)
  set(name ${arm}_plan_${modes}_${scalar})
  set(header ${FLEXARM_GENERATED_DIR}/${name}.hpp)
  # Written by the tool's own export (flexarm plan --format cpp) where the tool is built, so that what runs on the
  # target is what a user exports; the comparisons then use the library's plan (flexarm_plan_tool), a second path.
  if(TARGET flexarm_cli)
    set(arm_flags "")
    if(arm STREQUAL "elastic")
      set(arm_flags --params ${PROJECT_SOURCE_DIR}/data/elastic_joint_arm.yaml --time 1)
    endif()
    set(writer flexarm_cli plan ${arm_flags} --modes ${modes} --format cpp --scalar ${scalar} --name ${name}
        -o ${header})
    set(writer_target flexarm_cli)
  else()
    set(writer flexarm_plan_tool header ${arm} ${modes} ${scalar} ${name} ${header})
    set(writer_target flexarm_plan_tool)
  endif()
  add_custom_command(OUTPUT ${header}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${FLEXARM_GENERATED_DIR}
    COMMAND ${writer}
    DEPENDS ${writer_target}
    COMMENT "Writing the ${arm} arm's plan (n_e = ${modes}, ${scalar}) as a C++ header")
  set(generated_headers ${generated_headers} ${header} PARENT_SCOPE)
endfunction()
foreach(scalar float double)
  foreach(modes 3 10)
    flexarm_plan_header(paper ${modes} ${scalar})
  endforeach()
  flexarm_plan_header(elastic 3 ${scalar})
endforeach()
# A held-torque plan (the steps family's minimum peak, 90 deg in 2 s at 1 kHz) as the tool exports it: a
# HeldTorqueTable of 2000 ticks, for the firmware's tick-by-tick test. Only where the tool has the optimiser.
if(TARGET flexarm_cli AND TARGET flexarm_optimization)
  set(header ${FLEXARM_GENERATED_DIR}/steps_plan_3_float.hpp)
  add_custom_command(OUTPUT ${header}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${FLEXARM_GENERATED_DIR}
    COMMAND flexarm_cli plan --modes 3 --profile min-peak --family steps --time 2 --rate 1000 --format cpp
      --scalar float --name steps_plan_3_float -o ${header}
    DEPENDS flexarm_cli
    COMMENT "Writing the steps family's minimum-peak plan as a C++ header")
  list(APPEND generated_headers ${header})
  set(FLEXARM_STEPS_PLAN_HEADER ON CACHE INTERNAL "The held-torque plan header is generated")
else()
  set(FLEXARM_STEPS_PLAN_HEADER OFF CACHE INTERNAL "The held-torque plan header is generated")
endif()
add_custom_target(flexarm_generated_plan_headers DEPENDS ${generated_headers})

flexarm_add_test_area(NAME test_table_header SOURCES test_table_header.cpp)
target_include_directories(test_table_header PRIVATE ${FLEXARM_GENERATED_DIR})
add_dependencies(test_table_header flexarm_generated_plan_headers)

# A header of table format 1 (before the motor-angle rows) and one of a format this flexarm does not read must not
# compile, and the compiler must say why (flexarm/embedded/table_format.hpp); the same table of the current format
# compiles.
foreach(case format_1 other_version current)
  add_test(NAME embedded_old_table_header_${case}
    COMMAND ${CMAKE_COMMAND} -DCXX=${CMAKE_CXX_COMPILER} -DINCLUDE=${PROJECT_SOURCE_DIR}/include
      -DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/old_table_header.cpp -DCASE=${case}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/expect_compile_error.cmake)
  set_tests_properties(embedded_old_table_header_${case} PROPERTIES LABELS fast)
endforeach()

# docs/embedded.md's example loop, built for the host against a written header.
add_executable(embedded_example ${PROJECT_SOURCE_DIR}/docs/embedded_example.cpp)
target_include_directories(embedded_example PRIVATE ${PROJECT_SOURCE_DIR}/include ${FLEXARM_GENERATED_DIR})
target_link_libraries(embedded_example PRIVATE flexarm_warnings)
target_compile_features(embedded_example PRIVATE cxx_std_17)  # clang defaults to C++14
target_compile_options(embedded_example PRIVATE -fno-exceptions -fno-rtti -Wdouble-promotion)
add_dependencies(embedded_example flexarm_generated_plan_headers)
add_test(NAME docs_embedded_example COMMAND embedded_example)
set_tests_properties(docs_embedded_example PROPERTIES LABELS fast
  PASS_REGULAR_EXPRESSION "peak torque 2\\.78[0-9]* N m \\(table: 2\\.78[0-9]*\\), final angle 1\\.5707[0-9]* rad\nmotor encoder: peak torque 184\\.[0-9]+ N m \\(table: 184\\.[0-9]+\\), final motor angle 1\\.5707[0-9]* rad, largest twist 0\\.[0-9]+ rad\n")

# The same loop for a held-torque plan, read by tick index.
if(FLEXARM_STEPS_PLAN_HEADER)
  add_executable(embedded_ticks_example ${PROJECT_SOURCE_DIR}/docs/embedded_ticks_example.cpp)
  target_include_directories(embedded_ticks_example PRIVATE ${PROJECT_SOURCE_DIR}/include ${FLEXARM_GENERATED_DIR})
  target_link_libraries(embedded_ticks_example PRIVATE flexarm_warnings)
  target_compile_features(embedded_ticks_example PRIVATE cxx_std_17)
  target_compile_options(embedded_ticks_example PRIVATE -fno-exceptions -fno-rtti -Wdouble-promotion)
  add_dependencies(embedded_ticks_example flexarm_generated_plan_headers)
  add_test(NAME docs_embedded_ticks_example COMMAND embedded_ticks_example)
  set_tests_properties(docs_embedded_ticks_example PROPERTIES LABELS fast
    PASS_REGULAR_EXPRESSION "2000 ticks, peak torque 0\\.629[0-9]* N m \\(table: 0\\.629[0-9]*\\), final angle 1\\.5707[0-9]* rad, torque after the move 0\n")
endif()
