#!/bin/sh
# Learning benchmarks of docs/paper-method.md: bunny-64 (bunny-3674 simplified to 64 faces) and
# bunny-128 with and without transfer learning, each bounded in time. Usage:
#   bench/paper/run_learn.sh BUILD_DIR OUT_DIR [TIME_LIMIT_S] [POPULATION] [GENERATIONS] [UNFOLDERS]
set -eu
BUILD=${1:?build dir}
OUT=${2:?output dir}
LIMIT=${3:-600}
POP=${4:-100}
GEN=${5:-100}
K=${6:-8}
FK="$BUILD/src/foldkit"
MODELS="$(dirname "$0")/../../../shared/models"
mkdir -p "$OUT"
"$FK" simplify "$MODELS/classic/bunny-3674.obj" --faces 64 -o "$OUT/bunny-64.off"
COMMON="--unfolders $K --population $POP --generations $GEN --seed 1 --jobs 2 --time-limit $LIMIT"
run() {
  name=$1; shift
  start=$(date +%s.%N)
  set +e
  "$FK" learn "$@" $COMMON -o "$OUT/$name.json" --params-out "$OUT/$name.params.json" 2>"$OUT/$name.log"
  rc=$?
  set -e
  end=$(date +%s.%N)
  echo "$name exit=$rc wall=$(echo "$end - $start" | bc) s: $(tail -n 1 "$OUT/$name.log")"
}
run bunny-64 "$OUT/bunny-64.off"
run bunny-128 "$MODELS/paper/bunny-128.off"
run bunny-128-transfer "$MODELS/paper/bunny-128.off" --transfer-from-faces 64
