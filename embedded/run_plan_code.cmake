# ctest driver: the image with the plan code and no stdio links no malloc, no exception support and no abort; run
# with -icount shift=0 it prints the instructions a sample takes. Prints the image's and the table's sizes.
# -D QEMU, NM, SIZE, ELF, PLAN.
get_filename_component(name ${ELF} NAME_WE)
execute_process(COMMAND ${NM} -S ${ELF} OUTPUT_VARIABLE symbols)
foreach(forbidden malloc _malloc_r free _sbrk __cxa_throw __cxa_allocate_exception __gxx_personality_v0 abort)
  if(symbols MATCHES "[ \t]${forbidden}\n")
    message(FATAL_ERROR "${name}: ${forbidden} is linked in")
  endif()
endforeach()
string(REGEX MATCH "([0-9a-f]+) ([0-9a-f]+) [VRr] ${PLAN}\n" table "${symbols}")
if(NOT table)
  message(FATAL_ERROR "${name}: no table ${PLAN} in read-only data")
endif()
math(EXPR table_address "0x${CMAKE_MATCH_1}")
math(EXPR table_bytes "0x${CMAKE_MATCH_2}")
if(table_address GREATER_EQUAL 536870912)  # flash ends where the RAM begins, at 0x20000000
  message(FATAL_ERROR "${name}: the table ${PLAN} is not in read-only memory (flash)")
endif()
execute_process(COMMAND ${SIZE} ${ELF} OUTPUT_VARIABLE sizes)
message("${sizes}${PLAN}: ${table_bytes} bytes of table in flash")
execute_process(COMMAND timeout 60 ${QEMU} -M mps2-an386 -cpu cortex-m4 -nographic -monitor none -serial null
                  -semihosting-config enable=on,target=native -icount shift=0 -kernel ${ELF}
                OUTPUT_VARIABLE counts ERROR_VARIABLE counts RESULT_VARIABLE status)  # (SYS_WRITE0: stderr)
message("${counts}")
if(NOT status EQUAL 0 OR NOT counts MATCHES "evaluate instructions/sample [0-9]+")
  message(FATAL_ERROR "${name}: the firmware exited with ${status}")
endif()
