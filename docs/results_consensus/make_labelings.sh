#!/bin/bash
# Five automatic labelings of the same shapes, for the consensus benchmark (docs/RESULTS.md, "Consensus of
# several labelings"): per labeledDb class, the first five shapes in name order that can train a model alone
# (a shape with one label cannot) each train a one-shape model (thesis chapter 3, `partscope-cli train`), and
# every model labels the other fifteen shapes of the class.
# Usage: bash docs/results_consensus/make_labelings.sh [WORKDIR]   (default /tmp/consensus-bench)
set -euo pipefail
cd "$(dirname "$0")/../.."
data=../shared/data/labeledDb
work=${1:-/tmp/consensus-bench}
cli=build/bin/partscope-cli
mkdir -p "$work/models" "$work/labels"
for class in Airplane Ant Chair Cup Fish Glasses Hand Human Octopus Plier Table Teddy; do
  trained=()
  for n in $(ls "$data/$class" | sed -n 's/\.off$//p' | sort); do
    [ ${#trained[@]} -lt 5 ] || break
    k=$((${#trained[@]} + 1))
    mkdir -p "$work/train/$class/$n"
    ln -sf "$(realpath "$data/$class/$n.off")" "$(realpath "$data/$class/${n}_labels.txt")" "$work/train/$class/$n/"
    if [ -f "$work/models/$class-$k.model" ] || $cli train "$work/train/$class/$n" --out "$work/models/$class-$k.model" \
        --cache "$work/cache" --quiet > "$work/models/$class-$k.log" 2>&1; then
      trained+=("$n")
      echo "$class model $k: trained on $n"
    else
      echo "$class: $n cannot train a model alone: $(tail -1 "$work/models/$class-$k.log")"
    fi
  done
  mkdir -p "$work/test/$class"
  for n in $(ls "$data/$class" | sed -n 's/\.off$//p' | sort); do
    [[ " ${trained[*]} " == *" $n "* ]] && continue
    ln -sf "$(realpath "$data/$class/$n.off")" "$(realpath "$data/$class/${n}_labels.txt")" "$work/test/$class/"
  done
  for k in 1 2 3 4 5; do
    [ -d "$work/labels/$class/$k" ] || $cli label "$work/models/$class-$k.model" "$work/test/$class" \
        --out "$work/labels/$class/$k" --cache "$work/cache" --quiet > "$work/labels/$class-$k.log" 2>&1
    echo "$class model $k: $(tail -1 "$work/labels/$class-$k.log")"
  done
done
