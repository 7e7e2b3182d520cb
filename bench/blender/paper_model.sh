#!/usr/bin/env bash
# Issue 16's table on the other tool: Blender's Export Paper Model add-on (Debian's `blender`,
# which bundles it; `apt-get install blender`), headless, on the same meshes at the same printed
# size (the model's largest extent) on A4, islands limited to the page less its margin and tabs.
# Prints, per row: islands, pages, tabs, and how many tabs are lower than 1 mm and 2 mm, and the
# lowest (the add-on narrows a tab on a slit to the slit's angle instead of leaving it out;
# foldkit's layout prints no tab under 1 mm, and its search counts a slit without room for 2 mm
# as narrow).
# Usage: bench/blender/paper_model.sh [OUT_DIR]; BLENDER: the binary (default blender); SHARED:
# the shared models folder.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
BLENDER=${BLENDER:-blender}
SHARED=${SHARED:-$ROOT/../shared/models}
OUT=${1:-$(mktemp -d)}
mkdir -p "$OUT"
# shellcheck source=../sheets/table_rows.sh
source "$ROOT/bench/sheets/table_rows.sh"
printf '| model (size) | islands | pages | tabs | under 1 mm | under 2 mm | lowest tab | s |\n|---|---|---|---|---|---|---|---|\n'
for row in "${table_rows[@]}"; do
  read_table_row "$row"
  start=$(date +%s.%N)
  "$BLENDER" -b --factory-startup -P "$ROOT/bench/blender/paper_model.py" -- "$path" "$size" "$OUT/$name.svg" \
    >"$OUT/$name.log" 2>&1 || true
  secs=$(python3 -c "print(f'{$(date +%s.%N) - $start:.1f}')")
  python3 - "$OUT/$name.log" "$(basename "$model") ($size mm)" "$secs" <<'PY'
import json, sys
line = next((l for l in open(sys.argv[1]) if l.startswith("PAPER_MODEL ")), None)
if line is None:
    print(f"| {sys.argv[2]} | failed (see the log) | | | | | | {sys.argv[3]} |")
else:
    r = json.loads(line[len("PAPER_MODEL "):])
    print(f"| {sys.argv[2]} | {r['islands']} | {r['pages']} | {r['tabs']} | {r['tabs_under_1mm']} | "
          f"{r['tabs_under_2mm']} | {r['lowest_tab_mm']} mm | {sys.argv[3]} |")
PY
done
echo "outputs in $OUT" >&2
