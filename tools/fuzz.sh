#!/usr/bin/env bash
# Fuzzes what illum reads, with libFuzzer + ASan + UBSan, for a bounded time. Three targets, run side by side:
#   scene      bytes as a .gltf, .glb or scene file through loadScene (tests/fuzz/FuzzSceneLoading.cpp)
#   scenefile  a command-line value through every numeric parser, then a scene file (FuzzSceneFile.cpp)
#   image      bytes as an image: the header checks, then the decode (FuzzImageDecoding.cpp)
#   tools/fuzz.sh [SECONDS (default 300)] [TARGETS (default "scene scenefile image")]
# Builds build-fuzz/ with clang; seeds each target's working corpus (build-fuzz/corpus-TARGET) from the
# repository (samples, fuzz regressions, tests/fuzz/corpus-TARGET) and, where present, the small shared
# glTF and broken files; scene and scenefile use the dictionary tests/fuzz/json.dict, image
# tests/fuzz/image.dict (seeded with the lying headers of tests/fuzz/corpus-image and the small PNG and
# JPEG files of tests/data). Crashing inputs go to
# build-fuzz/findings-TARGET/; a finding becomes a test by copying it to tests/fuzz/regressions/.
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-300}
targets=${2:-scene scenefile image}
bash tools/install-deps.sh --fuzz
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DILLUM_FUZZ=ON -DILLUM_BUILD_TESTS=OFF >/dev/null
for t in $targets; do cmake --build build-fuzz -j"$(nproc)" --target "illum_fuzz_$t"; done
assets=tests/data  # the broken files and small models the tests read
for t in $targets; do
  corpus=build-fuzz/corpus-$t
  mkdir -p "$corpus" "build-fuzz/findings-$t"
  if [ "$t" = scene ]; then
    seeds=(tests/fuzz/regressions/*.gl* tests/fuzz/corpus-scene/* samples/*.gltf samples/*.scene.json)
    [ -d "$assets" ] && while IFS= read -r f; do seeds+=("$f"); done < <(find "$assets/broken" "$assets/gltf" \( -name '*.gltf' -o -name '*.glb' \) -size -64k)
  elif [ "$t" = image ]; then
    seeds=(tests/fuzz/corpus-image/*)
    while IFS= read -r f; do seeds+=("$f"); done < <(find "$assets" \( -name '*.png' -o -name '*.jp*g' \) -size -64k)
  else
    seeds=(tests/fuzz/corpus-scenefile/*)
    for f in samples/*.scene.json; do printf '1x1\n' | cat - "$f" > "$corpus/sample-$(basename "$f")"; done
  fi
  for f in "${seeds[@]}"; do [ -f "$f" ] && cp -n "$f" "$corpus/$(echo "$f" | tr '/ ' '__')"; done
done
# Leaks of a rejected input are findings too, and so are huge allocations (rss and malloc limits). Fork
# mode keeps fuzzing after a finding; its logs stay in build-fuzz/.
cd build-fuzz
for t in $targets; do
  ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=0 \
    dict=../tests/fuzz/json.dict
    [ "$t" = image ] && dict=../tests/fuzz/image.dict
    ./"illum_fuzz_$t" "corpus-$t" -dict="$dict" -max_total_time="$seconds" -fork=1 -ignore_crashes=1 \
    -ignore_ooms=1 -ignore_timeouts=1 -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=1024 -max_len=65536 \
    -artifact_prefix="findings-$t/" -print_final_stats=1 > "fuzz-$t.log" 2>&1 &
done
wait
for t in $targets; do
  tail -3 "fuzz-$t.log"
  echo "fuzz.sh: $t ${seconds} s; corpus $(ls "corpus-$t" | wc -l) inputs; findings: $(ls "findings-$t" | wc -l) in build-fuzz/findings-$t/"
done
