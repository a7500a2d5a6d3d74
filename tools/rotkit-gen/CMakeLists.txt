# rotkit-gen: the table generator (a host tool; see docs/embedded.md, "Generator (rotkit-gen)").
# The parser is a library of its own so that a fuzz target can link it without main().
add_library(rotkit_gen_options STATIC options.cpp)
target_include_directories(rotkit_gen_options PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(rotkit_gen_options PUBLIC rotkit::rotkit PRIVATE rotkit_warnings)

add_executable(rotkit-gen main.cpp generate.cpp)
target_link_libraries(rotkit-gen PRIVATE rotkit_gen_options rotkit::rotkit rotkit_warnings)
target_compile_definitions(rotkit-gen PRIVATE ROTKIT_GEN_VERSION="${PROJECT_VERSION}")

if(ROTKIT_BUILD_TESTS)
  add_subdirectory(tests)
endif()
