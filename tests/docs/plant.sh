#!/usr/bin/env bash
# tests/docs/plant.sh — controls of tools/docs_check.sh on a copy of the tree with one planted line.
#
#   tests/docs/plant.sh ROOT fail RULE FILE LINE   the check must pass on the copy, then fail once
#                                                  LINE is appended to FILE, reporting RULE at
#                                                  exactly FILE's new last line
#   tests/docs/plant.sh ROOT pass FILE LINE        the check must still pass with LINE appended
#
# The copy (a temporary directory, removed on exit) holds what the check reads: README.md,
# CHANGELOG.md, docs/, benchmarks/*.md and include/rotkit/, and the check itself.
set -euo pipefail
root="$(cd "$1" && pwd)"; want="$2"; shift 2
rule=""
if [[ "${want}" == fail ]]; then rule="$1"; shift; fi
file="$1"; line="$2"
tmp="$(mktemp -d "${TMPDIR:-/tmp}/rotkit-docs-check.XXXXXX")"
trap 'rm -rf "${tmp}"' EXIT
mkdir -p "${tmp}/include" "${tmp}/benchmarks" "${tmp}/tools"
cp -R "${root}/docs" "${tmp}/docs"
cp -R "${root}/include/rotkit" "${tmp}/include/rotkit"
cp "${root}/README.md" "${root}/CHANGELOG.md" "${tmp}/"
cp "${root}"/benchmarks/*.md "${tmp}/benchmarks/" 2>/dev/null || true
cp "${root}/tools/docs_check.sh" "${tmp}/tools/"
check=(bash "${tmp}/tools/docs_check.sh")
[[ -f "${tmp}/${file}" ]] || { echo "plant: ${file} not found in the copy" >&2; exit 2; }
if ! "${check[@]}" check --root "${tmp}"; then
  echo "plant: FAILED: the check fails on the copy before anything is planted" >&2
  exit 1
fi
printf '%s\n' "${line}" >>"${tmp}/${file}"
case "${want}" in
  fail)
    n="$(wc -l <"${tmp}/${file}")"
    exec "${check[@]}" expect-fail --root "${tmp}" "docs-check: ${rule}: ${file}:$((n)):" ;;
  pass) exec "${check[@]}" check --root "${tmp}" ;;
  *) echo "plant: give fail or pass" >&2; exit 2 ;;
esac
