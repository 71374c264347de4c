#!/usr/bin/env python3
"""tools/bench_compare.py pairs the same configuration across alternating runs of two builds: the
median, minimum and spread over each build's rounds, the ratio base / current, the machine the runs
name, and a warning where a build's rounds spread over 20%. Run by ctest (BenchCompareTest)."""
import json
import os
import subprocess
import sys
import tempfile

script, = sys.argv[1:]


SHADOWS = {"resolution": 512, "pcf": 3, "cascades": 2, "slope_bias": 1.5, "constant_bias": 1.0,
           "normal_offset": 0.5, "split": 0.75}


def entry(technique, lights, ms, shadows=None):
    e = {"technique": technique, "width": 64, "height": 32, "lights": lights, "cutoff": 0.004, "hdr": "rgba16f",
         "normals": "rgba16f", "positions": "rgba32f", "layout": "derived", "frame_ms": {"median": ms}}
    if shadows:  # a shadow sweep's entries: "off", or the settings
        e["shadows"] = SHADOWS if shadows == "on" else shadows
    return e


def bench(path, medians):  # one `illum bench` JSON: configuration (technique, lights[, shadows]) -> ms
    results = [entry(*configuration[:2], ms, *configuration[2:]) for configuration, ms in medians.items()]
    with open(path, "w") as f:
        json.dump({"machine_summary": "AMD EPYC, 2 cores (AVX2)", "results": results}, f)


with tempfile.TemporaryDirectory() as d:
    runs = []
    # Three rounds; "forward" only in the base build (a technique the current tree dropped); a shadow
    # sweep's rows differ in their shadow settings alone.
    for i, (base, current) in enumerate([(10.0, 5.0), (30.0, 6.0), (12.0, 4.0)]):
        bench(f"{d}/b{i}.json", {("default", 8): base, ("forward", 8): 99.0,
                                 ("tiled", 8, "off"): 20.0, ("tiled", 8, "on"): 40.0})
        bench(f"{d}/c{i}.json", {("default", 8): current, ("tiled", 8, "off"): 20.0, ("tiled", 8, "on"): 32.0})
        runs += [f"base={d}/b{i}.json", f"current={d}/c{i}.json"]
    done = subprocess.run([sys.executable, script, "abc123", f"{d}/c.md", f"{d}/c.json", *runs], check=True,
                          capture_output=True, text=True)
    with open(f"{d}/c.json") as f:
        compared = json.load(f)
    rows = compared["results"]
    assert compared["machine"] == "AMD EPYC, 2 cores (AVX2)", compared
    # the default rounds spread 167% (10, 30, 12) and 40% (5, 6, 4) of their medians: both said
    assert len(compared["warnings"]) == 2 and "base build's rounds spread 167%" in compared["warnings"][0], compared
    assert "warning" in done.stderr, done.stderr
    assert len(rows) == 3, rows  # a configuration only one build ran is not compared
    row = rows[0]
    assert [r["speedup"] for r in rows[1:]] == [1.0, 1.25], rows
    assert row["technique"] == "default" and row["rounds"] == 3, row
    assert row["base_ms"] == 12.0 and row["current_ms"] == 5.0, row  # medians, not means (30 is an outlier)
    assert row["base_min_ms"] == 10.0 and row["current_min_ms"] == 4.0, row
    assert abs(row["current_spread"] - 0.4) < 1e-12, row  # (6 - 4) / 5
    assert abs(row["speedup"] - 2.4) < 1e-12, row
    with open(f"{d}/c.md") as f:
        table = f.read()
    assert "on AMD EPYC, 2 cores (AVX2)" in table, table
    assert "| default | 64x32 | 8 | - | 12.0 (10.0, 167%) | 5.0 (4.0, 40%) | 2.40x |" in table, table
    assert "| tiled | 64x32 | 8 | 512, 3x3, 2 cascades, 1.5/1, 0.5 | 40.0 (40.0, 0%) | 32.0 (32.0, 0%) | 1.25x |" in table, table

    # A default that changed between the builds (the HDR target) is what is compared, not a reason to
    # leave the configuration out; a knob a run sweeps still tells its rows apart.
    def run(path, hdrs):
        with open(path, "w") as f:
            json.dump({"results": [dict(entry("default", 8, ms), hdr=hdr) for hdr, ms in hdrs]}, f)
    run(f"{d}/b.json", [("rgba16f", 10.0)])
    run(f"{d}/c.json", [("auto", 8.0)])
    subprocess.run([sys.executable, script, "abc123", f"{d}/d.md", f"{d}/d.json", f"base={d}/b.json",
                    f"current={d}/c.json"], check=True)
    with open(f"{d}/d.json") as f:
        rows = json.load(f)["results"]
    assert [r["speedup"] for r in rows] == [1.25], rows
    run(f"{d}/b.json", [("rgba16f", 10.0), ("rgba32f", 20.0)])
    run(f"{d}/c.json", [("rgba16f", 5.0), ("rgba32f", 20.0)])
    subprocess.run([sys.executable, script, "abc123", f"{d}/d.md", f"{d}/d.json", f"base={d}/b.json",
                    f"current={d}/c.json"], check=True)
    with open(f"{d}/d.json") as f:
        rows = json.load(f)["results"]
    assert sorted(r["speedup"] for r in rows) == [1.0, 2.0], rows

    # A build older than shadows wrote no settings; a newer one writes them even where the scene's
    # lights cast none (no map drawn): the same configuration, compared.
    with open(f"{d}/b.json", "w") as f:
        json.dump({"results": [entry("default", 8, 30.0)]}, f)
    with open(f"{d}/c.json", "w") as f:
        json.dump({"results": [dict(entry("default", 8, 10.0, "on"), shadow_bytes=0)]}, f)
    subprocess.run([sys.executable, script, "abc123", f"{d}/d.md", f"{d}/d.json", f"base={d}/b.json",
                    f"current={d}/c.json"], check=True)
    with open(f"{d}/d.json") as f:
        rows = json.load(f)["results"]
    assert [(r["shadows"], r["speedup"]) for r in rows] == [("-", 3.0)], rows
print("ok")
