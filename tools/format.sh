#!/usr/bin/env bash
# tools/format.sh — every C and C++ file of the repository is formatted by .clang-format.
#
#   tools/format.sh check    fail, listing each file clang-format would change (CI runs this)
#   tools/format.sh apply    rewrite those files in place
#
# Files: every tracked *.hpp, *.cpp, *.h and *.c (git ls-files). The formatter is clang-format-19
# (Debian package clang-format-19, installed by tools/install-deps.sh): the output of clang-format
# differs between major versions, so one version is the reference.
set -euo pipefail
export LC_ALL=C
cd "$(dirname "$0")/.."

mode="${1:-}"
case "${mode}" in
  check | apply) ;;
  *) sed -n '2,5p' "$0" | sed 's/^# \{0,1\}//' >&2; exit 2 ;;
esac
fmt="${CLANG_FORMAT:-clang-format-19}"
command -v "${fmt}" >/dev/null || { echo "format: ${fmt} not found (tools/install-deps.sh)" >&2; exit 2; }

mapfile -t files < <(git ls-files -- '*.hpp' '*.cpp' '*.h' '*.c')
if [[ "${mode}" == apply ]]; then
  printf '%s\0' "${files[@]}" | xargs -0 -n 32 -P 2 "${fmt}" --style=file -i
  exit 0
fi
bad=0
for f in "${files[@]}"; do
  if ! "${fmt}" --style=file "${f}" | cmp -s - "${f}"; then
    echo "format: ${f} differs from clang-format (tools/format.sh apply)"
    bad=1
  fi
done
if ((bad)); then exit 1; fi
echo "format: ${#files[@]} files formatted"
