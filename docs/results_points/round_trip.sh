#!/bin/bash
# Run from the repository root. faces -> N points -> faces on the 240 ground-truth labelings of labeledDb
# (N = 2048, PointNet's count, and 10000; seed 1), each face from the 5 nearest points (the default) and from
# the nearest one: agreement (eq. 4.12, names matched) per shape. One line per shape:
#   class id  agree(2048,k5) agree(2048,k1) agree(10000,k5) agree(10000,k1)  median-distance(2048)
set -e
source docs/results_points/common.sh
rm -rf $out; mkdir -p $out
shape() {  # CLASS ID MESH TRUTH
  local line="$1 $2"
  for n in 2048 10000; do
    $cli point-labels $3 $4 --to-points --count $n --out $out/$1_$2_$n.ply > /dev/null
    for k in 5 1; do
      $cli point-labels $3 $out/$1_$2_$n.ply --neighbours $k --out $out/$1_$2_${n}_$k.json --json > $out/$1_$2_${n}_$k.report
      line="$line $(agree $3 $out/$1_$2_${n}_$k.json $4)"
    done
  done
  echo "$line $(python3 -c "import json; print(json.load(open('$out/$1_$2_2048_5.report'))['median_distance_spacings'])")"
}
for_each_shape shape > docs/results_points/round_trip.txt
