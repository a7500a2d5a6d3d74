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

# rotkit needs no flag and imposes none: the target, installed or as a subproject, carries no
# compile option and no definition, so the consumer's own code keeps its floating-point
# behaviour (e.g. the contraction its own flags choose).
foreach(_property INTERFACE_COMPILE_OPTIONS INTERFACE_COMPILE_DEFINITIONS INTERFACE_LINK_OPTIONS)
  get_target_property(_value rotkit::rotkit ${_property})
  if(_value)
    message(FATAL_ERROR "rotkit::rotkit carries ${_property}: ${_value} (it must carry none)")
  endif()
endforeach()

add_executable(rotkit_consumer main.cpp)
target_link_libraries(rotkit_consumer PRIVATE rotkit::rotkit)
