#!/bin/bash
# The consensus benchmark (docs/RESULTS.md, "Consensus of several labelings"), after make_labelings.sh: per class,
# the five one-shape models' labelings of the fifteen test shapes, each scored against the ground truth (eq. 4.12,
# labels by name), and their consensus (`consensus-labels`, a strict majority: 3 of 5), unfilled and with
# --fill-disputed, scored the same way; also the consensus of the first three models (2 of 3), and the model the
# consensus agrees with most (chosen without the truth).
# Usage: bash docs/results_consensus/run_bench.sh [WORKDIR]   (default /tmp/consensus-bench)
set -euo pipefail
cd "$(dirname "$0")/../.."
work=${1:-/tmp/consensus-bench}
cli=build/bin/partscope-cli
score() { $cli eval labels "$1" "$2" --match names --json > "$3"; }
for class in Airplane Ant Chair Cup Fish Glasses Hand Human Octopus Plier Table Teddy; do
  t=$work/test/$class l=$work/labels/$class o=$work/scores/$class
  mkdir -p "$o"
  for k in 1 2 3 4 5; do score "$l/$k" "$t" "$o/model$k.json"; done
  rm -rf "$work/cons5/$class" "$work/cons5fill/$class" "$work/cons3/$class"
  $cli consensus-labels "$t" "$l"/{1,2,3,4,5} --out "$work/cons5/$class" --json > "$o/cons5-report.json"
  $cli consensus-labels "$t" "$l"/{1,2,3,4,5} --out "$work/cons5fill/$class" --fill-disputed --json > "$o/cons5fill-report.json"
  $cli consensus-labels "$t" "$l"/{1,2,3} --out "$work/cons3/$class" --fill-disputed --json > "$o/cons3-report.json"
  for v in cons5 cons5fill cons3; do score "$work/$v/$class" "$t" "$o/$v.json"; done
done
python3 - "$work/scores" <<'PY'
import json, sys, os
root = sys.argv[1]
classes = "Airplane Ant Chair Cup Fish Glasses Hand Human Octopus Plier Table Teddy".split()
def mean(c, name): return json.load(open(os.path.join(root, c, name + ".json")))["mean"]
rows = []
print("| Class | models: mean | best | worst | consensus 3 of 5 | + fill | 3 models, 2 of 3, + fill | disputed (5) | kappa (5) | most agreed model |")
print("|---|---|---|---|---|---|---|---|---|---|")
for c in classes:
    m = [mean(c, f"model{k}") for k in range(1, 6)]
    rep = json.load(open(os.path.join(root, c, "cons5-report.json")))
    agree = [s["agreement"] for s in rep["sources"]]
    pick = max(range(5), key=lambda k: agree[k])
    disputed = sum(s["disputed_area_percent"] for s in rep["shapes"]) / len(rep["shapes"])
    r = [sum(m) / 5, max(m), min(m), mean(c, "cons5"), mean(c, "cons5fill"), mean(c, "cons3"), disputed, rep["kappa"], m[pick]]
    rows.append(r)
    print(f"| {c} | {r[0]:.1f} | {r[1]:.1f} | {r[2]:.1f} | {r[3]:.1f} | {r[4]:.1f} | {r[5]:.1f} | {r[6]:.1f}% | {r[7]:.3f} | {r[8]:.1f} (model {pick + 1}) |")
avg = [sum(r[i] for r in rows) / len(rows) for i in range(9)]
print(f"| **Mean** | **{avg[0]:.1f}** | {avg[1]:.1f} | {avg[2]:.1f} | **{avg[3]:.1f}** | **{avg[4]:.1f}** | {avg[5]:.1f} | {avg[6]:.1f}% | {avg[7]:.3f} | {avg[8]:.1f} |")
better = sum(1 for r in rows if r[4] > r[0])
print(f"consensus + fill above the models' mean in {better} of 12 classes; above the best model in {sum(1 for r in rows if r[4] > r[1])}")
PY
