# rotkit-gen's tests: generated headers compile as C99 (gcc, and clang when present) and as
# C++17/20/23 with the project's warnings; their values equal rotkit's constexpr tables bit for
# bit (verify.cpp); bad arguments give exit status 2, a message and no output file.
# covers: REQ-DET-7
set(gen_dir "${CMAKE_CURRENT_BINARY_DIR}/generated")
file(MAKE_DIRECTORY "${gen_dir}")

# name | arguments ('|'-separated). "default" runs rotkit-gen without arguments. Every case is
# written as a C99 header <name>.h (table gen_<name>); those marked in cxx_cases also as a C++17
# header <name>_cxx.hpp (table gen_<name>_cxx). verify.cpp knows every name.
set(cases
  "default|"
  "sin_q15_1000|-f|sin|-t|q15|-n|1000"
  "cos_q15_6_quarter|-f|cos|-t|q15|-n|6|-r|quarter"
  "sincos_q15_4096|-f|sincos|-t|q15|-n|4096"
  "sin_q31_1|-f|sin|-t|q31|-n|1"
  "cos_q31_360|--function=cos|--type=q31|--entries=360"
  "sincos_q31_1024|-t|q31|-n|1024"
  "sin_float_256_quarter|-f|sin|-t|float|-n|256|-r|quarter"
  "cos_float_100_range|-f|cos|-t|float|-n|100|-r|1/8:3/8"
  "sincos_float_64|-t|float|-n|64"
  "sin_double_2048|-f|sin|-t|double|-n|2048"
  "cos_double_37_range|-f|cos|-t|double|-n|37|--range|-3/7:5/7"
  "sincos_double_12_quarter|-t|double|-n|12|-r|quarter")
set(cxx_cases sin_q15_1000 cos_q15_6_quarter sincos_q15_4096 sin_q31_1 cos_q31_360
  sin_float_256_quarter cos_float_100_range sincos_float_64 cos_double_37_range sincos_double_12_quarter)

find_program(ROTKIT_GEN_GCC NAMES gcc gcc-12)
find_program(ROTKIT_GEN_CLANG NAMES clang-19 clang)
set(headers "")
foreach(case IN LISTS cases)
  string(REPLACE "|" ";" parts "${case}")
  list(POP_FRONT parts name)
  if(name STREQUAL "default")
    set(table rotkit_sincos_q15_256)
    set(args "")
  else()
    set(table gen_${name})
    set(args ${parts} --name ${table})
  endif()
  set(h "${gen_dir}/${name}.h")
  add_custom_command(OUTPUT "${h}" COMMAND rotkit-gen ${args} -o "${h}" DEPENDS rotkit-gen VERBATIM)
  list(APPEND headers "${h}")
  foreach(cc IN ITEMS GCC CLANG)
    if(ROTKIT_GEN_${cc})
      string(TOLOWER "${cc}" cc_name)
      add_test(NAME gen.c99.${cc_name}.${name}
        COMMAND "${CMAKE_COMMAND}" "-DCC=${ROTKIT_GEN_${cc}}" "-DHEADER=${h}" -DNAME=${table}
                "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/c99/${cc_name}/${name}"
                "-DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/consumer.c" -P "${CMAKE_CURRENT_SOURCE_DIR}/check_c.cmake")
      set_tests_properties(gen.c99.${cc_name}.${name} PROPERTIES LABELS generator)
    endif()
  endforeach()
  if(name IN_LIST cxx_cases)
    set(hpp "${gen_dir}/${name}_cxx.hpp")
    add_custom_command(OUTPUT "${hpp}" COMMAND rotkit-gen ${parts} --name ${table}_cxx --lang c++ -o "${hpp}"
      DEPENDS rotkit-gen VERBATIM)
    list(APPEND headers "${hpp}")
  endif()
endforeach()
if(NOT ROTKIT_GEN_GCC)
  message(FATAL_ERROR "rotkit-gen's tests compile the generated C99 headers with gcc: install gcc (Debian: gcc)")
endif()
add_custom_target(rotkit_gen_headers DEPENDS ${headers})

# verify.cpp includes every generated header (C ones and C++ ones with ROTKIT_GEN_VERIFY);
# cxx_plain.cpp includes the C++ ones alone, as a firmware project without rotkit would.
add_executable(rotkit_gen_verify verify.cpp cxx_plain.cpp)
add_dependencies(rotkit_gen_verify rotkit_gen_headers)
target_include_directories(rotkit_gen_verify PRIVATE "${gen_dir}")
target_link_libraries(rotkit_gen_verify PRIVATE rotkit::rotkit rotkit_warnings)
if(ROTKIT_FIRMWARE_FLAGS AND CMAKE_CXX_COMPILER_ID MATCHES "^(GNU|Clang|AppleClang)$")
  target_compile_options(rotkit_gen_verify PRIVATE ${ROTKIT_FIRMWARE_COMPILE_FLAGS})
endif()
add_test(NAME gen.verify COMMAND rotkit_gen_verify)
set_tests_properties(gen.verify PROPERTIES LABELS generator)

# Command-line behaviour.
set(run "${CMAKE_CURRENT_SOURCE_DIR}/run_gen.cmake")
function(gen_case test_name)
  cmake_parse_arguments(PARSE_ARGV 1 G "" "MODE;ARGS;RC;ERR;EXISTING" "")
  add_test(NAME gen.cli.${test_name}
    COMMAND "${CMAKE_COMMAND}" "-DGEN=$<TARGET_FILE:rotkit-gen>" "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/cli/${test_name}"
            "-DMODE=${G_MODE}" "-DARGS=${G_ARGS}" "-DEXPECT_RC=${G_RC}" "-DEXPECT_ERR=${G_ERR}"
            "-DEXISTING=${G_EXISTING}" -P "${run}")
  set_tests_properties(gen.cli.${test_name} PROPERTIES LABELS generator)
endfunction()

gen_case(default MODE default)
gen_case(help MODE help ARGS "--help")
gen_case(write_file MODE file ARGS "-t|float|-n|32|-o|@OUT@")
gen_case(write_file_cxx MODE file ARGS "--lang=c++|-n|32|--output=@OUT@")
# Usage errors: status 2 and a message naming the problem.
gen_case(unknown_option MODE bad ARGS "--bogus" RC 2 ERR "unknown option '--bogus'.*--help")
gen_case(stray_argument MODE bad ARGS "table.h" RC 2 ERR "unexpected argument 'table.h'")
gen_case(entries_zero MODE bad ARGS "-n|0" RC 2 ERR "invalid value '0' for --entries: expected a whole number from 1 to 1048576")
gen_case(entries_not_number MODE bad ARGS "-n|12x" RC 2 ERR "invalid value '12x' for --entries")
gen_case(entries_negative MODE bad ARGS "-n|-4" RC 2 ERR "invalid value '-4' for --entries")
gen_case(entries_overflow MODE bad ARGS "-n|99999999999999999999999" RC 2 ERR "invalid value '99999999999999999999999' for --entries")
gen_case(entries_too_many MODE bad ARGS "-n|1048577" RC 2 ERR "for --entries: expected a whole number from 1 to 1048576")
gen_case(entries_missing MODE bad ARGS "-n" RC 2 ERR "option --entries needs a value")
gen_case(entries_twice MODE bad ARGS "-n|8|--entries=9" RC 2 ERR "option --entries given twice")
gen_case(bad_type MODE bad ARGS "-t|q16" RC 2 ERR "invalid value 'q16' for --type: expected q15, q31, float or double")
gen_case(bad_function MODE bad ARGS "--function=tan" RC 2 ERR "invalid value 'tan' for --function: expected sin, cos or sincos")
gen_case(bad_lang MODE bad ARGS "--lang|rust" RC 2 ERR "invalid value 'rust' for --lang")
gen_case(range_zero_den MODE bad ARGS "-r|1/0:1" RC 2 ERR "invalid value '1/0:1' for --range: expected 'full', 'quarter' or FIRST:LAST")
gen_case(range_empty MODE bad ARGS "-r|3/8:1/8" RC 2 ERR "for --range: the range is empty")
gen_case(range_too_fine MODE bad ARGS "-r|0:1/281474976710656|-n|2" RC 2 ERR "exceed rotkit's limits")
gen_case(range_overflow MODE bad ARGS "-r|1/3074457345618258602:1/3074457345618258603" RC 2 ERR "the numbers are too large")
gen_case(name_digit MODE bad ARGS "--name|9abc" RC 2 ERR "invalid value '9abc' for --name: the name must not start with a digit")
gen_case(name_keyword MODE bad ARGS "--name|int" RC 2 ERR "for --name: the name is a C or C\\+\\+ keyword")
gen_case(name_reserved MODE bad ARGS "--name|_x" RC 2 ERR "for --name: names starting with '_'")
gen_case(name_bytes MODE bad ARGS "--name|a-b*/" RC 2 ERR "invalid value 'a-b\\*/' for --name: the name must consist of")
gen_case(help_value MODE bad ARGS "--help=yes" RC 2 ERR "option --help takes no value")
gen_case(output_empty MODE bad ARGS "--output=" RC 2 ERR "invalid value '' for --output: the file name is empty")
# ... and with -o: no file appears, an existing one stays as it was.
gen_case(bad_with_output MODE bad ARGS "-t|q16|-o|@OUT@" RC 2 ERR "for --type")
gen_case(bad_with_existing_output MODE bad ARGS "-o|@OUT@|-n|0" RC 2 ERR "for --entries" EXISTING file)
gen_case(bad_range_existing_output MODE bad ARGS "-o|@OUT@|-r|1:1" RC 2 ERR "the range is empty" EXISTING file)
# Write failures: status 1, nothing left behind.
gen_case(output_dir_missing MODE bad ARGS "-o|@OUT@/missing/x.h" RC 1 ERR "cannot write .*: cannot create a temporary file")
gen_case(output_is_directory MODE bad ARGS "-o|@OUT@" RC 1 ERR "cannot write .*out.h.*nothing written" EXISTING dir)
