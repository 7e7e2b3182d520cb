#!/usr/bin/env bash
# Issue 16's table: pages, pieces and seams without a tab on A4 at a fixed printed size (the
# model's largest extent), per model: `foldkit unfold MODEL --seed 1 --max-pieces 8` then
# `foldkit layout NET --paper a4 --scale S` (S = size / largest bounding-box extent).
# Usage: bench/sheets/sheets_table.sh [OUT_DIR] [--print-size] [extra unfold args...]
#   --print-size: unfold is told the printed size too (--scale S --paper a4: nets that fit the page).
#   FOLDKIT: the binary (default build/src/foldkit); SHARED: the shared models folder.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
FOLDKIT=${FOLDKIT:-$ROOT/build/src/foldkit}
SHARED=${SHARED:-$ROOT/../shared/models}
OUT=${1:-$(mktemp -d)}
shift || true
print_size=0
if [ "${1:-}" = "--print-size" ]; then print_size=1; shift; fi
mkdir -p "$OUT"
# shellcheck source=table_rows.sh
source "$ROOT/bench/sheets/table_rows.sh"
printf '| model (size) | pages / pieces | seams without a tab | glue strips | narrow slits (found → kept) | unfold s |\n'
printf '|---|---|---|---|---|---|\n'
for row in "${table_rows[@]}"; do
  read_table_row "$row"
  extent=$("$FOLDKIT" info "$path" --json | python3 -c 'import json,sys; b=json.load(sys.stdin)["bbox_size_mm"]; print(max(b))')
  scale=$(python3 -c "print($size / $extent)")
  start=$(date +%s.%N)
  size_args=()
  if ((print_size)); then size_args=(--scale "$scale" --paper a4); fi
  "$FOLDKIT" unfold "$path" --seed 1 --max-pieces 8 "${size_args[@]}" -o "$OUT/$name.net.json" "$@" >"$OUT/$name.unfold.txt"
  secs=$(python3 -c "print(f'{$(date +%s.%N) - $start:.1f}')")
  "$FOLDKIT" layout "$OUT/$name.net.json" --paper a4 --scale "$scale" -o "$OUT/$name.pdf" \
    --layout "$OUT/$name.layout.json" >/dev/null 2>"$OUT/$name.layout.err" || true
  python3 - "$OUT/$name.layout.json" "$OUT/$name.net.json" "$(basename "$model") ($size mm)" "$secs" <<'PY'
import json, sys
L = json.load(open(sys.argv[1])); N = json.load(open(sys.argv[2]))
u = json.loads(N.get("extras", "{}")) if isinstance(N.get("extras"), str) else N.get("extras", {})
uf = u.get("unfold", {})
seams = len(L.get("seams", []))
print(f"| {sys.argv[3]} | {len(L['pages'])} / {len(L.get('pieces', []))} | {L['untabbed_seams']} of {seams} | "
      f"{L.get('glue_strips', 0)} | {uf.get('narrow_slits_found', '?')} → {uf.get('narrow_slits', '?')} | {sys.argv[4]} |")
PY
done
echo "outputs in $OUT" >&2
