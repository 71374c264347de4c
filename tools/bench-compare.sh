#!/usr/bin/env bash
# Compares the speed of two builds on the same machine in one run: BASE (a git revision, built in a
# worktree under build-compare/) and the current tree (build/). Their `illum bench` runs alternate,
# A B A B ..., over at least 5 rounds, so drifts of a shared, noisy machine fall on both; each
# configuration's median frame time is the median over the rounds of each build, reported with their
# minimum and spread (a warning past 20%), and the ratio is base / current (> 1: the current tree is
# faster). Where the CPU has AVX-512, every round runs at both of llvmpipe's vector widths
# (LP_NATIVE_VECTOR_WIDTH=256 and 512: subgroups of 8 and 16), two machines in one; with AVX2 alone,
# at 256, and it says so. Every speed-up claimed in a commit message or the docs comes from this script.
#   tools/bench-compare.sh BASE SCENE [illum bench options]     (ROUNDS=5 by default, at least 5;
#                                                                 WIDTHS="256 512" to choose)
# e.g. tools/bench-compare.sh 95b32fb samples/many_lights.scene.json --techniques default --lights 256,1024
# Writes build-compare/compare.md (a table per width, each naming its machine) and compare-W.json,
# and prints the Markdown.
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 2 ] || { sed -n 2,14p "$0" | sed 's/^# \{0,1\}//' >&2; exit 2; }
base=$(git rev-parse --verify --quiet "$1^{commit}") || { echo "bench-compare: '$1' is not a revision" >&2; exit 2; }
scene=$2
shift 2
rounds=${ROUNDS:-5}
[[ "$rounds" =~ ^[0-9]+$ ]] && ((rounds >= 5 && rounds <= 99)) ||
  { echo "bench-compare: ROUNDS must be 5 to 99 (fewer cannot tell a busy machine from a change)" >&2; exit 2; }
if [ -z "${WIDTHS:-}" ]; then
  if grep -qw avx512f /proc/cpuinfo; then WIDTHS="256 512"; else
    WIDTHS=256
    echo "bench-compare: this CPU has no AVX-512: llvmpipe runs at 256 bits only" >&2
  fi
fi
for width in $WIDTHS; do
  [[ "$width" =~ ^(128|256|512)$ ]] || { echo "bench-compare: WIDTHS holds 128, 256 or 512, not '$width'" >&2; exit 2; }
done

out=build-compare
tree=$out/base-${base:0:12}
mkdir -p "$out"
[ -d "$tree" ] || git worktree add --detach "$tree" "$base" >/dev/null
bash tools/install-deps.sh
cmake -S "$tree" -B "$tree/build" -DCMAKE_BUILD_TYPE=RelWithDebInfo -DILLUM_BUILD_TESTS=OFF >/dev/null
cmake --build "$tree/build" -j"$(nproc)" --target illum
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build -j"$(nproc)" --target illum

for width in $WIDTHS; do
  runs=()
  for ((r = 1; r <= rounds; ++r)); do
    for side in base current; do
      binary=build/tools/illum
      [ "$side" = base ] && binary=$tree/build/tools/illum
      json=$out/$side-$width-$r.json
      echo "bench-compare: round $r/$rounds, $side, vectors of $width bits" >&2
      LP_NATIVE_VECTOR_WIDTH=$width "$binary" bench "$scene" --json "$json" "$@" >&2
      runs+=("$side=$json")
    done
  done
  python3 tools/bench_compare.py "${base:0:12}" "$out/compare-$width.md" "$out/compare-$width.json" "${runs[@]}"
done
for width in $WIDTHS; do
  echo "### llvmpipe at $width bits"
  echo
  cat "$out/compare-$width.md"
done > "$out/compare.md"
cat "$out/compare.md"
