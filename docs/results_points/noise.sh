#!/bin/bash
# Run from the repository root after round_trip.sh (it reads its 2048-point files in $OUT, default /tmp/pt).
# The same faces <- points step with 5% of the points given another label at random (seeded; a stand-in for
# annotation noise), each face from its 5 nearest points and from the nearest one. One line per shape:
#   class id  agree(k5) agree(k1)
set -e
out=${OUT:-/tmp/pt}
cli=build/bin/partscope-cli
agree() { $cli compare $1 $2 $3 --match names --json 2>/dev/null | python3 -c "import json,sys; print(json.load(sys.stdin)['agreement'])"; }
for d in ../shared/data/labeledDb/*/; do
  c=$(basename $d)
  for m in $d*.off; do
    id=$(basename $m .off)
    truth=$d${id}_labels.txt
    python3 - $out/${c}_${id}_2048.ply $out/${c}_${id}_noisy.ply $id <<'PY'
import random, sys
src, dst, seed = sys.argv[1], sys.argv[2], int(sys.argv[3])
lines = open(src).read().split('\n')
end = lines.index('end_header')
labels = sorted({int(l.split()[-1]) for l in lines[end + 1:] if l})
rng = random.Random(seed)
out = lines[:end + 1]
for l in lines[end + 1:]:
    if not l:
        continue
    v = l.split()
    if len(labels) > 1 and rng.random() < 0.05:
        v[-1] = str(rng.choice([x for x in labels if x != int(v[-1])]))
    out.append(' '.join(v))
open(dst, 'w').write('\n'.join(out) + '\n')
PY
    line="$c $id"
    for k in 5 1; do
      $cli point-labels $m $out/${c}_${id}_noisy.ply --neighbours $k --out $out/${c}_${id}_noisy_$k.json > /dev/null
      line="$line $(agree $m $out/${c}_${id}_noisy_$k.json $truth)"
    done
    echo "$line"
  done
done > docs/results_points/noise.txt
