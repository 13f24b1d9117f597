#!/bin/bash
# The diagnostic of docs/RESULTS.md "Where FMA's variation over seeds comes from": FMAS on Ant and Cup with the SDF seed S
# and the maps' seed M in 1..5, one JSON per run in this folder. From anywhere, after a Release build.
set -euo pipefail
cd "$(dirname "$0")/../.."
out=docs/results_coseg
echo "started $(date -u +%T)"
for c in Ant:5 Cup:2; do
  for m in 1 2 3 4 5; do
    for s in 1 2 3 4 5; do
      f=$out/mapseed_fmas_${c%:*}_s${s}_m${m}.json
      build/bin/partscope-cli eval coseg ../shared/data/labeledDb/${c%:*} --labels ${c#*:} --json --seed $s --map-seed $m \
        --map-affinity --shape-adapted-models --cache /tmp/seeds/cache > $f.tmp
      mv $f.tmp $f
      echo "${c%:*} s$s m$m $(date -u +%T)"
    done
  done
done
echo "finished $(date -u +%T)"
