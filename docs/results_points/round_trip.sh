#!/bin/bash
# Run from the repository root. faces -> N points -> faces on the 240 ground-truth labelings of labeledDb
# (N = 2048, PointNet's count, and 10000; seed 1), each face from the 5 nearest points (the default) and from
# the nearest one: agreement (eq. 4.12, names matched) per shape. One line per shape:
#   class id  agree(2048,k5) agree(2048,k1) agree(10000,k5) agree(10000,k1)  median-distance(2048)
set -e
out=${OUT:-/tmp/pt}; rm -rf $out; mkdir -p $out
cli=build/bin/partscope-cli
agree() { $cli compare $1 $2 $3 --match names --json 2>/dev/null | python3 -c "import json,sys; print(json.load(sys.stdin)['agreement'])"; }
for d in ../shared/data/labeledDb/*/; do
  c=$(basename $d)
  for m in $d*.off; do
    id=$(basename $m .off)
    truth=$d${id}_labels.txt
    line="$c $id"
    for n in 2048 10000; do
      $cli point-labels $m $truth --to-points --count $n --out $out/${c}_${id}_$n.ply > /dev/null
      for k in 5 1; do
        $cli point-labels $m $out/${c}_${id}_$n.ply --neighbours $k --out $out/${c}_${id}_${n}_$k.json --json > $out/${c}_${id}_${n}_$k.report
        line="$line $(agree $m $out/${c}_${id}_${n}_$k.json $truth)"
      done
    done
    line="$line $(python3 -c "import json; print(json.load(open('$out/${c}_${id}_2048_5.report'))['median_distance_spacings'])")"
    echo "$line"
  done
done > docs/results_points/round_trip.txt
