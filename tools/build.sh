#!/usr/bin/env bash
# Installs the Debian packages illum needs (once) and builds it into build/. Safe to run again.
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
cmake -S . -B build -DCMAKE_BUILD_TYPE=RelWithDebInfo >/dev/null
cmake --build build -j"$(nproc)"
