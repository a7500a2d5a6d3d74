# Compile-time tests. Each is a CTest test that runs the compiler on one file,
# so a failing static_assert fails `ctest`, not the build of everything else.
#
#   static_tests/<stem>.cpp       test static.<stem>: must compile
#                                 (namespace-scope static_asserts).
#   static_tests/fail/<stem>.cpp  test fail.<stem>: must NOT compile, with
#                                 diagnostics matching its "// expect:" lines;
#                                 test fail.<stem>.twin: must compile with
#                                 -DROTKIT_TWIN. See cmake/compile_check.cmake.
#
# All are compiled with -fno-exceptions -fno-rtti, always: firmware users
# build that way, and the compile-time API must work there.

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "^(GNU|Clang|AppleClang)$")
  message(WARNING "static_tests: GCC-style compiler needed, ${CMAKE_CXX_COMPILER_ID} found; skipped")
  return()
endif()

file(GLOB ROTKIT_STATIC_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
file(GLOB ROTKIT_FAIL_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/fail/*.cpp")

# The flags a firmware build of rotkit user code would see: the build type's
# flags (so NDEBUG matches), the standard, the project warnings, rotkit's
# include dir and usage requirements.
include("${PROJECT_SOURCE_DIR}/cmake/compiler_flags_file.cmake")
set(ROTKIT_COMPILE_CHECK_FLAGS "${CMAKE_CURRENT_BINARY_DIR}/compile_check_flags.cmake")
# -Wfloat-equal stays a warning: cmake/compile_check.cmake fails a suite only when the warning
# points into include/rotkit/ (see detail::exactly_equal).
rotkit_write_flags_file("${ROTKIT_COMPILE_CHECK_FLAGS}" BUILD_TYPE_FLAGS
  EXTRA -Wfloat-equal -Wno-error=float-equal)

# Negative control of that check: a header under a directory named include/rotkit with a plain
# floating-point == must be reported.
add_test(NAME static.float_equal_negative_control
  COMMAND "${CMAKE_COMMAND}" "-DFLAGS_FILE=${ROTKIT_COMPILE_CHECK_FLAGS}"
          "-DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/float_equal_control/control.cpp" -DMODE=pass
          -P "${PROJECT_SOURCE_DIR}/cmake/compile_check.cmake")
set_tests_properties(static.float_equal_negative_control PROPERTIES LABELS static
  PASS_REGULAR_EXPRESSION "floating-point == in include/rotkit/ outside detail::exactly_equal")

# C++14 and older: every public header stops at config.hpp's #error (fail/cxx14_refused.cpp is
# the umbrella header's case with its twin).
add_test(NAME static.old_standard_refused
  COMMAND "${CMAKE_COMMAND}" "-DFLAGS_FILE=${ROTKIT_COMPILE_CHECK_FLAGS}"
          "-DINCLUDE_DIR=${PROJECT_SOURCE_DIR}/include" "-DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/old_standard"
          -P "${CMAKE_CURRENT_SOURCE_DIR}/old_standard_check.cmake")
set_tests_properties(static.old_standard_refused PROPERTIES LABELS static
  PASS_REGULAR_EXPRESSION "old-standard: [0-9]+ compilations refused")

set(_check "${PROJECT_SOURCE_DIR}/cmake/compile_check.cmake")
function(rotkit_compile_check name source mode)
  add_test(NAME ${name}
    COMMAND "${CMAKE_COMMAND}" "-DFLAGS_FILE=${ROTKIT_COMPILE_CHECK_FLAGS}"
            "-DSOURCE=${source}" -DMODE=${mode} -P "${_check}")
  set_tests_properties(${name} PROPERTIES LABELS ${ARGN})
endfunction()

foreach(source IN LISTS ROTKIT_STATIC_SOURCES)
  get_filename_component(stem "${source}" NAME_WE)
  rotkit_compile_check(static.${stem} "${source}" pass static)
endforeach()
# static.poison instantiates every cast and product of rotation_types (31 types, both value types):
# about a minute of one core's time, which a shared machine can stretch past the presets' 300 s.
if(TEST static.poison)
  set_tests_properties(static.poison PROPERTIES TIMEOUT 1200)
endif()
foreach(source IN LISTS ROTKIT_FAIL_SOURCES)
  get_filename_component(stem "${source}" NAME_WE)
  rotkit_compile_check(fail.${stem} "${source}" fail fail)
  rotkit_compile_check(fail.${stem}.twin "${source}" twin fail)
endforeach()

# The same suites as an ordinary target, kept out of ALL, so that IDEs and
# compile_commands.json see them (`cmake --build . -t rotkit_static_tests`).
if(ROTKIT_STATIC_SOURCES)
  add_library(rotkit_static_tests OBJECT EXCLUDE_FROM_ALL ${ROTKIT_STATIC_SOURCES})
  target_link_libraries(rotkit_static_tests PRIVATE rotkit::rotkit rotkit_warnings)
  if(ROTKIT_FIRMWARE_FLAGS)
    target_compile_options(rotkit_static_tests PRIVATE ${ROTKIT_FIRMWARE_COMPILE_FLAGS})
  endif()
endif()
