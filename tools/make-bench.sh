#!/usr/bin/env bash
# Regenerates docs/bench/many_lights.{json,md,png} with the current build (about 2 minutes on 2 cores).
set -euo pipefail
cd "$(dirname "$0")/.."
build/tools/illum bench samples/many_lights.scene.json --json docs/bench/many_lights.json --md docs/bench/many_lights.md \
  --lights 16,64,256,1024 --sizes 640x360 --frames 3 --warmup 1
tools/plot_bench.py docs/bench/many_lights.json docs/bench/many_lights.png
