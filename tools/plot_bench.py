#!/usr/bin/python3
"""Plots an `illum bench` JSON file (schema illum-bench/1): frame time against light count per technique
(log-log), or against pixels for a resolution sweep (several sizes, one light count), and, at the
largest light count and size, 8-bit error against frame time with the Pareto front marked.
Uses Debian's python3 and python3-matplotlib (hence /usr/bin/python3).

    tools/plot_bench.py BENCH.json OUT.png
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def pareto(points):
    """The points no other point beats in both time and error (lower is better in both)."""
    return [p for p in points if not any(q[0] <= p[0] and q[1] <= p[1] and q != p for q in points)]


def main(path, out):
    run = json.load(open(path))
    results = run["results"]
    fig, (left, right) = plt.subplots(1, 2, figsize=(12, 4.5))
    colour = {}
    sweep = len({(r["width"], r["height"]) for r in results}) > 1 and len({r["lights"] for r in results}) == 1
    x = (lambda r: r["width"] * r["height"]) if sweep else (lambda r: r["lights"])
    for name in sorted({r["technique"] for r in results}):
        rows = sorted((r for r in results if r["technique"] == name), key=x)
        line, = left.plot([x(r) for r in rows], [r["frame_ms"]["median"] for r in rows], marker="o", label=name)
        colour[name] = line.get_color()
    left.set(xscale="log", yscale="log", xlabel="pixels" if sweep else "lights", ylabel="frame time (ms, median)",
             title=f"Frame time at {results[0]['lights']} lights" if sweep else "Frame time")
    left.grid(True, which="both", alpha=0.3)
    left.legend()
    most = max(r["lights"] for r in results)
    biggest = max(r["width"] * r["height"] for r in results)
    points = [(r["frame_ms"]["median"], 100.0 * r["error"]["ldr_fraction_over_1"], r["technique"]) for r in results
              if r["lights"] == most and r["width"] * r["height"] == biggest]
    for t, e, name in points:
        right.scatter(t, e, color=colour[name], label=name)
    front = sorted(pareto([(t, e) for t, e, _ in points]))
    right.plot([p[0] for p in front], [p[1] for p in front], "k--", label="Pareto front")
    right.set(xscale="log", xlabel="frame time (ms)", ylabel="8-bit pixels off by > 1/255 (%)",
              title=f"Error against time at {most} lights")
    right.grid(True, alpha=0.3)
    handles, labels = right.get_legend_handles_labels()
    right.legend(dict(zip(labels, handles)).values(), dict(zip(labels, handles)).keys(), fontsize=8)
    fig.suptitle(f"{run['scene']} on {run['renderer']}")
    fig.tight_layout()
    fig.savefig(out, dpi=100)


if __name__ == "__main__":
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    main(sys.argv[1], sys.argv[2])
