# Sourced by round_trip.sh and noise.sh (run from the repository root).
cli=build/bin/partscope-cli
out=${OUT:-/tmp/pt}
# agree MESH LABELS TRUTH: the agreement (eq. 4.12, %) of LABELS with TRUTH, labels matched by name.
agree() { $cli compare $1 $2 $3 --match names --json 2>/dev/null | python3 -c "import json,sys; print(json.load(sys.stdin)['agreement'])"; }
# for_each_shape FN: FN CLASS ID MESH TRUTH for each of the 240 ground-truth labelings of labeledDb, in order.
for_each_shape() {
  for d in ../shared/data/labeledDb/*/; do
    for m in $d*.off; do
      local id=$(basename $m .off)
      "$1" $(basename $d) $id $m $d${id}_labels.txt
    done
  done
}
