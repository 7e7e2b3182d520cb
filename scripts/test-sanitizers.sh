#!/usr/bin/env bash
# Sanitizer job: builds foldkit and its tests with AddressSanitizer and UndefinedBehaviorSanitizer
# (FOLDKIT_SANITIZE=ON) in a build directory of its own (build-asan, or $FOLDKIT_ASAN_BUILD_DIR)
# and runs the whole CTest suite there. Any sanitizer report fails the test that triggered it.
# Usage: scripts/test-sanitizers.sh [ctest args...]
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD_DIR="${FOLDKIT_ASAN_BUILD_DIR:-$ROOT/build-asan}"

# -O1 keeps the sanitized suite fast enough for CI; -g1 gives file:line in reports.
cmake -S "$ROOT" -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DFOLDKIT_SANITIZE=ON >/dev/null
cmake --build "$BUILD_DIR" -j"$(nproc)"

# halt_on_error makes every UBSan finding fatal (the build keeps -fsanitize-recover, so the
# report still names the spot); leaks are reported at exit like any other error.
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=0}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1}"
if [ -f "$ROOT/scripts/lsan.supp" ]; then
  export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$ROOT/scripts/lsan.supp:print_suppressions=0}"
fi
ctest --test-dir "$BUILD_DIR" --output-on-failure -j"$(nproc)" --timeout 900 "$@"
