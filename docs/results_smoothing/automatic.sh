#!/bin/bash
# Smooth every boundary of an automatic labelling: per labeledDb class, the supervised method (thesis chapter 3,
# `partscope-cli train` with its defaults) is trained on the class's first 12 shapes by name and labels the other 8
# (`label MODEL DIR`); the labels are then smoothed (`smooth-boundary DIR RESULTDIR --all`) with the default convex
# factor (0.1) and with 1 (eq. 4.11 as the thesis writes it). Each of the three folders is scored against the truth
# with the label names known (`eval labels --match names`: eq. 4.12). From the repository root, after a Release build;
# writes automatic_<Class>.txt here (the three JSON reports) and prints one line per class.
set -euo pipefail
here=$(cd "$(dirname "$0")" && pwd)
work=${WORK:-/tmp/smooth-automatic}
data=${DATA:-../shared/data/labeledDb}
cli=build/bin/partscope-cli
rm -rf "$work"
echo "started $(date -u '+%F %T') UTC" >&2
printf '%-10s %8s %12s %12s\n' class labelled "smoothed 0.1" "smoothed 1"
for dir in "$data"/*/; do
  c=$(basename "$dir")
  mkdir -p "$work/$c/train" "$work/$c/test"
  i=0
  for m in $(ls "$dir" | grep '\.off$' | sort -V); do
    n=${m%.off}
    if [ $i -lt 12 ]; then to=train; else to=test; fi
    cp "$dir/$m" "$dir/${n}_labels.txt" "$work/$c/$to/"
    i=$((i + 1))
  done
  $cli train "$work/$c/train" --out "$work/$c/model.json" --cache "$work/cache" --quiet > /dev/null
  $cli label "$work/$c/model.json" "$work/$c/test" --out "$work/$c/labelled" > /dev/null
  $cli smooth-boundary "$work/$c/test" "$work/$c/labelled" --all --out "$work/$c/smoothed" > /dev/null
  $cli smooth-boundary "$work/$c/test" "$work/$c/labelled" --all --convex-scale 1 --out "$work/$c/smoothed1" > /dev/null
  out="$here/automatic_$c.txt"
  : > "$out.tmp"
  for r in labelled smoothed smoothed1; do
    $cli eval labels "$work/$c/$r" "$work/$c/test" --match names --json >> "$out.tmp"
  done
  mv "$out.tmp" "$out"
  python3 - "$out" "$c" <<'PY'
import json, sys
text = open(sys.argv[1]).read()
dec, i, objs = json.JSONDecoder(), 0, []
while i < len(text):
    while i < len(text) and text[i].isspace(): i += 1
    if i >= len(text): break
    o, i = dec.raw_decode(text, i)
    objs.append(o)
acc = [o["mean"] for o in objs]
print("%-10s %8.2f %12.2f %12.2f" % (sys.argv[2], *acc))
PY
done
echo "finished $(date -u '+%F %T') UTC" >&2
