#!/usr/bin/env bash
# Checks that every C++ file of the tree is formatted by .clang-format (clang-format 14, Debian
# package clang-format-14); exits 1 naming the files that are not. --fix formats them in place.
# ctest runs it as `format.check` (issue 18 item 5); without clang-format it exits 77 (skipped).
set -euo pipefail
cd "$(dirname "$0")/.."
CLANG_FORMAT=${CLANG_FORMAT:-$(command -v clang-format-14 || command -v clang-format || true)}
if [ -z "$CLANG_FORMAT" ]; then
  echo "check-format: clang-format-14 not found (apt install clang-format-14); skipped" >&2
  exit 77
fi
# The tree's C++ files: tracked ones when this is a git checkout, else every one under the sources.
if git rev-parse --is-inside-work-tree >/dev/null 2>&1; then
  mapfile -t files < <(git ls-files '*.cpp' '*.hpp' '*.h' | grep -v '^tests/data/')
else
  mapfile -t files < <(find src plotter python tests tools examples -name '*.cpp' -o -name '*.hpp' -o -name '*.h' | grep -v '^tests/data/')
fi
if [ "${1:-}" = "--fix" ]; then
  "$CLANG_FORMAT" -i "${files[@]}"
  exit 0
fi
# One run over every file; clang-format names each place it would change as FILE:LINE:COL: error.
if ! out=$("$CLANG_FORMAT" --dry-run --Werror "${files[@]}" 2>&1); then
  echo "check-format: files not formatted by .clang-format (fix: scripts/check-format.sh --fix):" >&2
  grep -o '^[^:]*:[0-9]*:[0-9]*: error' <<<"$out" | cut -d: -f1 | sort -u | sed 's/^/  /' >&2
  exit 1
fi
echo "check-format: ${#files[@]} files formatted"
