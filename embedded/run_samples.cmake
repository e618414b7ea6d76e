# ctest driver: runs the printing firmware in QEMU and has the host tool compare its samples with the double plan
# (torque within 1e-5 of the peak and angles within 1e-5 of the move in float, 1e-12 in double).
# -D QEMU, NM, ELF, TOOL, ARM (paper or elastic), MODES, SCALAR.
get_filename_component(name ${ELF} NAME_WE)
set(log ${CMAKE_CURRENT_BINARY_DIR}/${name}.log)
include(${CMAKE_CURRENT_LIST_DIR}/run_firmware.cmake)
run_firmware(${ELF} ${log})
execute_process(COMMAND ${TOOL} check ${ARM} ${MODES} ${SCALAR} ${log} RESULT_VARIABLE status)
if(NOT status EQUAL 0)
  message(FATAL_ERROR "${name}: its samples differ from the double plan")
endif()
# Even with newlib's stdio, nothing throws.
execute_process(COMMAND ${NM} ${ELF} OUTPUT_VARIABLE symbols)
if(symbols MATCHES "__cxa_throw|__cxa_allocate_exception")
  message(FATAL_ERROR "${name}: exception support is linked in")
endif()
