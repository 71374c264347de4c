#!/usr/bin/env python3
"""Pairs the configurations of alternating `illum bench` runs of two builds (tools/bench-compare.sh):
for each build, the median, minimum and spread over the rounds of its runs' median frame times, and the
ratio of the medians, base / current. Names the machine the runs recorded, and warns where a build's
rounds spread more than 20%: there the machine was busy, and a difference below that is noise."""
import json
import statistics
import sys

KEY = ("technique", "width", "height", "lights", "shadows")
# Knobs that pair configurations only where a run sweeps them: a default that changed between the
# builds (the HDR target, the normal encoding) is the change being measured, not another configuration.
SWEPT = ("cutoff", "hdr", "normals", "positions", "layout", "supersample", "edge_filter", "anisotropy")
NOISY = 0.20


def shadows(r):
    """A bench entry's shadow settings in a few words: a sweep's rows differ in them alone. Settings
    that drew no map (a scene whose lights cast none) are no shadows, as in a build that had none."""
    s = r.get("shadows")
    if not isinstance(s, dict) or r.get("shadow_bytes") == 0:
        return "-"
    return (f"{s['resolution']}, {s['pcf']}x{s['pcf']}, {s['cascades']} cascades, "
            f"{s['slope_bias']:g}/{s['constant_bias']:g}, {s['normal_offset']:g}")


def spread(values):
    """(largest - smallest) / median of one build's round medians."""
    return (max(values) - min(values)) / statistics.median(values)


def main(base_name, md_path, json_path, *runs):
    results, machines = [], []
    for run in runs:
        side, path = run.split("=", 1)
        with open(path) as f:
            data = json.load(f)
        results.append((side, data["results"]))
        machines.append(data.get("machine_summary", data.get("renderer", "an unnamed machine")))
    swept = tuple(k for k in SWEPT
                  if any(len({str(r.get(k)) for r in rs}) > 1 for _, rs in results))
    times = {}  # configuration -> side -> [median ms per round]
    for side, rs in results:
        for r in rs:
            key = tuple(shadows(r) if k == "shadows" else r[k] for k in KEY) + \
                tuple(str(r.get(k)) for k in swept)
            times.setdefault(key, {}).setdefault(side, []).append(r["frame_ms"]["median"])
    rows, warnings = [], []
    for key, sides in times.items():
        if "base" not in sides or "current" not in sides:
            continue  # a configuration only one build knows
        b, c = sides["base"], sides["current"]
        row = dict(zip(KEY + swept, key), base_ms=statistics.median(b), current_ms=statistics.median(c),
                   base_min_ms=min(b), current_min_ms=min(c), base_spread=spread(b), current_spread=spread(c),
                   rounds=min(len(b), len(c)))
        row["speedup"] = row["base_ms"] / row["current_ms"]
        rows.append(row)
        for side in ("base", "current"):
            if row[f"{side}_spread"] > NOISY:
                warnings.append(f"{row['technique']} {row['width']}x{row['height']} {row['lights']} lights: "
                                f"the {side} build's rounds spread {100 * row[f'{side}_spread']:.0f}%, over "
                                f"{100 * NOISY:.0f}%: the machine was busy, a smaller difference is noise")
    machine = machines[0] if len(set(machines)) == 1 else " / ".join(sorted(set(machines)))
    with open(json_path, "w") as f:
        json.dump({"schema": "illum-bench-compare/2", "base": base_name, "machine": machine,
                   "warnings": warnings, "results": rows}, f, indent=2)
    lines = [f"base {base_name} against the current tree on {machine}: alternating runs; per build the median, "
             "minimum and spread of its rounds' medians\n",
             "| technique | size | lights | shadows | base ms (min, spread) | current ms (min, spread) | speed-up |",
             "|---|---|---:|---|---:|---:|---:|"]
    for r in rows:
        lines.append(f"| {r['technique']} | {r['width']}x{r['height']} | {r['lights']} | {r['shadows']} | "
                     f"{r['base_ms']:.1f} ({r['base_min_ms']:.1f}, {100 * r['base_spread']:.0f}%) | "
                     f"{r['current_ms']:.1f} ({r['current_min_ms']:.1f}, {100 * r['current_spread']:.0f}%) | "
                     f"{r['speedup']:.2f}x |")
    lines += [""] + [f"warning: {w}" for w in warnings]
    for w in warnings:
        print(f"bench-compare: warning: {w}", file=sys.stderr)
    with open(md_path, "w") as f:
        f.write("\n".join(lines) + "\n")


if __name__ == "__main__":
    main(*sys.argv[1:])
