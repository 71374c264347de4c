#!/usr/bin/env bash
# Rewrites tests/golden/*.png from the current build. Look at every image before committing them.
set -euo pipefail
cd "$(dirname "$0")/.."
cmake --build build --target illum_gl_tests -j"$(nproc)"
ILLUM_UPDATE_GOLDENS=1 ./build/tests/illum_gl_tests --gtest_filter='Images/GoldenGLTest.*'
git status --short tests/golden
