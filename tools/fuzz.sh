#!/usr/bin/env bash
# Fuzzes scene loading (glTF, GLB, scene files) with libFuzzer + ASan + UBSan for a bounded time.
#   tools/fuzz.sh [SECONDS (default 300)] [JOBS (default 1)]
# Builds build-fuzz/ with clang, seeds a working corpus (build-fuzz/corpus) from tests/fuzz/corpus, the
# samples and the small shared glTF files and broken files, and writes any crashing input to
# build-fuzz/findings/. A finding becomes a test by copying it to tests/fuzz/regressions/ (FuzzRegressionTest
# loads every file there and expects an illum::Error or a scene, never a crash).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${1:-300}
jobs=${2:-1}
bash tools/install-deps.sh --fuzz
CC=clang CXX=clang++ cmake -S . -B build-fuzz -DCMAKE_BUILD_TYPE=RelWithDebInfo -DILLUM_FUZZ=ON -DILLUM_BUILD_TESTS=OFF >/dev/null
cmake --build build-fuzz -j"$(nproc)" --target illum_fuzz_scene
corpus=build-fuzz/corpus
mkdir -p "$corpus" build-fuzz/findings
assets=../shared/assets
seeds=(tests/fuzz/corpus/* tests/fuzz/regressions/* samples/*.gltf samples/*.scene.json)
[ -d "$assets" ] && while IFS= read -r f; do seeds+=("$f"); done < <(find "$assets/broken" "$assets/gltf" \( -name '*.gltf' -o -name '*.glb' \) -size -64k)
for f in "${seeds[@]}"; do [ -f "$f" ] && cp -n "$f" "$corpus/$(echo "$f" | tr '/ ' '__')"; done
# Leaks of a rejected input are findings too, and so are huge allocations (rss and malloc limits). Fork
# mode keeps fuzzing after a finding; its logs (fuzz-N.log) stay in build-fuzz/.
cd build-fuzz
ASAN_OPTIONS=detect_leaks=1:allocator_may_return_null=0 \
  ./illum_fuzz_scene corpus -max_total_time="$seconds" -fork="$jobs" -ignore_crashes=1 -ignore_ooms=1 -ignore_timeouts=1 \
  -timeout=10 -rss_limit_mb=2048 -malloc_limit_mb=1024 -max_len=65536 -artifact_prefix=findings/ \
  -print_final_stats=1 > fuzz.log 2>&1 || true
tail -5 fuzz.log
echo "fuzz.sh: ${seconds} s; corpus $(ls corpus | wc -l) inputs; findings: $(ls findings | wc -l) in build-fuzz/findings/"
