"""confocal-compare as a pvbatch script: surface fitting against direct volume rendering in
ParaView, side by side (the paper's Fig. 9 vs Fig. 15), with the ConfocalDVR plugin.

    xvfb-run -a pvbatch confocal_compare.py [--plugin ConfocalDVR.so] [INPUT.tif] -o OUT.png
        [--json OUT.json] [--phantom NAME] [--channel C] [--iso V] [--smooth N] [--size WxH]
        [--view-angle DEG] [--azimuth DEG] [--elevation DEG] [--zoom F]

The ParaView way to the same four panels as confocal-compare: ParaView's Contour filter (VTK's
contouring of image data: the vertices of Marching Cubes) at Otsu's iso-value, optional
Laplacian smoothing (ParaView's Smooth; ParaView 5.11 has no windowed-sinc filter), shown in a
render view with one directional scene light instead of the light kit (Gouraud shading: ParaView
has no Phong interpolation); the renderer ConfocalVolumeRendering with that view's camera
(confocaldvr.paraview.set_camera_from_view) and the same light; ConfocalIntensityProjection AIP and MIP
through ConfocalPseudocolor. A 2 x 2 layout with a label in each view is saved with
SaveScreenshot, and a JSON table of times, sizes and, on the phantom, the DVR's PSNR against the
clean volume's rendering and (sphere and cube presets) the surface's distance to the true
surface. confocal-compare (C++) also measures the distance for the cell phantoms.
Without --plugin the plugin must already be loaded (PV_PLUGIN_PATH).
"""
import argparse
import json
import math
import sys
import time

import numpy as np
from paraview import servermanager
from paraview.simple import *  # noqa: F401,F403 (pvbatch's usual namespace)
from vtkmodules.util.numpy_support import vtk_to_numpy


def otsu(values):
    """Otsu's threshold as skimage.filters.threshold_otsu: one bin per integer value of integer
    data (256 bins over the range otherwise); class 0 is every bin centre <= t."""
    values = values.ravel()
    if np.issubdtype(values.dtype, np.integer):
        low = int(values.min())
        counts = np.bincount((values.astype(np.int64) - low)).astype(np.float64)
        centres = np.arange(low, low + counts.size, dtype=np.float64)
    else:
        counts, edges = np.histogram(values[np.isfinite(values)], bins=256)
        counts = counts.astype(np.float64)
        centres = (edges[:-1] + edges[1:]) / 2
    if counts.size == 1:
        return float(centres[0])
    w0, w1 = np.cumsum(counts), np.cumsum(counts[::-1])[::-1]
    m0 = np.cumsum(counts * centres) / w0
    m1 = (np.cumsum((counts * centres)[::-1]) / w1[::-1])[::-1]
    return float(centres[np.argmax(w0[:-1] * w1[1:] * (m0[:-1] - m1[1:]) ** 2)])


def fetch(proxy, array=None):
    proxy.UpdatePipeline()
    data = servermanager.Fetch(proxy)
    scalars = data.GetPointData().GetArray(array) if array else data.GetPointData().GetScalars()
    return data, vtk_to_numpy(scalars)


def label(view, text):
    caption = Text(Text=text)
    display = Show(caption, view)
    display.WindowLocation = "Upper Left Corner"
    display.FontSize = 9
    display.Color = [1.0, 1.0, 1.0]


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("input", nargs="?", help="a stack the Confocal Stack Reader opens")
    parser.add_argument("-o", "--output", required=True, help="the picture (.png)")
    parser.add_argument("--json", help="the table as JSON")
    parser.add_argument("--plugin", help="path of ConfocalDVR.so (default: already loaded)")
    parser.add_argument("--phantom", default="paramecium-18", help="preset without INPUT")
    parser.add_argument("--channel", type=int, default=0)
    parser.add_argument("--iso", type=float, help="iso-value (default from Otsu's threshold)")
    parser.add_argument("--smooth", type=int, default=0, help="Laplacian smoothing iterations")
    parser.add_argument("--size", default="320x320", help="size of each panel, WxH")
    parser.add_argument("--view-angle", type=float, default=25.0)
    parser.add_argument("--azimuth", type=float, default=0.0)
    parser.add_argument("--elevation", type=float, default=-35.0)
    parser.add_argument("--zoom", type=float, default=1.0)
    parser.add_argument("--light", default=None, help="X,Y,Z[,I] (default: a headlight)")
    parser.add_argument("--neighbourhood", type=int, default=0,
                        help="the DVR's Hanning filter n (eq. 14-16; default 0: off)")
    parser.add_argument("--radius", type=float, default=3.0, help="its r_max, voxels")
    args = parser.parse_args()
    width, height = (int(n) for n in args.size.split("x"))
    if args.plugin:
        LoadPlugin(args.plugin, remote=False, ns=globals())
    import confocaldvr.paraview  # embedded in the plugin

    times = {}
    clock = time.perf_counter()
    if args.input:
        source = ConfocalStackReader(FileName=args.input)
    else:
        source = ConfocalPhantom(Preset=args.phantom)
    volume, voxels = fetch(source)
    times["read"] = time.perf_counter() - clock
    voxels = voxels.reshape(volume.GetNumberOfPoints(), -1)[:, args.channel]
    low, high = float(voxels.min()), float(voxels.max())
    threshold = otsu(voxels)
    above = voxels[voxels > threshold]
    iso = args.iso if args.iso is not None else (
        (threshold + float(above.min())) / 2 if above.size else threshold)

    # Surface fitting: ParaView's Contour of the channel, optionally smoothed.
    clock = time.perf_counter()
    component = ExtractComponent(Input=source, InputArray=["POINTS", "Intensity"],
                                 Component=args.channel, OutputArrayName="Channel")
    surface = Contour(Input=component, ContourBy=["POINTS", "Channel"], Isosurfaces=[iso],
                      ComputeNormals=1, ComputeScalars=0)
    if args.smooth:
        surface = GenerateSurfaceNormals(Input=Smooth(Input=surface,
                                                      NumberofIterations=args.smooth))
    surface.UpdatePipeline()
    times["surface"] = time.perf_counter() - clock
    information = surface.GetDataInformation()

    # The views: the surface with one light, then the renderer with that camera.
    layout = CreateLayout("confocal-compare")
    layout.SeparatorWidth = 0
    surface_view = CreateView("RenderView")
    AssignViewToLayout(view=surface_view, layout=layout, hint=0)
    layout.SplitHorizontal(0, 0.5)
    layout.SplitVertical(1, 0.5)
    layout.SplitVertical(2, 0.5)
    views = [surface_view]
    for cell in (5, 4, 6):  # the layout's cells: DVR top right, AIP bottom left, MIP bottom right
        view = CreateView("RenderView")
        AssignViewToLayout(view=view, layout=layout, hint=cell)
        views.append(view)
    for view in views:
        view.ViewSize = [width, height]  # the layout's size is its views': 2 width x 2 height
        view.OrientationAxesVisibility = 0
        view.UseColorPaletteForBackground = 0
        view.Background = [0.0, 0.0, 0.0]
        view.UseFXAA = 0
    shown = Show(surface, surface_view)
    shown.Ambient, shown.Diffuse, shown.Specular, shown.SpecularPower = 0.2, 0.4, 0.4, 10.0
    shown.AmbientColor = [0.2, 0.2, 0.2]
    shown.DiffuseColor = [1.0, 1.0, 1.0]
    ColorBy(shown, None)
    # The default view of the renderer: from +z at the centre of the voxel box, at the distance
    # where its bounding sphere fits the view angle; then the user's turns.
    bounds = volume.GetBounds()
    spacing = volume.GetSpacing()
    box = [(bounds[2 * a] - spacing[a] / 2, bounds[2 * a + 1] + spacing[a] / 2) for a in range(3)]
    centre = [(b[0] + b[1]) / 2 for b in box]
    radius = math.sqrt(sum(((b[1] - b[0]) / 2) ** 2 for b in box))
    aspect = min(1.0, width / height)
    half = math.atan(math.tan(math.radians(args.view_angle) / 2) * aspect)
    camera = surface_view.GetActiveCamera()

    def aim():
        camera.SetFocalPoint(*centre)
        camera.SetPosition(centre[0], centre[1], centre[2] + radius / math.sin(half))
        camera.SetViewUp(0, 1, 0)
        camera.SetViewAngle(args.view_angle)
        camera.Azimuth(args.azimuth)
        camera.Elevation(args.elevation)
        camera.OrthogonalizeViewUp()
        camera.Dolly(args.zoom)

    aim()
    if args.light:
        light_values = [float(x) for x in args.light.split(",")] + [1.0]
    else:
        light_values = [p - f for p, f in zip(camera.GetPosition(), camera.GetFocalPoint())] + [1.0]
    surface_view.UseLight = 0  # no light kit: one scene light
    light = AddLight(view=surface_view)
    light.Coords, light.Type = "Scene", "Directional"
    light.Position, light.FocalPoint = light_values[:3], [0.0, 0.0, 0.0]
    light.Intensity = light_values[3]
    Render(surface_view)  # the first Render resets the camera: aim it again afterwards
    aim()
    clock = time.perf_counter()
    Render(surface_view)
    times["surface_frame"] = time.perf_counter() - clock

    dvr = ConfocalVolumeRendering(Input=source, Mode=4, ValueRange=[low, high],
                                  Threshold=(iso - low) / (high - low), Transparency=0.85,
                                  BackgroundIntensity=0.2, Shade=1, Lights=light_values + [0],
                                  NeighbourhoodSize=args.neighbourhood,
                                  ActivityRadius=args.radius)
    confocaldvr.paraview.set_camera_from_view(dvr, surface_view)
    clock = time.perf_counter()
    dvr.UpdatePipeline()
    times["dvr"] = time.perf_counter() - clock
    visible = [1 if c == args.channel else 0 for c in range(volume.GetPointData()
                                                             .GetScalars().GetNumberOfComponents())]
    confocaldvr.paraview.show_image(ConfocalPseudocolor(Input=dvr, ChannelVisibility=visible), views[1],
                           fit=(width, height))
    projections = {}
    for name, mode, view in (("aip", 3, views[2]), ("mip", 1, views[3])):
        clock = time.perf_counter()
        projection = ConfocalIntensityProjection(Input=source, Mode=mode, Axis=2)
        projection.UpdatePipeline()
        projections[name] = time.perf_counter() - clock
        confocaldvr.paraview.show_image(ConfocalPseudocolor(Input=projection), view, fit=(width, height))
    label(surface_view, f"Surface: Contour, iso {iso:.1f}\n{information.GetNumberOfCells()} "
                        f"triangles")
    label(views[1], "Volume: BtF, t 0.85\nI0 0.2, Phong" +
          (f", Hanning n {args.neighbourhood}" if args.neighbourhood else ""))
    label(views[2], "AIP along z")
    label(views[3], "MIP along z")
    SaveScreenshot(args.output, layout)

    # Ground truth on the phantom.
    truth = {}
    if not args.input:
        clean = ConfocalPhantom(Preset=args.phantom, Noise=0)
        reference = ConfocalVolumeRendering(Input=clean, NeighbourhoodSize=0)  # the truth
        for name in ("Mode", "ValueRange", "Threshold", "Transparency", "BackgroundIntensity",
                     "Shade", "Lights", "AutomaticCamera", "Position", "FocalPoint", "ViewUp",
                     "ViewAngle", "OutputSize"):
            setattr(reference, name, getattr(dvr, name))
        ours = confocaldvr.paraview.fetch_image(dvr)[..., args.channel].astype(np.float64)
        theirs = confocaldvr.paraview.fetch_image(reference)[..., args.channel].astype(np.float64)
        mse = float(np.mean((ours - theirs) ** 2))
        truth["dvr_psnr_db"] = 10 * math.log10(theirs.max() ** 2 / mse) if mse > 0 else None
        if args.phantom in ("sphere", "cube"):
            points = vtk_to_numpy(servermanager.Fetch(surface).GetPoints().GetData())
            c = np.array([31.5, 31.5, 31.5])
            if args.phantom == "sphere":
                d = np.abs(np.linalg.norm(points - c, axis=1) - 24.0)
            else:  # distance to the surface of the cube |x - c| <= 16 (max norm)
                q = np.abs(points - c) - 16.0
                outside = np.linalg.norm(np.maximum(q, 0.0), axis=1)
                d = np.abs(outside + np.minimum(q.max(axis=1), 0.0))
            truth["surface_distance_um"] = {"mean": float(d.mean()), "max": float(d.max()),
                                            "points": int(points.shape[0])}
    table = {
        "input": args.input or f"phantom:{args.phantom}", "channel": args.channel,
        "otsu": threshold, "iso": iso,
        "surface": {"triangles": information.GetNumberOfCells(),
                    "points": information.GetNumberOfPoints(),
                    "memory_bytes": information.GetMemorySize() * 1024,
                    "smoothing_iterations": args.smooth},
        "dvr": {"output_size": [int(n) for n in dvr.OutputSize],
                "hanning": {"neighbourhood": args.neighbourhood, "activity_radius": args.radius}
                if args.neighbourhood else None,
                "memory_bytes": dvr.GetDataInformation().GetMemorySize() * 1024},
        "camera": {"position": list(camera.GetPosition()),
                   "focal_point": list(camera.GetFocalPoint()),
                   "view_up": list(camera.GetViewUp()), "view_angle": camera.GetViewAngle()},
        "ground_truth": truth or None,
        "timings_s": {**times, "aip": projections["aip"], "mip": projections["mip"]},
        "output": args.output,
    }
    if args.json:
        with open(args.json, "w", encoding="utf-8") as f:
            json.dump(table, f, indent=2)
    print(json.dumps(table, indent=2))
    # pvbatch 5.11 under Xvfb aborts at exit when several render views are left.
    for view in GetViews():
        Delete(view)
    return 0


if __name__ == "__main__":
    sys.exit(main())
