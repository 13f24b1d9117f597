#!/bin/bash
# Run from the repository root after round_trip.sh (it reads its 2048-point files in $OUT, default /tmp/pt).
# The same faces <- points step with 5% of the points given another label at random (seeded; a stand-in for
# annotation noise), each face from its 5 nearest points and from the nearest one. One line per shape:
#   class id  agree(k5) agree(k1)
set -e
source docs/results_points/common.sh
shape() {  # CLASS ID MESH TRUTH
  python3 - $out/$1_$2_2048.ply $out/$1_$2_noisy.ply $2 <<'PY'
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
  local line="$1 $2"
  for k in 5 1; do
    $cli point-labels $3 $out/$1_$2_noisy.ply --neighbours $k --out $out/$1_$2_noisy_$k.json > /dev/null
    line="$line $(agree $3 $out/$1_$2_noisy_$k.json $4)"
  done
  echo "$line"
}
for_each_shape shape > docs/results_points/noise.txt
