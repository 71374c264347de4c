#!/usr/bin/env bash
# Every test, twice: the normal build (build/), then the same tree built with AddressSanitizer and
# UndefinedBehaviorSanitizer (build-sanitize/), where any sanitizer report fails its test. First, the
# C++ must follow .clang-format (tools/format.sh fixes it).
# Installs the Debian packages first if needed. Headless: OSMesa/EGL on llvmpipe, Xvfb for the window test.
set -euo pipefail
cd "$(dirname "$0")/.."
tools/build.sh
tools/format.sh --check
ctest --test-dir build --output-on-failure -j2
tools/build.sh --sanitize
ctest --test-dir build-sanitize --output-on-failure -j2
