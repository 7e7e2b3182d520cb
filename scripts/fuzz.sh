#!/usr/bin/env bash
# Builds the libFuzzer targets in a separate clang build (build-fuzz), seeds their corpora from
# ../shared/models and runs each for a bounded time. Usage: scripts/fuzz.sh [seconds-per-target]
# Crash inputs land in build-fuzz/crashes/; once fixed, copy them to tests/data/fuzz-regressions/
# with the loader's extension (.obj, .off, .ply, .stl, .gltf, .glb) so test_mesh replays them.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${FOLDKIT_FUZZ_BUILD:-$ROOT/build-fuzz}
SECONDS_PER_TARGET=${1:-60}
MODELS=${FOLDKIT_SHARED_MODELS:-$ROOT/../shared/models}

cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DFOLDKIT_FUZZ=ON -DFOLDKIT_BUILD_TESTS=OFF \
  -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address -fno-omit-frame-pointer" >/dev/null
cmake --build "$BUILD" --target fuzz_obj fuzz_polygon fuzz_gltf -j2

# Seed corpora: small files whole; the polygon target's first byte picks off(0)/ply(1)/stl(2).
rm -rf "$BUILD/seeds"
mkdir -p "$BUILD/seeds/obj" "$BUILD/seeds/polygon" "$BUILD/seeds/gltf" "$BUILD/corpus" "$BUILD/crashes"
i=0
while IFS= read -r -d '' f; do
  i=$((i + 1))
  case "$f" in
    *.obj) cp "$f" "$BUILD/seeds/obj/$i.obj" ;;
    *.off) { printf '\x00'; cat "$f"; } >"$BUILD/seeds/polygon/$i.off" ;;
    *.ply) { printf '\x01'; cat "$f"; } >"$BUILD/seeds/polygon/$i.ply" ;;
    *.stl) { printf '\x02'; cat "$f"; } >"$BUILD/seeds/polygon/$i.stl" ;;
    *.gltf | *.glb) cp "$f" "$BUILD/seeds/gltf/$i.${f##*.}" ;;
  esac
done < <(find "$MODELS" -type f \( -name '*.obj' -o -name '*.off' -o -name '*.ply' -o -name '*.stl' \
  -o -name '*.gltf' -o -name '*.glb' \) -size -1000k -print0)
# Regression inputs seed the corpora too.
for f in "$ROOT"/tests/data/fuzz-regressions/*; do
  [ -f "$f" ] || continue
  case "$f" in
    *.obj) cp "$f" "$BUILD/seeds/obj/" ;;
    *.off) { printf '\x00'; cat "$f"; } >"$BUILD/seeds/polygon/$(basename "$f")" ;;
    *.ply) { printf '\x01'; cat "$f"; } >"$BUILD/seeds/polygon/$(basename "$f")" ;;
    *.stl) { printf '\x02'; cat "$f"; } >"$BUILD/seeds/polygon/$(basename "$f")" ;;
    *.gltf | *.glb) cp "$f" "$BUILD/seeds/gltf/" ;;
  esac
done

status=0
printf '%-14s %12s %10s %s\n' target executions exec/s result
for t in obj polygon gltf; do
  mkdir -p "$BUILD/corpus/$t"
  log="$BUILD/fuzz_$t.log"
  set +e
  ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 \
    "$BUILD/tests/fuzz/fuzz_$t" "$BUILD/corpus/$t" "$BUILD/seeds/$t" -max_total_time="$SECONDS_PER_TARGET" \
    -max_len=200000 -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 \
    -artifact_prefix="$BUILD/crashes/$t-" >"$log" 2>&1
  rc=$?
  set -e
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
  rate=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
  if [ $rc -eq 0 ]; then result=ok; else result="FAILED (rc $rc, see $log)"; status=1; fi
  printf '%-14s %12s %10s %s\n' "fuzz_$t" "$execs" "$rate" "$result"
done
ls "$BUILD/crashes" 2>/dev/null | sed 's/^/crash input: /' || true
exit $status
