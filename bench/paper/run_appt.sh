#!/bin/sh
# APPT (the paper's Table 2) on the star and on bunny-64, with small --nets/--plans.
#   bench/paper/run_appt.sh BUILD_DIR OUT_DIR [NETS] [PLANS] [PLAN_TIME_LIMIT] [PARAMS_DIR]
# PARAMS_DIR may hold star.params.json / bunny-64.params.json from `foldkit learn`; without
# them appt learns its own targets with a bounded run first.
set -eu
BUILD=${1:?build dir}
OUT=${2:?output dir}
NETS=${3:-5}
PLANS=${4:-3}
PT=${5:-10}
PDIR=${6:-}
FK="$BUILD/src/foldkit"
MODELS="$(dirname "$0")/../../../shared/models"
mkdir -p "$OUT"
[ -f "$OUT/bunny-64.off" ] || "$FK" simplify "$MODELS/classic/bunny-3674.obj" --faces 64 -o "$OUT/bunny-64.off"
for m in star:"$MODELS/classic/star.off" bunny-64:"$OUT/bunny-64.off"; do
  name=${m%%:*}; path=${m#*:}
  extra=""
  if [ -n "$PDIR" ] && [ -f "$PDIR/$name.params.json" ]; then extra="--params $PDIR/$name.params.json"; fi
  "$FK" appt "$path" --nets "$NETS" --plans "$PLANS" --plan-time-limit "$PT" --population 100 --generations 100 \
    --seed 1 $extra 2>"$OUT/appt-$name.log" | tee "$OUT/appt-$name.txt"
done
