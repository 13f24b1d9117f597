#!/bin/bash
# The consensus matched by overlap (docs/RESULTS.md, "Consensus of several labelings"): the same five labelings
# per class as run_bench.sh, written as .seg files (no names: ids only) with the label ids of each model shuffled
# (seeded), so only the overlap can match them. Their consensus (--match auto picks best) and the by-name consensus
# of the named files are both scored with one best matching of labels for the set (eval labels --match set), the
# protocol for labels without names.
# Usage: bash docs/results_consensus/run_unnamed.sh [WORKDIR]   (default /tmp/consensus-bench)
set -euo pipefail
cd "$(dirname "$0")/../.."
work=${1:-/tmp/consensus-bench}
cli=build/bin/partscope-cli
python3 - "$work" <<'PY'
import json, os, random, sys
work = sys.argv[1]
rng = random.Random(1)
for c in sorted(os.listdir(os.path.join(work, "labels"))):
    if not os.path.isdir(os.path.join(work, "labels", c)): continue
    for k in "12345":
        src = os.path.join(work, "labels", c, k)
        dst = os.path.join(work, "unnamed", c, k)
        os.makedirs(dst, exist_ok=True)
        perm = None
        for f in sorted(os.listdir(src)):
            j = json.load(open(os.path.join(src, f)))
            if perm is None:
                perm = list(range(len(j["labels"])))
                rng.shuffle(perm)
            with open(os.path.join(dst, f[:-5] + ".seg"), "w") as out:
                out.write("".join(f"{-1 if l < 0 else perm[l]}\n" for l in j["face_labels"]))
PY
echo "| Class | models, matched for the set: mean | by name, + fill | unnamed, by overlap, + fill |"
echo "|---|---|---|---|"
rows=""
for class in Airplane Ant Chair Cup Fish Glasses Hand Human Octopus Plier Table Teddy; do
  t=$work/test/$class
  rm -rf "$work/unnamedcons/$class"
  $cli consensus-labels "$t" "$work/unnamed/$class"/{1,2,3,4,5} --out "$work/unnamedcons/$class" --fill-disputed --json \
    | python3 -c "import json,sys; assert json.load(sys.stdin)['matching'] == 'best'"
  m=0
  for k in 1 2 3 4 5; do
    m=$(python3 -c "print($m + $($cli eval labels "$work/unnamed/$class/$k" "$t" --match set --json | python3 -c "import json,sys; print(json.load(sys.stdin)['mean'])") / 5)")
  done
  named=$($cli eval labels "$work/cons5fill/$class" "$t" --match set --json | python3 -c "import json,sys; print(json.load(sys.stdin)['mean'])")
  unnamed=$($cli eval labels "$work/unnamedcons/$class" "$t" --match set --json | python3 -c "import json,sys; print(json.load(sys.stdin)['mean'])")
  printf "| %s | %.1f | %.1f | %.1f |\n" "$class" "$m" "$named" "$unnamed"
  rows+="$m $named $unnamed"$'\n'
done
echo -n "$rows" | awk '{a += $1; b += $2; c += $3; n++} END {printf "| **Mean** | %.1f | %.1f | %.1f |\n", a / n, b / n, c / n}'
