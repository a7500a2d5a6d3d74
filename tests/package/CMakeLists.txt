# A consumer of rotkit, built by the package.* tests (tests/CMakeLists.txt):
#   -DROTKIT_CONSUME=find_package      with CMAKE_PREFIX_PATH at an install
#   -DROTKIT_CONSUME=add_subdirectory  with ROTKIT_SOURCE_DIR at the sources
#   -DROTKIT_CONSUME=FetchContent      with ROTKIT_SOURCE_DIR at the sources
# and ROTKIT_EXPECTED_VERSION, the version of the rotkit build that runs the test (its
# project(VERSION)): the consumer checks that the package (find_package's version file) and the
# header (<rotkit/version.hpp>, in main.cpp) both say that version.
# It asks for CMake 3.16 and sets every policy to 3.16's behaviour, the oldest CMake rotkit
# supports for consumers (README.md, "Using it").
# covers: REQ-API-16, REQ-PKG-1, REQ-PKG-4
cmake_minimum_required(VERSION 3.16)
cmake_policy(VERSION 3.16)
project(rotkit_consumer LANGUAGES CXX)

set(ROTKIT_CONSUME "find_package" CACHE STRING "find_package, add_subdirectory or FetchContent")
set(ROTKIT_EXPECTED_VERSION "" CACHE STRING "the version rotkit must report")
if(NOT ROTKIT_EXPECTED_VERSION MATCHES "^[0-9]+[.][0-9]+[.][0-9]+$")
  message(FATAL_ERROR "ROTKIT_EXPECTED_VERSION must be MAJOR.MINOR.PATCH, not '${ROTKIT_EXPECTED_VERSION}'")
endif()

if(ROTKIT_CONSUME STREQUAL "find_package")
  # EXACT: the installed rotkitConfigVersion.cmake must say the expected version.
  find_package(rotkit ${ROTKIT_EXPECTED_VERSION} EXACT REQUIRED CONFIG)
  if(NOT rotkit_VERSION VERSION_EQUAL ROTKIT_EXPECTED_VERSION)
    message(FATAL_ERROR "the installed rotkit says version ${rotkit_VERSION}, not ${ROTKIT_EXPECTED_VERSION}")
  endif()
elseif(ROTKIT_CONSUME MATCHES "^(add_subdirectory|FetchContent)$")
  if(ROTKIT_CONSUME STREQUAL "add_subdirectory")
    add_subdirectory("${ROTKIT_SOURCE_DIR}" rotkit)
  else()
    # The sources are already on disk: SOURCE_DIR alone, so nothing is downloaded. A project that
    # downloads rotkit names a GIT_REPOSITORY or URL instead; the rest is the same.
    include(FetchContent)
    FetchContent_Declare(rotkit SOURCE_DIR "${ROTKIT_SOURCE_DIR}")
    FetchContent_MakeAvailable(rotkit)
  endif()
  # As a subproject rotkit must not drag in its tests, examples or install rules.
  if(TARGET rotkit_tests OR TARGET rotkit_warnings OR ROTKIT_INSTALL)
    message(FATAL_ERROR "rotkit built its own tests/install rules as a subproject")
  endif()
else()
  message(FATAL_ERROR
    "ROTKIT_CONSUME must be find_package, add_subdirectory or FetchContent, not '${ROTKIT_CONSUME}'")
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
target_compile_definitions(rotkit_consumer PRIVATE "ROTKIT_EXPECTED_VERSION=\"${ROTKIT_EXPECTED_VERSION}\"")
