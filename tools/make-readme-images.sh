#!/usr/bin/env bash
# Renders the pictures of README.md and docs/usage.md into docs/images/ with the current build (tools/build.sh first).
set -euo pipefail
cd "$(dirname "$0")/.."
illum=build/tools/illum
out=docs/images
lamp=tests/data/gltf/LightsPunctualLamp/glTF/LightsPunctualLamp.gltf
mkdir -p "$out"
$illum render samples/spot_and_sun.gltf -o "$out/spot_and_sun.png" --size 768x512
$illum render "$lamp" -o "$out/lamp.png" --size 512x512 --exposure 0.03 --tonemap aces
for view in albedo normal depth material ambient diffuse specular light-count; do
  $illum render samples/spot_and_sun.gltf -o "$out/view_$view.png" --size 288x192 --view "$view"
done
$illum render samples/spot_and_sun.gltf -o "$out/model_toon.png" --size 288x192 --model toon
$illum render samples/spot_and_sun.gltf -o "$out/model_blinn-phong.png" --size 288x192 --model blinn-phong
for s in tp3 many_lights sun spots; do
  $illum render "samples/$s.scene.json" -o "$out/sample_$s.png" --size 480x300
done
$illum render samples/many_lights.scene.json -o "$out/sample_many_lights_count.png" --size 480x300 --view light-count --lighting volumes
for t in 1 5 9 12; do
  $illum render samples/sun.scene.json -o "$out/sun_t$t.png" --size 240x150 --time "$t"
  $illum render samples/sun.scene.json -o "$out/sun_t${t}_noshadows.png" --size 240x150 --time "$t" --shadows off
done
$illum render samples/spot_and_sun.gltf -o "$out/spot_and_sun_small.png" --size 288x192
$illum render samples/spot_and_sun.gltf -o "$out/spot_and_sun_noshadows.png" --size 288x192 --shadows off
# Real glTF content (the "after" half of the README's pairs; the "before" half came from 6fdde16).
$illum render tests/data/gltf/NormalTangentTest/glTF/NormalTangentTest.gltf \
  -o "$out/gltf_NormalTangentTest_after.png" --size 320x320
$illum render "$lamp" -o "$out/gltf_Lamp_before.png" --size 320x320
$illum render "$lamp" -o "$out/gltf_Lamp_after.png" --size 320x320 --exposure auto --tonemap pbr-neutral
$illum render tests/data/gltf/MeshPrimitiveModes/glTF/MeshPrimitiveModes.gltf \
  -o "$out/gltf_MeshPrimitiveModes_after.png" --size 320x320
# An edge's stair steps, enlarged 4x: one sample a pixel, FXAA, and 4x4 supersampling.
edge() {
  $illum render samples/spot_and_sun.gltf -o "$out/aa_$1_small.png" --size 96x64 "${@:2}"
  python3 tools/zoom_png.py "$out/aa_$1_small.png" "$out/aa_$1.png" 4
  rm "$out/aa_$1_small.png"
}
edge none
edge fxaa --edge-filter fxaa
edge k4 --supersample 4
bottle=../shared/assets/gltf/WaterBottle/glTF/WaterBottle.gltf  # not in tests/data (8 MB)
if [[ -f $bottle ]]; then
  $illum render "$bottle" -o "$out/gltf_WaterBottle_after.png" --size 320x320
fi
# The window path with its panel (docs/usage.md#the-viewer), after 40 frames of cost graph (needs an X
# server; Xvfb stands in for one).
xvfb-run -a -s "-screen 0 1600x1000x24" $illum view samples/many_lights.scene.json --size 1280x720 --frames 40 \
  --time 3 --screenshot-ui "$out/viewer_panel.png"
# Animation: CesiumMan's walk seen from the side, six frames over its 1.92 s cycle, its shadow
# following the pose, side by side.
cesium=$(realpath -q ../shared/assets/gltf/CesiumMan/glTF-Embedded/CesiumMan.gltf || true)  # 680 KB
if [[ -n $cesium ]]; then
  walk=$(mktemp -d)
  cat > "$walk/walk.scene.json" <<SCENE
{
  "camera": {"position": [0, 1.1, 3.4], "target": [0, 0.75, 0], "yfov": 0.55},
  "ambient": [0.04, 0.04, 0.05], "background": [0.03, 0.03, 0.04],
  "objects": [
    {"gltf": "$cesium", "rotation": [0, 90, 0]},
    {"shape": "plane", "scale": [3, 1, 2], "material": {"kd": [0.35, 0.35, 0.35], "model": "phong"}}
  ],
  "lights": [{"type": "directional", "direction": [-0.4, -1, -0.5], "intensity": 1.4, "castShadows": true}]
}
SCENE
  $illum render "$walk/walk.scene.json" --unconfined -o "$walk/walk.png" --size 160x200 --frames 6 --fps 3.125
  python3 tools/strip_png.py "$out/animation_walk.png" "$walk"/walk_000*.png
  rm -r "$walk"
fi
