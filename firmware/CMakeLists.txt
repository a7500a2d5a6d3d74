# The Cortex-M4F target: a bit-for-bit test suite run under QEMU (mps2-an386) and object checks
# on the cross-compiled objects and image. Configure with the toolchain file
# cmake/toolchains/arm-none-eabi-cortex-m4f.cmake, normally through the preset:
#
#   cmake --workflow --preset cortex-m4
#
# (the preset sets ROTKIT_BUILD_FIRMWARE=ON and turns the host tests off). Pieces:
#
#   rotkit_fw_expected      HOST program (built with ROTKIT_HOST_CXX, default g++) writing
#                           expected.hpp: the host compiler's constant evaluation of every case of
#                           cases.hpp (it first checks that host run time gives the same bits)
#   rotkit_fw_suite.elf     the suite (suite.cpp): target run time and cross-compiler constant
#                           evaluation, each compared word for word with expected.hpp
#   rotkit_fw_suite_Os.elf  the same image built with -Os
#   rotkit_fw_suite_negative.elf  one injected mismatch: must be reported, status 1
#
# CTest tests (label firmware):
#   fw.qemu.suite, fw.qemu.suite_Os        status 0 and "0 mismatches"
#   fw.qemu.negative_control               status 1 and exactly "1 mismatch"
#   fw.objects.float_path[_Os]             float_path.cpp's object: tables in .rodata, no
#                                          initialiser, no soft-double helper, no libm
#   fw.objects.image[_Os]                  the linked image: rotkit tables in .rodata below 4 MiB
#                                          (flash), empty .init_array/.ctors, no libm at all
#   fw.objects.negative_control            negative_control.cpp (double + libm): float_only must
#                                          report a soft-double helper and a libm function
#   fw.objects.dynamic_init_control        a dynamically initialised table: rodata and no_init
#                                          must both report it
#
# Not in the default build: `cmake --build <dir> --target rotkit_fw_code_size` prints the code
# size table of docs/embedded.md.

if(NOT CMAKE_CROSSCOMPILING OR NOT CMAKE_SYSTEM_PROCESSOR STREQUAL "arm" OR NOT CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  message(FATAL_ERROR "firmware/: needs the arm-none-eabi cross compiler; configure with "
    "-DCMAKE_TOOLCHAIN_FILE=cmake/toolchains/arm-none-eabi-cortex-m4f.cmake (preset cortex-m4)")
endif()
if(NOT DEFINED CMAKE_CXX_STANDARD)
  set(CMAKE_CXX_STANDARD 17)
endif()
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)

set(ROTKIT_HOST_CXX g++ CACHE STRING "Host C++ compiler for rotkit_fw_expected (the expected bit patterns)")
find_program(ROTKIT_HOST_CXX_PATH NAMES ${ROTKIT_HOST_CXX} NO_CMAKE_FIND_ROOT_PATH REQUIRED)
find_program(ROTKIT_QEMU_ARM qemu-system-arm REQUIRED)
find_program(ROTKIT_TIMEOUT timeout REQUIRED)
foreach(tool CMAKE_OBJDUMP CMAKE_NM CMAKE_SIZE)
  if(NOT ${tool})
    message(FATAL_ERROR "firmware/: ${tool} not found (binutils-arm-none-eabi)")
  endif()
endforeach()

# The project's warning flags (set by the top-level CMakeLists.txt).
set(ROTKIT_FW_WARNINGS ${ROTKIT_WARNING_FLAGS})
set(_src "${CMAKE_CURRENT_SOURCE_DIR}")
set(_gen "${CMAKE_CURRENT_BINARY_DIR}/generated")
set(_rotkit_include "${_src}/../include")
get_filename_component(_rotkit_include "${_rotkit_include}" ABSOLUTE)
set(_object_check "${_src}/../tests/objects/object_check.cmake")

# ---- host side: the expected bit patterns ----
# A plain custom command, not a target of this (cross) build: the host compiler is invoked
# directly, with the project's warnings and no floating-point flag (rotkit needs none), and
# writes a depfile so that a change to any rotkit header rebuilds it.
set(_host_exe "${CMAKE_CURRENT_BINARY_DIR}/rotkit_fw_expected")
add_custom_command(OUTPUT "${_host_exe}"
  COMMAND "${ROTKIT_HOST_CXX_PATH}" -std=c++${CMAKE_CXX_STANDARD} -O2 ${ROTKIT_FW_WARNINGS}
          "-I${_rotkit_include}" "-I${_src}" -MD -MT "${_host_exe}" -MF "${_host_exe}.d"
          -o "${_host_exe}" "${_src}/gen_expected.cpp"
  DEPENDS "${_src}/gen_expected.cpp" "${_src}/cases.hpp"
  DEPFILE "${_host_exe}.d"
  COMMENT "Building the host program rotkit_fw_expected (${ROTKIT_HOST_CXX})"
  VERBATIM)
add_custom_command(OUTPUT "${_gen}/expected.hpp"
  COMMAND "${CMAKE_COMMAND}" -E make_directory "${_gen}"
  COMMAND "${_host_exe}" "${_gen}/expected.hpp"
  DEPENDS "${_host_exe}"
  COMMENT "Writing the host's expected bit patterns (expected.hpp)"
  VERBATIM)
add_custom_target(rotkit_fw_expected_header DEPENDS "${_gen}/expected.hpp")

# ---- target side ----
function(rotkit_fw_object_library name)
  cmake_parse_arguments(PARSE_ARGV 1 arg "" "" "SOURCES;OPTIONS")
  add_library(${name} OBJECT ${arg_SOURCES})
  target_link_libraries(${name} PRIVATE rotkit)  # the include path: rotkit adds no flag
  # -ffp-contract=fast: the target code is compiled with contraction explicitly on (GCC's default
  # for the M4F, whose VFMA.F32 fuses float a*b+c), so the suite shows that rotkit's results do
  # not depend on it (include/rotkit/detail/fence.hpp).
  target_compile_options(${name} PRIVATE ${ROTKIT_FW_WARNINGS} -ffp-contract=fast ${arg_OPTIONS})
  target_include_directories(${name} PRIVATE "${_src}" "${_gen}")
  add_dependencies(${name} rotkit_fw_expected_header)
endfunction()

# -Os after the build type's -O flags: the last -O wins.
rotkit_fw_object_library(rotkit_fw_startup SOURCES startup.cpp)
rotkit_fw_object_library(rotkit_fw_suite_objects SOURCES suite.cpp)
rotkit_fw_object_library(rotkit_fw_suite_objects_Os SOURCES suite.cpp OPTIONS -Os)
rotkit_fw_object_library(rotkit_fw_float_path SOURCES float_path.cpp)
rotkit_fw_object_library(rotkit_fw_float_path_Os SOURCES float_path.cpp OPTIONS -Os)
rotkit_fw_object_library(rotkit_fw_inject_off SOURCES inject_off.cpp)
rotkit_fw_object_library(rotkit_fw_inject_on SOURCES inject_on.cpp)
rotkit_fw_object_library(rotkit_fw_negative_control SOURCES negative_control.cpp)
rotkit_fw_object_library(rotkit_fw_dynamic_init_control SOURCES "${_src}/../tests/objects/dynamic_init_control.cpp")

set(_ld "${_src}/mps2-an386.ld")
function(rotkit_fw_image name)
  add_executable(${name})
  foreach(lib IN LISTS ARGN)
    target_sources(${name} PRIVATE $<TARGET_OBJECTS:${lib}>)
  endforeach()
  set_target_properties(${name} PROPERTIES SUFFIX ".elf" LINK_DEPENDS "${_ld}")
  # rdimon: newlib's semihosting syscalls (write, _exit with status); -nostartfiles: the
  # startup code is ours (startup.cpp), not rdimon-crt0's.
  target_link_options(${name} PRIVATE --specs=rdimon.specs -nostartfiles "-T${_ld}"
                      "-Wl,-Map=${CMAKE_CURRENT_BINARY_DIR}/${name}.map")
endfunction()
rotkit_fw_image(rotkit_fw_suite rotkit_fw_startup rotkit_fw_suite_objects rotkit_fw_float_path rotkit_fw_inject_off)
rotkit_fw_image(rotkit_fw_suite_Os rotkit_fw_startup rotkit_fw_suite_objects_Os rotkit_fw_float_path_Os rotkit_fw_inject_off)
rotkit_fw_image(rotkit_fw_suite_negative rotkit_fw_startup rotkit_fw_suite_objects rotkit_fw_float_path rotkit_fw_inject_on)

# ---- tests ----
set(_run_qemu "${CMAKE_COMMAND}" "-DQEMU=${ROTKIT_QEMU_ARM}" "-DTIMEOUT=${ROTKIT_TIMEOUT}")
add_test(NAME fw.qemu.suite
  COMMAND ${_run_qemu} "-DELF=$<TARGET_FILE:rotkit_fw_suite>" -DEXPECT_STATUS=0
          "-DEXPECT_REGEX=\nsummary: [^\n]*: 0 mismatches\n" -P "${_src}/run_qemu.cmake")
add_test(NAME fw.qemu.suite_Os
  COMMAND ${_run_qemu} "-DELF=$<TARGET_FILE:rotkit_fw_suite_Os>" -DEXPECT_STATUS=0
          "-DEXPECT_REGEX=\nsummary: [^\n]*: 0 mismatches\n" -P "${_src}/run_qemu.cmake")
add_test(NAME fw.qemu.negative_control
  COMMAND ${_run_qemu} "-DELF=$<TARGET_FILE:rotkit_fw_suite_negative>" -DEXPECT_STATUS=1
          "-DEXPECT_REGEX=MISMATCH run time trig_rad_f word 12:.*\nsummary: [^\n]*: 1 mismatch\n" -P "${_src}/run_qemu.cmake")

set(_check "${CMAKE_COMMAND}" "-DOBJDUMP=${CMAKE_OBJDUMP}")
# Tables of the suite image: cases.hpp's and float_path.cpp's rotkit tables, the cross
# compiler's constant evaluations (cross_family, cross_table: 15 + 7) and the host's
# (rotkit_fw::expected::family_N, table_N: 15 + 7); 49 objects in all.
set(_table_symbols "rotkit_fw.*(sin_f256|rot_q15_256|rot_q31_256|float_path_|expected)|cross_family|cross_table")
foreach(variant "" _Os)
  add_test(NAME fw.objects.float_path${variant}
    COMMAND ${_check} "-DFILE=$<TARGET_OBJECTS:rotkit_fw_float_path${variant}>"
            "-DCHECKS=rodata$<SEMICOLON>no_init$<SEMICOLON>float_only" "-DSYMBOLS=float_path_"
            -P "${_object_check}")
  add_test(NAME fw.objects.image${variant}
    COMMAND ${_check} "-DFILE=$<TARGET_FILE:rotkit_fw_suite${variant}>"
            "-DCHECKS=rodata$<SEMICOLON>no_init$<SEMICOLON>no_libm" "-DSYMBOLS=${_table_symbols}"
            -DFLASH_END=0x400000 -DMIN_COUNT=49 -P "${_object_check}")
endforeach()
add_test(NAME fw.objects.negative_control
  COMMAND ${_check} "-DFILE=$<TARGET_OBJECTS:rotkit_fw_negative_control>" -DCHECKS=float_only -DEXPECT=fail
          "-DREQUIRE=soft-double helper __aeabi_d$<SEMICOLON>libm function sin "
          -P "${_object_check}")
add_test(NAME fw.objects.dynamic_init_control
  COMMAND ${_check} "-DFILE=$<TARGET_OBJECTS:rotkit_fw_dynamic_init_control>"
          "-DCHECKS=rodata$<SEMICOLON>no_init" "-DSYMBOLS=dynamic_table" -DEXPECT=fail
          "-DREQUIRE=not \\.rodata$<SEMICOLON>_GLOBAL__sub_I_" -P "${_object_check}")

# The flag matrix on the Cortex-M4F (tools/flag_matrix.sh, REQ-FW-9): tests/flag_matrix/matrix.cpp
# cross-compiled with the option sets of the CI subset, run under QEMU.
set(_fm_script "${_src}/../tools/flag_matrix.sh")
execute_process(COMMAND "${_fm_script}" names ci m4f
                OUTPUT_VARIABLE _fm_names OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
string(REPLACE "\n" ";" _fm_names "${_fm_names}")
foreach(_fm_name IN LISTS _fm_names)
  add_test(NAME fw.flag_matrix.${_fm_name} COMMAND "${_fm_script}" run ${_fm_name})
  set_tests_properties(fw.flag_matrix.${_fm_name} PROPERTIES
    ENVIRONMENT "ROTKIT_FLAG_MATRIX_DIR=${CMAKE_CURRENT_BINARY_DIR}/flag_matrix"
    PASS_REGULAR_EXPRESSION "flag-matrix: [0-9]+ results compared"
    FAIL_REGULAR_EXPRESSION "BUILD FAILED|[(]exit [1-9]")
endforeach()

get_property(_fw_tests DIRECTORY PROPERTY TESTS)
set_tests_properties(${_fw_tests} PROPERTIES LABELS firmware)

# ---- code size (docs/embedded.md), on demand ----
separate_arguments(_size_flags UNIX_COMMAND "${CMAKE_CXX_FLAGS}")
list(APPEND _size_flags -std=c++${CMAKE_CXX_STANDARD} ${ROTKIT_FW_WARNINGS} -DNDEBUG "-I${_rotkit_include}")
list(JOIN _size_flags "|" _size_flags)  # one argument; code_size.cmake splits it again
add_custom_target(rotkit_fw_code_size
  COMMAND "${CMAKE_COMMAND}" "-DCXX=${CMAKE_CXX_COMPILER}" "-DSIZE=${CMAKE_SIZE}" "-DNM=${CMAKE_NM}"
          "-DFLAGS=${_size_flags}" "-DSOURCE=${_src}/code_size.cpp"
          "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/code_size" -P "${_src}/code_size.cmake"
  COMMENT "Cortex-M4F code size of rotkit operations"
  VERBATIM)
