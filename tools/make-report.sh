#!/usr/bin/env bash
# Regenerates docs/report.md and docs/report/*.png with the current build (tools/build.sh first).
set -euo pipefail
cd "$(dirname "$0")/.."
rm -rf docs/report
build/tools/illum report docs
