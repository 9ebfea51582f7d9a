"""confocal-view as its user runs it: a window on an Xvfb this script starts, keys typed with
xdotool. 'p' saves a screenshot, 'm' switches the mode (BtF to FtB: the same picture to
rounding; FIP; round to BtF again), 's' shading, 'h' the Hanning filter, 'f' auto/fast/exact, 't' the
traversal, '+' and '-' the exposure, 'r' resets the view, 'q' quits. Checks: the keys are printed at start;
each 'p' writes confocal-view-NNN.png of the window's size showing the cell (lit middle, black
corners); a mode change changes the picture (BtF -> FtB -> FIP); --screenshot renders one still
frame without a window; bad options exit 2 with a message.

Run by CTest as: python3 test_confocal_view.py CONFOCAL_VIEW TEMP_DIR
"""
import os
import shutil
import subprocess
import sys
import time

import numpy as np
from PIL import Image

program, temp = sys.argv[1], sys.argv[2]
shutil.rmtree(temp, ignore_errors=True)
os.makedirs(temp)
failures = []


def check(what, ok, detail=""):
    print(("ok   " if ok else "FAIL ") + what + ("" if ok else f" {detail}"))
    if not ok:
        failures.append(what)


def free_display():
    for number in range(200, 260):
        if not os.path.exists(f"/tmp/.X11-unix/X{number}") and not os.path.exists(f"/tmp/.X{number}-lock"):
            return number
    raise RuntimeError("no free X display number")


def picture(path):
    return np.asarray(Image.open(path).convert("RGB")).astype(np.int32)


def looks_like_the_cell(what, pixels, size):
    h, w = pixels.shape[:2]
    check(f"{what}: {w} x {h}", (w, h) == size)
    corners = max(pixels[:4, :4].max(), pixels[-4:, -4:].max())
    middle = (pixels[h // 3:2 * h // 3, w // 3:2 * w // 3].max(axis=2) > 20).mean()
    check(f"{what}: black corners, the cell in the middle ({middle:.0%} lit)",
          corners == 0 and middle > 0.3, f"corners {corners}")


display = free_display()
xvfb = subprocess.Popen(["Xvfb", f":{display}", "-screen", "0", "800x600x24", "-nolisten", "tcp",
                         "-noreset"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
env = {**os.environ, "DISPLAY": f":{display}"}
try:
    for _ in range(50):
        if os.path.exists(f"/tmp/.X11-unix/X{display}"):
            break
        time.sleep(0.1)
    size = (320, 240)
    view = subprocess.Popen([program, "--phantom", "sphere", "--size", f"{size[0]}x{size[1]}"],
                            cwd=temp, env=env, stdout=subprocess.PIPE, stderr=subprocess.STDOUT,
                            text=True)

    def xdotool(*args):
        return subprocess.run(["xdotool", *args], env=env, capture_output=True, text=True)

    window = ""
    for _ in range(200):
        window = xdotool("search", "--name", "confocal-view").stdout.split()
        if window:
            window = window[0]
            break
        time.sleep(0.1)
    check("the window opens", bool(window))

    def key(name, expect=None):
        xdotool("key", "--window", window, name)
        if expect:
            for _ in range(300):
                if os.path.exists(os.path.join(temp, expect)):
                    time.sleep(0.3)  # (written whole: PNG writer then rename)
                    return True
                time.sleep(0.1)
            return False
        time.sleep(1.5)
        return True

    if window:
        time.sleep(2.0)  # the first frame
        check("'p' saves a screenshot", key("p", "confocal-view-001.png"))
        key("m")  # BtF -> FtB
        check("'p' again", key("p", "confocal-view-002.png"))
        key("m")  # FtB -> FIP
        check("and again", key("p", "confocal-view-003.png"))
        for _ in range(4):
            key("m")  # FIP -> MIP -> SIP -> AIP -> BtF
        check("BtF again", key("p", "confocal-view-004.png"))
        key("s")  # shading off
        check("without shading", key("p", "confocal-view-005.png"))
        key("s")
        key("h")  # the Hanning filter on (n = 3, automatic)
        check("with the Hanning filter", key("p", "confocal-view-006.png"))
        key("f")  # fast
        key("f")  # exact
        key("t")  # exact traversal
        key("plus")
        key("minus")
        key("r")
        xdotool("key", "--window", window, "q")
    try:
        output, _ = view.communicate(timeout=30)
    except subprocess.TimeoutExpired:
        view.kill()
        output, _ = view.communicate()
    check("'q' quits with status 0", view.returncode == 0, f"status {view.returncode}")
    check("the keys are printed at start", "m  next mode" in output and "q  quit" in output)
    check("each key says what it did", "mode FtB" in output and "mode FIP" in output, output[-500:])
    lines = [line for line in output.splitlines() if line.startswith("mode ")]
    said = "\n".join(lines)
    for mode in ("MIP", "SIP", "AIP"):
        check(f"'m' reaches {mode}", f"mode {mode}," in said, said)
    check("'s' turns shading off and on", "shading off" in said and said.count("shading on") >= 2,
          said)
    check("'h' turns the Hanning filter on (n = 3, automatic)", "Hanning n = 3 (auto" in said,
          said)
    check("'f' makes it fast, then exact",
          "Hanning n = 3 (fast)" in said and "Hanning n = 3 (exact)" in said, said)
    check("'t' goes to the next traversal", "mode BtF, exact, Hanning n = 3 (exact)" in said, said)
    exposures = [float(line.rsplit("exposure ", 1)[1]) for line in lines[-4:-1]]  # t, +, -
    check("'+' brightens by 1.25 and '-' darkens back",
          len(exposures) == 3 and abs(exposures[1] / exposures[0] - 1.25) < 1e-3
          and abs(exposures[2] - exposures[0]) < 1e-3 * exposures[0], str(exposures))
    shots = [os.path.join(temp, f"confocal-view-00{k}.png") for k in range(1, 7)]
    if all(os.path.exists(s) for s in shots):
        btf, ftb, fip, btf2, flat, hanning = (picture(s) for s in shots)
        looks_like_the_cell("the BtF screenshot", btf, size)
        d = np.abs(btf - ftb).max()
        check(f"BtF and FtB give the same picture to rounding (largest difference {d})", d <= 2)
        check("FIP gives another picture", np.abs(btf - fip).max() > 30)
        check("six modes later, BtF's picture again", np.abs(btf - btf2).max() <= 2)
        check("shading off changes the picture", np.abs(btf - flat).max() > 16)
        check("the Hanning filter changes the picture", np.abs(btf - hanning).max() > 4)
    else:
        check("six screenshots", False, str([os.path.exists(s) for s in shots]))

    still = os.path.join(temp, "still.png")
    run = subprocess.run([program, "--phantom", "sphere", "--size", "200x160", "--mode", "mip",
                          "--screenshot", still], env=env, capture_output=True, text=True)
    check("--screenshot renders one frame and exits", run.returncode == 0 and os.path.exists(still),
          run.stdout + run.stderr)
    if os.path.exists(still):
        looks_like_the_cell("--screenshot", picture(still), (200, 160))
    # The input options are confocal-render's. The sphere phantom is defined in micrometres:
    # with --spacing 2,1,1 its volume is twice as wide (128 x 64 x 64 um), the default view
    # frames the larger volume, and the sphere spans sqrt(3/6) of its width at spacing 1 (the
    # bounding sphere's radius grows with the diagonal), to perspective's few per cent.
    widths = []
    for spacing in ("1,1,1", "2,1,1"):
        shot = os.path.join(temp, f"spacing-{spacing.replace(',', '-')}.png")
        run = subprocess.run([program, "--phantom", "sphere", "--spacing", spacing, "--size",
                              "240x240", "--mode", "mip", "--screenshot", shot], env=env,
                             capture_output=True, text=True)
        check(f"--spacing {spacing}: one frame", run.returncode == 0 and os.path.exists(shot),
              run.stdout + run.stderr)
        if os.path.exists(shot):
            cols = np.nonzero(picture(shot).max(axis=(0, 2)) > 100)[0]
            widths.append(cols.max() - cols.min() + 1 if cols.size else 0)
    if len(widths) == 2 and widths[0] > 0:
        ratio = widths[1] / widths[0]
        check(f"--spacing 2,1,1: the sphere {ratio:.3f} of its width at 1,1,1 (sqrt(1/2) = 0.707)",
              abs(ratio - 0.5 ** 0.5) < 0.05)
    for args, message in ((["a.tif", "b.tif", "--files", "1,2"], "--files needs exactly one"),
                          (["--spacing", "1,1,0"], "--spacing: values must be positive")):
        bad = subprocess.run([program, *args], env=env, capture_output=True, text=True)
        check(f"{' '.join(args)}: status 2, '{message}'",
              bad.returncode == 2 and message in bad.stderr, bad.stderr)
    bad = subprocess.run([program, "--mode", "xyz"], env=env, capture_output=True, text=True)
    check("a bad option: status 2 and a message", bad.returncode == 2 and "--mode" in bad.stderr,
          bad.stderr)
finally:
    xvfb.terminate()
    xvfb.wait()

print(f"{len(failures)} failed")
sys.exit(1 if failures else 0)
