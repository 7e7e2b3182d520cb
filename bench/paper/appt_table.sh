#!/bin/sh
# The APPT table of docs/benchmarks.md (issue 3, the paper's Table 2): arbitrary vs optimised
# nets of the L-shape, the star, the moneybox-48, bunny-64 and the fish-96, with small
# --nets/--plans and a per-plan time limit (timeouts count at the limit), one unfolder thread.
#   bench/paper/appt_table.sh BUILD_DIR LEARN_DIR OUT_DIR [NETS] [PLANS] [PLAN_LIMIT] [MOTION_CHECK]
# LEARN_DIR is learn_table.sh's output (l-shape-s1, moneybox-48-s1, bunny-64-s1 parameters and
# bunny-64.off); the star and the fish get their targets from a bounded `learn` run here.
set -eu
BUILD=${1:?build dir}
LEARN=${2:?learn_table.sh output dir}
OUT=${3:?output dir}
NETS=${4:-4}
PLANS=${5:-2}
PT=${6:-5}
MC=${7:-certified}
FK="$BUILD/src/foldkit"
ROOT="$(cd "$(dirname "$0")/../.." && pwd)"
MODELS="$ROOT/../shared/models"
G="--population 100 --generations 100 --jobs 1"
mkdir -p "$OUT"
for m in star:"$MODELS/classic/star.off" fish-96:"$ROOT/examples/geometry/fish-96.off"; do
  name=${m%%:*}; path=${m#*:}
  [ -f "$OUT/$name.params.json" ] || "$FK" learn "$path" --unfolders 8 $G --seed 1 --time-limit 120 \
    -o "$OUT/$name.learn.json" --params-out "$OUT/$name.params.json" >"$OUT/$name.learn.txt" 2>/dev/null || true
done
for m in l-shape:"$ROOT/examples/geometry/l-shape.off":"$LEARN/l-shape-s1.params.json" \
         star:"$MODELS/classic/star.off":"$OUT/star.params.json" \
         moneybox-48:"$ROOT/examples/geometry/moneybox-48.off":"$LEARN/moneybox-48-s1.params.json" \
         bunny-64:"$LEARN/bunny-64.off":"$LEARN/bunny-64-s1.params.json" \
         fish-96:"$ROOT/examples/geometry/fish-96.off":"$OUT/fish-96.params.json"; do
  name=${m%%:*}; rest=${m#*:}; path=${rest%%:*}; params=${rest#*:}
  "$FK" appt "$path" --nets "$NETS" --plans "$PLANS" --plan-time-limit "$PT" --motion-check "$MC" $G \
    --seed 1 --params "$params" 2>"$OUT/appt-$name.log" >"$OUT/appt-$name.txt"
  sed -n 4p "$OUT/appt-$name.txt"
done
