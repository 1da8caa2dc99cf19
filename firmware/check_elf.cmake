# Post-link check of foot.elf: the firmware must not pull in a heap or stdio.
# Usage: cmake -DNM=<arm-none-eabi-nm> -DELF=<foot.elf> -P check_elf.cmake
execute_process(COMMAND ${NM} ${ELF} OUTPUT_VARIABLE symbols RESULT_VARIABLE rc)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "check_elf: ${NM} failed on ${ELF}")
endif()
foreach(sym malloc free calloc realloc _sbrk _sbrk_r _malloc_r printf vprintf _printf_r puts)
  if(symbols MATCHES "[ \t]${sym}\n")
    message(FATAL_ERROR "check_elf: ${ELF} contains '${sym}': the firmware must use no heap and no stdio")
  endif()
endforeach()
