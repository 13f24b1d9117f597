#!/bin/bash
# The segmentation benchmark's measures for three methods on the same shapes (docs/RESULTS.md, "The segmentation
# benchmark's measures"): per labeledDb class, the fifteen test shapes of the consensus benchmark
# (docs/results_consensus/make_labelings.sh must have run: WORKDIR/test/<class>, WORKDIR/labels/<class>/1 and
# WORKDIR/cons5fill/<class> from run_bench.sh), scored with `eval labels` against their ground truth:
# - the unsupervised co-segmentation (thesis chapter 4, defaults, --seed 1) of the whole class of twenty shapes, L =
#   the class's number of labels, one matching of labels for the set;
# - the supervised labeling by a model trained on one shape (thesis chapter 3; model 1 of the consensus benchmark),
#   labels by name;
# - the consensus of five such models with the disputed faces filled (consensus-labels --fill-disputed), by name.
# Usage: bash docs/results_segmetrics/run_methods.sh [WORKDIR] [OUTDIR]
#   (defaults /tmp/consensus-bench and /tmp/segmetrics; the per-class JSON goes to OUTDIR/scores)
set -euo pipefail
cd "$(dirname "$0")/../.."
work=${1:-/tmp/consensus-bench}
out=${2:-/tmp/segmetrics}
cli=build/bin/partscope-cli
data=../shared/data/labeledDb
mkdir -p "$out/scores"
for c in Airplane:5 Ant:5 Chair:4 Cup:2 Fish:3 Glasses:3 Hand:6 Human:8 Octopus:2 Plier:3 Table:2 Teddy:5; do
  class=${c%:*} L=${c#*:}
  [ -f "$out/coseg/$class/report.json" ] || $cli coseg "$data/$class" --labels "$L" --out "$out/coseg/$class" \
      --seed 1 --cache "$out/cache" > /dev/null
  $cli eval labels "$out/coseg/$class" "$work/test/$class" --json > "$out/scores/$class-coseg.json"
  $cli eval labels "$work/labels/$class/1" "$work/test/$class" --match names --json > "$out/scores/$class-model1.json"
  $cli eval labels "$work/cons5fill/$class" "$work/test/$class" --match names --json > "$out/scores/$class-consensus.json"
done
python3 docs/results_segmetrics/summarise.py "$out/scores"
