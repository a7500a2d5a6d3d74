# rotkit_write_flags_file(<output> [BUILD_TYPE_FLAGS] [EXTRA <flag>...])
#
# Writes a CMake script to <output> that sets, for scripts run by CTest
# (compile_check.cmake, codegen_check.cmake, object checks):
#   ROTKIT_CXX         the project's C++ compiler
#   ROTKIT_CXX_FAMILY  gcc or clang
#   ROTKIT_CXX_FLAGS   the flags a user of rotkit would compile with: CMAKE_CXX_FLAGS, the
#                      standard, the project warnings, -fno-exceptions -fno-rtti (always:
#                      firmware users build that way), rotkit's include directory (rotkit
#                      adds no flag of its own), then EXTRA.
# BUILD_TYPE_FLAGS adds the build type's flags (CMAKE_CXX_FLAGS_<CONFIG>, so NDEBUG and the
# optimisation level match the build); without it the caller chooses them (e.g. per test).
# One function, so that every script-driven test sees the same flags as the targets.
function(rotkit_write_flags_file output)
  cmake_parse_arguments(arg "BUILD_TYPE_FLAGS" "" "EXTRA" ${ARGN})
  set(_cxx_flags "${CMAKE_CXX_FLAGS}")
  if(arg_BUILD_TYPE_FLAGS)
    string(TOUPPER "${CMAKE_BUILD_TYPE}" _config)
    string(APPEND _cxx_flags " ${CMAKE_CXX_FLAGS_${_config}}")
  endif()
  separate_arguments(_base UNIX_COMMAND "${_cxx_flags}")
  set(_flags
    ${_base}
    ${CMAKE_CXX${CMAKE_CXX_STANDARD}_STANDARD_COMPILE_OPTION}
    ${ROTKIT_WARNING_FLAGS}
    ${ROTKIT_FIRMWARE_COMPILE_FLAGS}
    "-I${PROJECT_SOURCE_DIR}/include")
  list(APPEND _flags ${arg_EXTRA})
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    set(_family gcc)
  else()
    set(_family clang)
  endif()
  file(CONFIGURE OUTPUT "${output}" CONTENT [==[
set(ROTKIT_CXX [=[@CMAKE_CXX_COMPILER@]=])
set(ROTKIT_CXX_FAMILY @_family@)
set(ROTKIT_CXX_FLAGS [=[@_flags@]=])
]==] @ONLY)
endfunction()
