#!/usr/bin/env bash
# The 143 CGAL demo meshes (defects: holes, several components, degenerate faces, polygons, a point cloud)
# converted to .glb and read back: faces and vertices as in the original (partscope-cli info --json).
# Run from the repository root after a build: bash docs/results_gltf/cgal_meshes.sh
set -euo pipefail
data=${1:-build/cgal-data/data/meshes}
cli=build/bin/partscope-cli
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
same=0; differ=0; refused=0
counts() { "$cli" info "$1" --json | python3 -c "import json,sys; d=json.load(sys.stdin); print(d['faces'], d['vertices'])"; }
start=$(date +%s.%N)
for f in "$data"/*; do
  n=$(basename "$f")
  out="$work/${n%.*}_${n##*.}.glb"
  if ! "$cli" convert "$f" "$out" > /dev/null 2> "$work/err"; then
    refused=$((refused + 1)); echo "refused $n: $(head -c 200 "$work/err")"; continue
  fi
  a=$(counts "$f"); b=$(counts "$out")
  if [[ "$a" == "$b" ]]; then same=$((same + 1)); else differ=$((differ + 1)); echo "differs $n: $a / $b"; fi
done
echo "$(ls "$data" | wc -l) meshes: $same same faces and vertices after .glb, $differ differ, $refused refused" \
     "($(python3 -c "print(f'{$(date +%s.%N) - $start:.1f}')") s with the info calls)"
