#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz) in a separate clang build (build-fuzz, with ASan and
# UBSan), seeds their corpora and runs each for a bounded time, then prints executions and the
# result per target. Usage: scripts/fuzz.sh [seconds-per-target] [target...]
#   targets: obj polygon gltf draco meshopt net layout kit gpgl (default: all)
#   FOLDKIT_FUZZ_RUNS=N stops each target after N executions (or the time, whichever is first);
#   FOLDKIT_FUZZ_MAX_LEN caps the input size (default 65536).
# Seeds: meshes from ../shared/models, nets/layouts generated from examples/ by build/src/foldkit
# (if built), kit files from templates/kits, GPGL jobs from tests/data/plotter, Draco and meshopt
# payloads (and their GLBs, for gltf) written by make_compressed_seeds from the real encoders, and every
# regression input in tests/data/fuzz-regressions/. Crash inputs land in build-fuzz/crashes/;
# once fixed, copy them to tests/data/fuzz-regressions/ with the extension of their parser
# (.obj .off .ply .stl .gltf .glb for the mesh loaders, .net.json, .layout.json, .toml, .gpgl)
# so test_mesh and test_reliability replay them.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
BUILD=${FOLDKIT_FUZZ_BUILD:-$ROOT/build-fuzz}
SECONDS_PER_TARGET=${1:-60}
shift || true
TARGETS=${*:-obj polygon gltf draco meshopt net layout kit gpgl}
RUNS=${FOLDKIT_FUZZ_RUNS:--1}
MAX_LEN=${FOLDKIT_FUZZ_MAX_LEN:-65536}
MODELS=${FOLDKIT_SHARED_MODELS:-$ROOT/../shared/models}
FOLDKIT=${FOLDKIT_BINARY:-$ROOT/build/src/foldkit}
REG=$ROOT/tests/data/fuzz-regressions

cmake -S "$ROOT" -B "$BUILD" -G Ninja -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DFOLDKIT_FUZZ=ON -DFOLDKIT_BUILD_TESTS=OFF \
  -DCMAKE_CXX_FLAGS="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer" >/dev/null
# shellcheck disable=SC2086
cmake --build "$BUILD" -j"$(nproc)" --target $(for t in $TARGETS; do printf 'fuzz_%s ' "$t"; done) make_compressed_seeds

S=$BUILD/seeds
rm -rf "$S"
mkdir -p "$S"/{obj,polygon,gltf,draco,meshopt,net,layout,kit,gpgl} "$BUILD/corpus" "$BUILD/crashes"
# Draco and meshopt payloads from the encoders (their whole GLBs seed fuzz_gltf too).
ASAN_OPTIONS=detect_leaks=0 "$BUILD/tests/fuzz/make_compressed_seeds" "$S/draco" "$S/meshopt" "$S/gltf" >/dev/null
# Mesh seeds: files under 64 KiB (bigger ones make a sanitized run take a second each, and
# libFuzzer would spend its time replaying them instead of mutating); whole files; the polygon target's first byte picks off(0)/ply(1)/stl(2).
add_mesh_seed() {  # file name-in-corpus
  case "$1" in
    *.obj) cp "$1" "$S/obj/$2.obj" ;;
    *.off) { printf '\x00'; cat "$1"; } >"$S/polygon/$2.off" ;;
    *.ply) { printf '\x01'; cat "$1"; } >"$S/polygon/$2.ply" ;;
    *.stl) { printf '\x02'; cat "$1"; } >"$S/polygon/$2.stl" ;;
    *.gltf | *.glb) cp "$1" "$S/gltf/$2.${1##*.}" ;;
  esac
}
i=0
while IFS= read -r -d '' f; do
  i=$((i + 1))
  add_mesh_seed "$f" "$i"
done < <(find "$MODELS" "$ROOT/examples" -type f \( -name '*.obj' -o -name '*.off' -o -name '*.ply' \
  -o -name '*.stl' -o -name '*.gltf' -o -name '*.glb' \) -size -64k -print0 2>/dev/null)
# Nets and layouts: made by the program itself from a few small examples.
if [ -x "$FOLDKIT" ]; then
  for m in "$ROOT"/examples/geometry/*.off; do
    [ -f "$m" ] || continue
    n=$(basename "$m" .off)
    "$FOLDKIT" net "$m" --tree bfs -o "$S/net/$n.net.json" >/dev/null 2>&1 || continue
    mkdir -p "$S/sheets"
    "$FOLDKIT" layout "$S/net/$n.net.json" -o "$S/sheets/$n.svg" --layout "$S/layout/$n.layout.json" \
      >/dev/null 2>&1 || true
  done
  rm -rf "$S/sheets"
else
  echo "note: $FOLDKIT not built; net/layout corpora start from tests/data only" >&2
fi
cp "$ROOT"/tests/data/layout/*.layout.json "$S/layout/" 2>/dev/null || true
cp "$ROOT"/templates/kits/*.toml "$S/kit/" 2>/dev/null || true
cp "$ROOT"/tests/data/plotter/*.gpgl "$S/gpgl/" 2>/dev/null || true
# Regression inputs seed the corpora too.
for f in "$REG"/*; do
  [ -f "$f" ] || continue
  b=$(basename "$f")
  case "$b" in
    *.net.json) cp "$f" "$S/net/" ;;
    *.layout.json) cp "$f" "$S/layout/" ;;
    *.toml) cp "$f" "$S/kit/" ;;
    *.gpgl) cp "$f" "$S/gpgl/" ;;
    *) add_mesh_seed "$f" "reg-$b" ;;
  esac
done

status=0
summary=$BUILD/fuzz-summary.txt
printf '%-14s %8s %12s %10s %8s %s\n' target seconds executions exec/s corpus result | tee "$summary"
for t in $TARGETS; do
  mkdir -p "$BUILD/corpus/$t"
  log="$BUILD/fuzz_$t.log"
  set +e
  ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=1 UBSAN_OPTIONS=print_stacktrace=1 \
    "$BUILD/tests/fuzz/fuzz_$t" "$BUILD/corpus/$t" "$S/$t" -max_total_time="$SECONDS_PER_TARGET" \
    -max_len="$MAX_LEN" -runs="$RUNS" -rss_limit_mb=2048 -timeout=10 -print_final_stats=1 \
    -artifact_prefix="$BUILD/crashes/$t-" >"$log" 2>&1
  rc=$?
  set -e
  execs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
  rate=$(grep -o 'stat::average_exec_per_sec: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo '?')
  units=$(find "$BUILD/corpus/$t" -type f | wc -l)
  if [ $rc -eq 0 ]; then result=ok; else result="FAILED (rc $rc, see $log)"; status=1; fi
  printf '%-14s %8s %12s %10s %8s %s\n' "fuzz_$t" "$SECONDS_PER_TARGET" "$execs" "$rate" "$units" "$result" | tee -a "$summary"
done
ls "$BUILD/crashes" 2>/dev/null | sed 's/^/crash input: /' || true
exit $status
