# Checks that pairs of functions compile to the same machine code. Run by CTest
# (see tests/codegen/CMakeLists.txt), or by hand:
#
#   cmake -DFLAGS_FILE=<file> -DSOURCE=<file.cpp> -DOUTPUT=<file.s> [-DOPT=-O2]
#         [-DCOMPARE=exact|mnemonics|arithmetic] [-DEXPECT=same|different]
#         -P codegen_check.cmake
#
# FLAGS_FILE sets ROTKIT_CXX (compiler), ROTKIT_CXX_FAMILY (gcc|clang) and
# ROTKIT_CXX_FLAGS (list). SOURCE defines extern "C" functions in pairs,
# rotkit_codegen_plain_<case> and rotkit_codegen_framed_<case>. The script
# compiles SOURCE to assembly (OUTPUT) with OPT (default -O2), finds every pair
# and requires, for each, that the two instruction sequences are identical
# after normalisation:
#
#   - directives (.cfi_*, .p2align, .loc, ...), comments and blank lines are
#     dropped;
#   - local labels (.L*, e.g. GCC's .L3, Clang's .LBB0_2) are renamed L0, L1,
#     ... in order of first appearance inside the function, so that the branch
#     structure is compared but not the label numbering;
#   - a local label that names constant data (GCC's .LC0, Clang's .LCPI0_0) is
#     replaced by the data itself, so constants are compared by value;
#   - every other symbol (a call to a function that was not inlined, say) is
#     kept: calling a differently named helper is a difference.
#
# COMPARE=mnemonics (default exact) compares only the sorted multiset of
# instruction mnemonics (how many mulsd, addsd, movsd, ...): a weaker check for
# optimisation levels at which the scheduler or register allocator may order
# the same instructions differently. COMPARE=arithmetic compares only the sorted
# multiset of floating-point arithmetic mnemonics and calls: the same computation,
# whatever register moves, loads and integer code surround it. EXPECT=different (default same) inverts
# the verdict: every pair must differ (the negative control of this script).
#
# GCC is given -fno-ipa-icf, or it would fold the identical functions into one
# (which proves the point, but leaves nothing to compare). Finding no pair, a
# framed function that refers to its plain twin (a tail call or alias), or an
# empty body is a failure. On success the instruction count of each pair is
# printed.

foreach(var FLAGS_FILE SOURCE OUTPUT)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "codegen_check.cmake: ${var} is not set")
  endif()
endforeach()
include("${FLAGS_FILE}")
if(NOT DEFINED OPT)
  set(OPT -O2)
endif()
if(NOT DEFINED COMPARE)
  set(COMPARE exact)
endif()
if(NOT DEFINED EXPECT)
  set(EXPECT same)
endif()
if(NOT COMPARE MATCHES "^(exact|mnemonics|arithmetic)$" OR NOT EXPECT MATCHES "^(same|different)$")
  message(FATAL_ERROR "codegen_check.cmake: COMPARE must be exact, mnemonics or arithmetic, EXPECT same or different")
endif()

set(ENV{LC_ALL} C)
set(cmd "${ROTKIT_CXX}" ${ROTKIT_CXX_FLAGS} ${OPT} -g0 -fdiagnostics-color=never)
if(ROTKIT_CXX_FAMILY STREQUAL "gcc")
  list(APPEND cmd -fno-ipa-icf)
endif()
list(APPEND cmd -S -o "${OUTPUT}" "${SOURCE}")
execute_process(COMMAND ${cmd} RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
string(JOIN " " cmdline ${cmd})
if(NOT rc EQUAL 0)
  message(NOTICE "Command:\n  ${cmdline}\n${out}${err}")
  message(FATAL_ERROR "codegen_check.cmake: ${SOURCE} did not compile (exit code ${rc})")
endif()

# The assembly as a list of lines. ';', '[' and ']' would confuse CMake's list
# handling (a '[' opens a bracket in which ';' does not separate), so they are
# replaced by placeholders first; they never matter for the comparison.
file(READ "${OUTPUT}" asm)
string(REPLACE ";" "<sc>" asm "${asm}")
string(REPLACE "[" "<lb>" asm "${asm}")
string(REPLACE "]" "<rb>" asm "${asm}")
string(REPLACE "\n" ";" lines "${asm}")

# Comments: x86 '#' comments (Clang's "# %bb.0:", "# kill:"), "//" and "@ "
# comments; an AArch64 immediate such as "#1" or "#-8" is not a comment.
function(strip_comment line out_var)
  string(REGEX REPLACE "(^|[ \t])#([ \t%#].*)?$" "" line "${line}")
  string(REGEX REPLACE "(^|[ \t])//.*$" "" line "${line}")
  string(REGEX REPLACE "(^|[ \t])@[ \t].*$" "" line "${line}")
  string(STRIP "${line}" line)
  set(${out_var} "${line}" PARENT_SCOPE)
endfunction()

# Constant data: for each local label outside the functions' bodies, the data
# directives that follow it, joined (e.g. ".long 0,.long -2147483648").
set(data_labels "")
set(current "")
foreach(raw IN LISTS lines)
  strip_comment("${raw}" line)
  if(line MATCHES "^(\\.L[A-Za-z0-9_$.]*):$")
    set(current "${CMAKE_MATCH_1}")
    list(APPEND data_labels "${current}")
    set(data_${current} "")
  elseif(line MATCHES "^[A-Za-z_][A-Za-z0-9_$.]*:$")
    set(current "")
  elseif(NOT current STREQUAL "" AND line MATCHES "^\\.(byte|short|value|word|hword|long|int|quad|xword|octa|float|single|double|zero|ascii|asciz|string)([ \t].*)?$")
    string(REGEX REPLACE "[ \t]+" " " line "${line}")
    string(APPEND data_${current} "${line},")
  elseif(NOT line STREQUAL "" AND NOT line MATCHES "^\\.(p2align|align|balign)")
    if(NOT line MATCHES "^\\.")
      set(current "")  # an instruction: not a data label
    endif()
  endif()
endforeach()

# The normalised body of function `name`, as a list; count of instructions.
function(function_body name out_var count_var)
  set(inside FALSE)
  set(body "")
  set(count 0)
  set(label_names "")
  foreach(raw IN LISTS lines)
    strip_comment("${raw}" line)
    if(NOT inside)
      if(line STREQUAL "${name}:" OR line STREQUAL "_${name}:")
        set(inside TRUE)
      endif()
      continue()
    endif()
    if(line MATCHES "^\\.size[ \t]+_?${name}[ \t]*," OR line MATCHES "^\\.Lfunc_end" OR line STREQUAL ".cfi_endproc")
      break()
    endif()
    if(line STREQUAL "" OR line MATCHES "^\\.[A-Za-z_0-9]+([ \t].*)?$")
      continue()  # blank or a directive (not a label: those end with ':')
    endif()
    # Canonical local labels, in order of first appearance; data labels by value.
    string(REGEX MATCHALL "\\.L[A-Za-z0-9_$.]*" refs "${line}")
    list(REMOVE_DUPLICATES refs)  # keeps the order of appearance
    foreach(ref IN LISTS refs)
      list(FIND data_labels "${ref}" is_data)
      if(is_data GREATER -1 AND NOT "${data_${ref}}" STREQUAL "")
        set(canon "CONST{${data_${ref}}}")
      else()
        list(FIND label_names "${ref}" index)
        if(index EQUAL -1)
          list(LENGTH label_names index)
          list(APPEND label_names "${ref}")
        endif()
        set(canon "L${index}")
      endif()
      string(REGEX REPLACE "([.$])" "\\\\\\1" ref_regex "${ref}")  # .L3 -> \.L3
      string(REGEX REPLACE "${ref_regex}([^A-Za-z0-9_$.]|$)" "${canon}\\1" line "${line}")
    endforeach()
    string(REGEX REPLACE "[ \t]+" " " line "${line}")
    if(NOT line MATCHES ":$")
      math(EXPR count "${count} + 1")
    endif()
    list(APPEND body "${line}")
  endforeach()
  set(${out_var} "${body}" PARENT_SCOPE)
  set(${count_var} ${count} PARENT_SCOPE)
endfunction()

# The pairs.
set(cases "")
foreach(raw IN LISTS lines)
  if(raw MATCHES "^_?rotkit_codegen_plain_([A-Za-z0-9_]+):")
    list(APPEND cases "${CMAKE_MATCH_1}")
  endif()
endforeach()
if(cases STREQUAL "")
  message(FATAL_ERROR "codegen_check.cmake: no rotkit_codegen_plain_<case> function in ${OUTPUT}")
endif()

# The mnemonics of a normalised body, sorted (labels left out).
function(mnemonics body out_var)
  set(result "")
  foreach(line IN LISTS body)
    if(NOT line MATCHES ":$" AND line MATCHES "^([^ ]+)")
      list(APPEND result "${CMAKE_MATCH_1}")
    endif()
  endforeach()
  list(SORT result)
  set(${out_var} "${result}" PARENT_SCOPE)
endfunction()

# The floating-point arithmetic of a normalised body: the sorted multiset of its SSE/AVX and VFP
# arithmetic mnemonics (add, sub, mul, div, sqrt, fused multiply-add, min, max; scalar or packed,
# with or without the VEX prefix) and of its calls. Register moves, loads, stores and integer
# instructions are left out.
function(arithmetic body out_var)
  set(result "")
  foreach(line IN LISTS body)
    if(line MATCHES "^(v?(add|sub|mul|div|sqrt|min|max)(ss|sd|ps|pd)|v?f(n?m(add|sub))[0-9]*(ss|sd|ps|pd)|v(add|sub|mul|div|sqrt|fma|fms|fnma|fnms)\\.f(32|64)|call|bl|jmp[ \t]+[_A-Za-z])")
      string(REGEX MATCH "^[^ \t]+" m "${line}")
      list(APPEND result "${m}")
    endif()
  endforeach()
  list(SORT result)
  set(${out_var} "${result}" PARENT_SCOPE)
endfunction()

set(failures "")
foreach(case IN LISTS cases)
  function_body(rotkit_codegen_plain_${case} plain plain_count)
  function_body(rotkit_codegen_framed_${case} framed framed_count)
  if(plain_count EQUAL 0)
    string(APPEND failures "  ${case}: rotkit_codegen_plain_${case} has no instructions (not found?)\n")
    continue()
  elseif(framed_count EQUAL 0)
    string(APPEND failures "  ${case}: rotkit_codegen_framed_${case} has no instructions (not found?)\n")
    continue()
  elseif("${framed}" MATCHES "rotkit_codegen_plain_")
    string(APPEND failures "  ${case}: the framed function refers to the plain one (folded?), nothing to compare\n")
    continue()
  endif()
  if(COMPARE STREQUAL "exact")
    set(lhs "${plain}")
    set(rhs "${framed}")
  elseif(COMPARE STREQUAL "mnemonics")
    mnemonics("${plain}" lhs)
    mnemonics("${framed}" rhs)
  else()
    arithmetic("${plain}" lhs)
    arithmetic("${framed}" rhs)
  endif()
  if("${lhs}" STREQUAL "${rhs}")
    set(verdict "identical")
  else()
    set(verdict "different")
  endif()
  set(summary "codegen ${OPT} ${case}: plain ${plain_count} instructions, framed ${framed_count}: ${verdict} (${COMPARE})")
  if(EXPECT STREQUAL "same" AND verdict STREQUAL "different")
    string(REPLACE ";" "\n    " plain_text "${plain}")
    string(REPLACE ";" "\n    " framed_text "${framed}")
    string(APPEND failures "  ${summary}:\n   plain:\n    ${plain_text}\n   framed:\n    ${framed_text}\n")
  elseif(EXPECT STREQUAL "different" AND verdict STREQUAL "identical")
    string(APPEND failures "  ${summary}, but the pair was expected to differ\n")
  else()
    message(STATUS "${summary}")
  endif()
endforeach()

if(NOT failures STREQUAL "")
  string(REPLACE "<sc>" ";" failures "${failures}")
  string(REPLACE "<lb>" "[" failures "${failures}")
  string(REPLACE "<rb>" "]" failures "${failures}")
  message(NOTICE "Command:\n  ${cmdline}\n${failures}")
  message(FATAL_ERROR "codegen_check.cmake: the comparison failed (EXPECT=${EXPECT}, COMPARE=${COMPARE}, ${OUTPUT})")
endif()
