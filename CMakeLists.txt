# Consuming rotkit (add_subdirectory, FetchContent, find_package of an install) needs CMake 3.16:
# everything outside the development block below exists there. Development (tests, examples,
# tools, presets) needs 3.25, required in that block.
cmake_minimum_required(VERSION 3.16...3.25)

# The version has one source of truth, include/rotkit/version.hpp: its ROTKIT_VERSION_MAJOR,
# _MINOR and _PATCH lines are read here for project(VERSION), from which rotkitConfigVersion.cmake
# and rotkit.pc take theirs.
file(STRINGS "${CMAKE_CURRENT_LIST_DIR}/include/rotkit/version.hpp" _rotkit_version_lines
  REGEX "^#define[ \t]+ROTKIT_VERSION_(MAJOR|MINOR|PATCH)[ \t]+[0-9]+[ \t]*$")
set(_rotkit_version "")
foreach(_rotkit_part MAJOR MINOR PATCH)
  if(NOT _rotkit_version_lines MATCHES "ROTKIT_VERSION_${_rotkit_part}[ \t]+([0-9]+)")
    message(FATAL_ERROR "include/rotkit/version.hpp has no '#define ROTKIT_VERSION_${_rotkit_part} <number>' line")
  endif()
  list(APPEND _rotkit_version "${CMAKE_MATCH_1}")
endforeach()
string(REPLACE ";" "." _rotkit_version "${_rotkit_version}")

project(rotkit VERSION ${_rotkit_version} LANGUAGES CXX)

include(GNUInstallDirs)

# Tests, examples and install rules are only wanted when rotkit is the project being built, not
# when it is pulled in with add_subdirectory or FetchContent. (PROJECT_IS_TOP_LEVEL would say the
# same, but needs CMake 3.21.)
if(CMAKE_SOURCE_DIR STREQUAL PROJECT_SOURCE_DIR)
  set(_rotkit_top_level ON)
else()
  set(_rotkit_top_level OFF)
endif()
option(ROTKIT_BUILD_TESTS "Build rotkit's tests" ${_rotkit_top_level})
option(ROTKIT_BUILD_EXAMPLES "Build rotkit's examples" ${_rotkit_top_level})
option(ROTKIT_INSTALL "Generate rotkit's install rules" ${_rotkit_top_level})
# rotkit-gen, the table generator (tools/rotkit-gen): a host program, built by the demo preset.
option(ROTKIT_BUILD_TOOLS "Build rotkit's command-line tools (rotkit-gen)" ${_rotkit_top_level})
# Benchmarks are built (never run as tests) when asked for; see benchmarks/README.md.
option(ROTKIT_BUILD_BENCHMARKS "Build rotkit's benchmarks (Google Benchmark)" OFF)
# libFuzzer targets (Clang only; fuzz/CMakeLists.txt, tools/fuzz.sh).
option(ROTKIT_BUILD_FUZZERS "Build rotkit's libFuzzer targets (Clang)" OFF)
# The Cortex-M4F suite run under QEMU and its object checks (firmware/; needs the
# arm-none-eabi toolchain file, see the cortex-m4 preset).
option(ROTKIT_BUILD_FIRMWARE "Build rotkit's Cortex-M4F target suite (cross build)" OFF)
# Firmware users build without exceptions and RTTI; this builds the static
# tests and examples that way too (Catch2 itself needs exceptions).
option(ROTKIT_FIRMWARE_FLAGS "Build static tests and examples with -fno-exceptions -fno-rtti" OFF)
# For the Catch2 test executable, e.g. address,undefined (the sanitize preset).
set(ROTKIT_SANITIZE "" CACHE STRING "Sanitizers for rotkit_tests, as a -fsanitize= list")

add_library(rotkit INTERFACE)
add_library(rotkit::rotkit ALIAS rotkit)
target_compile_features(rotkit INTERFACE cxx_std_17)
target_include_directories(rotkit INTERFACE
  $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
# No compile options or definitions in the usage requirements: rotkit needs no flag (its
# products cannot be contracted whatever -ffp-contract says, include/rotkit/detail/fence.hpp), and
# a consumer's own code keeps the floating-point behaviour its own flags give it.

if(ROTKIT_BUILD_TESTS OR ROTKIT_BUILD_EXAMPLES OR ROTKIT_BUILD_BENCHMARKS OR ROTKIT_BUILD_TOOLS
   OR ROTKIT_BUILD_FIRMWARE OR ROTKIT_BUILD_FUZZERS)
  # Development only: the tests, tools and presets use CMake 3.25 (file(CONFIGURE),
  # COMMAND_ERROR_IS_FATAL, workflow presets).
  cmake_minimum_required(VERSION 3.25)
  # The project's own targets follow the standard chosen by the preset
  # (17, 20 or 23), strictly: no GNU extensions.
  if(NOT DEFINED CMAKE_CXX_STANDARD)
    set(CMAKE_CXX_STANDARD 17)
  endif()
  set(CMAKE_CXX_STANDARD_REQUIRED ON)
  set(CMAKE_CXX_EXTENSIONS OFF)

  # Warnings for rotkit's own tests and examples only: they are not part of
  # rotkit's usage requirements, consumers choose their own.
  set(ROTKIT_WARNING_FLAGS
    -Wall -Wextra -Wpedantic -Wconversion -Wsign-conversion -Wshadow
    -Wdouble-promotion -Wold-style-cast -Werror)
  set(ROTKIT_FIRMWARE_COMPILE_FLAGS -fno-exceptions -fno-rtti)
  add_library(rotkit_warnings INTERFACE)
  if(CMAKE_CXX_COMPILER_ID MATCHES "^(GNU|Clang|AppleClang)$")
    target_compile_options(rotkit_warnings INTERFACE ${ROTKIT_WARNING_FLAGS})
  endif()

  # Tests and examples both register CTest tests (the demo preset runs the
  # demo as a test even with ROTKIT_BUILD_TESTS off).
  enable_testing()
endif()

if(ROTKIT_BUILD_TESTS)
  add_subdirectory(static_tests)
  add_subdirectory(tests)
endif()

if(ROTKIT_BUILD_EXAMPLES)
  add_subdirectory(examples)
endif()

if(ROTKIT_BUILD_BENCHMARKS)
  add_subdirectory(benchmarks)
endif()

if(ROTKIT_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()

if(ROTKIT_BUILD_FIRMWARE)
  add_subdirectory(firmware)
endif()

if(ROTKIT_BUILD_TOOLS)
  add_subdirectory(tools/rotkit-gen)
endif()

if(ROTKIT_INSTALL)
  include(CMakePackageConfigHelpers)
  set(ROTKIT_CONFIG_DIR "${CMAKE_INSTALL_DATADIR}/cmake/rotkit") # header-only: not libdir

  install(DIRECTORY include/rotkit DESTINATION "${CMAKE_INSTALL_INCLUDEDIR}")
  install(TARGETS rotkit EXPORT rotkitTargets)
  install(EXPORT rotkitTargets
    NAMESPACE rotkit::
    DESTINATION "${ROTKIT_CONFIG_DIR}")

  configure_package_config_file(cmake/rotkitConfig.cmake.in
    "${PROJECT_BINARY_DIR}/rotkitConfig.cmake"
    INSTALL_DESTINATION "${ROTKIT_CONFIG_DIR}")
  write_basic_package_version_file("${PROJECT_BINARY_DIR}/rotkitConfigVersion.cmake"
    COMPATIBILITY SameMajorVersion
    ARCH_INDEPENDENT)
  install(FILES
    "${PROJECT_BINARY_DIR}/rotkitConfig.cmake"
    "${PROJECT_BINARY_DIR}/rotkitConfigVersion.cmake"
    DESTINATION "${ROTKIT_CONFIG_DIR}")
  # pkg-config: rotkit.pc in ${datadir}/pkgconfig, where Debian puts the .pc files of header-only,
  # architecture-independent libraries (libeigen3-dev, libglm-dev, catch2: /usr/share/pkgconfig).
  # Cflags is -I${includedir} only: rotkit needs no flag. The prefix is found from the file's own
  # place (${pcfiledir}), so the installed tree can be moved or installed with --prefix.
  set(ROTKIT_PKGCONFIG_DIR "${CMAKE_INSTALL_DATADIR}/pkgconfig")
  if(IS_ABSOLUTE "${ROTKIT_PKGCONFIG_DIR}" OR IS_ABSOLUTE "${CMAKE_INSTALL_INCLUDEDIR}")
    set(ROTKIT_PC_PREFIX "${CMAKE_INSTALL_PREFIX}")
    set(ROTKIT_PC_INCLUDEDIR "${CMAKE_INSTALL_FULL_INCLUDEDIR}")
  else()
    file(RELATIVE_PATH _rotkit_pc_up "/${ROTKIT_PKGCONFIG_DIR}" "/")
    string(REGEX REPLACE "/$" "" _rotkit_pc_up "${_rotkit_pc_up}")
    set(ROTKIT_PC_PREFIX "\${pcfiledir}/${_rotkit_pc_up}")
    set(ROTKIT_PC_INCLUDEDIR "\${prefix}/${CMAKE_INSTALL_INCLUDEDIR}")
  endif()
  configure_file(cmake/rotkit.pc.in "${PROJECT_BINARY_DIR}/rotkit.pc" @ONLY)
  install(FILES "${PROJECT_BINARY_DIR}/rotkit.pc" DESTINATION "${ROTKIT_PKGCONFIG_DIR}")
  # The Boost Software License asks that its text travel with every copy.
  install(FILES LICENSE DESTINATION "${CMAKE_INSTALL_DOCDIR}")
endif()
