# ctest driver: runs the tick-reading firmware in QEMU and has the host tool integrate the levels it read (the
# held-torque plan of 2 s, n_e = 3); prints the image's and the table's sizes.
# -D QEMU, SIZE, ELF, TOOL.
get_filename_component(name ${ELF} NAME_WE)
set(log ${CMAKE_CURRENT_BINARY_DIR}/${name}.log)
include(${CMAKE_CURRENT_LIST_DIR}/run_firmware.cmake)
run_firmware(${ELF} ${log})
file(STRINGS ${log} table_line REGEX "^table ")
execute_process(COMMAND ${SIZE} ${ELF} OUTPUT_VARIABLE sizes)
message("${sizes}${table_line}")
execute_process(COMMAND ${TOOL} check-ticks 3 2 ${log} RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${name}: the levels it read do not bring the arm to rest (log: ${log})")
endif()
