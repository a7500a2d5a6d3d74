# Object checks on the host build (GCC and Clang, every preset): rotkit tables declared
# `inline constexpr` / `static constexpr` at namespace scope are constant-initialised, i.e. they
# land in .rodata and the object has no .init_array entry and no _GLOBAL__sub_I_ initialiser.
# The objects are compiled with the project's flags (rotkit_warnings, the firmware flags);
# object_check.cmake inspects them with the toolchain's objdump. The Cortex-M4F build
# (firmware/CMakeLists.txt) runs the same script on its objects and image.
#
#   objects.host.tables            table_probe.cpp: rodata + no_init must hold
#   objects.host.negative_control  dynamic_init_control.cpp: both checks must report it
#
# Registered from tests/CMakeLists.txt with add_subdirectory(objects).
# covers: REQ-FW-2, REQ-FW-6

if(NOT CMAKE_OBJDUMP)
  message(WARNING "tests/objects: no objdump found (CMAKE_OBJDUMP); object checks skipped")
  return()
endif()

set(_object_check "${CMAKE_CURRENT_SOURCE_DIR}/object_check.cmake")

add_library(rotkit_objects_probe OBJECT table_probe.cpp)
add_library(rotkit_objects_dynamic_control OBJECT dynamic_init_control.cpp)
foreach(t rotkit_objects_probe rotkit_objects_dynamic_control)
  target_link_libraries(${t} PRIVATE rotkit::rotkit rotkit_warnings)
  if(ROTKIT_FIRMWARE_FLAGS)
    target_compile_options(${t} PRIVATE ${ROTKIT_FIRMWARE_COMPILE_FLAGS})
  endif()
endforeach()

add_test(NAME objects.host.tables
  COMMAND "${CMAKE_COMMAND}" "-DOBJDUMP=${CMAKE_OBJDUMP}" "-DFILE=$<TARGET_OBJECTS:rotkit_objects_probe>"
          "-DCHECKS=rodata$<SEMICOLON>no_init" "-DSYMBOLS=probe_"
          -P "${_object_check}")
add_test(NAME objects.host.negative_control
  COMMAND "${CMAKE_COMMAND}" "-DOBJDUMP=${CMAKE_OBJDUMP}" "-DFILE=$<TARGET_OBJECTS:rotkit_objects_dynamic_control>"
          "-DCHECKS=rodata$<SEMICOLON>no_init" "-DSYMBOLS=dynamic_table" -DEXPECT=fail
          "-DREQUIRE=in \\.bss, not \\.rodata$<SEMICOLON>_GLOBAL__sub_I_"
          -P "${_object_check}")
set_tests_properties(objects.host.tables objects.host.negative_control PROPERTIES LABELS objects)
