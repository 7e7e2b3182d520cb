#!/usr/bin/env bash
# Sheets of organ-like blobs that are in no shared folder (issue 16: judged on models beyond the
# listed ones): four random lobed ellipsoids (an icosphere of 1,280 faces, displaced by five
# random lobes and scaled per axis; seeds 1-4, stdlib Python, so the same on every machine),
# each through `foldkit make BLOB --faces 200 --height H` at 120 and 200 mm on A4.
# Usage: bench/sheets/blobs_table.sh [OUT_DIR]; FOLDKIT: the binary (default build/src/foldkit).
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/../.." && pwd)
FOLDKIT=${FOLDKIT:-$ROOT/build/src/foldkit}
OUT=${1:-$(mktemp -d)}
mkdir -p "$OUT"
python3 - "$OUT" <<'PY'
import math, random, sys
def icosphere(levels):
    t = (1 + 5 ** 0.5) / 2
    V = [(-1, t, 0), (1, t, 0), (-1, -t, 0), (1, -t, 0), (0, -1, t), (0, 1, t), (0, -1, -t), (0, 1, -t),
         (t, 0, -1), (t, 0, 1), (-t, 0, -1), (-t, 0, 1)]
    V = [tuple(c / math.sqrt(sum(x * x for x in v)) for c in v) for v in V]
    F = [(0, 11, 5), (0, 5, 1), (0, 1, 7), (0, 7, 10), (0, 10, 11), (1, 5, 9), (5, 11, 4), (11, 10, 2), (10, 7, 6),
         (7, 1, 8), (3, 9, 4), (3, 4, 2), (3, 2, 6), (3, 6, 8), (3, 8, 9), (4, 9, 5), (2, 4, 11), (6, 2, 10),
         (8, 6, 7), (9, 8, 1)]
    for _ in range(levels):
        cache, NF = {}, []
        def mid(a, b):
            k = (min(a, b), max(a, b))
            if k not in cache:
                p = [(V[a][i] + V[b][i]) / 2 for i in range(3)]
                n = math.sqrt(sum(x * x for x in p))
                V.append(tuple(x / n for x in p))
                cache[k] = len(V) - 1
            return cache[k]
        for a, b, c in F:
            ab, bc, ca = mid(a, b), mid(b, c), mid(c, a)
            NF += [(a, ab, ca), (b, bc, ab), (c, ca, bc), (ab, bc, ca)]
        F = NF
    return V, F
for seed in range(1, 5):
    random.seed(seed)
    V, F = icosphere(3)
    lobes = [(tuple(random.gauss(0, 1) for _ in range(3)), random.uniform(-0.35, 0.5), random.uniform(1.5, 4))
             for _ in range(5)]
    sx, sy, sz = random.uniform(0.6, 1.0), random.uniform(0.9, 1.4), random.uniform(0.5, 0.9)
    with open(f"{sys.argv[1]}/blob{seed}.obj", "w") as f:
        for v in V:
            r = 1.0
            for d, a, k in lobes:
                n = math.sqrt(sum(x * x for x in d))
                r += a * math.exp(k * (sum(d[i] / n * v[i] for i in range(3)) - 1))
            f.write("v %.5f %.5f %.5f\n" % (v[0] * r * sx * 40, v[1] * r * sy * 40, v[2] * r * sz * 40))
        for a, b, c in F:
            f.write("f %d %d %d\n" % (a + 1, b + 1, c + 1))
PY
echo "| blob | height | pages / pieces | untabbed | glue strips | make s |"
echo "|---|---|---|---|---|---|"
for b in 1 2 3 4; do
  for h in 120 200; do
    start=$(date +%s.%N)
    "$FOLDKIT" make "$OUT/blob$b.obj" --faces 200 --height "${h}mm" -o "$OUT/blob$b-$h.pdf" >"$OUT/blob$b-$h.txt" 2>&1
    secs=$(python3 -c "print(f'{$(date +%s.%N) - $start:.1f}')")
    python3 - "$OUT/blob$b-$h.layout.json" "blob$b" "$h" "$secs" <<'PY'
import json, sys
L = json.load(open(sys.argv[1]))
print(f"| {sys.argv[2]} | {sys.argv[3]} mm | {len(L['pages'])} / {len(L['pieces'])} | {L['untabbed_seams']} of "
      f"{len(L['seams'])} | {L['glue_strips']} | {sys.argv[4]} |")
PY
  done
done
echo "outputs in $OUT" >&2
