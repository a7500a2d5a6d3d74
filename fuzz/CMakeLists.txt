# libFuzzer targets (docs/static-analysis.md, "Fuzzing"). Built only with
# -DROTKIT_BUILD_FUZZERS=ON and Clang (libFuzzer is Clang's; Debian: clang-19 and
# libclang-rt-19-dev). Preset: `cmake --preset fuzz && cmake --build --preset fuzz`;
# runs: tools/fuzz.sh smoke | long [SECONDS].
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "ROTKIT_BUILD_FUZZERS needs Clang (libFuzzer); ${CMAKE_CXX_COMPILER_ID} "
    "found: fuzz targets not built (use the fuzz preset, clang++-19)")
  return()
endif()

# The math target compares against MPFR, through the tests' oracle (tests/mpfr_oracle.hpp).
find_path(ROTKIT_MPFR_INCLUDE_DIR mpfr.h)
find_library(ROTKIT_MPFR_LIBRARY mpfr)
find_library(ROTKIT_GMP_LIBRARY gmp)
if(NOT ROTKIT_MPFR_INCLUDE_DIR OR NOT ROTKIT_MPFR_LIBRARY OR NOT ROTKIT_GMP_LIBRARY)
  message(FATAL_ERROR "rotkit fuzz targets need MPFR and GMP: install libmpfr-dev and libgmp-dev")
endif()

# libFuzzer plus ASan and UBSan; every UBSan report aborts (a finding, not a log line).
# float-divide-by-zero is not in Clang's "undefined" group; the sanitize preset adds it too.
set(ROTKIT_FUZZ_FLAGS
  -fsanitize=fuzzer,address,undefined,float-divide-by-zero
  -fno-sanitize-recover=all -fno-omit-frame-pointer)

set(ROTKIT_FUZZ_TARGETS "")
# rotkit_add_fuzzer(<short> [libs...]): executable rotkit_fuzz_<short> from <short>.cpp, seed
# corpus corpus/<short>/.
function(rotkit_add_fuzzer short)
  set(name rotkit_fuzz_${short})
  add_executable(${name} ${short}.cpp)
  target_link_libraries(${name} PRIVATE rotkit::rotkit rotkit_warnings ${ARGN})
  target_include_directories(${name} PRIVATE "${CMAKE_CURRENT_SOURCE_DIR}")
  target_compile_options(${name} PRIVATE ${ROTKIT_FUZZ_FLAGS})
  target_link_options(${name} PRIVATE ${ROTKIT_FUZZ_FLAGS})
  # The seed corpus, each file run once (no mutation, nothing written): a regression test.
  file(GLOB _seeds CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${short}/*")
  if(_seeds)
    add_test(NAME fuzz.${short}.corpus COMMAND ${name} -runs=0 ${_seeds})
    set_tests_properties(fuzz.${short}.corpus PROPERTIES LABELS fuzz)
  endif()
  set(ROTKIT_FUZZ_TARGETS ${ROTKIT_FUZZ_TARGETS} ${name} PARENT_SCOPE)
endfunction()

rotkit_add_fuzzer(math ${ROTKIT_MPFR_LIBRARY} ${ROTKIT_GMP_LIBRARY})
target_include_directories(rotkit_fuzz_math SYSTEM PRIVATE "${ROTKIT_MPFR_INCLUDE_DIR}")
target_include_directories(rotkit_fuzz_math PRIVATE "${PROJECT_SOURCE_DIR}/tests")

rotkit_add_fuzzer(try_construct ${ROTKIT_MPFR_LIBRARY} ${ROTKIT_GMP_LIBRARY})
target_include_directories(rotkit_fuzz_try_construct SYSTEM PRIVATE "${ROTKIT_MPFR_INCLUDE_DIR}")
target_include_directories(rotkit_fuzz_try_construct PRIVATE "${PROJECT_SOURCE_DIR}/tests")

# Output oracles for rotation_cast: poison in -> poison out, valid in -> the same rotation out,
# round trips (libm in double as the oracle; no MPFR needed).
rotkit_add_fuzzer(cast_oracle)
target_compile_options(rotkit_fuzz_cast_oracle PRIVATE -ffp-exception-behavior=maytrap)

rotkit_add_fuzzer(literal ${ROTKIT_MPFR_LIBRARY} ${ROTKIT_GMP_LIBRARY})
target_include_directories(rotkit_fuzz_literal SYSTEM PRIVATE "${ROTKIT_MPFR_INCLUDE_DIR}")
target_include_directories(rotkit_fuzz_literal PRIVATE "${PROJECT_SOURCE_DIR}/tests")

# rotkit-gen's argument parser, compiled into the target (with the fuzzer's instrumentation)
# when the generator's sources are in the tree.
set(_gen_dir "${PROJECT_SOURCE_DIR}/tools/rotkit-gen")
if(EXISTS "${_gen_dir}/options.hpp" AND EXISTS "${_gen_dir}/options.cpp")
  rotkit_add_fuzzer(gen_options)
  target_sources(rotkit_fuzz_gen_options PRIVATE "${_gen_dir}/options.cpp")
  target_include_directories(rotkit_fuzz_gen_options PRIVATE "${_gen_dir}")
else()
  message(STATUS "fuzz: tools/rotkit-gen/options.hpp not found, rotkit_fuzz_gen_options not built")
endif()
