#!/usr/bin/python3
"""The measured figures of the deck, drawn from `cglab bench --json` output with matplotlib.

Usage: slides/plots.py BENCH.json OUTDIR   ->   OUTDIR/<key>.png for every series below that BENCH.json has.
Same JSON, same pictures: no randomness, a fixed style and size, PNG metadata without a timestamp.
"""
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")  # no display
import matplotlib.pyplot as plt  # noqa: E402


def flip_share(series, ax):
    a = [r["a"] for r in series]
    for key, label in (("lecture_torus", "lecture, torus"), ("lecture_sphere", "lecture, sphere"),
                       ("surface_gradient", "surface gradient")):
        ax.plot(a, [100 * r[key] for r in series], marker="o", label=label)
    ax.axvline(1 / math.sqrt(3), color="grey", linestyle="--", label="a = 1/sqrt(3)")
    ax.set_xlabel("a (height of the bumps)")
    ax.set_ylabel("normals facing away (% of pixels)")


def tangent_error(series, ax):
    modes = [r["tangents"] for r in series]
    x = range(len(modes))
    ax.bar([i - 0.2 for i in x], [r["cap_max_deg"] for r in series], width=0.4, label="max in polar caps")
    ax.bar([i + 0.2 for i in x], [r["mean_deg"] for r in series], width=0.4, label="mean, whole sphere")
    ax.set_yscale("symlog", linthresh=0.01)
    ax.set_xticks(list(x), modes, rotation=15)
    ax.set_ylabel("tangent angle error (degrees)")


def mip_bias(series, ax):
    modes = [r["mip"] for r in series]
    x = range(len(modes))
    ax.bar([i - 0.2 for i in x], [r["bias_percent"] for r in series], width=0.4, label="brightness bias (%)")
    ax.bar([i + 0.2 for i in x], [r["flicker_ratio"] for r in series], width=0.4, label="flicker / reference's")
    ax.axhline(0, color="black", linewidth=0.8)
    ax.set_xticks(list(x), modes)
    ax.set_ylabel("against the 8x8 supersampled reference")


PLOTS = {
    "10.1_flip_share_vs_a": (flip_share, "10.1: flipped normals against a"),
    "10.2_tangent_error": (tangent_error, "10.2: sphere tangent modes against cross(Y, P)"),
    "10.4_mip_bias": (mip_bias, "10.4: shimmer and brightness of each mip mode"),
}


def main():
    if len(sys.argv) != 3:
        sys.exit("usage: slides/plots.py BENCH.json OUTDIR")
    with open(sys.argv[1], encoding="utf-8") as f:
        data = json.load(f)
    os.makedirs(sys.argv[2], exist_ok=True)
    for key, (draw, title) in PLOTS.items():
        if key not in data:
            continue
        fig, ax = plt.subplots(figsize=(8, 4.5), dpi=100)
        draw(data[key], ax)
        ax.set_title(title)
        ax.grid(alpha=0.3)
        ax.legend()
        out = os.path.join(sys.argv[2], key + ".png")
        fig.tight_layout()
        fig.savefig(out + ".tmp.png", metadata={"Software": None})  # no version or date: reproducible
        os.replace(out + ".tmp.png", out)
        plt.close(fig)
        print("wrote", out)


if __name__ == "__main__":
    main()
