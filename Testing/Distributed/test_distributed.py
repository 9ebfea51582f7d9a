"""The ray-cast filter and the "Confocal Volume" representation under MPI.

The filter: `mpirun -np 2` and `-np 3 pvbatch` against `-np 1` on a 2-channel stack written by
tifffile, cameras along +z, -z and oblique, BtF and FtB with shading and the Hanning filter
n = 3 (fast and exact), and MIP, SIP, AIP, FIP. Asserts RMS <= 1/255 and largest difference
<= 4/255 on the 8-bit pictures (and, tighter, on the float intensities), and that each rank
read only the pages of its z slab and ghost slices. The representation: the screenshots of a
one-channel stack, BtF and FtB shaded with the Hanning filter (fast and exact) for the three
cameras (parallel projection), MIP, SIP, AIP and FIP, and the two-channel stack in BtF, FtB
and MIP (these composed by the mapper on rank 0, not by IceT's "over": docs/distributed.md),
against the 1-rank screenshots with the same bound. And client-server: `mpirun -np 2 pvserver` with a pvpython
client connected over localhost, its screenshot within the same bound. Starts its own
Xvfb on a free display (pvbatch wants one; `xvfb-run -a mpirun ...` loses the X connection).
usage: test_distributed.py MPIRUN PVBATCH PACKAGE_DIR PLUGIN OUT"""
import json
import os
import subprocess
import sys
import time

import numpy as np

mpirun, pvbatch, package, plugin, out = sys.argv[1:6]
os.makedirs(out, exist_ok=True)
failures = []


def check(what, ok, detail=""):
    print(("ok   " if ok else "FAIL ") + what + ("" if ok else f": {detail}"), flush=True)
    if not ok:
        failures.append(what)


# A cell of two channels, 0.25 x 0.25 x 1 um voxels, 96 x 80 x 31 (ImageJ ZCYX, by tifffile).
nz, ny, nx = 31, 80, 96
z, y, x = np.meshgrid(np.arange(nz) * 1.0, np.arange(ny) * 0.25, np.arange(nx) * 0.25,
                      indexing="ij")
r2 = ((x - 12) / 8) ** 2 + ((y - 10) / 7) ** 2 + ((z - 15) / 11) ** 2
cell = 3000 * np.exp(-3 * r2) + 900 * np.exp(-40 * (np.sqrt(r2) - 1) ** 2)
nucleus = 2500 * np.exp(-((x - 10) ** 2 + (y - 11) ** 2 + (z - 17) ** 2) / 6)
rng = np.random.default_rng(11)
voxels = np.stack([cell, nucleus], axis=1) + rng.normal(0, 60, (nz, 2, ny, nx))
voxels = np.clip(voxels, 0, 4095).astype(np.uint16)
stack = os.path.join(out, "cell.tif")
import tifffile  # noqa: E402
tifffile.imwrite(stack, voxels, imagej=True, resolution=(4.0, 4.0),
                 metadata={"spacing": 1.0, "unit": "micron", "axes": "ZCYX"})

center = [12.0, 10.0, 15.0]
cameras = {"+z": ([12, 10, 75], [0, 1, 0]), "-z": ([12, 10, -45], [0, 1, 0]),
           "oblique": ([-30, 42, 58], [0, 0, 1])}
BTF, FTB, MIP, SIP, AIP, FIP = 4, 5, 1, 2, 3, 0
EXACT, TRILINEAR, BRESENHAM = 1, 2, 0
cases = []
for cam, (eye, up) in cameras.items():
    for name, mode, traversal, shade, hanning, fast, background in (
            ("BtF shaded Hanning3 fast", BTF, EXACT, 1, 3, 1, 0.2),
            ("BtF shaded Hanning3 exact", BTF, EXACT, 1, 3, 0, 0.2),
            ("FtB shaded Hanning3 fast", FTB, TRILINEAR, 1, 3, 1, 0.0),
            ("FtB shaded Hanning3 exact", FTB, BRESENHAM, 1, 3, 0, 0.1),
            ("MIP", MIP, TRILINEAR, 0, 0, 0, 0.0), ("SIP", SIP, EXACT, 0, 0, 0, 0.0),
            ("AIP", AIP, TRILINEAR, 0, 0, 0, 0.0), ("FIP", FIP, BRESENHAM, 0, 0, 0, 0.0)):
        cases.append(dict(name=f"{name} {cam}", mode=mode, traversal=traversal, shade=shade,
                          hanning=hanning, fast=fast, background=background, size=[56, 48],
                          parallel=0, eye=eye, focus=center, up=up))
with open(os.path.join(out, "cases.json"), "w") as f:
    json.dump(cases, f)

# The representation: the first channel alone (exact under "over"), and both (measured).
stack1 = os.path.join(out, "cell-1channel.tif")
tifffile.imwrite(stack1, voxels[:, :1], imagej=True, resolution=(4.0, 4.0),
                 metadata={"spacing": 1.0, "unit": "micron", "axes": "ZCYX"})
# First a view that needs no ghost voxels, so that the next ones need more than the pieces of
# the first update have (the representation must update them).
views = [dict(name="FtB +z, no ghosts needed", stack=stack1, mode=FTB, traversal=BRESENHAM,
              shade=0, hanning=0, fast=0, background=0.0, eye=cameras["+z"][0], focus=center,
              up=cameras["+z"][1])]
for cam, (eye, up) in cameras.items():
    for name, mode, traversal, shade, hanning, fast, background in (
            ("BtF shaded Hanning3 fast", BTF, EXACT, 1, 3, 1, 0.2),
            ("BtF shaded Hanning3 exact", BTF, BRESENHAM, 1, 3, 0, 0.0),
            ("FtB shaded Hanning3 fast", FTB, TRILINEAR, 1, 3, 1, 0.1),
            ("FtB shaded", FTB, EXACT, 1, 0, 0, 0.0)):
        views.append(dict(name=f"{name} {cam}", stack=stack1, mode=mode, traversal=traversal,
                          shade=shade, hanning=hanning, fast=fast, background=background,
                          eye=eye, focus=center, up=up))
# The modes IceT's "over" cannot compose, and several channels: composed by the mapper on rank 0.
for cam in ("+z", "oblique"):
    eye, up = cameras[cam]
    for name, mode, traversal in (("MIP", MIP, TRILINEAR), ("SIP", SIP, EXACT),
                                  ("AIP", AIP, TRILINEAR), ("FIP", FIP, BRESENHAM)):
        views.append(dict(name=f"{name} {cam}", stack=stack1, mode=mode, traversal=traversal,
                          shade=0, hanning=0, fast=0, background=0.0, eye=eye, focus=center,
                          up=up))
for cam in ("+z", "-z", "oblique"):
    eye, up = cameras[cam]
    for name, mode, traversal, shade, hanning, fast, background in (
            ("BtF shaded Hanning3 fast", BTF, EXACT, 1, 3, 1, 0.2),
            ("FtB shaded", FTB, TRILINEAR, 1, 0, 0, 0.1), ("MIP", MIP, EXACT, 0, 0, 0, 0.0)):
        views.append(dict(name=f"two channels, {name} {cam}", stack=stack, mode=mode,
                          traversal=traversal, shade=shade, hanning=hanning, fast=fast,
                          background=background, eye=eye, focus=center, up=up))
# Reset Camera frames the volume alike for any number of ranks; a stack of 2 slices leaves the
# third of 3 ranks without voxels of its own, and it takes part in each frame all the same.
thin = os.path.join(out, "cell-2slices.tif")
tifffile.imwrite(thin, voxels[14:16], imagej=True, resolution=(4.0, 4.0),
                 metadata={"spacing": 1.0, "unit": "micron", "axes": "ZCYX"})
for name, mode, stack_file in (("MIP", MIP, stack1), ("2 slices, two channels, MIP", MIP, thin),
                               ("2 slices, two channels, BtF", BTF, thin)):
    views.append(dict(views[1], name=f"{name}, Reset Camera", stack=stack_file, mode=mode,
                      traversal=BRESENHAM, shade=0, hanning=0, fast=0, reset=True))
with open(os.path.join(out, "views.json"), "w") as f:
    json.dump(views, f)

# An X server of our own on a free display.
display = next(d for d in range(150, 230) if not os.path.exists(f"/tmp/.X11-unix/X{d}")
               and not os.path.exists(f"/tmp/.X{d}-lock"))
xvfb = subprocess.Popen(["Xvfb", f":{display}", "-screen", "0", "640x480x24", "-nolisten", "tcp",
                         "-noreset"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
try:
    for _ in range(100):
        if os.path.exists(f"/tmp/.X11-unix/X{display}"):
            break
        time.sleep(0.1)
    env = {**os.environ, "DISPLAY": f":{display}", "PYTHONPATH": package,
           "OMPI_MCA_rmaps_base_oversubscribe": "1", "OMPI_ALLOW_RUN_AS_ROOT": "1",
           "OMPI_ALLOW_RUN_AS_ROOT_CONFIRM": "1", "OMPI_MCA_btl_vader_single_copy_mechanism": "none"}
    here = os.path.dirname(os.path.abspath(__file__))
    script = os.path.join(here, "mpi_filter.py")
    representation = os.path.join(here, "mpi_representation.py")
    for n in (1, 2, 3):
        start = time.time()
        run = subprocess.run([mpirun, "-np", str(n), "-x", "DISPLAY", "-x", "PYTHONPATH", pvbatch, "--symmetric",
                              script, stack, out], env=env, capture_output=True, text=True,
                             timeout=600)
        print(f"note np {n}: {time.time() - start:.1f} s")
        check(f"mpirun -np {n} pvbatch exits 0 (filter)", run.returncode == 0,
              run.stdout[-2000:] + run.stderr[-3000:])
        start = time.time()
        run = subprocess.run([mpirun, "-np", str(n), "-x", "DISPLAY", "-x", "PYTHONPATH", pvbatch,
                              "--symmetric", representation, plugin, out], env=env,
                             capture_output=True, text=True, timeout=600)
        print(f"note np {n}: {time.time() - start:.1f} s (representation)")
        check(f"mpirun -np {n} pvbatch exits 0 (representation)", run.returncode == 0,
              run.stdout[-2000:] + run.stderr[-3000:])
        check(f"np {n}: every view drawn without an error",
              "Cannot render" not in run.stdout + run.stderr, (run.stdout + run.stderr)[-2000:])
    # Client-server: 2 server ranks, a pvpython client over localhost.
    import socket
    with socket.socket() as probe:
        probe.bind(("localhost", 0))
        port = probe.getsockname()[1]
    pvserver = os.path.join(os.path.dirname(pvbatch), "pvserver")
    pvpython = os.path.join(os.path.dirname(pvbatch), "pvpython")
    server = subprocess.Popen([mpirun, "-np", "2", "-x", "DISPLAY", pvserver,
                               f"--server-port={port}", "--timeout=10"], env=env,
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    try:
        for line in server.stdout:
            if "Accepting connection" in line:
                break
        start = time.time()
        run = subprocess.run([pvpython, representation, plugin, out, f"localhost:{port}"],
                             env=env, capture_output=True, text=True, timeout=600)
        print(f"note client-server: {time.time() - start:.1f} s")
        check("pvpython client of a 2-rank pvserver exits 0", run.returncode == 0,
              run.stdout[-2000:] + run.stderr[-3000:])
    finally:
        server.terminate()
        server.wait(timeout=30)
finally:
    xvfb.terminate()
    xvfb.wait()
if failures:
    sys.exit(1)

one = np.load(os.path.join(out, "np1.npz"))
check("1 rank reads every page once per update", (one["pages"][:, 0] == nz * 2).all(),
      f"{one['pages'][:, 0]}")
for n in (2, 3):
    many = np.load(os.path.join(out, f"np{n}.npz"))
    pages = many["pages"]
    # Each rank: its slab of about nz / n slices and at most 2 x 5 ghost slices (Hanning n = 3
    # + shading + trilinear), 2 channels each; together not the whole stack n times.
    check(f"np {n}: each rank reads only its slab and ghost slices",
          pages.max() <= 2 * (-(-nz // n) + 2 * 5) and pages.min() > 0, f"{pages.tolist()}")
    for case in cases:
        key = case["name"]
        a, b = one[key + ".rgba"], many[key + ".rgba"]
        a8 = np.round(np.clip(a, 0, 1) * 255).astype(int)
        b8 = np.round(np.clip(b, 0, 1) * 255).astype(int)
        rms, largest = np.sqrt(np.mean((a8 - b8) ** 2)), np.abs(a8 - b8).max()
        ia, ib = one[key + ".intensity"], many[key + ".intensity"]
        rel = np.abs(ia - ib).max() / max(np.abs(ia).max(), 1e-30)
        lit = (a8[:, :3].max(axis=1) > 20).sum()
        check(f"np {n} {key}: RGBA RMS {rms * 1:.3f}/255, largest {largest}/255, "
              f"intensity {rel:.1e} relative, {lit} lit pixels",
              rms <= 1.0 and largest <= 4 and rel <= 2e-3 and lit > 150,
              f"rms {rms}, largest {largest}, rel {rel}, lit {lit}")

def screenshot(path):
    from PIL import Image
    return np.asarray(Image.open(path).convert("RGB")).astype(int)


for n in (2, 3):
    for k, view in enumerate(views):
        a = screenshot(os.path.join(out, f"np1-{k}.png"))
        b = screenshot(os.path.join(out, f"np{n}-{k}.png"))
        rms, largest = np.sqrt(np.mean((a - b) ** 2)), np.abs(a - b).max()
        lit = (a.max(axis=2) > 20).sum()
        what = (f"np {n} representation {view['name']}: RMS {rms:.3f}/255, largest "
                f"{largest}/255, {lit} lit pixels")
        check(what, rms <= 1.0 and largest <= 4 and lit > 300,
              f"rms {rms}, largest {largest}, lit {lit}")
with open(os.path.join(out, "np1-cameras.json")) as f:
    reset = json.load(f)
for n in (2, 3):
    with open(os.path.join(out, f"np{n}-cameras.json")) as f:
        many = json.load(f)
    for k, camera in reset.items():
        name = "a new view's Reset Camera" if k == "fresh" else views[int(k)]["name"]
        check(f"np {n} {name}: the camera of 1 rank",
              np.allclose(camera, many[k], rtol=0, atol=1e-9), f"{camera} against {many[k]}")
a, b = screenshot(os.path.join(out, "np1-1.png")), screenshot(os.path.join(out, "client-0.png"))
rms, largest = np.sqrt(np.mean((a - b) ** 2)), np.abs(a - b).max()
check(f"client-server {views[1]['name']}: RMS {rms:.3f}/255, largest {largest}/255 against "
      "1-rank pvbatch", rms <= 1.0 and largest <= 4 and (b.max(axis=2) > 20).sum() > 1000,
      f"rms {rms}, largest {largest}")
print(f"{len(failures)} failed")
sys.exit(1 if failures else 0)
