#!/bin/sh
# The learn table of docs/benchmarks.md (issue 3, the paper's Table 3): iterations and minutes to
# the first linearly foldable net, each run bounded in time, one unfolder thread (--jobs 1).
#   bench/paper/learn_table.sh BUILD_DIR OUT_DIR PART
# PART a: L-shape (seeds 1-3), moneybox-48 (seeds 1-2), bunny-128 without transfer (seed 1).
# PART b: bunny-64 (seed 1, writes bunny-64.params.json), bunny-128 --init with those
#         parameters, bunny-128 --transfer-from-faces 64 (seed 1).
# PART c: bunny-128 --transfer-from-faces 64 and without transfer, seed 2.
# PART d: bunny-128 --init (bunny-64 seed-1 parameters) seed 2, then bunny-64 seed 2.
# PART e: bunny-128 --init with the bunny-64 seed-2 parameters, seed 1.
# PART f: bunny-128 without transfer, seed 2 (the end of part c, run on its own).
# Parts a and b run side by side on a 2-core machine, then c and d, then e.
set -eu
BUILD=${1:?build dir}
OUT=${2:?output dir}
PART=${3:?a or b}
FK="$BUILD/src/foldkit"
ROOT="$(cd "$(dirname "$0")/../.." && pwd)"
MODELS="$ROOT/../shared/models"
mkdir -p "$OUT"
[ -f "$OUT/bunny-64.off" ] || "$FK" simplify "$MODELS/classic/bunny-3674.obj" --faces 64 -o "$OUT/bunny-64.off" >/dev/null
COMMON="--unfolders 8 --population 100 --generations 100 --jobs 1"
run() {
  name=$1; limit=$2; seed=$3; shift 3
  start=$(date +%s.%N)
  set +e
  "$FK" learn "$@" $COMMON --seed "$seed" --time-limit "$limit" -o "$OUT/$name.json" \
    --params-out "$OUT/$name.params.json" >"$OUT/$name.txt" 2>"$OUT/$name.log"
  rc=$?
  set -e
  end=$(date +%s.%N)
  echo "$name seed=$seed limit=$limit exit=$rc wall=$(echo "$end - $start" | bc) s: $(tail -n 1 "$OUT/$name.txt")"
}
if [ "$PART" = a ]; then
  for s in 1 2 3; do run l-shape-s$s 120 $s "$ROOT/examples/geometry/l-shape.off"; done
  for s in 1 2; do run moneybox-48-s$s 240 $s "$ROOT/examples/geometry/moneybox-48.off"; done
  run bunny-128-s1 420 1 "$MODELS/paper/bunny-128.off"
elif [ "$PART" = c ]; then
  run bunny-128-transfer64-s2 420 2 "$MODELS/paper/bunny-128.off" --transfer-from-faces 64
  run bunny-128-s2 420 2 "$MODELS/paper/bunny-128.off"
elif [ "$PART" = d ]; then
  run bunny-128-init64-s2 420 2 "$MODELS/paper/bunny-128.off" --init "$OUT/bunny-64-s1.params.json"
  run bunny-64-s2 300 2 "$OUT/bunny-64.off"
elif [ "$PART" = f ]; then
  run bunny-128-s2 420 2 "$MODELS/paper/bunny-128.off"
elif [ "$PART" = e ]; then
  run bunny-128-init64s2-s1 420 1 "$MODELS/paper/bunny-128.off" --init "$OUT/bunny-64-s2.params.json"
else
  run bunny-64-s1 300 1 "$OUT/bunny-64.off"
  run bunny-128-init64-s1 420 1 "$MODELS/paper/bunny-128.off" --init "$OUT/bunny-64-s1.params.json"
  run bunny-128-transfer64-s1 420 1 "$MODELS/paper/bunny-128.off" --transfer-from-faces 64
fi
