#!/usr/bin/env python3
"""Pairs the configurations of alternating `illum bench` runs of two builds (tools/bench-compare.sh):
median over the rounds of each build's median frame time, and their ratio base / current."""
import json
import statistics
import sys

KEY = ("technique", "width", "height", "lights", "shadows")
# Knobs that pair configurations only where a run sweeps them: a default that changed between the
# builds (the HDR target, the normal encoding) is the change being measured, not another configuration.
SWEPT = ("cutoff", "hdr", "normals", "positions", "layout", "supersample", "edge_filter", "anisotropy")


def shadows(s):
    """A bench entry's shadow settings in a few words: a sweep's rows differ in them alone."""
    if not isinstance(s, dict):
        return s or "-"
    return (f"{s['resolution']}, {s['pcf']}x{s['pcf']}, {s['cascades']} cascades, "
            f"{s['slope_bias']:g}/{s['constant_bias']:g}, {s['normal_offset']:g}")


def main(base_name, md_path, json_path, *runs):
    results = []
    for run in runs:
        side, path = run.split("=", 1)
        with open(path) as f:
            results.append((side, json.load(f)["results"]))
    swept = tuple(k for k in SWEPT
                  if any(len({str(r.get(k)) for r in rs}) > 1 for _, rs in results))
    times = {}  # configuration -> side -> [median ms per round]
    for side, rs in results:
        for r in rs:
            key = tuple(shadows(r.get(k)) if k == "shadows" else r[k] for k in KEY) + \
                tuple(str(r.get(k)) for k in swept)
            times.setdefault(key, {}).setdefault(side, []).append(r["frame_ms"]["median"])
    rows = []
    for key, sides in times.items():
        if "base" not in sides or "current" not in sides:
            continue  # a configuration only one build knows
        base, current = statistics.median(sides["base"]), statistics.median(sides["current"])
        rows.append(dict(zip(KEY + swept, key), base_ms=base, current_ms=current, speedup=base / current,
                         rounds=min(len(sides["base"]), len(sides["current"]))))
    with open(json_path, "w") as f:
        json.dump({"schema": "illum-bench-compare/1", "base": base_name, "results": rows}, f, indent=2)
    lines = [f"base {base_name} against the current tree, alternating runs, median of each build's medians\n",
             "| technique | size | lights | shadows | base ms | current ms | speed-up |", "|---|---|---:|---|---:|---:|---:|"]
    for r in rows:
        lines.append(f"| {r['technique']} | {r['width']}x{r['height']} | {r['lights']} | {r['shadows']} | {r['base_ms']:.1f} | "
                     f"{r['current_ms']:.1f} | {r['speedup']:.2f}x |")
    with open(md_path, "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main(*sys.argv[1:])
