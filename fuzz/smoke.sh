#!/usr/bin/env bash
# Runs every fuzz target for a bounded time and fails on the first crash, leak, timeout or
# sanitizer report. Usage: fuzz/smoke.sh BUILD_DIR [SECONDS_PER_TARGET]
# BUILD_DIR is a build folder configured with clang, -DPARTSCOPE_BUILD_FUZZERS=ON and
# -DPARTSCOPE_SANITIZE=address,undefined (see fuzz/CMakeLists.txt). The seed corpora in
# fuzz/corpus/<format>/ are only read; new inputs go to a scratch folder, and crash inputs
# are kept in BUILD_DIR/fuzz-artifacts/ for reproduction (run the target on the file).
set -euo pipefail
build=${1:?usage: fuzz/smoke.sh BUILD_DIR [SECONDS_PER_TARGET]}
seconds=${2:-20}
here=$(cd "$(dirname "$0")" && pwd)
bin="$build/bin"
artifacts="$build/fuzz-artifacts"
mkdir -p "$artifacts"
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
status=0
for target in off obj ply stl gltf labels_txt seg json vocabulary vertex points partnet; do
  exe="$bin/fuzz_$target"
  if [[ ! -x "$exe" ]]; then
    echo "missing $exe (build the partscope-fuzzers target)" >&2
    exit 2
  fi
  dict=()
  dictname=$target
  [[ $target == vocabulary || $target == partnet || $target == gltf ]] && dictname=json  # vocabularies, part trees, glTF are JSON
  [[ $target == points ]] && dictname=ply        # a points file is often a PLY
  [[ -f "$here/$dictname.dict" ]] && dict=(-dict="$here/$dictname.dict")
  mkdir -p "$scratch/$target"
  echo "== fuzz_$target for ${seconds}s"
  if ! "$exe" -max_total_time="$seconds" -rss_limit_mb=2048 -timeout=10 -max_len=65536 \
       -print_final_stats=1 -artifact_prefix="$artifacts/${target}-" "${dict[@]}" \
       "$scratch/$target" "$here/corpus/$target" > "$scratch/$target.log" 2>&1; then
    tail -60 "$scratch/$target.log"
    echo "FAILED: fuzz_$target (inputs in $artifacts)" >&2
    status=1
  else
    grep -E "stat::number_of_executed_units|cov:" "$scratch/$target.log" | tail -2
  fi
done
exit $status
