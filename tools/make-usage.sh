#!/usr/bin/env bash
# Writes docs/usage.md's synopsis and option tables from the program's own table
# (tools/illum/Usage.cpp): the block after each `<!-- illum ARGS -->` line is replaced by what
# `illum ARGS` prints. UsageCliTest fails while they differ. Usage: tools/make-usage.sh [BUILD_DIR]
set -euo pipefail
cd "$(dirname "$0")/.."
illum="${1:-build}/tools/illum"
python3 - "$illum" docs/usage.md <<'PY'
import re, subprocess, sys
illum, doc = sys.argv[1], sys.argv[2]
lines = open(doc).read().split("\n")
out, i = [], 0
while i < len(lines):
    out.append(lines[i])
    m = re.fullmatch(r"<!-- illum (.+) -->", lines[i])
    i += 1
    if not m:
        continue
    printed = subprocess.run([illum] + m.group(1).split(), check=True, capture_output=True, text=True).stdout
    if lines[i] == "```":  # the synopsis, without its "usage:" line and indent
        end = lines.index("```", i + 1)
        body = [l[2:] for l in printed.splitlines() if l.startswith("  ")]
        out += ["```"] + body + ["```"]
        i = end + 1
    else:  # a table
        while i < len(lines) and lines[i].startswith("|"):
            i += 1
        out += printed.rstrip("\n").split("\n")
open(doc, "w").write("\n".join(out))
PY
