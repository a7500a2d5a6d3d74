# Code size of single rotkit operations on the Cortex-M4F (target rotkit_fw_code_size; the
# figures are quoted in docs/embedded.md):
#
#   cmake -DCXX=<arm-none-eabi-g++> -DSIZE=<arm-none-eabi-size> -DNM=<arm-none-eabi-nm>
#         "-DFLAGS=<flag>|<flag>|..." -DSOURCE=<code_size.cpp> -DWORK=<dir> -P code_size.cmake
#
# For every case of code_size.cpp and for -Os and -O2, the object's .text* (code) and
# .rodata* (constants, tables) sizes from `size -A`, and the external functions it calls (libgcc
# helpers such as __aeabi_uldivmod, whose code is not counted). Objects are not linked, so the
# sizes include nothing of newlib or startup.
foreach(var CXX SIZE NM FLAGS SOURCE WORK)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "code_size.cmake: ${var} is not set")
  endif()
endforeach()
set(ENV{LC_ALL} C)
string(REPLACE "|" ";" FLAGS "${FLAGS}")
set(names "math::sin(float)" "math::cos(float)" "math::sincos(float)" "sincos(degrees<float>)"
          "rotation2<float> * vec2" "rotation3<float> * vec3" "rotation2<float>(radians) * vec2"
          "lookup_linear, 256-entry float table")
file(MAKE_DIRECTORY "${WORK}")
set(report "| operation | -Os .text | -Os .rodata | -O2 .text | -O2 .rodata | calls (not counted) |\n| --- | --- | --- | --- | --- | --- |\n")
set(case 0)
foreach(name IN LISTS names)
  math(EXPR case "${case} + 1")
  set(row "| ${name} |")
  set(calls "")
  foreach(opt -Os -O2)
    set(obj "${WORK}/case${case}${opt}.o")
    execute_process(COMMAND "${CXX}" ${FLAGS} ${opt} -DROTKIT_FW_SIZE_CASE=${case} -c "${SOURCE}" -o "${obj}"
                    RESULT_VARIABLE rc ERROR_VARIABLE err)
    if(NOT rc EQUAL 0)
      message(FATAL_ERROR "code_size.cmake: case ${case} ${opt} did not compile:\n${err}")
    endif()
    execute_process(COMMAND "${SIZE}" -A "${obj}" OUTPUT_VARIABLE sizes)
    string(REPLACE "\n" ";" lines "${sizes}")
    set(text 0)
    set(rodata 0)
    foreach(line IN LISTS lines)
      if(line MATCHES "^\\.text[^ ]*[ ]+([0-9]+)")
        math(EXPR text "${text} + ${CMAKE_MATCH_1}")
      elseif(line MATCHES "^\\.rodata[^ ]*[ ]+([0-9]+)")
        math(EXPR rodata "${rodata} + ${CMAKE_MATCH_1}")
      endif()
    endforeach()
    string(APPEND row " ${text} | ${rodata} |")
    execute_process(COMMAND "${NM}" -u "${obj}" OUTPUT_VARIABLE undefined)
    string(REGEX MATCHALL "[A-Za-z_][A-Za-z0-9_]*" syms "${undefined}")
    list(REMOVE_ITEM syms U)
    list(APPEND calls ${syms})
  endforeach()
  list(REMOVE_DUPLICATES calls)
  list(JOIN calls ", " calls_text)
  if(calls_text STREQUAL "")
    set(calls_text "none")
  endif()
  string(APPEND report "${row} ${calls_text} |\n")
endforeach()
message(NOTICE "Cortex-M4F code size in bytes (arm-none-eabi-g++, unlinked objects):\n${report}")
file(WRITE "${WORK}/code_size.md" "${report}")
