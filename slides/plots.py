#!/usr/bin/python3
"""The measured figures of the deck, drawn from `cglab bench -o FILE` output with matplotlib, and the colour
scales of the false-colour figures.

Usage: slides/plots.py BENCH.json OUTDIR   ->   OUTDIR/<key>.png for every series below that BENCH.json has,
and OUTDIR/<scale>.png for every colour scale in SCALES.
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


def paired_bars(ax, names, left, right, rotation=0):
    """Two bars a name: (values, label) on its left and on its right."""
    x = range(len(names))
    for offset, (values, label) in ((-0.2, left), (0.2, right)):
        ax.bar([i + offset for i in x], values, width=0.4, label=label)
    ax.set_xticks(list(x), names, rotation=rotation)


def tangent_error(series, ax):
    paired_bars(ax, [r["tangents"] for r in series], ([r["cap_max_deg"] for r in series], "max in polar caps"),
                ([r["mean_deg"] for r in series], "mean, whole sphere"), rotation=15)
    ax.set_yscale("symlog", linthresh=0.01)
    ax.set_ylabel("tangent angle error (degrees)")


def mip_bias(series, ax):
    paired_bars(ax, [r["mip"] for r in series], ([r["bias_percent"] for r in series], "brightness bias (%)"),
                ([r["flicker_ratio"] for r in series], "flicker / reference's"))
    ax.axhline(0, color="black", linewidth=0.8)
    ax.set_ylabel("against the 8x8 supersampled reference")


def speed_accuracy_front(series, ax):
    """10.6: each mode and layer count, its mean height lookups against its 99th-percentile uv error; the
    front (no other setting better in both) joined, the default marked."""
    ax.scatter([r["lookups"] for r in series], [r["p99_texels"] for r in series], color="grey", s=18,
               label="a mode and its layers")
    front = sorted((r for r in series if r["front"]), key=lambda r: r["lookups"])
    ax.plot([r["lookups"] for r in front], [r["p99_texels"] for r in front], marker="o", label="front")
    for r in series:
        if r.get("default"):
            ax.scatter([r["lookups"]], [r["p99_texels"]], marker="*", s=220, color="red", zorder=3,
                       label="default: %s, %s layers" % (r["mode"], r["layers"]))
    last = None  # names the front's points, skipping those too close to the last one named to read
    for r in front:
        if last is None or r["lookups"] > 1.3 * last + 0.5:
            ax.annotate(r["configuration"], (r["lookups"], r["p99_texels"]), textcoords="offset points",
                        xytext=(4, 4), fontsize=8)
            last = r["lookups"]
    ax.axhline(1, color="grey", linestyle="--", label="1 texel")
    ax.set_xscale("symlog", linthresh=1)
    ax.set_xlim(left=0)
    ax.set_yscale("log")
    ax.set_xlabel("height lookups per fragment (mean)")
    ax.set_ylabel("uv error, 99th percentile (texels)")


def clamp01(x):
    return min(max(x, 0.0), 1.0)


# The colour maps of the shaders' false-colour views, written again here to draw their scales. Each names the
# shader whose formula it repeats; the figure and its scale must change together.
def tangent_error_colour(deg):  # shaders/10_surface_detail/normal_mapping.frag, VIEW_TANGENT_ERROR
    return (clamp01(deg), clamp01(math.log10(max(deg, 1.0))), clamp01(math.log(max(deg / 10, 1.0)) / math.log(9)))


def height_error_colour(pct):  # shaders/10_surface_detail/height_mapping.frag, errorColour()
    return (clamp01(pct), clamp01(math.log10(max(pct, 1.0))), clamp01(math.log10(max(pct / 10, 1.0))))


def mip_level_colour(level):  # shaders/10_surface_detail/mipmapping.frag, levelColor()
    hue = [clamp01(abs((level + o) % 6.0 - 3.0) - 1.0) for o in (0.0, 4.0, 2.0)]
    return tuple(h * 0.85 + 0.15 for h in hue)


def normal_length_colour(length):  # shaders/10_surface_detail/mipmapping.frag, VIEW_NORMAL_LENGTH
    return (clamp01(length),) * 3


# key: (colour of a value, the values' range, the axis scale, ticks, label)
SCALES = {
    "10.2_scale_tangent_error": (tangent_error_colour, (0.0, 180.0), "symlog", [0, 0.5, 1, 10, 90, 180],
                                 "tangent angle error (degrees); dark blue: no exact frame"),
    "10.4_scale_mip_level": (mip_level_colour, (0.0, 9.0), "linear", list(range(10)), "mip level read"),
    "10.4_scale_normal_length": (normal_length_colour, (0.0, 1.0), "linear", [0, 0.25, 0.5, 0.75, 1],
                                 "|N| of the filtered normal map"),
    "10.5_scale_height_error": (height_error_colour, (0.0, 100.0), "symlog", [0, 0.5, 1, 10, 100],
                                "height error (% of the relief)"),
}


def draw_scale(colour, span, scale, ticks, label, out):
    fig, ax = plt.subplots(figsize=(7, 0.95), dpi=100)
    if scale == "symlog":
        ax.set_xscale("symlog", linthresh=1.0, linscale=1.0)
    lo, hi = span
    n = 1024  # strips evenly spaced on the axis as drawn, so a log axis gets as many as a linear one
    edges = [ax.xaxis.get_transform().inverted().transform(
        ax.xaxis.get_transform().transform(lo) + (ax.xaxis.get_transform().transform(hi) -
                                                   ax.xaxis.get_transform().transform(lo)) * k / n) for k in range(n + 1)]
    for a, b in zip(edges, edges[1:]):
        ax.axvspan(float(a), float(b), color=colour(0.5 * (float(a) + float(b))), linewidth=0)
    ax.set_xlim(lo, hi)
    ax.set_xticks(ticks, [f"{t:g}" for t in ticks])
    ax.set_yticks([])
    ax.set_xlabel(label)
    fig.tight_layout()
    fig.savefig(out + ".tmp.png", metadata={"Software": None})
    os.replace(out + ".tmp.png", out)
    plt.close(fig)


PLOTS = {
    "10.1_flip_share_vs_a": (flip_share, "10.1: flipped normals against a"),
    "10.2_tangent_error": (tangent_error, "10.2: sphere tangent modes against cross(Y, P)"),
    "10.4_mip_bias": (mip_bias, "10.4: shimmer and brightness of each mip mode"),
    "10.6_speed_accuracy": (speed_accuracy_front, "10.6: cost and accuracy of each parallax mode"),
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
    for key, scale in SCALES.items():
        draw_scale(*scale, os.path.join(sys.argv[2], key + ".png"))
    print("wrote", len(SCALES), "colour scales to", sys.argv[2])


if __name__ == "__main__":
    main()
