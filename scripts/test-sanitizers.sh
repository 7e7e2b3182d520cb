#!/usr/bin/env bash
# Sanitizer job: builds foldkit and its tests with AddressSanitizer and UndefinedBehaviorSanitizer
# (FOLDKIT_SANITIZE=ON) in a build directory of its own (build-asan, or $FOLDKIT_ASAN_BUILD_DIR)
# and runs the whole CTest suite there. Exits non-zero if a test fails or if any process of the
# suite (test executables and the foldkit binaries they run) made a sanitizer report.
# Usage: [FOLDKIT_ASAN_JOBS=N] scripts/test-sanitizers.sh [ctest args...]
#   FOLDKIT_ASAN_JOBS: parallel compile jobs and parallel tests (default: nproc).
#   FOLDKIT_WERROR=ON|OFF (CI: .ci/run sets ON): compiler warnings are errors in this build too,
#   as in scripts/build.sh; unset, the option keeps the build directory's setting (OFF in a new one).
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD_DIR="${FOLDKIT_ASAN_BUILD_DIR:-$ROOT/build-asan}"
JOBS="${FOLDKIT_ASAN_JOBS:-$(nproc)}"
WERROR=()
if [[ -n "${FOLDKIT_WERROR:-}" ]]; then WERROR=(-DFOLDKIT_WERROR="$FOLDKIT_WERROR"); fi

# -O1 keeps the sanitized suite fast enough for CI; -g1 gives file:line in reports.
start=$SECONDS
cmake -S "$ROOT" -B "$BUILD_DIR" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" -DFOLDKIT_SANITIZE=ON "${WERROR[@]}" >/dev/null
cmake --build "$BUILD_DIR" -j"$JOBS"
echo "sanitizer job: build took $((SECONDS - start)) s"

# A child process's report (the CLI tests run the sanitized foldkit binary and may only look at
# its exit code) must fail the job too, so:
# - ASan and LSan reports go to files in $REPORTS (log_path), checked after the suite;
# - every sanitizer error exits 66 (ASan, UBSan) or 23 (LSan), never one of foldkit's own codes
#   (0, 1, 2, 3, 130), so a test that expects "exit 1" does not pass on a sanitizer abort;
# - UBSan halts on its first report (halt_on_error; the build keeps -fsanitize-recover so the
#   report names the spot). GCC's combined runtime ignores log_path for UBSan, so its reports
#   stay on stderr and are also searched for in the CTest log.
REPORTS="$BUILD_DIR/sanitizer-reports"
rm -rf "$REPORTS"
mkdir -p "$REPORTS"
export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=0:strict_string_checks=1:detect_stack_use_after_return=0:exitcode=66:log_path=$REPORTS/asan}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-halt_on_error=1:print_stacktrace=1:exitcode=66}"
# Third-party caches that are never freed (scripts/lsan.supp says which and why).
export LSAN_OPTIONS="${LSAN_OPTIONS:-suppressions=$ROOT/scripts/lsan.supp:print_suppressions=0}"

start=$SECONDS
status=0
# The corpus test (label "corpus": every shared model through unfold and check, minutes even
# unsanitized) is left out here; its code paths run sanitized through the mesh and unfold tests.
ctest --test-dir "$BUILD_DIR" --output-on-failure -j"$JOBS" --timeout 900 -LE corpus "$@" || status=$?
echo "sanitizer job: test suite took $((SECONDS - start)) s"

shopt -s nullglob
reports=("$REPORTS"/*)
if ((${#reports[@]})); then
  echo "sanitizer job: ${#reports[@]} AddressSanitizer/LeakSanitizer report(s):" >&2
  for f in "${reports[@]}"; do  # the top of each stack; the whole report stays in the file
    echo "==== $f" >&2
    head -n 30 "$f" | cut -c1-300 >&2
    grep -m1 "^SUMMARY" "$f" | cut -c1-300 >&2 || true
  done
  status=1
fi
log="$BUILD_DIR/Testing/Temporary/LastTest.log"
if [ -f "$log" ] && grep -E -n "runtime error:|ERROR: (Address|Leak|UndefinedBehavior)Sanitizer" "$log" >&2; then
  echo "sanitizer job: sanitizer report(s) in the CTest output (lines above, in $log)" >&2
  status=1
fi
if ((status == 0)); then echo "sanitizer job: passed, no sanitizer report"; fi
exit "$status"
