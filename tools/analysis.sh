#!/usr/bin/env bash
# Static analysis and coverage of rotkit's headers (include/rotkit/). See docs/static-analysis.md.
#
#   tools/analysis.sh tidy       clang-tidy-19 (.clang-tidy) on a TU including every header,
#                                and on static_tests/*.cpp; findings reported in include/rotkit/ only
#   tools/analysis.sh cppcheck   cppcheck on the TU including every header
#   tools/analysis.sh coverage   line/branch coverage of include/rotkit/ from the run-time Catch2
#                                tests (ctest -L unit): gcov's JSON merged over template
#                                instantiations, reported by gcovr, against the gate below
#   tools/analysis.sh all        all three (each runs even if an earlier one failed)
#
# Each subcommand prints one summary line "analysis <name>: ..." and exits non-zero on any finding
# or when the coverage gate fails. Missing Debian packages are installed with apt-get (as root or
# through sudo), like tools/install-deps.sh.
#
# Environment: ANALYSIS_JOBS (default 2), ANALYSIS_BUILD_DIR (default build/analysis, the coverage
# build), CLANG_TIDY (default clang-tidy-19).
# covers: REQ-ASR-1, REQ-ASR-2, REQ-ASR-3
set -euo pipefail
cd "$(dirname "$0")/.."

# The coverage gate (issue 6). Do not lower these to make a run pass.
COVERAGE_MIN_LINES=95
COVERAGE_MIN_BRANCHES=90

JOBS="${ANALYSIS_JOBS:-2}"
BUILD_DIR="${ANALYSIS_BUILD_DIR:-build/analysis}"
CLANG_TIDY="${CLANG_TIDY:-clang-tidy-19}"
# The flags of a firmware build (static_tests/CMakeLists.txt) plus rotkit's usage requirement.
CXX_FLAGS=(-std=c++17 -Iinclude -fno-exceptions -fno-rtti)

# --- packages (the style of tools/install-deps.sh) -------------------------------------------
ensure_packages() {
  local missing=() p
  for p in "$@"; do
    if [[ "$(dpkg-query -W -f='${Status}' "$p" 2>/dev/null)" != "install ok installed" ]]; then
      missing+=("$p")
    fi
  done
  (( ${#missing[@]} == 0 )) && return 0
  echo "analysis: installing ${missing[*]}"
  local as_root=(env DEBIAN_FRONTEND=noninteractive)
  if (( EUID != 0 )); then
    if command -v sudo >/dev/null; then
      as_root=(sudo "${as_root[@]}")
    else
      echo "analysis: need root (or sudo) to install: ${missing[*]}" >&2
      return 1
    fi
  fi
  "${as_root[@]}" apt-get update -qq
  "${as_root[@]}" apt-get install -y -qq --no-install-recommends "${missing[@]}"
}

# The analysis package list, per subcommand. libboost-dev: rotkit/boost_units.hpp and
# static_tests/boost_units.cpp; g++: the libstdc++ headers clang-tidy parses against.
TIDY_PACKAGES=(clang-tidy-19 g++ libboost-dev)
CPPCHECK_PACKAGES=(cppcheck)
COVERAGE_PACKAGES=(gcovr)  # plus everything tools/install-deps.sh installs (the tests' deps)

WORK="$(mktemp -d "${TMPDIR:-/tmp}/rotkit-analysis.XXXXXX")"
trap 'rm -rf "${WORK}"' EXIT

# A translation unit that includes every header under include/rotkit/ (found now, so new headers
# are analysed too): checks that they are all includable together, and gives clang-tidy and
# cppcheck every non-template entity.
headers() { (cd include && find rotkit -name '*.hpp' | LC_ALL=C sort); }
make_all_headers_tu() {
  local tu="${WORK}/all_headers.cpp" h
  : >"${tu}"
  for h in $(headers); do echo "#include <${h}>" >>"${tu}"; done
  echo "${tu}"
}

# --- tidy ---------------------------------------------------------------------------------------
run_tidy() {
  ensure_packages "${TIDY_PACKAGES[@]}"
  local tu filter sources
  tu="$(make_all_headers_tu)"
  # Report findings in rotkit's headers only: clang-tidy's line filter keeps just the files named
  # (matched as path suffixes). The test files' own code is the tests' business, not the library's.
  filter="[$(headers | sed 's|.*|{"name":"include/&"}|' | paste -sd, -)]"
  sources=("${tu}" static_tests/*.cpp)
  mkdir -p "${WORK}/tidy"
  export ROTKIT_TIDY_FILTER="${filter}" ROTKIT_TIDY_OUT="${WORK}/tidy" CLANG_TIDY
  # One clang-tidy per TU, JOBS at a time; each TU's output and exit status to its own file.
  printf '%s\n' "${sources[@]}" | xargs -P "${JOBS}" -I{} bash -c '
    out="${ROTKIT_TIDY_OUT}/$(echo "$1" | tr / _)"
    rc=0
    "${CLANG_TIDY}" --quiet --config-file=.clang-tidy --line-filter="${ROTKIT_TIDY_FILTER}" "$1" \
      -- "${@:2}" >"${out}.txt" 2>&1 || rc=$?
    echo "${rc}" >"${out}.rc"' _ {} "${CXX_FLAGS[@]}"
  # A header finding repeats in every TU that includes the header: count each one once.
  local findings failed_tus
  grep -hE '^[^ ]+:[0-9]+:[0-9]+: (warning|error): ' "${WORK}"/tidy/*.txt | sed "s|^$(pwd)/||" \
    | LC_ALL=C sort -u >"${WORK}/tidy-findings.txt" || true
  findings=$(wc -l <"${WORK}/tidy-findings.txt")
  failed_tus=$(grep -lvx 0 "${WORK}"/tidy/*.rc | wc -l || true)
  cat "${WORK}/tidy-findings.txt"
  echo "analysis tidy: ${findings} findings in include/rotkit/, ${failed_tus} of ${#sources[@]} TUs not clean ($(${CLANG_TIDY} --version | grep -o 'version [0-9.]*'))"
  (( findings == 0 && failed_tus == 0 ))
}

# --- cppcheck -----------------------------------------------------------------------------------
run_cppcheck() {
  ensure_packages "${CPPCHECK_PACKAGES[@]}"
  local tu rc=0
  tu="$(make_all_headers_tu)"
  # --max-configs=64: more than cppcheck's default 12 preprocessor configurations exist
  # (config.hpp's refused flags, detail/fence.hpp's targets); all are checked.
  # missingIncludeSystem: cppcheck is not given the system include paths on purpose (it would
  # analyse libstdc++ and Boost); their declarations come from its std/boost library configs.
  cppcheck --std=c++17 --language=c++ --enable=warning,performance,portability --inline-suppr \
    --error-exitcode=1 --quiet --suppress=missingIncludeSystem --max-configs=64 -I include \
    --template='{file}:{line}:{column}: {severity}: {message} [{id}]' \
    "${tu}" >"${WORK}/cppcheck.txt" 2>&1 || rc=$?
  local findings
  findings=$(grep -cE '^[^ ]+:[0-9]+:[0-9]+: ' "${WORK}/cppcheck.txt" || true)
  cat "${WORK}/cppcheck.txt"
  echo "analysis cppcheck: ${findings} findings in include/rotkit/ ($(cppcheck --version))"
  (( rc == 0 && findings == 0 ))
}

# --- coverage -----------------------------------------------------------------------------------
run_coverage() {
  tools/install-deps.sh
  ensure_packages "${COVERAGE_PACKAGES[@]}"
  local t0=${SECONDS} t1 t2
  # Unoptimised, instrumented build of the Catch2 tests only (no examples, no static tests).
  cmake -S . -B "${BUILD_DIR}" -G Ninja -DCMAKE_BUILD_TYPE=Debug -DCMAKE_CXX_COMPILER=g++ \
    -DCMAKE_CXX_STANDARD=17 "-DCMAKE_CXX_FLAGS=--coverage -O0" -DCMAKE_EXE_LINKER_FLAGS=--coverage \
    -DROTKIT_BUILD_TESTS=ON -DROTKIT_BUILD_EXAMPLES=OFF -DROTKIT_INSTALL=OFF >"${WORK}/configure.log"
  cmake --build "${BUILD_DIR}" --target rotkit_tests -j "${JOBS}" >"${WORK}/build.log" \
    || { cat "${WORK}/build.log"; echo "analysis coverage: build FAILED"; return 1; }
  t1=${SECONDS}
  find "${BUILD_DIR}" -name '*.gcda' -delete  # counts from this run only
  local rc=0
  ctest --test-dir "${BUILD_DIR}" -L unit -j "${JOBS}" --output-on-failure >"${WORK}/ctest.log" 2>&1 || rc=$?
  tail -n 3 "${WORK}/ctest.log"
  if (( rc != 0 )); then
    cat "${WORK}/ctest.log"
    echo "analysis coverage: unit tests FAILED"
    return 1
  fi
  t2=${SECONDS}
  # The measurement (docs/static-analysis.md, "Coverage"): gcov's JSON output, which lists each
  # template instantiation's branches, merged by the script below into one gcovr tracefile, then
  # gcovr for the reports. gcovr 5.2 reading gcov's text output itself loses the branches of the
  # copy of a header template that actually ran (measured: mat.hpp operator==, 431,666 executions,
  # 6 branches reported never taken).
  local gcda_dirs d
  gcda_dirs=$(find "${BUILD_DIR}" -name '*.gcda' -printf '%h\n' | LC_ALL=C sort -u)
  : >"${WORK}/gcov.jsonl"
  for d in ${gcda_dirs}; do
    gcov --json-format --stdout --branch-probabilities --object-directory "${d}" "${d}"/*.gcda \
      >>"${WORK}/gcov.jsonl" 2>>"${WORK}/gcov.log" \
      || { tail -n 20 "${WORK}/gcov.log"; echo "analysis coverage: gcov FAILED"; return 1; }
  done
  # Only rotkit's headers matter (the report is of include/rotkit/; a test source edited by
  # someone else meanwhile does not change it).
  if grep -q 'include/rotkit/.*is newer than notes file' "${WORK}/gcov.log"; then
    grep 'include/rotkit/.*is newer than notes file' "${WORK}/gcov.log" | head -n 5
    echo "analysis coverage: a header changed after the build (line numbers would not match): rerun"
    return 1
  fi
  rm -f "${BUILD_DIR}"/coverage-*.txt "${BUILD_DIR}"/coverage*.json
  python3 - "${WORK}/gcov.jsonl" . "${BUILD_DIR}/coverage-tracefile.json" \
    "${BUILD_DIR}/coverage-untaken.txt" <<'EOF' || { echo "analysis coverage: merge FAILED"; return 1; }
# gcov JSON (one document per object file) -> one gcovr 0.3 tracefile of include/rotkit/.
#
# Lines: a line's count is the sum over objects and instantiations; a line is code if gcov
# lists it, except (as gcovr 5.2) a never-executed line that is only a brace, "else" or comment.
# Branches: gcov lists a line's branches per function (each template instantiation, each
# lambda). Lists of equal length are added position by position, so a branch counts as taken
# if any instantiation in any object took it (the meaning of branch coverage for header
# templates: the outcome of that source construct was exercised). gcov does not always list
# instantiations apart: it may give one list for a line (no function name) that concatenates
# the branches of several instantiations, and the two shapes of one line can occur in
# different objects. Lists of different lengths are kept apart (never added position by
# position), which can only under-count. As gcovr's --exclude-unreachable-branches and
# --exclude-throw-branches: no branches on lines that are only braces, none of exception edges.
# Excluded on principle: branches on a line calling __builtin_is_constant_evaluated(), whose
# other outcome exists only in constant evaluation (invisible to gcov; proven by static_assert).
import json, os, re, sys
src, root, out, untaken = sys.argv[1], os.path.abspath(sys.argv[2]), sys.argv[3], sys.argv[4]
prefix = os.path.join(root, 'include', 'rotkit') + os.sep
comment = re.compile(r'//.*$|/\*.*?\*/')
constant_evaluation_only = re.compile(r'__builtin_is_constant_evaluated\(\)')
files, funcs = {}, {}
for doc in open(src):
    d = json.loads(doc)
    for f in d['files']:
        path = os.path.normpath(os.path.join(d['current_working_directory'], f['file']))
        if not path.startswith(prefix):
            continue
        fl = files.setdefault(path, {})
        for l in f['lines']:
            e = fl.setdefault(l['line_number'], [0, {}])
            e[0] += l['count']
            name = l.get('function_name', '')
            counts = [0 if b['throw'] else b['count'] for b in l['branches']]
            keep = [not b['throw'] for b in l['branches']]
            key = (name, len(counts))
            if key in e[1]:
                e[1][key] = [[a + c for a, c in zip(e[1][key][0], counts)], e[1][key][1]]
            elif any(k[0] == name and name for k in e[1]):
                sys.exit(f'{path}:{l["line_number"]}: {name}: different branches in two objects '
                         '(a header changed during the build? rebuild and rerun)')
            else:
                e[1][key] = [counts, keep]
        fu = funcs.setdefault(path, {})
        for fn in f['functions']:
            k = (fn['start_line'], fn['demangled_name'])
            fu[k] = fu.get(k, 0) + fn['execution_count']

report, uneven, excluded, missing = {'gcovr/format_version': '0.3', 'files': []}, [], [], []
for path in sorted(files):
    rel = os.path.relpath(path, root)
    text = open(path, encoding='utf-8').read().split('\n')
    lines = []
    for n in sorted(files[path]):
        count, lists = files[path][n]
        code = comment.sub('', text[n - 1]).strip() if n <= len(text) else ''
        if count == 0 and code in ('', '{', '}', 'else'):
            continue
        shapes = {}  # length -> (counts added position by position, not-a-throw-edge)
        for counts, keep in lists.values():
            if counts:
                acc = shapes.setdefault(len(counts), [[0] * len(counts), keep])
                acc[0] = [a + c for a, c in zip(acc[0], counts)]
        if len(shapes) > 1:
            uneven.append(f'{rel}:{n}')
        branches = []
        if constant_evaluation_only.search(code):
            excluded.append(f'{rel}:{n} ({sum(len(s[0]) for s in shapes.values())} branches)')
        elif code.replace(' ', '') not in ('', '{', '}', '{}'):
            for width in sorted(shapes):
                c, keep = shapes[width]
                branches += [{'count': x, 'fallthrough': False, 'throw': False}
                             for x, k in zip(c, keep) if k]
        taken = sum(1 for b in branches if b['count'] > 0)
        if taken < len(branches):
            missing.append(f"{rel}:{n}  {taken}/{len(branches)} taken  [{' '.join(str(b['count']) for b in branches)}]"
                           f"  {text[n - 1].strip()[:80]}")
        lines.append({'line_number': n, 'count': count, 'branches': branches,
                      'gcovr/noncode': False, 'gcovr/excluded': False})
    report['files'].append({'file': rel, 'lines': lines, 'functions': [
        {'lineno': k[0], 'name': k[1], 'execution_count': c} for k, c in sorted(funcs[path].items())]})
json.dump(report, open(out, 'w'))
open(untaken, 'w').write(''.join(m + '\n' for m in missing))
print(f"merged {sum(1 for _ in open(src))} objects; branches excluded (constant evaluation only): "
      f"{', '.join(excluded) or 'none'}; lines with two list shapes (kept apart): {', '.join(uneven) or 'none'}")
EOF
  local gcovr_args=(--root . --filter 'include/rotkit/' --add-tracefile "${BUILD_DIR}/coverage-tracefile.json")
  if ! gcovr "${gcovr_args[@]}" --txt "${BUILD_DIR}/coverage-lines.txt" \
      --json-summary "${BUILD_DIR}/coverage-summary.json" --json "${BUILD_DIR}/coverage.json" \
      >"${WORK}/gcovr.log" 2>&1 \
    || ! gcovr "${gcovr_args[@]}" --branches --txt "${BUILD_DIR}/coverage-branches.txt" \
      >>"${WORK}/gcovr.log" 2>&1; then
    tail -n 20 "${WORK}/gcovr.log"
    echo "analysis coverage: gcovr FAILED"
    return 1
  fi
  cat "${BUILD_DIR}/coverage-lines.txt" "${BUILD_DIR}/coverage-branches.txt"
  echo "untaken branches (file:line, taken/total, the count of each branch, the source):"
  sed 's/^/  /' "${BUILD_DIR}/coverage-untaken.txt"
  python3 - "${BUILD_DIR}/coverage.json" <<'EOF'
# The least-covered functions: instantiations of one template merged by line.
import json, re, sys
rows = []
for f in json.load(open(sys.argv[1]))['files']:
    starts = {}
    for fu in f['functions']:
        name = re.sub(r'\(.*', '', fu['name'])
        starts.setdefault(fu['lineno'], name)
    lines = {l['line_number']: l for l in f['lines'] if not l['gcovr/noncode']}
    ls_ = sorted(starts)
    for i, start in enumerate(ls_):
        end = ls_[i + 1] if i + 1 < len(ls_) else 1 << 30
        sel = [l for n, l in lines.items() if start <= n < end]
        lt, lc = len(sel), sum(1 for l in sel if l['count'] > 0)
        bt = sum(len(l['branches']) for l in sel)
        bc = sum(1 for l in sel for b in l['branches'] if b['count'] > 0)
        if lc < lt or bc < bt:
            rows.append((lc / max(lt, 1), bc / max(bt, 1), f"{f['file']}:{start}", starts[start][:90], lc, lt, bc, bt))
rows.sort(key=lambda r: (r[0], r[1]))
print("least-covered functions (lines, branches):")
for r in rows[:15]:
    print(f"  {r[2]}  lines {r[4]}/{r[5]}  branches {r[6]}/{r[7]}  {r[3]}")
EOF
  local verdict
  verdict=$(python3 - "${BUILD_DIR}/coverage-summary.json" "${COVERAGE_MIN_LINES}" "${COVERAGE_MIN_BRANCHES}" <<'EOF'
import json, sys
s = json.load(open(sys.argv[1]))
lines, branches = s['line_percent'], s['branch_percent']
# On the counts, not gcovr's percentages (rounded to 0.1: 89.96 % would print, and pass, as 90.0).
ok = (s['line_total'] > 0 and s['branch_total'] > 0  # no data is a failure, not 100 %
      and 100 * s['line_covered'] >= float(sys.argv[2]) * s['line_total']
      and 100 * s['branch_covered'] >= float(sys.argv[3]) * s['branch_total'])
print(f"lines {lines:.1f}% ({s['line_covered']}/{s['line_total']}, gate {sys.argv[2]}%), "
      f"branches {branches:.1f}% ({s['branch_covered']}/{s['branch_total']}, gate {sys.argv[3]}%): "
      + ("gate passed" if ok else "gate FAILED"))
EOF
)
  echo "analysis coverage: ${verdict} (build $((t1 - t0)) s, tests $((t2 - t1)) s, report $((SECONDS - t2)) s)"
  [[ "${verdict}" == *"gate passed" ]]
}

# --- main ---------------------------------------------------------------------------------------
timed() {  # timed NAME: runs run_NAME, appends "NAME: passed|FAILED (N s)" to SUMMARY
  local start=${SECONDS} status=passed
  "run_$1" || status=FAILED
  SUMMARY+=("$1: ${status} ($((SECONDS - start)) s)")
  [[ ${status} == passed ]]
}

SUMMARY=()
case "${1:-}" in
  tidy | cppcheck | coverage)
    rc=0
    timed "$1" || rc=1
    echo "analysis: ${SUMMARY[0]}"
    exit "${rc}"
    ;;
  all)
    rc=0
    for step in tidy cppcheck coverage; do
      echo "=== analysis ${step}"
      timed "${step}" || rc=1
    done
    echo "=== analysis summary"
    printf 'analysis: %s\n' "${SUMMARY[@]}"
    exit "${rc}"
    ;;
  *)
    echo "usage: tools/analysis.sh tidy|cppcheck|coverage|all" >&2
    exit 2
    ;;
esac
