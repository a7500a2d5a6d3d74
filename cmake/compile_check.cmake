# Compiles one source file the way a rotkit user would and checks the outcome.
# Run by CTest (see static_tests/CMakeLists.txt):
#
#   cmake -DFLAGS_FILE=<file> -DSOURCE=<file.cpp> -DMODE=<pass|fail|twin>
#         -P compile_check.cmake
#
# FLAGS_FILE sets ROTKIT_CXX (compiler), ROTKIT_CXX_FAMILY (gcc|clang) and
# ROTKIT_CXX_FLAGS (list). MODE:
#   pass  the file must compile (a static_assert suite).
#   twin  the file must compile with -DROTKIT_TWIN (the valid twin of a
#         must-not-compile case).
#   fail  the file must NOT compile, and the diagnostics must match every
#         "// expect: <regex>" line of the file. "// expect-gcc: <regex>" or
#         "// expect-clang: <regex>" lines, when present, replace the plain
#         expect lines for that compiler family. The regexes are CMake regexes
#         (no \d, no {n}); they are matched against the compiler's output
#         produced in the C locale (plain ASCII quotes) without colour.
# In pass and twin modes a -Wfloat-equal warning located in include/rotkit/ is a failure.
# A "// flags: <flag> ..." line adds compiler flags for that file only (e.g. a
# case that needs another floating-point unit); the twin gets them too. A
# "// flags-fail: <flag> ..." line adds flags in fail mode only, for a case whose
# defect is the flag itself (e.g. -std=c++14): its twin compiles without them.

foreach(var FLAGS_FILE SOURCE MODE)
  if(NOT DEFINED ${var})
    message(FATAL_ERROR "compile_check.cmake: ${var} is not set")
  endif()
endforeach()
include("${FLAGS_FILE}")

# GCC quotes with ‘ ’ in a UTF-8 locale and ' ' in the C locale: pin the
# locale so that expect regexes do not depend on the machine's.
set(ENV{LC_ALL} C)

set(cmd "${ROTKIT_CXX}" ${ROTKIT_CXX_FLAGS} -fdiagnostics-color=never -fsyntax-only)
if(MODE STREQUAL "twin")
  list(APPEND cmd -DROTKIT_TWIN)
elseif(NOT MODE MATCHES "^(pass|fail)$")
  message(FATAL_ERROR "compile_check.cmake: unknown MODE '${MODE}'")
endif()
if(MODE STREQUAL "fail")
  set(flag_regex "^[ \t]*//[ \t]*flags(-fail)?:")
else()
  set(flag_regex "^[ \t]*//[ \t]*flags:")
endif()
file(STRINGS "${SOURCE}" flag_lines REGEX "${flag_regex}")
foreach(line IN LISTS flag_lines)
  string(REGEX REPLACE "^[ \t]*//[ \t]*flags(-fail)?:[ \t]*" "" extra "${line}")
  separate_arguments(extra UNIX_COMMAND "${extra}")
  list(APPEND cmd ${extra})
endforeach()
list(APPEND cmd "${SOURCE}")

execute_process(COMMAND ${cmd}
  RESULT_VARIABLE rc
  OUTPUT_VARIABLE out
  ERROR_VARIABLE err)
string(JOIN " " cmdline ${cmd})
set(diagnostics "${out}${err}")
set(problem "")

if(NOT MODE STREQUAL "fail")
  if(NOT rc EQUAL 0)
    set(problem "must compile, but did not (exit code ${rc})")
  elseif(diagnostics MATCHES "include/rotkit/[^\n]*\\[-Wfloat-equal\\]")
    # The flags include -Wfloat-equal as a warning (static_tests/CMakeLists.txt): the suites'
    # own exact comparisons are their statements, but in rotkit's headers every intended exact
    # comparison is written detail::exactly_equal (detail/float_bits.hpp), so a warning there is
    # an unintended floating-point ==.
    set(problem "instantiates a floating-point == in include/rotkit/ outside detail::exactly_equal (-Wfloat-equal)")
  endif()
elseif(rc EQUAL 0)
  set(problem "must not compile, but it compiled")
else()
  # file(STRINGS) keeps a ';' inside a line escaped, so regexes may contain it.
  file(STRINGS "${SOURCE}" lines REGEX "^[ \t]*//[ \t]*expect(-gcc|-clang)?:")
  set(wanted "expect")
  foreach(line IN LISTS lines)
    if(line MATCHES "^[ \t]*//[ \t]*expect-${ROTKIT_CXX_FAMILY}:")
      set(wanted "expect-${ROTKIT_CXX_FAMILY}")
    endif()
  endforeach()

  set(checked 0)
  set(missing "")
  foreach(line IN LISTS lines)
    if(line MATCHES "^[ \t]*//[ \t]*${wanted}:[ \t]*(.*[^ \t])[ \t]*$")
      set(regex "${CMAKE_MATCH_1}")
      math(EXPR checked "${checked} + 1")
      if(NOT diagnostics MATCHES "${regex}")
        string(APPEND missing "  ${regex}\n")
      endif()
    endif()
  endforeach()

  if(checked EQUAL 0)
    set(problem "has no '// ${wanted}: <regex>' line; a must-not-compile case must say which error it expects")
  elseif(NOT missing STREQUAL "")
    set(problem "did not compile, but not for the expected reason")
    set(diagnostics "Expected (// ${wanted}:) regexes that did not match:\n${missing}Actual diagnostics:\n${diagnostics}")
  endif()
endif()

if(NOT problem STREQUAL "")
  # message(FATAL_ERROR) re-flows its text: print the details verbatim first.
  message(NOTICE "Command:\n  ${cmdline}\n${diagnostics}")
  message(FATAL_ERROR "${SOURCE} ${problem}")
endif()
