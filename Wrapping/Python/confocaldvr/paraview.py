"""ConfocalDVR helpers for paraview.simple (pvpython, pvbatch, the Python shell of ParaView).

The submodule ``confocaldvr.paraview`` of the package ``confocaldvr``; the ConfocalDVR plugin
embeds both, so after the plugin is loaded ``import confocaldvr.paraview`` works in the same
interpreter wherever the plugin was installed (the build tree's package, when it is on
PYTHONPATH, is the same code). ``confocaldvr.set_camera_from_view`` and the other names below
still work through the package, as before they moved here.

The renderer (``ConfocalVolumeRendering``) has its own camera: it runs in the data server and
renders an image, so it does not follow the camera of a render view. These functions copy
cameras between the two and show the rendered image pixel for pixel::

    from paraview.simple import *
    from confocaldvr.paraview import set_camera_from_view, show_image
    stack = ConfocalPhantom()
    view = GetActiveViewOrCreate('RenderView')
    Show(stack, view)                        # e.g. as an Outline or Volume, to aim the camera
    dvr = ConfocalVolumeRendering(Input=stack)
    set_camera_from_view(dvr, view)          # the renderer now looks as the view does
    picture = ConfocalPseudocolor(Input=dvr) # windowed RGB, as confocal-render's pictures
    image_view = show_image(picture)         # in a render view of its own, pixel for pixel
    SaveScreenshot('dvr.png', image_view)
"""

__all__ = ["set_camera_from_view", "set_view_from_renderer", "show_image", "fetch_image"]


def _simple():
    from paraview import simple
    return simple


def set_camera_from_view(renderer, view=None, size=True):
    """Sets the renderer's camera properties to the render view's camera.

    Copies position, focal point, view-up, view angle (ParaView's is vertical, as the
    renderer's), parallel scale and projection, and turns AutomaticCamera off. With ``size``,
    OutputSize becomes the view's size in pixels, so that the image matches the view (a
    different aspect ratio widens or narrows the horizontal field, as in VTK). ``view``
    defaults to the active view. Returns the renderer.
    """
    view = view or _simple().GetActiveView()
    if view is None:
        raise RuntimeError("set_camera_from_view: there is no active view")
    camera = view.GetActiveCamera()
    if camera.GetUseHorizontalViewAngle():
        raise RuntimeError("set_camera_from_view: the view uses a horizontal view angle")
    renderer.AutomaticCamera = 0
    renderer.Position = list(camera.GetPosition())
    renderer.FocalPoint = list(camera.GetFocalPoint())
    renderer.ViewUp = list(camera.GetViewUp())
    renderer.ViewAngle = camera.GetViewAngle()
    renderer.ParallelScale = camera.GetParallelScale()
    renderer.ParallelProjection = 1 if camera.GetParallelProjection() else 0
    if size:
        renderer.OutputSize = [int(n) for n in view.ViewSize]
    return renderer


def set_view_from_renderer(view, renderer):
    """The reverse: the render view's camera becomes the renderer's (AutomaticCamera off), e.g.
    to compare the renderer with ParaView's own volume rendering from the same eye. The view's
    size is not changed. Returns the view."""
    if renderer.AutomaticCamera:
        raise RuntimeError("set_view_from_renderer: the renderer's AutomaticCamera is on; turn it"
                           " off and set its camera (or use set_camera_from_view)")
    view.CameraPosition = list(renderer.Position)
    view.CameraFocalPoint = list(renderer.FocalPoint)
    view.CameraViewUp = list(renderer.ViewUp)
    view.CameraViewAngle = renderer.ViewAngle
    view.CameraParallelScale = renderer.ParallelScale
    view.CameraParallelProjection = renderer.ParallelProjection
    return view


def show_image(source, view=None, array=None, fit=None):
    """Shows a rendered image (or any 2D image) in a render view, one view pixel per image pixel.

    ``source`` is the renderer (shown by its "RGBA" array, the channels mixed in their colours,
    values clamped to [0, 1], alpha as opacity over the black background) or a
    ``ConfocalPseudocolor`` filter on it (its windowed "RGB" array, as confocal-render writes
    its pictures): ``show_image(ConfocalPseudocolor(Input=dvr))``. ``array`` overrides the
    array; a one-component array such as "Intensity" goes through a grey colour map over its
    range. The view (a new render view by default) gets the image's size in pixels, a parallel
    camera on the image, a black background, no orientation axes and no anti-aliasing, so that
    SaveScreenshot(file, view) writes the picture. With ``fit`` = (width, height), the view's
    size is left alone (e.g. a view in a layout of that size) and the image is fitted into it.
    ParaView draws image data out to its outermost pixel centres: the top row and the right
    column of the view show the background. Returns the view.
    """
    simple = _simple()
    if view is None:
        view = simple.CreateView("RenderView")
    source.UpdatePipeline()
    information = source.GetDataInformation()
    extent, bounds = information.GetExtent(), information.GetBounds()
    width, height = extent[1] - extent[0] + 1, extent[3] - extent[2] + 1
    # The pixels' box: the points' bounds and half a pixel around them.
    half = [(bounds[1] - bounds[0]) / max(width - 1, 1) / 2,
            (bounds[3] - bounds[2]) / max(height - 1, 1) / 2]
    if width == 1 or height == 1:
        half = [0.5, 0.5]
    box = [bounds[0] - half[0], bounds[1] + half[0], bounds[2] - half[1], bounds[3] + half[1]]
    if array is None:
        array = "RGB" if source.GetXMLName() == "ConfocalPseudocolor" else "RGBA"
    display = simple.Show(source, view)
    display.SetRepresentationType("Slice")
    simple.ColorBy(display, ("POINTS", array))
    if array in ("RGB", "RGBA"):
        display.MapScalars = 0
    else:
        simple.GetColorTransferFunction(array).ApplyPreset("Grayscale", True)
        display.RescaleTransferFunctionToDataRange(False, True)
        display.MapScalars = 1
    if fit is None:
        view.ViewSize = [width, height]
    view.OrientationAxesVisibility = 0
    view.UseFXAA = 0  # ParaView's default anti-aliasing would blur the pixels
    view.UseColorPaletteForBackground = 0
    view.Background = [0.0, 0.0, 0.0]
    view.CameraParallelProjection = 1
    simple.Render(view)  # the first Render of a session resets the camera: set it afterwards
    centre = [(box[0] + box[1]) / 2, (box[2] + box[3]) / 2, (bounds[4] + bounds[5]) / 2]
    view.CameraFocalPoint = centre
    view.CameraPosition = [centre[0], centre[1], centre[2] + 1000.0 * (box[3] - box[2])]
    view.CameraViewUp = [0.0, 1.0, 0.0]
    box_width, box_height = box[1] - box[0], box[3] - box[2]
    if fit is None:
        view.CameraParallelScale = box_height / 2
    else:
        view.CameraParallelScale = max(box_height, box_width * fit[1] / fit[0]) / 2
    simple.Render(view)
    return view


def fetch_image(renderer, array="Intensity"):
    """The renderer's output array as a numpy array of shape (H, W, components), row 0 at the
    bottom (VTK's order; flip with [::-1] for the top row first, as in image files)."""
    from paraview import servermanager
    from vtkmodules.util.numpy_support import vtk_to_numpy
    renderer.UpdatePipeline()
    image = servermanager.Fetch(renderer)
    width, height, _ = image.GetDimensions()
    values = vtk_to_numpy(image.GetPointData().GetArray(array))
    return values.reshape(height, width, -1)
