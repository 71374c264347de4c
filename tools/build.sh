#!/usr/bin/env bash
# Installs the Debian packages illum needs (once) and builds it. Safe to run again.
#   tools/build.sh             -> build/ (RelWithDebInfo)
#   tools/build.sh --sanitize  -> build-sanitize/: the same tree and tests with ASan + UBSan
set -euo pipefail
cd "$(dirname "$0")/.."
bash tools/install-deps.sh
dir=build
options=()
if [ "${1:-}" = "--sanitize" ]; then
  dir=build-sanitize
  options=(-DILLUM_SANITIZE=ON)
fi
cmake -S . -B "$dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo "${options[@]}" >/dev/null
cmake --build "$dir" -j"$(nproc)"
