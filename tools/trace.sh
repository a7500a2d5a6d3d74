#!/usr/bin/env bash
# tools/trace.sh — the requirements trace: docs/requirements.md <-> the tests that cover them.
#
#   tools/trace.sh generate [--root DIR]   write DIR/docs/traceability.md (DIR defaults to the repo)
#   tools/trace.sh check    [--root DIR]   fail unless every requirement has a test, every test names
#                                          only known requirements, and docs/traceability.md is what
#                                          `generate` would write (CTest: trace.check)
#   tools/trace.sh expect-fail --root DIR PATTERN...
#                                          negative control: `check` on DIR must fail and its output
#                                          must contain every PATTERN (fixed strings)
#
# Needs only bash and the Debian base system (find, awk — mawk or gawk —, sort, cmp, diff), so a
# fresh machine runs it without installing anything.
#
# What counts as a requirement: a line of docs/requirements.md that starts with "- **REQ-XXX-N**"
# (XXX upper-case letters, N digits); the text after it, with the indented lines that follow, is the
# requirement. Other mentions of IDs (cross-references) define nothing. A requirement whose text
# starts with "(pending)" states a property of work not finished yet: it may have no test (it is
# listed as pending), and the check fails once a test names it, so that the mark is removed.
#
# What counts as a test naming a requirement, in tests/, static_tests/, examples/, fuzz/, firmware/,
# tools/rotkit-gen/ and tools/analysis.sh (tests/trace/fixtures/ and tests/catch.hpp are skipped):
#   * a Catch2 tag on a TEST_CASE line: TEST_CASE("name", "[REQ-ACC-1][REQ-DET-2]") names those IDs
#     for the test "name" of that file (the tags may continue on the lines up to the opening brace);
#   * a comment marker anywhere in a file: "// covers: REQ-DER-3, REQ-DER-4" (also "# covers:"
#     in CMake and shell files) names those IDs for the whole file — one static test, one
#     must-not-compile case, one example, one codegen check.
# Any token starting "REQ-" in such a tag or marker must be a defined requirement.
#
# Output is sorted with LC_ALL=C and holds no paths outside the tree, no dates and no host names,
# so the committed docs/traceability.md is reproducible byte for byte.
set -euo pipefail
export LC_ALL=C

usage() {
  sed -n '2,12p' "$0" | sed 's/^# \{0,1\}//' >&2
  exit 2
}

mode="${1:-}"
[[ -n "${mode}" ]] || usage
shift
root="$(cd "$(dirname "$0")/.." && pwd)"
patterns=()
while (($#)); do
  case "$1" in
    --root) root="$(cd "$2" && pwd)"; shift 2 ;;
    *) patterns+=("$1"); shift ;;
  esac
done

# --- negative control ------------------------------------------------------------------------
if [[ "${mode}" == expect-fail ]]; then
  ((${#patterns[@]})) || { echo "trace expect-fail: give at least one expected message" >&2; exit 2; }
  set +e
  out="$("$0" check --root "${root}" 2>&1)"
  rc=$?
  set -e
  printf '%s\n' "${out}"
  if ((rc == 0)); then
    echo "trace expect-fail: FAILED: the check passed on ${root##*/}, but it must fail" >&2
    exit 1
  fi
  missing=0
  for p in "${patterns[@]}"; do
    if ! grep -qF -- "${p}" <<<"${out}"; then
      echo "trace expect-fail: FAILED: expected message not reported: ${p}" >&2
      missing=1
    fi
  done
  ((missing == 0)) || exit 1
  echo "trace expect-fail: ok (check failed with exit ${rc} and reported all ${#patterns[@]} expected messages)"
  exit 0
fi

[[ "${mode}" == generate || "${mode}" == check ]] || usage

req_file="${root}/docs/requirements.md"
out_file="${root}/docs/traceability.md"
[[ -f "${req_file}" ]] || { echo "trace: ${req_file#"${root}"/} not found" >&2; exit 1; }

work="$(mktemp -d)"
trap 'rm -rf "${work}"' EXIT

# --- 1. requirements: "D<TAB>id<TAB>text" and "S<TAB>section" in document order -------------
awk '
  function flush() { if (id != "") { print "D\t" id "\t" text; id = "" } }
  /^## / { flush(); s = $0; sub(/^## +/, "", s); print "S\t" s; next }
  /^- \*\*REQ-[A-Z]+-[0-9]+\*\*/ {
    flush()
    id = $0; sub(/^- \*\*/, "", id); sub(/\*\*.*$/, "", id)
    text = $0; sub(/^- \*\*REQ-[A-Z]+-[0-9]+\*\*[ :—-]*/, "", text)
    next
  }
  id != "" && /^  +[^ ]/ { t = $0; sub(/^ +/, "", t); text = text " " t; next }
  { flush() }
  END { flush() }
' "${req_file}" >"${work}/reqs"

# --- 2. tests: "T<TAB>label<TAB>token" per named ID, "U<TAB>label" per untagged test case ------
(
  cd "${root}"
  dirs=()
  # tools/analysis.sh, tools/fuzz.sh: the analysis, coverage and fuzz gates name the requirements
  # they verify.
  for d in tests static_tests examples fuzz firmware tools/rotkit-gen tools/analysis.sh tools/fuzz.sh; do
    [[ -e "${d}" ]] && dirs+=("${d}")
  done
  ((${#dirs[@]})) || exit 0
  find "${dirs[@]}" -path tests/trace/fixtures -prune -o -type f \
    \( -name '*.cpp' -o -name '*.hpp' -o -name '*.c' -o -name '*.h' -o -name '*.cmake' \
       -o -name CMakeLists.txt -o -name '*.sh' -o -name '*.py' \) -print \
    | grep -vx 'tests/catch.hpp' | sort
) >"${work}/files"

if [[ -s "${work}/files" ]]; then
  (cd "${root}" && xargs -d '\n' awk '
    function emit_tags(label, s,   t) {
      n = 0
      while (match(s, /\[[^]]*\]/)) {
        t = substr(s, RSTART + 1, RLENGTH - 2)
        s = substr(s, RSTART + RLENGTH)
        if (t ~ /^REQ-/) { print "T\t" label "\t" t; n++ }
      }
      return n
    }
    function test_case(buf,   rest, name, label) {
      rest = buf; sub(/^.*TEST_CASE[A-Z_]*[ \t]*\(/, "", rest)
      if (!match(rest, /"([^"\\]|\\.)*"/)) return
      name = substr(rest, RSTART + 1, RLENGTH - 2)
      rest = substr(rest, RSTART + RLENGTH)
      label = "`" FILENAME "` \"" name "\""
      # the tags: the second string literal, if any
      if (match(rest, /^[ \t]*,[ \t]*"([^"\\]|\\.)*"/)) {
        rest = substr(rest, RSTART, RLENGTH)
        if (emit_tags(label, rest) > 0) return
      }
      print "U\t" label
    }
    FNR == 1 { pending = "" ; lines = 0 }
    pending != "" {
      pending = pending " " $0; lines++
      if ($0 ~ /[{)]/ || lines >= 6) { test_case(pending); pending = "" }
      next
    }
    /TEST_CASE[A-Z_]*[ \t]*\(/ && $0 !~ /^[ \t]*(\/\/|#)/ && $0 !~ /\/\/.*TEST_CASE/ {
      if ($0 ~ /"[ \t]*\)/ || $0 ~ /\{[ \t]*$/ || $0 ~ /\{.*\}/) test_case($0)
      else { pending = $0; lines = 0 }
    }
    /(\/\/|#|\*)[ \t]*covers:/ {
      s = $0; sub(/^.*covers:/, "", s)
      m = split(s, tok, /[ \t,;()]+/)
      for (i = 1; i <= m; i++) {
        t = tok[i]; sub(/[.:]+$/, "", t)
        if (t ~ /^REQ-/) print "T\t`" FILENAME "`\t" t
      }
    }
  ' <"${work}/files") >"${work}/links.raw"
else
  : >"${work}/links.raw"
fi
sort -u "${work}/links.raw" >"${work}/links"

# --- 3. join, report, write --------------------------------------------------------------------
awk -F '\t' -v errs="${work}/errors" -v md="${work}/traceability.md" '
  FNR == NR {
    if ($1 == "S") { nsec++; sec[nsec] = $2; next }
    if ($2 in idx) { print "trace: requirement " $2 " is defined twice in docs/requirements.md" > errs; next }
    nreq++; ids[nreq] = $2; idx[$2] = nreq; text[$2] = $3; secof[$2] = nsec
    if ($3 ~ /^\(pending\)/) { pending[$2] = 1; npend++ }
    next
  }
  $1 == "U" { untagged[++nun] = $2; next }
  $1 == "T" {
    label = $2; id = $3
    if (!(id in idx)) { print "trace: unknown requirement " id " named by " label > errs; next }
    if (!(label in seen)) { seen[label] = 1; labels[++nlab] = label }
    key = id SUBSEP label
    if (!(key in link)) {
      link[key] = 1; nlinks++
      cnt[id]++; byreq[id, cnt[id]] = label
      tcnt[label]++; bytest[label, tcnt[label]] = idx[id]
    }
  }
  function isort(a, n,   i, j, t) {   # insertion sort, C-locale string order (the input is sorted)
    for (i = 2; i <= n; i++) { t = a[i]; for (j = i - 1; j >= 1 && a[j] > t; j--) a[j + 1] = a[j]; a[j + 1] = t }
  }
  function nsort(a, n,   i, j, t) {
    for (i = 2; i <= n; i++) { t = a[i]; for (j = i - 1; j >= 1 && a[j] + 0 > t + 0; j--) a[j + 1] = a[j]; a[j + 1] = t }
  }
  END {
    if (nreq == 0) print "trace: no requirements found in docs/requirements.md (lines \"- **REQ-XXX-N** ...\")" > errs
    uncovered = 0
    for (i = 1; i <= nreq; i++) {
      if ((ids[i] in pending) && (ids[i] in cnt))
        print "trace: requirement " ids[i] " is marked (pending) but " cnt[ids[i]] " test(s) name it: remove the mark in docs/requirements.md" > errs
      if ((ids[i] in pending) || (ids[i] in cnt)) continue
      uncovered++
      print "trace: requirement " ids[i] " has no test (tag a TEST_CASE with [" ids[i] "] or add // covers: " ids[i] ")" > errs
    }
    print "# Requirements traceability" > md
    print "" > md
    print "Generated by `tools/trace.sh generate` from [requirements.md](requirements.md) and the test sources;" > md
    print "do not edit by hand. `tools/trace.sh check` (CTest `trace.check`) fails when this file is out of" > md
    print "date, when a requirement has no test or when a test names an unknown requirement. How tests name" > md
    print "requirements: Catch2 tags `[REQ-…]` on `TEST_CASE`s, `// covers: REQ-…` markers in compile-time" > md
    print "tests, must-not-compile cases, examples and code-generation checks (see `tools/trace.sh`)." > md
    print "" > md
    printf "**%d requirements (%d of them pending: not implemented yet, no test expected), %d tests naming at least one (%d links), %d requirements without a test.**\n", nreq, npend, nlab, nlinks, uncovered > md
    print "" > md
    print "## Requirement → tests" > md
    cur = -1
    for (i = 1; i <= nreq; i++) {
      id = ids[i]
      if (secof[id] != cur) { cur = secof[id]; print "" > md; print "### " (cur > 0 ? sec[cur] : "Requirements") > md; print "" > md }
      n = cnt[id] + 0
      printf "- **%s** (%d): %s\n", id, n, text[id] > md
      delete tmp
      for (k = 1; k <= n; k++) tmp[k] = byreq[id, k]
      isort(tmp, n)
      if (n == 0) print ((id in pending) ? "  - pending: no test yet" : "  - **no test**") > md
      for (k = 1; k <= n; k++) print "  - " tmp[k] > md
    }
    print "" > md
    print "## Test → requirements" > md
    print "" > md
    delete tmp
    for (k = 1; k <= nlab; k++) tmp[k] = labels[k]
    isort(tmp, nlab)
    for (k = 1; k <= nlab; k++) {
      label = tmp[k]; m = tcnt[label]
      delete r
      for (j = 1; j <= m; j++) r[j] = bytest[label, j]
      nsort(r, m)
      s = ""
      for (j = 1; j <= m; j++) s = s (j > 1 ? ", " : "") ids[r[j]]
      print "- " label ": " s > md
    }
    print "" > md
    print "## Test cases that name no requirement" > md
    print "" > md
    delete tmp
    for (k = 1; k <= nun; k++) tmp[k] = untagged[k]
    isort(tmp, nun)
    if (nun == 0) print "None." > md
    for (k = 1; k <= nun; k++) print "- " tmp[k] > md
    printf "trace: %d requirements (%d pending), %d tests naming at least one (%d links), %d untagged test cases, %d requirements without a test\n", nreq, npend, nlab, nlinks, nun, uncovered
  }
' "${work}/reqs" "${work}/links"
touch "${work}/errors"

status=0
if [[ -s "${work}/errors" ]]; then
  cat "${work}/errors" >&2
  status=1
fi

rel="${out_file#"${root}"/}"
if [[ "${mode}" == generate ]]; then
  cp "${work}/traceability.md" "${out_file}"
  echo "trace: wrote ${rel}"
else
  if [[ ! -f "${out_file}" ]]; then
    echo "trace: ${rel} is missing: run tools/trace.sh generate and commit it" >&2
    status=1
  elif ! cmp -s "${work}/traceability.md" "${out_file}"; then
    echo "trace: ${rel} is out of date: run tools/trace.sh generate and commit it; the difference:" >&2
    diff -u --label "${rel} (committed)" --label "${rel} (generated)" "${out_file}" "${work}/traceability.md" \
      | head -n 60 >&2 || true
    status=1
  fi
  ((status == 0)) && echo "trace: check passed"
fi
exit "${status}"
