#!/bin/bash
# Runs cluster_composition.py on the dev half at seed 1, for the default and for candidate 37 (EVEN), after that
# candidate's look (forty-first session). From the repository root, after a Release build:
#   bash docs/results_coseg/cluster_composition.sh > docs/results_coseg/cluster_composition_seed1.txt
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
for c in Ant:5 Chair:4 Cup:2 Hand:6 Octopus:2 Plier:3; do
  for v in default even; do
    opts=()
    [ $v = even ] && opts=(--map-affinity --shape-adapted-models --map-draw even)
    build/bin/partscope-cli eval coseg ../shared/data/labeledDb/${c%:*} --labels ${c#*:} --json --seed 1 \
      --cache "${CACHE:-/tmp/seeds/cache}" "${opts[@]}" --segments-csv "$tmp/seg.csv" > "$tmp/run.json"
    echo "== ${c%:*} $v (initial $(python3 -c "import json;print(round(json.load(open('$tmp/run.json'))['initial_mean'],1))"))"
    python3 "$here/cluster_composition.py" "$tmp/seg.csv"
  done
done
