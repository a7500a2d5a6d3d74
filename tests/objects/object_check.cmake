# Checks an object file or a linked ELF with objdump (GNU binutils or llvm-objdump; the host
# build passes CMAKE_OBJDUMP, the Cortex-M4F build arm-none-eabi-objdump). Run by CTest
# (tests/objects/CMakeLists.txt, firmware/CMakeLists.txt), or by hand:
#
#   cmake -DOBJDUMP=<objdump> -DFILE=<file.o|file.elf> -DCHECKS=<list> [-DSYMBOLS=<regex>]
#         [-DFLASH_END=<hex>] [-DEXPECT=pass|fail] -P object_check.cmake
#
# CHECKS, any of:
#   rodata      every defined data object whose name matches SYMBOLS (at least one must) sits in
#               a read-only data section (.rodata or .rodata.*), and, with FLASH_END, at an
#               address below it (a linked image: the flash region of the linker script);
#               with MIN_COUNT, at least that many objects must match (none was optimised away
#               or renamed out of the check's sight);
#   no_init     no static initialisation code: no non-empty .init_array, .preinit_array or .ctors
#               section, and no _GLOBAL__sub_I_* function (GCC's and Clang's name for a
#               translation unit's dynamic initialiser);
#   float_only  no reference to a double-precision soft-float helper (ARM EABI __aeabi_d*,
#               __aeabi_*2d*; libgcc __*df*) nor to any libm function: the float path stays
#               float and uses rotkit's own maths;
#   no_libm     no libm function at all, defined or referenced (a linked image).
# EXPECT=fail is for negative controls: then EVERY listed check must find a violation (so the
# control proves each check can fail), and the script fails if one does not; REQUIRE (a list of
# regular expressions) names violations that must all be among those reported, e.g. both a
# soft-double helper and a libm function.
#
# The libm names: the C99/C11 <math.h> functions that rotkit replaces (trigonometric, inverse
# trigonometric, hyperbolic, exp/log/pow, sqrt/hypot/cbrt, rounding and remainder, frexp/ldexp/
# scalbn/modf), in the double, float (f) and long double (l) forms, plus the GNU sincos.

foreach(var OBJDUMP FILE CHECKS)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "object_check.cmake: ${var} is not set")
  endif()
endforeach()
if(NOT DEFINED EXPECT)
  set(EXPECT pass)
endif()
if(NOT EXISTS "${FILE}")
  message(FATAL_ERROR "object_check.cmake: ${FILE} does not exist")
endif()
set(ENV{LC_ALL} C)

execute_process(COMMAND "${OBJDUMP}" -t "${FILE}" RESULT_VARIABLE rc OUTPUT_VARIABLE symtab ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "object_check.cmake: ${OBJDUMP} -t ${FILE} failed: ${err}")
endif()
execute_process(COMMAND "${OBJDUMP}" -h "${FILE}" RESULT_VARIABLE rc OUTPUT_VARIABLE headers ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "object_check.cmake: ${OBJDUMP} -h ${FILE} failed: ${err}")
endif()

# Symbols: "<address> <flags> <section>\t<size> <name>" (GNU and LLVM). The section is the
# last word before the tab, the name the last word after it (GNU may put ".hidden" before it).
set(sym_names "")
string(REPLACE ";" "<sc>" symtab "${symtab}")
string(REPLACE "\n" ";" symtab_lines "${symtab}")
foreach(line IN LISTS symtab_lines)
  if(NOT line MATCHES "^([0-9a-fA-F]+) (.*[ \t])([^ \t]+)\t([0-9a-fA-F]+)[ \t]+(.*[ \t])?([^ \t]+)$")
    continue()
  endif()
  set(addr "${CMAKE_MATCH_1}")
  set(flags "${CMAKE_MATCH_2}")
  set(section "${CMAKE_MATCH_3}")
  set(name "${CMAKE_MATCH_6}")
  if(name MATCHES "^\\$")
    continue()  # ARM mapping symbols ($t, $d): not names of anything
  endif()
  list(APPEND sym_names "${name}")
  set("sym_section_${name}" "${section}")
  set("sym_addr_${name}" "${addr}")
  set("sym_flags_${name}" "${flags}")
endforeach()

# Sections: "<idx> <name> <size> <vma> ..." (GNU and LLVM).
set(sec_names "")
string(REPLACE "\n" ";" header_lines "${headers}")
foreach(line IN LISTS header_lines)
  if(line MATCHES "^ *[0-9]+ ([^ \t]+)[ \t]+([0-9a-fA-F]+)[ \t]+([0-9a-fA-F]+)")
    list(APPEND sec_names "${CMAKE_MATCH_1}")
    set("sec_size_${CMAKE_MATCH_1}" "${CMAKE_MATCH_2}")
  endif()
endforeach()
if(sec_names STREQUAL "")
  message(FATAL_ERROR "object_check.cmake: no section found in ${OBJDUMP} -h ${FILE}; output:\n${headers}")
endif()

function(hex_to_dec hex out)
  math(EXPR value "0x${hex}")
  set(${out} ${value} PARENT_SCOPE)
endfunction()

set(libm_bases
  sin cos tan asin acos atan atan2 sinh cosh tanh asinh acosh atanh
  exp exp2 expm1 log log2 log10 log1p pow sqrt cbrt hypot
  fmod remainder remquo floor ceil trunc round lround llround rint lrint llrint nearbyint
  frexp ldexp scalbn scalbln modf logb ilogb fma)
set(libm_regex "")
foreach(b IN LISTS libm_bases)
  string(APPEND libm_regex "|${b}[fl]?")
endforeach()
set(libm_regex "^(sincos[fl]?${libm_regex})$")
set(soft_double_regex "^(__aeabi_d[a-z0-9_]*|__aeabi_[a-z0-9]*2d[a-z]*|__[a-z]*df[0-9]?|__[a-z]*df[a-z0-9]*2)$")

set(results "")   # one "<check>: ok|violated: ..." line per check
set(violated_checks "")
foreach(check IN LISTS CHECKS)
  set(problems "")
  set(info "")
  if(check STREQUAL "rodata")
    if(NOT DEFINED SYMBOLS)
      message(FATAL_ERROR "object_check.cmake: the rodata check needs SYMBOLS")
    endif()
    set(found 0)
    foreach(name IN LISTS sym_names)
      if(NOT name MATCHES "${SYMBOLS}" OR NOT "${sym_flags_${name}}" MATCHES "O")
        continue()
      endif()
      set(section "${sym_section_${name}}")
      if(section STREQUAL "*UND*")
        continue()
      endif()
      math(EXPR found "${found} + 1")
      if(NOT section MATCHES "^\\.rodata(\\..*)?$")
        string(APPEND problems "    ${name} is in ${section}, not .rodata\n")
      elseif(DEFINED FLASH_END)
        hex_to_dec("${sym_addr_${name}}" a)
        math(EXPR limit "${FLASH_END}")
        if(a GREATER_EQUAL limit)
          string(APPEND problems "    ${name} is at 0x${sym_addr_${name}}, outside flash (below ${FLASH_END})\n")
        endif()
      endif()
    endforeach()
    if(NOT DEFINED MIN_COUNT)
      set(MIN_COUNT 1)
    endif()
    if(found LESS MIN_COUNT)
      string(APPEND problems "    ${found} defined data objects match '${SYMBOLS}', expected at least ${MIN_COUNT}\n")
    endif()
    set(info "${found} table objects")
  elseif(check STREQUAL "no_init")
    list(LENGTH sec_names n_sections)
    set(info "${n_sections} sections inspected")
    foreach(sec IN LISTS sec_names)
      if(sec MATCHES "^\\.(init_array|preinit_array|ctors)(\\..*)?$")
        hex_to_dec("${sec_size_${sec}}" size)
        if(size GREATER 0)
          string(APPEND problems "    section ${sec} holds ${size} bytes of initialiser pointers\n")
        endif()
      endif()
    endforeach()
    foreach(name IN LISTS sym_names)
      if(name MATCHES "^_GLOBAL__sub_I_")
        string(APPEND problems "    static initialiser ${name}\n")
      endif()
    endforeach()
  elseif(check STREQUAL "float_only" OR check STREQUAL "no_libm")
    set(n_undefined 0)
    foreach(name IN LISTS sym_names)
      set(section "${sym_section_${name}}")
      if(section STREQUAL "*UND*")
        math(EXPR n_undefined "${n_undefined} + 1")
      elseif(check STREQUAL "float_only")
        continue()  # float_only: references only; a definition (e.g. a local helper) is not a call
      endif()
      if(name MATCHES "${libm_regex}")
        string(APPEND problems "    libm function ${name} (${section})\n")
      elseif(check STREQUAL "float_only" AND name MATCHES "${soft_double_regex}")
        string(APPEND problems "    soft-double helper ${name}\n")
      endif()
    endforeach()
    set(info "${n_undefined} undefined symbols inspected")
  else()
    message(FATAL_ERROR "object_check.cmake: unknown check '${check}'")
  endif()
  if(problems STREQUAL "")
    list(APPEND results "${check}: ok (${info})")
  else()
    list(APPEND results "${check}: violated:\n${problems}")
    list(APPEND violated_checks "${check}")
  endif()
endforeach()

string(REPLACE ";" "\n  " summary "${results}")
string(REPLACE "<sc>" ";" summary "${summary}")
if(EXPECT STREQUAL "pass")
  if(violated_checks STREQUAL "")
    message(STATUS "object_check ${FILE}:\n  ${summary}")
  else()
    message(FATAL_ERROR "object_check ${FILE}: failed\n  ${summary}")
  endif()
elseif(EXPECT STREQUAL "fail")
  list(LENGTH CHECKS n_checks)
  list(LENGTH violated_checks n_violated)
  set(missing "")
  foreach(required IN LISTS REQUIRE)
    if(NOT summary MATCHES "${required}")
      string(APPEND missing " '${required}'")
    endif()
  endforeach()
  if(NOT missing STREQUAL "")
    message(FATAL_ERROR "object_check ${FILE} (negative control): expected violations not reported:${missing}\n  ${summary}")
  elseif(n_violated EQUAL n_checks)
    message(STATUS "object_check ${FILE} (negative control): every check found its violation, as it must:\n  ${summary}")
  else()
    message(FATAL_ERROR "object_check ${FILE} (negative control): a check found nothing to report, so it cannot be trusted:\n  ${summary}")
  endif()
else()
  message(FATAL_ERROR "object_check.cmake: EXPECT must be pass or fail")
endif()
