"""The installed plugin: `cmake --install` into a temporary prefix, then pvbatch loads it from
there in the three documented ways, with the build tree out of the picture:

1. PV_PLUGIN_PATH=<prefix>/lib/paraview-5.11/plugins: ParaView loads the plugin at start-up;
   LoadDistributedPlugin("ConfocalDVR") finds it by name;
2. LoadPlugin("<prefix>/lib/paraview-5.11/plugins/ConfocalDVR/ConfocalDVR.so") by path;
3. PV_PLUGIN_CONFIG_FILE=<prefix>/lib/paraview-5.11/plugins/ConfocalDVR.plugins (not loaded
   at start-up): LoadDistributedPlugin("ConfocalDVR") by name.

Then Examples/MinimalVTK is configured, built and run on its own with find_package(ConfocalDVR)
against the prefix, as an application would, and every installed header (the public API only:
no kernel header is installed) is compiled in one file.

Each run renders the sphere phantom (MIP along z: 1 inside the disc of radius 24 voxels, 0
outside), imports the package confocaldvr embedded in the plugin, which finds the installed
wrapped modules beside the installed plugin, and checks in /proc/self/maps that every
ConfocalDVR library it mapped (the modules, the plugin, the wrapped modules) comes from the
prefix (RUNPATHs), none from the build.

Run by CTest as: python3 test_plugin_install.py CMAKE PVBATCH BUILD_DIR TEMP_DIR
"""
import os
import shutil
import subprocess
import sys
import textwrap

CMAKE, PVBATCH, BUILD, TEMP = sys.argv[1:5]
PREFIX = os.path.join(TEMP, "prefix")
PLUGINS = os.path.join(PREFIX, "lib", "paraview-5.11", "plugins")
failures = []


def check(what, ok, detail=""):
    print(("ok   " if ok else "FAIL ") + what + ("" if ok else f" {detail}"))
    if not ok:
        failures.append(what)


# The pvbatch side: how to load is the first argument ("path", "name" or "auto").
SCRIPT = textwrap.dedent('''
    import os
    import sys
    import numpy as np
    from paraview.simple import *
    how, plugin, prefix = sys.argv[1], sys.argv[2], sys.argv[3]
    if how == "auto":
        assert "ConfocalPhantom" in globals(), "not loaded at start-up from PV_PLUGIN_PATH"
    if how == "path":
        LoadPlugin(plugin, remote=False, ns=globals())
    else:
        LoadDistributedPlugin("ConfocalDVR", remote=False, ns=globals())
    import confocaldvr
    mip = ConfocalVolumeRendering(Input=ConfocalPhantom(Preset="sphere"), Mode=1,
                                  OutputSize=[64, 64], AutomaticCamera=0, ParallelProjection=1,
                                  Position=[31.5, 31.5, 200], FocalPoint=[31.5, 31.5, 31.5],
                                  ParallelScale=32)
    image = confocaldvr.fetch_image(mip)[..., 0]
    i = np.arange(64) - 31.5
    disc = (i[:, None] ** 2 + i[None, :] ** 2) <= 24 ** 2
    assert np.array_equal(image, disc.astype(np.float32)), "MIP of the sphere"
    # The embedded package found the installed wrapped modules beside the installed plugin.
    from confocaldvr import vtkConfocalRayCastFilter
    from confocaldvr._wrapped import MODULES
    assert [p.startswith(prefix) for p in confocaldvr.__path__] == [True], confocaldvr.__path__
    # The modules, the plugin and the wrapped modules, all from the installed prefix.
    libraries = sorted({line.split()[-1] for line in open("/proc/self/maps")
                        if "ConfocalDVR" in line.split()[-1]})
    print("LIBRARIES", *libraries)
    outside = [name for name in libraries if not name.startswith(prefix)]
    names = [name.rsplit("/", 1)[-1] for name in libraries]
    for module in MODULES:  # the module's library and its wrapped module
        assert any(n.startswith(f"lib{module}.so") for n in names), f"lib{module}"
        assert any(n.startswith(f"{module}.") for n in names), f"confocaldvr.{module}"
    assert "ConfocalDVR.so" in names and not outside, f"from elsewhere: {outside}"
    print("INSTALLED PLUGIN OK")
''')

shutil.rmtree(PREFIX, ignore_errors=True)
os.makedirs(TEMP, exist_ok=True)
result = subprocess.run([CMAKE, "--install", BUILD, "--prefix", PREFIX], capture_output=True,
                        text=True)
check("cmake --install into a temporary prefix", result.returncode == 0, result.stderr[-2000:])
plugin = os.path.join(PLUGINS, "ConfocalDVR", "ConfocalDVR.so")
config = os.path.join(PLUGINS, "ConfocalDVR.plugins")
check("the plugin in ParaView's layout", os.path.isfile(plugin), plugin)
check("the plugin configuration file", os.path.isfile(config), config)
programs = [os.path.join(PREFIX, "bin", name) for name in ("confocal-render", "confocal-compare")]
for program in programs:
    run = subprocess.run([program, "--version"], capture_output=True, text=True,
                         env={k: v for k, v in os.environ.items() if k != "LD_LIBRARY_PATH"})
    check(f"the installed {os.path.basename(program)} runs (RUNPATH)", run.returncode == 0,
          run.stderr)
script = os.path.join(TEMP, "load_installed_plugin.py")
with open(script, "w", encoding="utf-8") as f:
    f.write(SCRIPT)

base = {k: v for k, v in os.environ.items()
        if k not in ("PV_PLUGIN_PATH", "PV_PLUGIN_CONFIG_FILE", "LD_LIBRARY_PATH")}
for how, extra in (("auto", {"PV_PLUGIN_PATH": PLUGINS}), ("path", {}),
                   ("name", {"PV_PLUGIN_CONFIG_FILE": config})):
    run = subprocess.run([PVBATCH, script, how, plugin, PREFIX], env={**base, **extra},
                         capture_output=True, text=True, timeout=120, cwd=TEMP)
    output = run.stdout + run.stderr
    check(f"pvbatch loads the installed plugin ({how})",
          run.returncode == 0 and "INSTALLED PLUGIN OK" in run.stdout, output[-3000:])
    for line in run.stdout.splitlines():
        if line.startswith("LIBRARIES"):
            print("     " + line)

# An application built on its own against the installed package (Examples/MinimalVTK).
example = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "Examples",
                       "MinimalVTK")
application = os.path.join(TEMP, "minimal-build")
shutil.rmtree(application, ignore_errors=True)
steps = [[CMAKE, "-S", example, "-B", application, f"-DCMAKE_PREFIX_PATH={PREFIX}"],
         [CMAKE, "--build", application],
         [os.path.join(application, "minimal-confocal-dvr"), os.path.join(TEMP, "minimal.png")]]
for step in steps:
    run = subprocess.run(step, capture_output=True, text=True, timeout=300)
    check(f"find_package(ConfocalDVR) application: {os.path.basename(step[0])} {step[1]}",
          run.returncode == 0, (run.stdout + run.stderr)[-3000:])
    if run.returncode != 0:
        break

# The installed headers are the public API only (the VTK classes and their export headers; the
# kernels are private), and they compile together in one file.
include = os.path.join(PREFIX, "include", "ConfocalDVR")
headers = sorted(os.listdir(include)) if os.path.isdir(include) else []
kernels = [h for h in headers if not h.startswith("vtk") and not h.endswith("Module.h")]
check(f"{len(headers)} installed headers, none of them a kernel", headers and not kernels,
      f"kernel headers installed: {kernels}")
together = os.path.join(TEMP, "headers-together")
shutil.rmtree(together, ignore_errors=True)
os.makedirs(together)
with open(os.path.join(together, "all_headers.cxx"), "w", encoding="utf-8") as f:
    f.writelines(f'#include "{h}"\n' for h in headers)
    f.write("int main() { return 0; }\n")
with open(os.path.join(together, "CMakeLists.txt"), "w", encoding="utf-8") as f:
    f.write(textwrap.dedent("""\
        cmake_minimum_required(VERSION 3.25)
        project(HeadersTogether C CXX)
        set(CMAKE_CXX_STANDARD 17)
        find_package(ConfocalDVR REQUIRED)
        add_executable(all_headers all_headers.cxx)
        target_link_libraries(all_headers PRIVATE ConfocalDVR::Common ConfocalDVR::IO
          ConfocalDVR::Filters ConfocalDVR::Rendering ConfocalDVR::RenderingVolume)
        if (TARGET ConfocalDVR::ParaViewRepresentation)
          target_link_libraries(all_headers PRIVATE ConfocalDVR::ParaViewRepresentation)
        endif ()
        """))
for step in ([CMAKE, "-S", together, "-B", os.path.join(together, "build"),
              f"-DCMAKE_PREFIX_PATH={PREFIX}"],
             [CMAKE, "--build", os.path.join(together, "build")]):
    run = subprocess.run(step, capture_output=True, text=True, timeout=300)
    check(f"every installed header in one file: cmake {step[1]}", run.returncode == 0,
          (run.stdout + run.stderr)[-3000:])
    if run.returncode != 0:
        break

print(f"{len(failures)} failed")
sys.exit(1 if failures else 0)
