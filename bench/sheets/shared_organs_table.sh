#!/bin/bash
# Usage: bench/sheets/shared_organs_table.sh [OUT_DIR]; FOLDKIT: the binary (default build/src/foldkit).
# The issue-16 target rows "../shared/models organs at 150/200/250 faces". Edit the unfold line
# (drop --scale/--paper) to measure the search that does not know the print size.
# shared organs at 150/200/250 faces, largest extent 120 mm on A4
ROOT=$(cd "$(dirname "$0")/../.." && pwd); SHARED=${SHARED:-$ROOT/../shared/models}
F=${FOLDKIT:-$ROOT/build/src/foldkit}; OUT=${1:-$(mktemp -d)}; mkdir -p $OUT
echo "| organ | faces | pages / pieces | untabbed | narrow (found → kept) | unfold s |"
echo "|---|---|---|---|---|---|"
for m in heart_left_ventricle kidney_left stomach; do for n in 150 200 250; do
  ext=$($F info $SHARED/organs/$m.obj --json | python3 -c "import json,sys; print(max(json.load(sys.stdin)[\"bbox_size_mm\"]))"); sc=$(python3 -c "print(120/$ext)")
  s=$(date +%s.%N)
  $F unfold $SHARED/organs/$m.obj --faces $n --seed 1 --scale $sc --paper a4 -o $OUT/$m-$n.net.json > $OUT/$m-$n.txt 2>/dev/null
  t=$(python3 -c "print(f'{$(date +%s.%N)-$s:.1f}')")
  $F layout $OUT/$m-$n.net.json --paper a4 --scale $sc -o $OUT/$m-$n.pdf --layout $OUT/$m-$n.layout.json > /dev/null 2>&1
  python3 - $OUT/$m-$n.layout.json $OUT/$m-$n.net.json $m $n $t <<'PY'
import json,sys
L=json.load(open(sys.argv[1]));N=json.load(open(sys.argv[2]));u=N.get("extras",{});u=json.loads(u) if isinstance(u,str) else u;uf=u.get("unfold",{})
print(f"| {sys.argv[3]} | {sys.argv[4]} | {len(L['pages'])} / {len(L.get('pieces',[]))} | {L['untabbed_seams']} of {len(L.get('seams',[]))} | {uf.get('narrow_slits_found')} → {uf.get('narrow_slits')} | {sys.argv[5]} |")
PY
done; done
