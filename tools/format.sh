#!/usr/bin/env bash
# Formats the tree's C++ with .clang-format (clang-format 14, Debian 12's).
#   tools/format.sh          rewrites the files that differ
#   tools/format.sh --check  lists them and fails instead (tools/test.sh runs this)
set -euo pipefail
cd "$(dirname "$0")/.."
mapfile -t files < <(git ls-files --cached --others --exclude-standard -- '*.cpp' '*.hpp' 'shaders/shared/*.h')
if [ "${1:-}" = "--check" ]; then
  if ! report=$(clang-format-14 --dry-run --Werror "${files[@]}" 2>&1); then
    grep -oE '^[^:]+: error' <<<"$report" | sort -u | sed 's/: error$/: not formatted/' >&2
    echo "tools/format.sh rewrites them" >&2
    exit 1
  fi
else
  clang-format-14 -i "${files[@]}"
fi
