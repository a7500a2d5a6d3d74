# Benchmarks: every benchmarks/<stem>.cpp is an executable rotkit_bench_<stem> (Google Benchmark,
# Debian's libbenchmark-dev). They are benchmarks, not tests: nothing here is registered with
# CTest. Build and run: cmake --workflow --preset bench (see benchmarks/README.md).
find_package(benchmark REQUIRED)
find_package(Eigen3 3.4 QUIET NO_MODULE)
find_package(glm QUIET)

file(GLOB ROTKIT_BENCH_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
foreach(source IN LISTS ROTKIT_BENCH_SOURCES)
  get_filename_component(stem "${source}" NAME_WE)
  add_executable(rotkit_bench_${stem} "${source}")
  target_link_libraries(rotkit_bench_${stem} PRIVATE rotkit::rotkit rotkit_warnings benchmark::benchmark)
  if(TARGET Eigen3::Eigen)
    target_link_libraries(rotkit_bench_${stem} PRIVATE Eigen3::Eigen)
    target_compile_definitions(rotkit_bench_${stem} PRIVATE ROTKIT_HAVE_EIGEN)
  endif()
  if(TARGET glm::glm)
    target_link_libraries(rotkit_bench_${stem} PRIVATE glm::glm)
    target_compile_definitions(rotkit_bench_${stem} PRIVATE ROTKIT_HAVE_GLM)
  endif()
endforeach()
