"""Errors that a Python script can catch: VTK reports a failed step as an error event and an
empty output; an ErrorEvent observer (VTK's way) sees the message, and confocaldvr.update()
raises it as confocaldvr.PipelineError. Cases: a missing file, a truncated TIFF, a slab outside
the volume, an image without scalars for the ray caster, and a failure upstream of a filter
(the reader's message, not only the executive's). After each error the same objects work again
once the input is fixed.

Run by CTest as: python3 test_errors.py TEMP_DIR (PYTHONPATH = the build's package directory)
"""
import os
import sys

from vtkmodules.util.misc import calldata_type
from vtkmodules.util.vtkConstants import VTK_STRING
from vtkmodules.vtkCommonCore import vtkCommand
from vtkmodules.vtkCommonDataModel import vtkImageData

import confocaldvr
from confocaldvr import (PipelineError, vtkConfocalPhantomSource, vtkConfocalRayCastFilter,
                         vtkConfocalStackReader, vtkConfocalStackWriter,
                         vtkIntensityProjectionFilter)

TEMP = sys.argv[1]
os.makedirs(TEMP, exist_ok=True)
failures = []


def check(what, ok, detail=""):
    print(("ok   " if ok else "FAIL ") + what + ("" if ok else f": {detail}"))
    if not ok:
        failures.append(what)


def raised(algorithm):
    """The PipelineError's text that updating `algorithm` raises, or None."""
    try:
        confocaldvr.update(algorithm)
    except PipelineError as error:
        return str(error)
    return None


# 1. A missing file: VTK's own way first, an observer of the reader's ErrorEvent.
missing = os.path.join(TEMP, "no-such-stack.tif")
reader = vtkConfocalStackReader()
reader.SetFileName(missing)
seen = []


@calldata_type(VTK_STRING)
def on_error(caller, event, text):
    seen.append(str(text))


reader.AddObserver(vtkCommand.ErrorEvent, on_error)
reader.Update()
check("ErrorEvent observer: the missing file named", any(missing in text for text in seen),
      f"{seen}")
check("the output of a failed read is empty", reader.GetOutput().GetNumberOfPoints() == 0)


def reader_of(path):
    """A new reader: VTK does not run a failed, unmodified algorithm's request again."""
    fresh = vtkConfocalStackReader()
    fresh.SetFileName(path)
    return fresh


message = raised(reader_of(missing))
check("update(): PipelineError names the missing file",
      message is not None and missing in message and "cannot open" in message, f"{message}")

# 2. A failure upstream: the projection's update reports the reader's message.
upstream = reader_of(missing)  # kept: an output port does not keep its algorithm alive
projection = vtkIntensityProjectionFilter()
projection.SetInputConnection(upstream.GetOutputPort())
message = raised(projection)
check("update() of a filter: the reader's message, first line only",
      message is not None and message.startswith("vtkConfocalStackReader: ") and
      missing in message and "\n" not in message, f"{message}")

# 3. A truncated TIFF (the first 300 bytes of a valid one): an error naming the file.
phantom = vtkConfocalPhantomSource()
phantom.SetPreset("sphere")
valid = os.path.join(TEMP, "valid.tif")
writer = vtkConfocalStackWriter()
writer.SetInputConnection(phantom.GetOutputPort())
writer.SetFileName(valid)
check("writer: a valid stack", writer.Write() == 1)
truncated = os.path.join(TEMP, "truncated.tif")
with open(valid, "rb") as source, open(truncated, "wb") as target:
    target.write(source.read(300))
reader = reader_of(truncated)
message = raised(reader)
check("update(): PipelineError names the truncated file", message is not None and
      truncated in message, f"{message}")

# ... and the same reader works again on the valid file.
reader.SetFileName(valid)
check("the reader works again after an error", raised(reader) is None and
      reader.GetOutput().GetDimensions() == (64, 64, 64))

# 4. Absurd parameters: a slab outside the 64 slices.
projection.SetInputConnection(phantom.GetOutputPort())
projection.SetSlabRange(70, 80)
message = raised(projection)
check("update(): a slab outside the volume", message is not None and "slab" in message,
      f"{message}")
projection.SetSlabRange(0, 63)
check("the projection works again with a slab inside", raised(projection) is None)

# 5. The ray caster on an image without point scalars.
empty = vtkImageData()
empty.SetDimensions(4, 4, 4)
caster = vtkConfocalRayCastFilter()
caster.SetInputData(empty)
caster.AutomaticCameraOn()
message = raised(caster)
check("update(): the ray caster without scalars", message is not None and
      message.startswith("vtkConfocalRayCastFilter: "), f"{message}")

print(f"{len(failures)} failed")
sys.exit(1 if failures else 0)
