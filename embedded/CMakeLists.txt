# Firmware proof: the paper's plan, written as a header by the host (tests/embedded), cross-compiled for a
# Cortex-M4F and run in QEMU's mps2-an386; the tests compare its samples with the host's double plan and check that
# the plan code pulls in no malloc and no exception support. Needs FLEXARM_BUILD_TESTS (the host tool and headers).
set(FLEXARM_FIRMWARE_FLAGS
  -std=c++17 -mcpu=cortex-m4 -mthumb -mfpu=fpv4-sp-d16 -mfloat-abi=hard -fno-exceptions -fno-rtti -Os
  -fno-math-errno -ffunction-sections -fdata-sections -Wall -Wextra -Wconversion -Wshadow
  -Wdouble-promotion -Werror)
set(linker_script ${CMAKE_CURRENT_SOURCE_DIR}/mps2_an386.ld)
set(firmware_sources ${CMAKE_CURRENT_SOURCE_DIR}/startup.cpp ${CMAKE_CURRENT_SOURCE_DIR}/semihosting.hpp)
set(firmware_images "")

# name: the image; main: print_plan.cpp or plan_only.cpp; libraries: how it links.
function(flexarm_firmware name main plan)
  set(elf ${CMAKE_CURRENT_BINARY_DIR}/${name}.elf)
  add_custom_command(OUTPUT ${elf}
    COMMAND ${FLEXARM_ARM_CXX} ${FLEXARM_FIRMWARE_FLAGS}
      -I${PROJECT_SOURCE_DIR}/include -I${FLEXARM_GENERATED_DIR}
      "-DFLEXARM_PLAN_HEADER=\"${plan}.hpp\"" -DFLEXARM_PLAN=${plan}
      ${CMAKE_CURRENT_SOURCE_DIR}/startup.cpp ${CMAKE_CURRENT_SOURCE_DIR}/${main}
      -nostartfiles -T ${linker_script} -Wl,--gc-sections -Wl,-Map=${name}.map ${ARGN} -o ${elf}
    DEPENDS ${firmware_sources} ${CMAKE_CURRENT_SOURCE_DIR}/${main} ${linker_script}
      ${FLEXARM_GENERATED_DIR}/${plan}.hpp ${PROJECT_SOURCE_DIR}/include/flexarm/embedded/plan_table.hpp
      ${PROJECT_SOURCE_DIR}/include/flexarm/embedded/held_torque_table.hpp
    WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
    COMMENT "Cross-compiling ${name}.elf" VERBATIM)
  set(firmware_images ${firmware_images} ${elf} PARENT_SCOPE)
endfunction()

foreach(modes 3 10)
  foreach(scalar float double)
    set(plan paper_plan_${modes}_${scalar})
    # Prints every sample through newlib's semihosting stdio (which brings malloc with it).
    flexarm_firmware(print_${modes}_${scalar} print_plan.cpp ${plan} --specs=rdimon.specs)
    # The plan code alone, without libc's stdio: only what it references is linked (memcpy).
    flexarm_firmware(plan_${modes}_${scalar} plan_only.cpp ${plan}
      -nostdlib -Wl,--start-group -lc -lgcc -Wl,--end-group)

    add_test(NAME firmware_samples_${modes}_${scalar}
      COMMAND ${CMAKE_COMMAND} -DQEMU=${FLEXARM_QEMU_ARM} -DNM=${FLEXARM_ARM_NM}
        -DELF=${CMAKE_CURRENT_BINARY_DIR}/print_${modes}_${scalar}.elf -DTOOL=$<TARGET_FILE:flexarm_plan_tool>
        -DARM=paper -DMODES=${modes} -DSCALAR=${scalar} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_samples.cmake)
    add_test(NAME firmware_plan_code_${modes}_${scalar}
      COMMAND ${CMAKE_COMMAND} -DQEMU=${FLEXARM_QEMU_ARM} -DNM=${FLEXARM_ARM_NM} -DSIZE=${FLEXARM_ARM_SIZE}
        -DELF=${CMAKE_CURRENT_BINARY_DIR}/plan_${modes}_${scalar}.elf -DPLAN=${plan}
        -P ${CMAKE_CURRENT_SOURCE_DIR}/run_plan_code.cmake)
    set_tests_properties(firmware_samples_${modes}_${scalar} firmware_plan_code_${modes}_${scalar}
      PROPERTIES TIMEOUT 120 LABELS firmware)
  endforeach()
endforeach()
# The plan behind an elastic joint (docs/elastic_joint.md): its motor angle theta_m, which a motor-encoder loop
# tracks, against the host's.
foreach(scalar float double)
  set(plan elastic_plan_3_${scalar})
  flexarm_firmware(print_elastic_3_${scalar} print_plan.cpp ${plan} --specs=rdimon.specs)
  add_test(NAME firmware_samples_elastic_3_${scalar}
    COMMAND ${CMAKE_COMMAND} -DQEMU=${FLEXARM_QEMU_ARM} -DNM=${FLEXARM_ARM_NM}
      -DELF=${CMAKE_CURRENT_BINARY_DIR}/print_elastic_3_${scalar}.elf -DTOOL=$<TARGET_FILE:flexarm_plan_tool>
      -DARM=elastic -DMODES=3 -DSCALAR=${scalar} -P ${CMAKE_CURRENT_SOURCE_DIR}/run_samples.cmake)
  set_tests_properties(firmware_samples_elastic_3_${scalar} PROPERTIES TIMEOUT 120 LABELS firmware)
endforeach()
# The held-torque plan: read tick by tick (no time) and checked by integrating its levels on the host; and the plan
# code alone, for its size in flash and its instructions a sample.
if(FLEXARM_STEPS_PLAN_HEADER)
  set(plan steps_plan_3_float)
  flexarm_firmware(print_ticks_3_float print_ticks.cpp ${plan} --specs=rdimon.specs)
  flexarm_firmware(plan_steps_3_float plan_only.cpp ${plan} -nostdlib -Wl,--start-group -lc -lgcc -Wl,--end-group)
  add_test(NAME firmware_ticks_steps_3_float
    COMMAND ${CMAKE_COMMAND} -DQEMU=${FLEXARM_QEMU_ARM} -DSIZE=${FLEXARM_ARM_SIZE}
      -DELF=${CMAKE_CURRENT_BINARY_DIR}/print_ticks_3_float.elf -DTOOL=$<TARGET_FILE:flexarm_plan_tool>
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_ticks.cmake)
  add_test(NAME firmware_plan_code_steps_3_float
    COMMAND ${CMAKE_COMMAND} -DQEMU=${FLEXARM_QEMU_ARM} -DNM=${FLEXARM_ARM_NM} -DSIZE=${FLEXARM_ARM_SIZE}
      -DELF=${CMAKE_CURRENT_BINARY_DIR}/plan_steps_3_float.elf -DPLAN=${plan}
      -P ${CMAKE_CURRENT_SOURCE_DIR}/run_plan_code.cmake)
  set_tests_properties(firmware_ticks_steps_3_float firmware_plan_code_steps_3_float PROPERTIES TIMEOUT 120
                       LABELS firmware)
endif()
add_custom_target(flexarm_firmware ALL DEPENDS ${firmware_images})
add_dependencies(flexarm_firmware flexarm_generated_plan_headers)  # the headers come from tests/embedded
