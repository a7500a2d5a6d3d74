# The documents-as-manuals check (tools/docs_check.sh), as CTest tests so that every preset runs
# it. Registered from tests/CMakeLists.txt, beside the requirements trace.
#
#   docs.check                         the repository: no dated diary entry, commit hash, load
#                                      average or before/after language in the documents (outside
#                                      CHANGELOG.md), no timing in the comments of include/rotkit/
#   docs.negative_control.<rule>       a copy of the tree passes; with one offending line planted
#                                      the check must fail and name the rule, the file and the line
#   docs.control.benign                a copy with hexadecimal literals, a hex float, a decimal
#                                      exponent, an FNV-1a checksum and a date in CHANGELOG.md
#                                      planted: the check must still pass (no false positive)
#
# covers: REQ-ASR-6
find_program(ROTKIT_BASH bash)
if(NOT ROTKIT_BASH)
  message(WARNING "tests/docs: bash not found; the docs tests are not registered")
  return()
endif()

set(_check "${PROJECT_SOURCE_DIR}/tools/docs_check.sh")
set(_plant "${CMAKE_CURRENT_SOURCE_DIR}/plant.sh")
set(_root "${PROJECT_SOURCE_DIR}")

add_test(NAME docs.check COMMAND "${ROTKIT_BASH}" "${_check}" check --root "${_root}")

# rule, file, planted line (each fails for exactly one rule)
set(_plants
  "date|docs/performance.md|Measured in the session of 2026-12-14."
  "hash|docs/accuracy.md|Headers of commit 5a12ac3, seed 20240601."
  "load|docs/embedded.md|Measured at a load average of 1.5."
  "history|README.md|Before this change the same call was slower."
  "timing|include/rotkit/detail/reduce.hpp|// -O2 took 29.6 ns against 12.2 ns here.")
set(_names "")
foreach(_p IN LISTS _plants)
  string(REPLACE "|" ";" _f "${_p}")
  list(GET _f 0 _rule)
  list(GET _f 1 _file)
  list(GET _f 2 _line)
  add_test(NAME docs.negative_control.${_rule}
    COMMAND "${ROTKIT_BASH}" "${_plant}" "${_root}" fail "${_rule}" "${_file}" "${_line}")
  list(APPEND _names docs.negative_control.${_rule})
endforeach()

add_test(NAME docs.control.benign
  COMMAND "${ROTKIT_BASH}" "${_plant}" "${_root}" pass docs/accuracy.md
    "| x | 0x1.dd8c281dbe067p+72 (-8.8091962780258235e+21) | FNV-1a 0x9e3779b97f4a7c15 | deadbeef |")
add_test(NAME docs.control.changelog
  COMMAND "${ROTKIT_BASH}" "${_plant}" "${_root}" pass CHANGELOG.md
    "- 2026-12-14: before this change, commit 5a12ac3, load average 2.")
set_tests_properties(docs.check docs.control.benign docs.control.changelog ${_names} PROPERTIES LABELS docs)
