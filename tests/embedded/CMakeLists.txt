# The plan table for targets without the core (flexarm/embedded/plan_table.hpp).

# Compile-only: with nothing but include/ on the path (no Eigen, no Boost), as freestanding code without exceptions
# or RTTI; a warning is an error, so a float expression promoted to double fails the build.
add_library(flexarm_freestanding_check OBJECT freestanding_check.cpp)
target_include_directories(flexarm_freestanding_check PRIVATE ${PROJECT_SOURCE_DIR}/include)
target_compile_features(flexarm_freestanding_check PRIVATE cxx_std_17)
target_compile_options(flexarm_freestanding_check PRIVATE
  -ffreestanding -fno-exceptions -fno-rtti -Wall -Wextra -Wpedantic -Wconversion -Wshadow -Wdouble-promotion -Werror)
