# Every examples/<stem>.cpp is an executable rotkit_<stem>.
file(GLOB ROTKIT_EXAMPLE_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")

foreach(source IN LISTS ROTKIT_EXAMPLE_SOURCES)
  get_filename_component(stem "${source}" NAME_WE)
  add_executable(rotkit_${stem} "${source}")
  target_link_libraries(rotkit_${stem} PRIVATE rotkit::rotkit rotkit_warnings)
  if(ROTKIT_FIRMWARE_FLAGS AND CMAKE_CXX_COMPILER_ID MATCHES "^(GNU|Clang|AppleClang)$")
    target_compile_options(rotkit_${stem} PRIVATE ${ROTKIT_FIRMWARE_COMPILE_FLAGS})
  endif()
endforeach()

# The demo must run, with its default angle and with one given in degrees.
if(TARGET rotkit_demo)
  add_test(NAME example.demo COMMAND rotkit_demo)
  add_test(NAME example.demo.angle COMMAND rotkit_demo 45)
  add_test(NAME example.demo.radians COMMAND rotkit_demo 1.2rad)
  add_test(NAME example.demo.bad_input COMMAND rotkit_demo abc)
  set_tests_properties(example.demo.bad_input PROPERTIES WILL_FAIL TRUE)
  set_tests_properties(example.demo example.demo.angle example.demo.radians example.demo.bad_input PROPERTIES LABELS example)
endif()

# The frames walk-through (sensor -> body -> world) must run too.
if(TARGET rotkit_frames)
  add_test(NAME example.frames COMMAND rotkit_frames)
  set_tests_properties(example.frames PROPERTIES LABELS example)
endif()
