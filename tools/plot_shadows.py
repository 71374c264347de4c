#!/usr/bin/python3
"""Plots the shadow sweep of an `illum bench` JSON file (its entries with "shadow_error"): for each
setting, the shadows' cost (ShadowPass plus what they add to the lighting passes, against the frame
without shadows) against their error (the share of pixels with |V - V_exact| > 0.5, and the PSNR
against the exact-visibility image). Uses Debian's python3 and python3-matplotlib.

    tools/plot_shadows.py BENCH.json OUT.png
"""
import json
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def label(s):
    if s == "off":
        return "off"
    return (f"{s['resolution']} pcf{s['pcf']} c{s['cascades']} "
            f"b{s['slope_bias']:g}/{s['constant_bias']:g}/{s['normal_offset']:g}")


def main(path, out):
    results = [r for r in json.load(open(path))["results"] if "shadow_error" in r]
    off = next(r for r in results if r["shadows"] == "off")
    base = off["frame_ms"]["median"]
    fig, (left, right) = plt.subplots(1, 2, figsize=(13, 5))
    for r in results:
        cost = r["frame_ms"]["median"] / base
        wrong = 100.0 * r["shadow_error"]["v_wrong_fraction"]
        psnr = r["shadow_error"]["psnr_db"]
        for axis, y in ((left, wrong), (right, psnr if not isinstance(psnr, str) else 99.0)):
            axis.scatter([cost], [y], color="black" if r["shadows"] == "off" else "tab:blue")
            axis.annotate(label(r["shadows"]), (cost, y), fontsize=7, xytext=(3, 3),
                          textcoords="offset points")
    left.set(xlabel="frame time / frame without shadows", ylabel="% pixels with |V - V_exact| > 0.5",
             yscale="log", title=f"{off['width']}x{off['height']}: visibility error")
    right.set(xlabel="frame time / frame without shadows", ylabel="PSNR against exact V (dB)",
              title="image error")
    for axis in (left, right):
        axis.axvline(1.5, color="grey", linestyle=":", label="1.5x")
        axis.grid(True, alpha=0.3)
    left.legend()
    fig.tight_layout()
    fig.savefig(out, dpi=110)


if __name__ == "__main__":
    main(*sys.argv[1:3])
