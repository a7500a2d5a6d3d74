# The requirements trace (tools/trace.sh, docs/requirements.md -> docs/traceability.md), as CTest
# tests so that every preset runs it. Registered from tests/CMakeLists.txt.
#
#   trace.check                      the repository: every requirement has a test, every test names
#                                    only defined requirements, docs/traceability.md is up to date
#   trace.fixture.consistent         positive control: a consistent fixture tree passes
#   trace.negative_control.bad_ids   a fixture with an unknown ID, a malformed ID, a requirement
#                                    without a test, a duplicate ID and a "(pending)" requirement
#                                    that a test names: the check must fail and report each one
#   trace.negative_control.stale     a fixture whose committed traceability.md is out of date
#
# covers: REQ-ASR-4
find_program(ROTKIT_BASH bash)
if(NOT ROTKIT_BASH)
  message(WARNING "tests/trace: bash not found; the trace tests are not registered")
  return()
endif()

set(_trace "${PROJECT_SOURCE_DIR}/tools/trace.sh")
set(_fixtures "${CMAKE_CURRENT_SOURCE_DIR}/fixtures")

add_test(NAME trace.check COMMAND "${ROTKIT_BASH}" "${_trace}" check --root "${PROJECT_SOURCE_DIR}")
add_test(NAME trace.fixture.consistent
  COMMAND "${ROTKIT_BASH}" "${_trace}" check --root "${_fixtures}/good")
add_test(NAME trace.negative_control.bad_ids
  COMMAND "${ROTKIT_BASH}" "${_trace}" expect-fail --root "${_fixtures}/bad"
    "trace: unknown requirement REQ-FIX-9 named by `tests/a_test.cpp` \"a: names an unknown requirement\""
    "trace: unknown requirement REQ-FIX named by `static_tests/b.cpp`"
    "trace: requirement REQ-FIX-2 has no test"
    "trace: requirement REQ-FIX-1 is defined twice"
    "trace: requirement REQ-FIX-3 is marked (pending) but 1 test(s) name it")
add_test(NAME trace.negative_control.stale
  COMMAND "${ROTKIT_BASH}" "${_trace}" expect-fail --root "${_fixtures}/stale"
    "trace: docs/traceability.md is out of date")
set_tests_properties(trace.check trace.fixture.consistent trace.negative_control.bad_ids
  trace.negative_control.stale PROPERTIES LABELS trace)
