find_package(Catch2 2 REQUIRED)
include(Catch)

# The sanitizer build compiles the libraries with libFuzzer's coverage instrumentation (-fsanitize=fuzzer-no-link)
# for the fuzz targets that link them; no fuzzer runs the test code, which keeps ASan and UBSan without it.
add_compile_options("$<$<CONFIG:Sanitize>:-fno-sanitize=fuzzer-no-link>")

add_library(flexarm_test_main OBJECT support/catch_main.cpp)
target_link_libraries(flexarm_test_main PUBLIC Catch2::Catch2)
# Catch2's own implementation is not the code under test: the sanitizer build compiles it uninstrumented at -O0
# (a fifth of that build's time otherwise).
set_source_files_properties(support/catch_main.cpp PROPERTIES COMPILE_OPTIONS "$<$<CONFIG:Sanitize>:-O0;-fno-sanitize=all>")

# Test files not built (names without .cpp; the `asan` preset leaves out the slowest to compile under sanitizers).
set(FLEXARM_TEST_EXCLUDE "" CACHE STRING "Test files (names without .cpp) not to build")
include(test_area.cmake)

# The real-time contract counts every allocation of its process through malloc: an executable of its own.
flexarm_add_test_area(NAME test_realtime SOURCES core/test_evaluator_realtime.cpp)
file(GLOB core_tests CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/core/test_*.cpp)
list(FILTER core_tests EXCLUDE REGEX "test_evaluator_realtime\\.cpp$")
flexarm_add_test_area(NAME test_core SOURCES ${core_tests})

foreach(part simulation optimization parameter_file identification cli)
  if(TARGET flexarm_${part} AND EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${part}/CMakeLists.txt)
    add_subdirectory(${part})
  endif()
endforeach()

# The two-link arm (model, simulator, planner) needs the simulator.
if(TARGET flexarm_simulation)
  add_subdirectory(two_link)
endif()

add_subdirectory(install)

# flexarm/modal_model.hpp needs Eigen alone (code given identified data takes neither Boost nor the beam modes):
# a program built against Eigen and flexarm's include directory only, without flexarm::flexarm's Boost, and the
# compiler's list of the headers it reads, which must name neither Boost nor the beam modes.
add_executable(modal_model_eigen_only core/modal_model_eigen_only.cpp)
target_include_directories(modal_model_eigen_only PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_link_libraries(modal_model_eigen_only PRIVATE Eigen3::Eigen flexarm_warnings)
target_compile_features(modal_model_eigen_only PRIVATE cxx_std_17)
add_test(NAME modal_model_eigen_only COMMAND modal_model_eigen_only)
add_test(NAME modal_model_eigen_only_headers
  COMMAND ${CMAKE_CXX_COMPILER} -std=c++17 -M -I${PROJECT_SOURCE_DIR}/include
    "-I$<JOIN:$<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>,;-I>"
    ${CMAKE_CURRENT_SOURCE_DIR}/core/modal_model_eigen_only.cpp
  COMMAND_EXPAND_LISTS)
set_tests_properties(modal_model_eigen_only_headers PROPERTIES
  PASS_REGULAR_EXPRESSION "flexarm/modal_model\\.hpp"
  FAIL_REGULAR_EXPRESSION "boost/;beam_modes;characteristic_equation;arm_parameters")
set_tests_properties(modal_model_eigen_only modal_model_eigen_only_headers PROPERTIES LABELS fast)

# The README's C++ example is a real program: it must build against the core alone and run.
add_executable(example_plan ${PROJECT_SOURCE_DIR}/docs/example_plan.cpp)
target_link_libraries(example_plan PRIVATE flexarm::flexarm flexarm_warnings)
add_test(NAME readme_example_plan COMMAND example_plan)
set_tests_properties(readme_example_plan PROPERTIES PASS_REGULAR_EXPRESSION "peak torque 2\\.78[0-9]* N m, degree 19"
                                                     LABELS fast)

# The docs stay honest: links and named paths in README.md and docs/*.md exist, the README stays a front page
# (<= 300 lines) and shows docs/example_plan.cpp verbatim.
add_test(NAME docs_links_and_paths COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/docs/check_docs.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(docs_links_and_paths PROPERTIES LABELS fast)

add_subdirectory(embedded)
