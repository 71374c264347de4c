#!/usr/bin/env bash
# Regenerates docs/bench/ with the current build: the techniques against the light count on the
# many-lights sample at 1280x720, then each knob alone on deferred-volumes at 512 lights (about 15 minutes
# on 2 cores: forward at 4096 lights takes a minute a frame).
# docs/benchmarks.md quotes docs/bench/many_lights.md and the knob tables by hand: update it after a run.
set -euo pipefail
cd "$(dirname "$0")/.."
illum=build/tools/illum
scene=samples/many_lights.scene.json
out=docs/bench
mkdir -p "$out"
$illum bench $scene --json $out/many_lights.json --md $out/many_lights.md --lights 64,256,1024,4096 --sizes 1280x720 --frames 2 --warmup 1
tools/plot_bench.py $out/many_lights.json $out/many_lights.png
: > $out/knobs.md
for knob in "--cutoffs 1/16,1/256,1/4096,1/65536" "--hdrs r11g11b10f,rgba16f,rgba32f" "--normals rgba8,oct16,rgba16f,rgba32f" \
            "--positions rgba16f,rgba32f,depth24,depth32" "--layouts derived,full"; do
  name=$(echo "$knob" | cut -d' ' -f1 | tr -d -)
  $illum bench $scene --json $out/knob_$name.json --md $out/knob_$name.md --techniques deferred-volumes \
    --lights 512 --sizes 1280x720 --frames 3 --warmup 1 $knob
  { echo "### $knob"; echo; tail -n +3 $out/knob_$name.md; echo; } >> $out/knobs.md
  rm $out/knob_$name.md
done
