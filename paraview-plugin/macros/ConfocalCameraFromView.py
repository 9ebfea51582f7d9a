# ParaView macro: the selected Confocal Volume Rendering filter takes the camera of the active
# render view (AutomaticCamera off, OutputSize = the view's size), and every view is rendered.
# Install it once with Macros > Import new macro... (it is installed with the plugin under
# share/ConfocalDVR/macros); then aim a 3D view at the stack, select the renderer in the
# Pipeline Browser, click into the 3D view and run the macro from the Macros menu.
from paraview.simple import GetActiveSource, GetActiveView, RenderAllViews

import confocaldvr.paraview  # embedded in the ConfocalDVR plugin

renderer = GetActiveSource()
if renderer is None or renderer.GetXMLName() != "ConfocalVolumeRendering":
    raise RuntimeError("Select a Confocal Volume Rendering filter in the Pipeline Browser first")
confocaldvr.paraview.set_camera_from_view(renderer, GetActiveView())
RenderAllViews()
