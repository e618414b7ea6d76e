# Shared by the ctest drivers: runs ${ELF} in QEMU's mps2-an386 with semihosting, its output into ${log}; a non-zero
# exit fails the test.
function(run_firmware elf log)
  get_filename_component(name ${elf} NAME_WE)
  execute_process(COMMAND timeout 60 ${QEMU} -M mps2-an386 -cpu cortex-m4 -nographic -monitor none -serial null
                    -semihosting-config enable=on,target=native -kernel ${elf}
                  OUTPUT_FILE ${log} RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${name}: the firmware exited with ${status} (log: ${log})")
  endif()
endfunction()
