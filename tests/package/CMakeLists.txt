# A consumer of rotkit, built by the package.* tests (tests/CMakeLists.txt):
#   -DROTKIT_CONSUME=find_package      with CMAKE_PREFIX_PATH at an install
#   -DROTKIT_CONSUME=add_subdirectory  with ROTKIT_SOURCE_DIR at the sources
# covers: REQ-API-16
cmake_minimum_required(VERSION 3.25)
project(rotkit_consumer LANGUAGES CXX)

set(ROTKIT_CONSUME "find_package" CACHE STRING "find_package or add_subdirectory")
if(ROTKIT_CONSUME STREQUAL "find_package")
  find_package(rotkit 0.1 REQUIRED CONFIG)
elseif(ROTKIT_CONSUME STREQUAL "add_subdirectory")
  add_subdirectory("${ROTKIT_SOURCE_DIR}" rotkit)
  # As a subproject rotkit must not drag in its tests, examples or install rules.
  if(TARGET rotkit_tests OR TARGET rotkit_warnings OR ROTKIT_INSTALL)
    message(FATAL_ERROR "rotkit built its own tests/install rules as a subproject")
  endif()
else()
  message(FATAL_ERROR "ROTKIT_CONSUME must be find_package or add_subdirectory, not '${ROTKIT_CONSUME}'")
endif()

# Bit-identity between compile time and run time depends on this usage
# requirement reaching consumers, through the export as well.
option(ROTKIT_EXPECT_NO_FP_CONTRACT "rotkit::rotkit must carry -ffp-contract=off" ON)
get_target_property(_options rotkit::rotkit INTERFACE_COMPILE_OPTIONS)
if(ROTKIT_EXPECT_NO_FP_CONTRACT AND NOT _options MATCHES "-ffp-contract=off")
  message(FATAL_ERROR "rotkit::rotkit does not carry -ffp-contract=off: ${_options}")
endif()
# ... and the definition that tells config.hpp the flag is there (required on FMA targets).
get_target_property(_definitions rotkit::rotkit INTERFACE_COMPILE_DEFINITIONS)
if(ROTKIT_EXPECT_NO_FP_CONTRACT AND NOT _definitions MATCHES "ROTKIT_FP_CONTRACT_OFF")
  message(FATAL_ERROR "rotkit::rotkit does not carry ROTKIT_FP_CONTRACT_OFF: ${_definitions}")
endif()

add_executable(rotkit_consumer main.cpp)
target_link_libraries(rotkit_consumer PRIVATE rotkit::rotkit)
