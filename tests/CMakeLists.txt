# Run-time tests: one Catch2 executable from every tests/*.cpp, each test case
# a CTest test named unit.<test case name>; plus the packaging tests.

# Catch2 v3 provides main() in Catch2::Catch2WithMain. Catch2 v2 (Debian 12's
# catch2 package) is header-only, so tests/main.cpp defines
# CATCH_CONFIG_MAIN; it is compiled for v2 only. Test sources include the
# right header by checking ROTKIT_CATCH2_V3.
find_package(Catch2 3 QUIET)
file(GLOB ROTKIT_TEST_SOURCES CONFIGURE_DEPENDS "${CMAKE_CURRENT_SOURCE_DIR}/*.cpp")
if(Catch2_FOUND)
  list(REMOVE_ITEM ROTKIT_TEST_SOURCES "${CMAKE_CURRENT_SOURCE_DIR}/main.cpp")
  set(ROTKIT_CATCH2_TARGET Catch2::Catch2WithMain)
  set(ROTKIT_CATCH2_DEFINITIONS ROTKIT_CATCH2_V3)
else()
  find_package(Catch2 2 REQUIRED)
  set(ROTKIT_CATCH2_TARGET Catch2::Catch2)
  set(ROTKIT_CATCH2_DEFINITIONS "")
endif()
# Both versions ship Catch.cmake (catch_discover_tests) next to their config.
list(APPEND CMAKE_MODULE_PATH "${Catch2_DIR}")
include(Catch)

# The tests compare against correctly rounded MPFR results.
find_path(ROTKIT_MPFR_INCLUDE_DIR mpfr.h)
find_library(ROTKIT_MPFR_LIBRARY mpfr)
find_library(ROTKIT_GMP_LIBRARY gmp)
if(NOT ROTKIT_MPFR_INCLUDE_DIR OR NOT ROTKIT_MPFR_LIBRARY OR NOT ROTKIT_GMP_LIBRARY)
  message(FATAL_ERROR "rotkit tests need MPFR and GMP (mpfr.h, libmpfr, libgmp): "
    "install the Debian packages libmpfr-dev and libgmp-dev (tools/install-deps.sh), "
    "or configure with -DROTKIT_BUILD_TESTS=OFF.")
endif()

# Eigen 3.4 (Debian's libeigen3-dev) is an independent oracle for the representations.
find_package(Eigen3 3.4 REQUIRED NO_MODULE)

if(ROTKIT_TEST_SOURCES)
  add_executable(rotkit_tests ${ROTKIT_TEST_SOURCES})
  target_link_libraries(rotkit_tests PRIVATE
    rotkit::rotkit rotkit_warnings ${ROTKIT_CATCH2_TARGET} Eigen3::Eigen
    ${ROTKIT_MPFR_LIBRARY} ${ROTKIT_GMP_LIBRARY})
  target_include_directories(rotkit_tests SYSTEM PRIVATE "${ROTKIT_MPFR_INCLUDE_DIR}")
  target_compile_definitions(rotkit_tests PRIVATE ${ROTKIT_CATCH2_DEFINITIONS})
  # The special-value suite reads the floating-point exception flags. Clang's default
  # (-ffp-exception-behavior=ignore) may speculate floating-point operations out of branches and
  # raise flags the source never raises (measured: FE_INVALID from float atan2); maytrap forbids
  # that. It must hold for every translation unit of the executable, not only the one that reads
  # the flags: an inline function or template instantiated in several units is linked once, from
  # any of them (seen: the special-value file alone with maytrap still failed, because the linker
  # kept atan2<float> from another test file). GCC needs nothing: its default -ftrapping-math
  # already forbids such speculation (docs/static-analysis.md).
  if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    target_compile_options(rotkit_tests PRIVATE -ffp-exception-behavior=maytrap)
  endif()

  if(ROTKIT_SANITIZE)
    set(_sanitize "${ROTKIT_SANITIZE}")
    string(REPLACE "," ";" _sanitizers "${ROTKIT_SANITIZE}")
    # "undefined" leaves out floating-point checks (GCC both of these, Clang
    # the first); rotkit's conversions and divisions are where they matter.
    if("undefined" IN_LIST _sanitizers)
      if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
        string(APPEND _sanitize ",float-divide-by-zero,float-cast-overflow")
      elseif(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
        string(APPEND _sanitize ",float-divide-by-zero")
      endif()
    endif()
    set(_sanitize_flags -fsanitize=${_sanitize} -fno-sanitize-recover=all -fno-omit-frame-pointer)
    target_compile_options(rotkit_tests PRIVATE ${_sanitize_flags})
    # GCC's manual advises against -Werror with sanitizers: they cause false
    # positives (e.g. -Wmaybe-uninitialized inside <regex> in Catch2's main).
    # The other presets enforce the warnings on the same sources.
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
      target_compile_options(rotkit_tests PRIVATE -Wno-error)
    endif()
    target_link_options(rotkit_tests PRIVATE ${_sanitize_flags})
  endif()

  # poison_test.cpp instantiates a cast for each of 3,584 pairs of rotation types: minutes of
  # optimisation for one file (g++ -O2 5 min, clang++ -O3 over 10). Its property is the value of
  # each operation, which -O0 computes with the same IEEE operations; the optimised code of the
  # same functions runs in every other test file.
  set_source_files_properties("${CMAKE_CURRENT_SOURCE_DIR}/poison_test.cpp" PROPERTIES COMPILE_OPTIONS "-O0")

  # Runs in declaration order (Catch2's default): results are reproducible.
  # A test case whose name CTest cannot pass back to Catch2 (e.g. one with a ';') would run no
  # test at all and still exit 0: "No test cases matched" makes that a failure.
  catch_discover_tests(rotkit_tests TEST_PREFIX "unit."
    PROPERTIES LABELS unit FAIL_REGULAR_EXPRESSION "No test cases matched")
else()
  message(WARNING "tests/: no *.cpp yet, rotkit_tests not built")
endif()

# Zero-overhead evidence: framed and plain code compile to the same instructions.
add_subdirectory(codegen)

# Object checks: constexpr tables land in .rodata with no run-time initialiser (GCC and Clang).
add_subdirectory(objects)

# The float kernels fuse exact products where the target has FMA (detail::fma_exact_product). On
# x86-64 this executable is built with -mfma, so that its run time takes the fused path, and it
# compares that with constant evaluation (skipped, exit status 77, on a CPU without FMA).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "^(x86_64|AMD64|amd64)$")
  add_executable(rotkit_fma_determinism fma/fma_determinism.cpp)
  target_link_libraries(rotkit_fma_determinism PRIVATE rotkit::rotkit rotkit_warnings)
  target_compile_options(rotkit_fma_determinism PRIVATE -mfma)
  # Not labelled unit: the coverage build (tools/analysis.sh) builds rotkit_tests only.
  add_test(NAME fma.determinism COMMAND rotkit_fma_determinism)
  set_tests_properties(fma.determinism PROPERTIES LABELS fma SKIP_RETURN_CODE 77)
endif()

# The flag matrix (tools/flag_matrix.sh, REQ-FW-9): tests/flag_matrix/matrix.cpp built with other
# flags than this build's, by the script, one CTest test per option set of the CI subset; run in
# the C++17 preset of each compiler (the option sets choose their own -std), not in the
# sanitizer build.
if(CMAKE_CXX_STANDARD EQUAL 17 AND NOT ROTKIT_SANITIZE)
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    set(_fm_family gcc)
  elseif(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    set(_fm_family clang)
  endif()
  if(DEFINED _fm_family)
    set(_fm_script "${PROJECT_SOURCE_DIR}/tools/flag_matrix.sh")
    execute_process(COMMAND "${_fm_script}" names ci ${_fm_family}
                    OUTPUT_VARIABLE _fm_names OUTPUT_STRIP_TRAILING_WHITESPACE COMMAND_ERROR_IS_FATAL ANY)
    string(REPLACE "\n" ";" _fm_names "${_fm_names}")
    foreach(_fm_name IN LISTS _fm_names)
      add_test(NAME flag_matrix.${_fm_name} COMMAND "${_fm_script}" run ${_fm_name})
      set_tests_properties(flag_matrix.${_fm_name} PROPERTIES
        ENVIRONMENT "ROTKIT_FLAG_MATRIX_DIR=${CMAKE_CURRENT_BINARY_DIR}/flag_matrix"
        PASS_REGULAR_EXPRESSION "flag-matrix: [0-9]+ results compared"
        FAIL_REGULAR_EXPRESSION "BUILD FAILED|[(]exit [1-9]"
        LABELS flag_matrix
        # Each test compiles matrix.cpp with its flags first: minutes on a loaded 2-core machine.
        # The timeout only guards against a hang; it is not a time requirement.
        TIMEOUT 1500)
    endforeach()
  endif()
endif()

# The requirements trace (tools/trace.sh): trace.check and its negative controls.
add_subdirectory(trace)

# The documents-as-manuals check (tools/docs_check.sh): docs.check and its controls.
add_subdirectory(docs)

# Packaging: rotkit must be usable by a consumer every way in (README.md, "Using it"). The CMake
# consumer (package/CMakeLists.txt) asks for CMake 3.16 with 3.16's policies; every consumer
# checks that the package metadata and <rotkit/version.hpp> say this build's version.
set(_consumer_args
  --build-generator "${CMAKE_GENERATOR}"
  --build-makeprogram "${CMAKE_MAKE_PROGRAM}"
  --build-options
    "-DCMAKE_CXX_COMPILER=${CMAKE_CXX_COMPILER}"
    "-DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE}"
    "-DCMAKE_CXX_STANDARD=${CMAKE_CXX_STANDARD}"
    "-DROTKIT_EXPECTED_VERSION=${PROJECT_VERSION}")
set(_consumer_src "${CMAKE_CURRENT_SOURCE_DIR}/package")
set(_consumer_bin "${CMAKE_CURRENT_BINARY_DIR}/package")
set(_prefix "${_consumer_bin}/prefix")

# (b) find_package against an installed tree, made by (a).
if(ROTKIT_INSTALL)
  add_test(NAME package.install
    COMMAND "${CMAKE_COMMAND}" "-DBUILD_DIR=${PROJECT_BINARY_DIR}" "-DPREFIX=${_prefix}"
            -P "${_consumer_src}/install.cmake")
  set_tests_properties(package.install PROPERTIES
    FIXTURES_SETUP rotkit_installed LABELS package)

  add_test(NAME package.find_package
    COMMAND "${CMAKE_CTEST_COMMAND}" --build-and-test "${_consumer_src}" "${_consumer_bin}/find_package"
      ${_consumer_args} -DROTKIT_CONSUME=find_package "-DCMAKE_PREFIX_PATH=${_prefix}"
      --test-command "${_consumer_bin}/find_package/rotkit_consumer")
  set_tests_properties(package.find_package PROPERTIES
    FIXTURES_REQUIRED rotkit_installed LABELS package)

  # (d) pkg-config and a Makefile against the same install (package/pkg_config/Makefile).
  find_program(ROTKIT_MAKE NAMES make gmake)
  find_program(ROTKIT_PKG_CONFIG NAMES pkg-config pkgconf)
  add_test(NAME package.pkg_config
    COMMAND "${CMAKE_COMMAND}" "-DMAKE=${ROTKIT_MAKE}" "-DPKG_CONFIG=${ROTKIT_PKG_CONFIG}"
      "-DPKG_CONFIG_PATH=${_prefix}/${CMAKE_INSTALL_DATADIR}/pkgconfig"
      "-DMAKEFILE=${_consumer_src}/pkg_config/Makefile" "-DSRCDIR=${_consumer_src}"
      "-DWORK_DIR=${_consumer_bin}/pkg_config" "-DCXX=${CMAKE_CXX_COMPILER}"
      "-DSTD=${CMAKE_CXX${CMAKE_CXX_STANDARD}_STANDARD_COMPILE_OPTION}" "-DCXXFLAGS=${ROTKIT_WARNING_FLAGS}"
      -P "${_consumer_src}/pkg_config/run.cmake")
  set_tests_properties(package.pkg_config PROPERTIES
    FIXTURES_REQUIRED rotkit_installed LABELS package)
endif()

# (c) add_subdirectory of the source tree.
add_test(NAME package.add_subdirectory
  COMMAND "${CMAKE_CTEST_COMMAND}" --build-and-test "${_consumer_src}" "${_consumer_bin}/add_subdirectory"
    ${_consumer_args} -DROTKIT_CONSUME=add_subdirectory "-DROTKIT_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    --test-command "${_consumer_bin}/add_subdirectory/rotkit_consumer")
set_tests_properties(package.add_subdirectory PROPERTIES LABELS package)

# (e) FetchContent of the source tree.
add_test(NAME package.fetch_content
  COMMAND "${CMAKE_CTEST_COMMAND}" --build-and-test "${_consumer_src}" "${_consumer_bin}/fetch_content"
    ${_consumer_args} -DROTKIT_CONSUME=FetchContent "-DROTKIT_SOURCE_DIR=${PROJECT_SOURCE_DIR}"
    --test-command "${_consumer_bin}/fetch_content/rotkit_consumer")
set_tests_properties(package.fetch_content PROPERTIES LABELS package)
