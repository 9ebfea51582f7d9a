#!/usr/bin/env python3
"""Speed against error of the volume renderers, from BenchmarkRayCast --json (docs/benchmarks.md).

One panel per volume (rows) and per kind of picture (columns: the rows of the benchmark's
tables that have our traversals, composite, shaded + specular and MIP), log-log: the median
time of a rendering (ms) against its RMS error (values in [0, 1]) relative to the benchmark's
converged reference. One point per renderer and traversal and step: VTK's fixed-point and GPU
mappers, our Bresenham and Exact traversals, and our Trilinear sampling at each step (joined,
coarse to fine). Lower left is better.

  python3 scripts/plot-speed-error.py BENCHMARK.json OUT.png

Needs python3-matplotlib (Debian's). Exit status 1 if the file holds no point with both a time
and an error.
"""

import argparse
import json
import sys

import matplotlib

matplotlib.use("Agg")  # no display needed
import matplotlib.pyplot as plt  # noqa: E402 (after the backend is chosen)
from matplotlib.ticker import FuncFormatter  # noqa: E402

# How each renderer or traversal is drawn: (label, marker, colour).
STYLES = {
    "fixed point": ("vtkFixedPointVolumeRayCastMapper", "s", "tab:red"),
    "GPU (llvmpipe)": ("vtkOpenGLGPUVolumeRayCastMapper (llvmpipe)", "D", "tab:purple"),
    "Bresenham": ("ours, Bresenham", "^", "tab:green"),
    "Exact": ("ours, Exact (IA)", "v", "tab:olive"),
    "Trilinear": ("ours, Trilinear (steps 2, 1, 1/2, 1/4 voxel)", "o", "tab:blue"),
}


def usable(point):
    return point["ms"] > 0 and point["rms"] > 0


def tick_label(value, _position):
    """Labels for a log axis that spans less than a decade: 1, 2 and 5 times a power of 10."""
    mantissa = f"{value:.0e}".split("e")[0]
    return f"{value:g}" if mantissa in ("1", "2", "5") else ""


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("json", help="the output of BenchmarkRayCast --json=FILE")
    parser.add_argument("png", help="the picture to write")
    a = parser.parse_args()
    with open(a.json, encoding="utf-8") as f:
        data = json.load(f)

    volumes = data["volumes"]
    rows = []
    for volume in volumes:
        for p in volume["points"]:
            if p["renderer"] == "ours, traversals" and p["row"] not in rows:
                rows.append(p["row"])
    if not volumes or not rows:
        print(f"{a.json}: no traversal points to plot", file=sys.stderr)
        return 1

    figure, axes = plt.subplots(len(volumes), len(rows), squeeze=False,
                                figsize=(4.2 * len(rows), 3.4 * len(volumes)))
    plotted = 0
    for i, volume in enumerate(volumes):
        for j, row in enumerate(rows):
            ax = axes[i][j]
            points = [p for p in volume["points"] if p["row"] == row and usable(p)]
            trilinear = [p for p in points if p["renderer"] == "ours, traversals"
                         and p["traversal"].startswith("Trilinear")]
            trilinear.sort(key=lambda p: float(p["traversal"].split()[1]), reverse=True)
            if trilinear:
                label, marker, colour = STYLES["Trilinear"]
                ax.plot([p["ms"] for p in trilinear], [p["rms"] for p in trilinear],
                        marker=marker, color=colour, label=label)
                for p in trilinear:
                    ax.annotate(p["traversal"].split()[1], (p["ms"], p["rms"]),
                                textcoords="offset points", xytext=(4, 4), fontsize=7,
                                color=colour)
            for p in points:
                key = p["renderer"] if p["renderer"] != "ours, traversals" else p["traversal"]
                if key not in STYLES or key == "Trilinear":
                    continue
                label, marker, colour = STYLES[key]
                ax.plot([p["ms"]], [p["rms"]], linestyle="none", marker=marker, color=colour,
                        markersize=8, label=label)
            plotted += len(points)
            ax.set_xscale("log")
            ax.set_yscale("log")
            for axis in (ax.xaxis, ax.yaxis):
                axis.set_major_formatter(FuncFormatter(tick_label))
                axis.set_minor_formatter(FuncFormatter(tick_label))
            ax.grid(True, which="both", alpha=0.3)
            ax.set_title(f"{volume['name']}: {row}", fontsize=10)
            if i == len(volumes) - 1:
                ax.set_xlabel("median time of a rendering (ms)")
            if j == 0:
                ax.set_ylabel("RMS error against the reference")
    if plotted == 0:
        print(f"{a.json}: no point has both a time and an error", file=sys.stderr)
        return 1
    handles, labels = [], []
    for ax in axes.flat:
        for h, l in zip(*ax.get_legend_handles_labels()):
            if l not in labels:
                handles.append(h)
                labels.append(l)
    figure.legend(handles, labels, loc="lower center", ncol=3, fontsize=8, frameon=False)
    figure.suptitle(f"Speed against error, {data['image']}\u00b2 pixels, {data['projection']} "
                    f"projection, {data['threads']} threads, medians of {data['repetitions']} "
                    f"(reference: ours, Trilinear, step {data['reference_step']} voxel)",
                    fontsize=10)
    figure.tight_layout(rect=(0, 0.06, 1, 0.97))
    figure.savefig(a.png, dpi=110)
    print(f"{a.png}: {plotted} points, {len(volumes)} volume(s) x {len(rows)} rows")
    return 0


if __name__ == "__main__":
    sys.exit(main())
