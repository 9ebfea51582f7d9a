"""The real ParaView GUI, driven as a user drives it: under an Xvfb this script starts, the
`paraview` client replays Qt events (its --test-script): Sources > Confocal Phantom, Apply, then
"Confocal Volume" in the Representation combo box of the toolbar. A Python script run from the
GUI's Python shell then checks what the GUI did (the representation, the mapper's last frame)
and saves the view; the whole screen is captured with ImageMagick's `import`.

Checks: the representation is Confocal Volume and its mapper drew a frame; the view's screenshot
shows the cell (lit pixels in the middle, the background at the corners) and equals the Confocal
Volume Rendering filter's picture for the view's camera.

Run by CTest as: python3 test_gui.py PARAVIEW PLUGIN TEMP_DIR [--docs-image FILE]
"""
import json
import os
import shutil
import subprocess
import sys
import textwrap
import time

paraview, plugin, temp = sys.argv[1:4]
docs_image = sys.argv[sys.argv.index("--docs-image") + 1] if "--docs-image" in sys.argv else None
os.makedirs(temp, exist_ok=True)
failures = []


def check(what, ok, detail=""):
    print(("ok   " if ok else "FAIL ") + what + ("" if ok else f" {detail}"))
    if not ok:
        failures.append(what)


def free_display():
    for number in range(130, 200):
        if not os.path.exists(f"/tmp/.X11-unix/X{number}") and not os.path.exists(f"/tmp/.X{number}-lock"):
            return number
    raise RuntimeError("no free X display number in 130..199")


result = os.path.join(temp, "gui-result.json")
view_shot = os.path.join(temp, "gui-view.png")
screen_shot = os.path.join(temp, "gui-screen.png")
for stale in (result, view_shot, screen_shot):
    if os.path.exists(stale):
        os.remove(stale)

# What the GUI's Python shell runs once the representation is chosen.
check_script = os.path.join(temp, "gui_check.py")
with open(check_script, "w", encoding="utf-8") as f:
    f.write(textwrap.dedent(f"""\
        import json
        import numpy as np
        from paraview.simple import *
        from paraview import servermanager
        from vtkmodules.util.numpy_support import vtk_to_numpy
        source = GetActiveSource()
        view = GetActiveView()
        display = GetDisplayProperties(source, view)
        display.ConfocalExposure = 0.3  # (a known factor for the oracle below)
        view.OrientationAxesVisibility = 0
        Render(view)
        size = [int(n) for n in view.ViewSize]
        SaveScreenshot({view_shot!r}, view, ImageResolution=size, TransparentBackground=0)
        cam = view.GetActiveCamera()
        dvr = ConfocalVolumeRendering(Input=source, OutputSize=size, AutomaticCamera=0,
            Position=list(cam.GetPosition()), FocalPoint=list(cam.GetFocalPoint()),
            ViewUp=list(cam.GetViewUp()), ViewAngle=cam.GetViewAngle(),
            ParallelScale=cam.GetParallelScale(), ParallelProjection=cam.GetParallelProjection(),
            Mode=4, Threshold=display.ConfocalThreshold, Transparency=display.ConfocalTransparency)
        image = servermanager.Fetch(dvr)
        rgba = vtk_to_numpy(image.GetPointData().GetArray("RGBA")).reshape(size[1], size[0], 4)
        np.save({os.path.join(temp, "gui-filter.npy")!r}, rgba)
        Delete(dvr)
        SetActiveSource(source)  # (the screen shows the stack's properties)
        display.ConfocalExposure = 0.0
        view.OrientationAxesVisibility = 1
        Render(view)
        with open({result!r} + ".part", "w") as out:
            json.dump(dict(representation=display.GetProperty("Representation").GetElement(0), size=size,
                           background=[float(x) for x in view.Background], shade=int(display.Shade)), out)
        import os
        os.rename({result!r} + ".part", {result!r})
        """))

events = os.path.join(temp, "gui_events.xml")
with open(events, "w", encoding="utf-8") as f:
    f.write(textwrap.dedent(f"""\
        <?xml version="1.0" ?>
        <pqevents>
          <pqevent object="pqClientMainWindow/menubar" command="activate" arguments="menuSources" />
          <pqevent object="pqClientMainWindow/menubar/menuSources/Alphabetical" command="activate" arguments="ConfocalPhantom" />
          <pqevent object="pqClientMainWindow/propertiesDock/propertiesPanel/Accept" command="activate" arguments="" />
          <pqevent object="pqClientMainWindow/representationToolbar/displayRepresentation/comboBox" command="activated" arguments="Confocal Volume" />
          <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/runScriptButton" command="activate" arguments="" />
          <pqevent object="pqClientMainWindow/pythonShellDock/pythonShell/PythonShellRunScriptDialog" command="filesSelected" arguments="{check_script}" />
        </pqevents>
        """))

display = free_display()
xvfb = subprocess.Popen(["Xvfb", f":{display}", "-screen", "0", "1400x900x24", "-nolisten", "tcp",
                         "-noreset"], stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
try:
    for _ in range(50):
        if os.path.exists(f"/tmp/.X11-unix/X{display}"):
            break
        time.sleep(0.1)
    home = os.path.join(temp, "home")
    shutil.rmtree(home, ignore_errors=True)
    os.makedirs(home)
    env = {**os.environ, "DISPLAY": f":{display}", "HOME": home, "XDG_CONFIG_HOME": home,
           "PV_PLUGIN_PATH": os.path.dirname(plugin)}
    env.pop("PV_PLUGIN_CONFIG_FILE", None)
    client = subprocess.Popen([paraview, "--dr", f"--test-script={events}"], env=env,
                              stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    # The events run, then the check script; then the screen is captured and the GUI closed.
    deadline = time.time() + 240
    while time.time() < deadline and not os.path.exists(result) and client.poll() is None:
        time.sleep(0.5)
    time.sleep(1.0)
    subprocess.run(["import", "-display", f":{display}", "-window", "root", screen_shot],
                   capture_output=True)
    client.terminate()
    try:
        output, _ = client.communicate(timeout=20)
    except subprocess.TimeoutExpired:
        client.kill()
        output, _ = client.communicate()
finally:
    xvfb.terminate()
    xvfb.wait()

check("the GUI ran the events and the check script", os.path.exists(result), output[-3000:])
if os.path.exists(result):
    import numpy as np
    from PIL import Image
    info = json.load(open(result))
    check("the toolbar's choice is the representation: Confocal Volume",
          info["representation"] == "Confocal Volume", info["representation"])
    shot = np.asarray(Image.open(view_shot).convert("RGB")).astype(np.int32)[::-1]  # bottom-up
    h, w = shot.shape[:2]
    background = np.array(info["background"]) * 255
    corner = shot[:5, :5].reshape(-1, 3).mean(axis=0)
    check("the view's corners are the background", np.abs(corner - background).max() < 3,
          f"{corner} vs {background}")
    middle = shot[h // 3:2 * h // 3, w // 3:2 * w // 3]
    lit = (np.abs(middle - background).max(axis=2) > 20).mean()
    check(f"the cell fills the middle of the view ({lit:.0%} of its pixels differ)", lit > 0.2)
    # The GUI's frame against the filter for the same camera: its RGBA times the exposure,
    # premultiplied "over" the view's background (which OpenGL blends in 8 bits: +-1 levels).
    rgba = np.load(os.path.join(temp, "gui-filter.npy")).astype(np.float64)
    over = np.clip(rgba[..., :3] * 0.3, 0, 1) * 255 + (1 - rgba[..., 3:]) * background
    expected = np.floor(np.clip(over, 0, 255) + 0.5)
    d = np.abs(expected - shot)
    rms = float(np.sqrt(np.mean(d ** 2)))
    check(f"the GUI's frame is the filter's picture over the background: RMS {rms:.2f}/255, "
          f"largest {int(d.max())}/255", rms <= 2.0 and d.max() <= 4)
if os.path.exists(screen_shot):
    check("the screen was captured", True)
    if docs_image:
        shutil.copy(screen_shot, docs_image)
        print("copied the screen to", docs_image)
print(f"{len(failures)} failed")
sys.exit(1 if failures else 0)
