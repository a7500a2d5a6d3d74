# Compiles consumer.c against one generated C99 header with CC and strict C99 warnings, runs it.
#   cmake -DCC=gcc -DHEADER=x.h -DNAME=table -DWORK=dir -DSOURCE=consumer.c -P check_c.cmake
string(TOUPPER "${NAME}" upper)
file(MAKE_DIRECTORY "${WORK}")
set(exe "${WORK}/consumer")
execute_process(
  COMMAND "${CC}" -std=c99 -Wall -Wextra -Wpedantic -Werror -Wconversion -Wshadow
          "-DROTKIT_GEN_HEADER=\"${HEADER}\"" -DTABLE=${NAME} -DTABLE_SIZE=${upper}_SIZE
          -DTABLE_FNV1A=${upper}_FNV1A "${SOURCE}" -o "${exe}"
  RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "${CC} -std=c99 failed on ${HEADER}:\n${out}${err}")
endif()
execute_process(COMMAND "${exe}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
message("${HEADER}: ${out}${err}")
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "the C consumer of ${HEADER} failed (${rc})")
endif()
