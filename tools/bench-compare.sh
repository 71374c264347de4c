#!/usr/bin/env bash
# Compares the speed of two builds on the same machine in one run: BASE (a git revision, built in a
# worktree under build-compare/) and the current tree (build/). Their `illum bench` runs alternate,
# A B A B ..., so drifts of a shared, noisy machine fall on both; each configuration's median frame time
# is the median over the rounds of each build, and the ratio is base / current (> 1: the current tree
# is faster). Every speed-up claimed in a commit message or the docs comes from this script.
#   tools/bench-compare.sh BASE SCENE [illum bench options]     (ROUNDS=3 by default)
# e.g. tools/bench-compare.sh 95b32fb samples/many_lights.scene.json --techniques default --lights 256,1024
# Writes build-compare/compare.md and build-compare/compare.json, and prints the Markdown.
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 2 ] || { sed -n 2,9p "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
base=$(git rev-parse --verify --quiet "$1^{commit}") || { echo "bench-compare: '$1' is not a revision" >&2; exit 2; }
scene=$2
shift 2
rounds=${ROUNDS:-3}
[[ "$rounds" =~ ^[1-9][0-9]?$ ]] || { echo "bench-compare: ROUNDS must be 1 to 99" >&2; exit 2; }

out=build-compare
tree=$out/base-${base:0:12}
mkdir -p "$out"
[ -d "$tree" ] || git worktree add --detach "$tree" "$base" >/dev/null
bash tools/install-deps.sh
cmake -S "$tree" -B "$tree/build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DILLUM_BUILD_TESTS=OFF >/dev/null
cmake --build "$tree/build" -j"$(nproc)" --target illum
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build -j"$(nproc)" --target illum

runs=()
for ((r = 1; r <= rounds; ++r)); do
  for side in base current; do
    binary=build/tools/illum
    [ "$side" = base ] && binary=$tree/build/tools/illum
    json=$out/$side-$r.json
    echo "bench-compare: round $r/$rounds, $side" >&2
    "$binary" bench "$scene" --json "$json" "$@" >&2
    runs+=("$side=$json")
  done
done
python3 tools/bench_compare.py "${base:0:12}" "$out/compare.md" "$out/compare.json" "${runs[@]}"
cat "$out/compare.md"
