#!/usr/bin/env bash
# Runs a pre-registered co-segmentation candidate on the development half of the classes and applies the
# decision rule of docs/RESULTS.md ("Stage 3 under the microscope"): adopt only if the dev refined mean
# rises by >= 1.0 point over the default and refined >= initial on every dev class. Writes
# docs/results_coseg/dev_<TAG>_<Class>.json and prints the table row and the decision.
#
#   bench/coseg_candidate.sh TAG [coseg options...]        # e.g. bench/coseg_candidate.sh ds --synchronize-labels
#   bench/coseg_candidate.sh --heldout TAG [options...]    # after adoption only: the held-out half, default and candidate
#
# First the default is re-run with the same binary and compared shape by shape with dev_r1_*.json, so a
# change of the default between sessions cannot pass for a candidate's effect. Pre-register before running.
set -euo pipefail
cd "$(dirname "${BASH_SOURCE[0]}")/.."
heldout=0
if [ "${1:-}" = "--heldout" ]; then heldout=1; shift; fi
tag=${1:?usage: bench/coseg_candidate.sh [--heldout] TAG [coseg options...]}
shift
cli=build/bin/partscope-cli
data=../shared/data/labeledDb
cache=${PARTSCOPE_COSEG_CACHE:-/tmp/coseg-candidate-cache}
out=docs/results_coseg
[ -x "$cli" ] || { echo "build first: $cli not found" >&2; exit 1; }
[ -d "$data" ] || { echo "$data not found" >&2; exit 1; }
if [ $heldout = 1 ]; then
  classes="Airplane:5 Fish:3 Glasses:3 Human:8 Table:2 Teddy:5"; prefix=heldout
else
  classes="Ant:5 Chair:4 Cup:2 Hand:6 Octopus:2 Plier:3"; prefix=dev
fi
echo "$(date -u +%H:%M) UTC: $prefix half, candidate '$tag' = $*" >&2
for c in $classes; do
  n=${c%:*} L=${c#*:}
  "$cli" eval coseg "$data/$n" --labels "$L" --json --cache "$cache" > "/tmp/coseg-candidate-default-$n.json" 2>/dev/null
  "$cli" eval coseg "$data/$n" --labels "$L" --json --cache "$cache" "$@" > "$out/${prefix}_${tag}_$n.json" 2>/dev/null
done
python3 - "$prefix" "$tag" "$out" $classes <<'PY'
import json, sys
prefix, tag, out, classes = sys.argv[1], sys.argv[2], sys.argv[3], [c.split(':')[0] for c in sys.argv[4:]]
def load(p): return json.load(open(p))
d = {c: load(f'/tmp/coseg-candidate-default-{c}.json') for c in classes}
x = {c: load(f'{out}/{prefix}_{tag}_{c}.json') for c in classes}
if prefix == 'dev':
    for c in classes:
        ref = load(f'{out}/dev_r1_{c}.json')
        same = [(s['initial'], s['refined']) for s in d[c]['shapes']] == [(s['initial'], s['refined']) for s in ref['shapes']]
        if not same:
            sys.exit(f'the default no longer reproduces {out}/dev_r1_{c}.json: fix that before judging a candidate')
def row(name, r):
    cells = ' | '.join(f"{r[c]['initial_mean']:.1f} / {r[c]['refined_mean']:.1f}" for c in classes)
    mi = sum(r[c]['initial_mean'] for c in classes) / len(classes)
    mr = sum(r[c]['refined_mean'] for c in classes) / len(classes)
    return f'| {name} | {cells} | **{mi:.1f} / {mr:.1f}** |', mr
print('| variant (initial / refined, %) | ' + ' | '.join(classes) + ' | mean initial / refined |')
print('|---' * (len(classes) + 2) + '|')
line, base = row('default', d); print(line)
line, cand = row(tag, x); print(line)
if prefix == 'dev':
    below = [c for c in classes if x[c]['refined_mean'] < x[c]['initial_mean']]
    ok = cand >= base + 1.0 and not below
    why = f'refined mean {cand - base:+.1f} (needs >= +1.0)' + (f'; refined < initial on {", ".join(below)}' if below else '')
    print(f"decision: {'ADOPT, then run the held-out half once' if ok else 'rejected'} ({why})")
PY
