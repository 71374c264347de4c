#!/usr/bin/env bash
# Renders the README's pictures into docs/images/ with the current build (tools/build.sh first).
set -euo pipefail
cd "$(dirname "$0")/.."
illum=build/tools/illum
out=docs/images
lamp=../shared/assets/gltf/LightsPunctualLamp/glTF/LightsPunctualLamp.gltf
mkdir -p "$out"
$illum render samples/spot_and_sun.gltf -o "$out/spot_and_sun.png" --size 768x512
$illum render "$lamp" -o "$out/lamp.png" --size 512x512 --exposure 0.03 --tonemap aces
for view in albedo normal depth material ambient diffuse specular light-count; do
  $illum render samples/spot_and_sun.gltf -o "$out/view_$view.png" --size 288x192 --view "$view"
done
$illum render samples/spot_and_sun.gltf -o "$out/model_toon.png" --size 288x192 --model toon
$illum render samples/spot_and_sun.gltf -o "$out/model_blinn-phong.png" --size 288x192 --model blinn-phong
