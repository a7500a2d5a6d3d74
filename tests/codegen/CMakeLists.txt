# Code-generation checks (cmake/codegen_check.cmake): frame-typed rotations and
# vectors (rotkit/frames.hpp) must compile to the same instructions as the
# plain rotkit types. frames_codegen.cpp holds pairs of extern "C" functions,
# rotkit_codegen_plain_<case> and rotkit_codegen_framed_<case>; each test
# compiles it to assembly with the project's compiler, standard, warnings and
# firmware flags and compares every pair.
#
#   codegen.frames.O1/.O2/.O3/.Os   the same floating-point arithmetic: the same
#                                   multiset of arithmetic instructions and calls
#                                   (COMPARE=arithmetic). Not the same instruction
#                                   sequence: rotkit's products pass through empty
#                                   asm statements (include/rotkit/detail/fence.hpp),
#                                   around which the register allocator and scheduler
#                                   make different choices for the two bodies
#                                   (register moves, an integer test written with
#                                   setb or a branch).
#   codegen.negative_control        pairs that differ must be reported as such
#                                   (exact comparison; codegen.negative_control.arithmetic
#                                   the same for COMPARE=arithmetic)
#
# Registered from tests/CMakeLists.txt with add_subdirectory(codegen).

if(NOT CMAKE_CXX_COMPILER_ID MATCHES "^(GNU|Clang)$")
  message(WARNING "tests/codegen: GCC or Clang needed, ${CMAKE_CXX_COMPILER_ID} found; skipped")
  return()
endif()

# The user-facing flags without the build type's optimisation level (each test
# sets its own), so that the comparison is the same in every configuration.
include("${PROJECT_SOURCE_DIR}/cmake/compiler_flags_file.cmake")
set(_codegen_flags_file "${CMAKE_CURRENT_BINARY_DIR}/codegen_flags.cmake")
rotkit_write_flags_file("${_codegen_flags_file}" EXTRA -DNDEBUG)

set(_codegen_script "${PROJECT_SOURCE_DIR}/cmake/codegen_check.cmake")
function(rotkit_codegen_check name source opt compare expect)
  add_test(NAME ${name}
    COMMAND "${CMAKE_COMMAND}" "-DFLAGS_FILE=${_codegen_flags_file}"
            "-DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/${source}"
            "-DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/${name}.s"
            "-DOPT=${opt}" "-DCOMPARE=${compare}" "-DEXPECT=${expect}"
            -P "${_codegen_script}")
  set_tests_properties(${name} PROPERTIES LABELS codegen)
endfunction()

foreach(opt O1 O2 O3 Os)
  rotkit_codegen_check(codegen.frames.${opt} frames_codegen.cpp -${opt} arithmetic same)
endforeach()
rotkit_codegen_check(codegen.negative_control codegen_negative_control.cpp -O2 exact different)
rotkit_codegen_check(codegen.negative_control.arithmetic codegen_negative_control_arithmetic.cpp -O2 arithmetic different)
