#!/bin/bash
# Run from the repository root. faces -> vertices -> faces on the 240 ground-truth labelings of labeledDb: agreement (eq. 4.12) per shape.
set -e
out=${OUT:-/tmp/rt}; rm -rf $out; mkdir -p $out
for d in ../shared/data/labeledDb/*/; do
  c=$(basename $d)
  for m in $d*.off; do
    id=$(basename $m .off)
    build/bin/partscope-cli vertex-labels $m $d${id}_labels.txt --to-vertices --out $out/${c}_${id}_v.json > /dev/null
    build/bin/partscope-cli vertex-labels $m $out/${c}_${id}_v.json --out $out/${c}_$id.json > /dev/null
    a=$(build/bin/partscope-cli compare $m $out/${c}_$id.json $d${id}_labels.txt --match names --json 2>/dev/null | python3 -c "import json,sys; j=json.load(sys.stdin); print(j['agreement'], j['differing_faces'])")
    echo "$c $id $a"
  done
done > docs/results_vertex/round_trip.txt
