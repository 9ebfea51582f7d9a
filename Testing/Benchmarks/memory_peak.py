#!/usr/bin/env python3
"""Peak memory of confocal-render against the size of the volume it renders (docs/hardening.md).

Each case runs `confocal-render --phantom PRESET ...` in its own process; the child's peak
resident set size comes from os.wait4 (ru_maxrss), its wall time from the clock around it.
The case `info` (generate the volume, print its metadata, no rendering) is the baseline: the
volume itself plus what the program holds just by running (`startup`, `--version`: the
libraries). The table gives each case's peak, the ratio peak / raw volume
(width x height x slices x channels x bytes per sample) and the extra over `info`.

Exit status 1 if a case fails (nonzero exit) or, except with --smoke, a case's peak exceeds
--bound (default 2.5) times the raw volume.
"""

import argparse
import json
import os
import sys
import tempfile
import time

# name -> confocal-render options (the phantom and the size are added by run_case)
VOLUME = ["--size", "512x512"]
CASES = [
    ("startup", ["--version"]),
    ("info", ["--info"]),
]
for _mode in ("fip", "mip", "sip", "aip"):
    for _traversal in ("bresenham", "trilinear"):
        CASES.append((f"{_mode}-{_traversal}", ["--mode", _mode, "--traversal", _traversal] + VOLUME))
for _mode in ("btf", "ftb"):
    for _traversal in ("bresenham", "trilinear"):
        CASES.append((f"{_mode}-{_traversal}-shade",
                      ["--mode", _mode, "--traversal", _traversal, "--shade"] + VOLUME))
HANNING = ["--mode", "ftb", "--traversal", "bresenham", "--hanning", "3"] + VOLUME
CASES += [
    ("ftb-bresenham-shade-hanning3", HANNING + ["--shade"]),
    ("ftb-bresenham-hanning3", HANNING),
    # The fast filter without its memory limit (--filter-memory 0): what the limit saves.
    ("ftb-bresenham-shade-hanning3-unlimited", HANNING + ["--shade", "--filter-memory", "0"]),
    ("ftb-bresenham-hanning3-unlimited", HANNING + ["--filter-memory", "0"]),
    ("axis-z-mip", ["--axis", "z", "--mode", "mip"]),
    ("axis-z-aip", ["--axis", "z", "--mode", "aip"]),
]
SMOKE_CASES = ["info", "ftb-trilinear-shade"]
# Not held to the bound: startup renders nothing (the program alone); the unlimited cases show
# what the fast filter's memory limit saves.
UNBOUNDED = {"startup", "ftb-bresenham-shade-hanning3-unlimited", "ftb-bresenham-hanning3-unlimited"}

SAMPLE_BYTES = {"uint8": 1, "uint16": 2, "int16": 2, "float32": 4, "float64": 8}
MB = 1e6


def run_case(render, preset, name, options, work, threads):
    """Runs one case; returns a dict with exit status, peak RSS (bytes), wall seconds, output."""
    args = [render]
    if name != "startup":
        args += ["--phantom", preset, "--no-progress"]
        if threads:
            args += ["--threads", str(threads)]
    args += options
    if name not in ("startup", "info"):
        args += ["-o", os.path.join(work, name + ".png")]
    out_path = os.path.join(work, name + ".stdout")
    err_path = os.path.join(work, name + ".stderr")
    with open(out_path, "wb") as out, open(err_path, "wb") as err:
        start = time.monotonic()
        pid = os.posix_spawn(args[0], args, os.environ,
                             file_actions=[(os.POSIX_SPAWN_DUP2, out.fileno(), 1),
                                           (os.POSIX_SPAWN_DUP2, err.fileno(), 2)])
        _, status, usage = os.wait4(pid, 0)
        wall = time.monotonic() - start
    with open(out_path, encoding="utf-8", errors="replace") as f:
        stdout = f.read()
    with open(err_path, encoding="utf-8", errors="replace") as f:
        stderr = f.read()
    return {
        "name": name,
        "args": args,
        "exit": os.waitstatus_to_exitcode(status),
        "peak": usage.ru_maxrss * 1024,  # Linux: KiB
        "wall": wall,
        "stdout": stdout,
        "stderr": stderr,
    }


def raw_volume_bytes(info_stdout):
    info = json.loads(info_stdout)
    x, y, z = info["dimensions"]
    return int(x) * int(y) * int(z) * len(info["channels"]) * SAMPLE_BYTES[info["scalar_type"]]


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--render", required=True, help="the confocal-render executable")
    parser.add_argument("--preset", default="paramecium-56", help="phantom preset (default %(default)s)")
    parser.add_argument("--cases", help="comma-separated subset of: " + ", ".join(n for n, _ in CASES))
    parser.add_argument("--smoke", action="store_true",
                        help="the small preset paramecium-18 and 2 cases, no bound (for CI)")
    parser.add_argument("--bound", type=float, default=2.5,
                        help="largest allowed peak / raw volume (default %(default)s)")
    parser.add_argument("--threads", type=int, help="--threads of confocal-render (default: its own)")
    parser.add_argument("--work", help="directory for the pictures (default: a temporary one)")
    a = parser.parse_args()

    known = dict(CASES)
    if a.smoke:
        preset, names = "paramecium-18", SMOKE_CASES
    else:
        preset = a.preset
        names = [n for n, _ in CASES]
    if a.cases:
        names = [n.strip() for n in a.cases.split(",") if n.strip()]
        unknown = [n for n in names if n not in known]
        if unknown:
            parser.error("unknown case(s) " + ", ".join(unknown))
    if "info" not in names:
        names = ["info"] + names  # the baseline, and the raw size comes from it
    if not os.access(a.render, os.X_OK):
        parser.error(f"{a.render}: not an executable")

    with tempfile.TemporaryDirectory(prefix="memory-peak-") as temporary:
        work = a.work or temporary
        os.makedirs(work, exist_ok=True)
        results = []
        for name in sorted(names, key=lambda n: n != "info"):
            r = run_case(a.render, preset, name, known[name], work, a.threads)
            results.append(r)
            print(f"# {name}: exit {r['exit']}, {r['peak'] / MB:.1f} MB, {r['wall']:.2f} s",
                  file=sys.stderr, flush=True)

    info = next(r for r in results if r["name"] == "info")
    failures = [r for r in results if r["exit"] != 0]
    if info["exit"] != 0:
        print(f"info failed (exit {info['exit']}): {info['stderr'].strip()}")
        return 1
    raw = raw_volume_bytes(info["stdout"])
    meta = json.loads(info["stdout"])

    threads = a.threads or os.cpu_count()
    print(f"confocal-render --phantom {preset}: {'x'.join(map(str, meta['dimensions']))} voxels, "
          f"{len(meta['channels'])} channel(s) of {meta['scalar_type']}, raw volume "
          f"{raw / MB:.1f} MB; {threads} thread(s); peak RSS from wait4 (ru_maxrss), MB = 10^6 bytes")
    print()
    print("| case | options | peak RSS MB | peak / raw | over `info` MB | wall s |")
    print("| --- | --- | ---: | ---: | ---: | ---: |")
    over = []
    for r in results:
        ratio = r["peak"] / raw
        bounded = r["name"] not in UNBOUNDED
        if bounded and ratio > a.bound:
            over.append(r)
        options = " ".join(known[r["name"]])
        status = "" if r["exit"] == 0 else f" (exit {r['exit']})"
        extra = (r["peak"] - info["peak"]) / MB
        print(f"| {r['name']}{status} | `{options}` | {r['peak'] / MB:.0f} | {ratio:.2f} | "
              f"{extra:+.0f} | {r['wall']:.1f} |")
    print()
    bounded = [r for r in results if r["name"] not in UNBOUNDED]
    worst = max(bounded, key=lambda r: r["peak"])
    if over:
        print(f"NOT within {a.bound}x raw: " +
              ", ".join(f"{r['name']} ({r['peak'] / raw:.2f}x)" for r in over) +
              f"; largest {worst['name']} {worst['peak'] / raw:.2f}x" +
              (" [smoke: the bound is not enforced]" if a.smoke else ""))
    else:
        print(f"Every case is within {a.bound}x raw (largest: {worst['name']}, "
              f"{worst['peak'] / raw:.2f}x)")
    for r in failures:
        print(f"case {r['name']} failed with exit {r['exit']}: {' '.join(r['args'])}\n"
              f"  {r['stderr'].strip()}")
    if failures or (over and not a.smoke):
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
