#!/usr/bin/env python3
"""The Hanning filter with the eye in and near the cell: fig18 and a path through the cell.

Every camera renders fig18's scene (euplotes-2x27, BtF, the transparency model, Phong, n = r_max
= 3, central 40 degrees) three times with `confocal-render --float`: unfiltered, with the fast
path and with the exact path. The table gives each rendering's time (the `render` timing of
`--json`: filtering included, reading excluded), fast / unfiltered, and the fast picture's error
against the exact one (RMS of the difference relative to the exact picture's RMS, largest
difference relative to its largest value, as scripts/compare-float-pictures.py).

The cameras: an orbit at fig18's distance from the volume's centre (the eye inside the cell,
looking at the centre, 60 degrees apart; the first is fig18's own camera), and a line through
the cell along x (the eye outside, entering, inside, leaving; looking along +x).

    python3 Testing/Benchmarks/hanning_orbit.py --render build/release/bin/confocal-render

A benchmark, not a test: the numbers go to docs/hanning.md. Exit status 1 if a rendering fails
or writes a picture of the wrong size; --smoke renders two cameras at 64 x 64.
"""

import argparse
import json
import math
import os
import subprocess
import sys
import tempfile

import numpy as np
import tifffile

CENTRE = (56.125, 57.375, 19.5)  # euplotes-2x27's centre (um)
RADIUS = 28.0625  # fig18's eye from it


def cameras():
    """(name, eye, focal point) of every camera."""
    out = []
    for degrees in range(0, 360, 60):
        a = math.radians(degrees)
        eye = (CENTRE[0] - RADIUS * math.cos(a), CENTRE[1] - RADIUS * math.sin(a), CENTRE[2])
        out.append((f"orbit {degrees}°", eye, CENTRE))
    for x in (-30.0, 5.0, 40.0, 75.0, 105.0):
        eye = (x, CENTRE[1], CENTRE[2])
        out.append((f"line x = {x:g}", eye, (x + 10.0, CENTRE[1], CENTRE[2])))
    return out


def vector(v):
    return ",".join(f"{c:.6g}" for c in v)


def render(binary, size, eye, focal, method, path):
    """The render time (s) of one picture."""
    options = ["--preset", "fig18", "--size", size, "--camera-position", vector(eye),
               "--focal-point", vector(focal), "--view-up", "0,0,1", "--float", "--json",
               "-o", path]
    if method == "unfiltered":
        options += ["--hanning", "0"]
    else:
        options += ["--filter", method]
    run = subprocess.run([binary] + options, capture_output=True, text=True)
    if run.returncode != 0:
        sys.exit(f"confocal-render {' '.join(options)} failed ({run.returncode}): {run.stderr.strip()}")
    report = json.loads(run.stdout)
    if method != "unfiltered" and report["hanning"]["filter_used"] != method:
        sys.exit(f"{path}: asked for the {method} filter, used {report['hanning']['filter_used']}")
    return float(report["timings_s"]["render"])


def picture(path, size):
    image = tifffile.imread(path).astype(np.float64)
    width, height = (int(v) for v in size.split("x"))
    if image.shape[:2] != (height, width):
        sys.exit(f"{path}: {image.shape} pixels, expected {height} x {width}")
    return image


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--render", required=True, help="the confocal-render executable")
    parser.add_argument("--size", default="512x512")
    parser.add_argument("--smoke", action="store_true", help="two cameras at 64 x 64")
    parser.add_argument("--keep", help="write the pictures to this directory")
    args = parser.parse_args()
    size = "64x64" if args.smoke else args.size
    views = cameras()
    if args.smoke:
        views = [views[0], views[6]]
    directory = args.keep or tempfile.mkdtemp(prefix="hanning-orbit-")
    os.makedirs(directory, exist_ok=True)

    print(f"fig18's scene at {size}, 2 threads unless OMP/VTK say otherwise; times in s\n")
    print("| camera | eye (um) | unfiltered | fast | exact | fast / unfiltered | RMS | largest |")
    print("| --- | --- | --- | --- | --- | --- | --- | --- |")
    ratios, errors = [], []
    for index, (name, eye, focal) in enumerate(views):
        times, images = {}, {}
        for method in ("unfiltered", "fast", "exact"):
            path = os.path.join(directory, f"camera{index:02d}-{method}.tif")
            times[method] = render(args.render, size, eye, focal, method, path)
            images[method] = picture(path, size)
        difference = images["fast"] - images["exact"]
        reference = images["exact"]
        rms = math.sqrt((difference ** 2).mean() / max((reference ** 2).mean(), 1e-300))
        largest = np.abs(difference).max() / max(np.abs(reference).max(), 1e-300)
        ratio = times["fast"] / times["unfiltered"]
        ratios.append(ratio)
        errors.append(rms)
        print(f"| {name} | {vector(eye)} | {times['unfiltered']:.2f} | {times['fast']:.2f} | "
              f"{times['exact']:.2f} | {ratio:.2f} | {100 * rms:.3f} % | {100 * largest:.2f} % |",
              flush=True)
    print(f"\nfast / unfiltered at most {max(ratios):.2f}, RMS at most {100 * max(errors):.3f} %")


if __name__ == "__main__":
    main()
