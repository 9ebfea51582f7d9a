"""The ConfocalStackReader proxy of the ParaView plugin, run by pvbatch:

    pvbatch TestConfocalReaderParaView.py PLUGIN FIXTURES_DIR

Loads the plugin, reads fixtures written by write_fixtures.py through the proxy and checks the
extent, spacing, channels, time steps and voxels against the oracles (NAME.raw / NAME.expect,
tifffile's reading). Prints one line per check and exits 1 if any failed.
"""
import os
import sys

import numpy as np
from paraview.simple import *  # noqa: F401,F403 (pvbatch's usual namespace)
from paraview import servermanager
from vtkmodules.util.misc import calldata_type
from vtkmodules.util.numpy_support import vtk_to_numpy
from vtkmodules.util.vtkConstants import VTK_STRING

PLUGIN, FIXTURES = sys.argv[1], sys.argv[2]
failures = []
passed = 0


def check(what, ok, detail=''):
    global passed
    if ok:
        passed += 1
        print(f'ok   {what}')
    else:
        failures.append(what)
        print(f'FAIL {what} {detail}')


def oracle(base):
    """(array T Z C Y X, spacing, channel names) from write_fixtures.py's files."""
    meta = {}
    channels = []
    with open(os.path.join(FIXTURES, base + '.expect'), encoding='utf-8') as f:
        for line in f:
            key, _, value = line.rstrip('\n').partition(' ')
            if key == 'channel':
                channels.append(value)
            else:
                meta[key] = value
    shape = [int(n) for n in meta['shape'].split()]
    data = np.fromfile(os.path.join(FIXTURES, base + '.raw'),
                       dtype=np.dtype(meta['dtype']).newbyteorder('<')).reshape(shape)
    spacing = [float(s) for s in meta['spacing'].split()]
    return data, spacing, channels


def oracle_colours(base):
    """The channel colours of NAME.expect (tifffile's reading): RGB lists, None for none."""
    with open(os.path.join(FIXTURES, base + '.expect'), encoding='utf-8') as f:
        return [None if line.split()[1] == 'none' else [float(v) for v in line.split()[1:]]
                for line in f if line.startswith('color ')]


def voxels(image):
    """The Intensity array as (Z, C, Y, X) with Y in file order (the reader flips rows)."""
    nx, ny, nz = image.GetDimensions()
    a = vtk_to_numpy(image.GetPointData().GetArray('Intensity'))
    a = a.reshape(nz, ny, nx, -1)[:, ::-1]
    return np.transpose(a, (0, 3, 1, 2))


LoadPlugin(PLUGIN, remote=False, ns=globals())

# An ImageJ hyperstack: 2 channels, 3 slices, 2 frames, spacing 0.2 x 0.25 x 1.5 um.
data, spacing, names = oracle('ij_hyperstack')
r = ConfocalStackReader(FileName=os.path.join(FIXTURES, 'ij_hyperstack.tif'))
r.UpdatePipeline()
extent = list(r.GetDataInformation().GetExtent())
check('extent', extent == [0, 19, 0, 23, 0, 2], extent)
image = servermanager.Fetch(r)
check('spacing', np.allclose(image.GetSpacing(), spacing, rtol=1e-9), image.GetSpacing())
check('voxels of time point 0', np.array_equal(voxels(image), data[0]))
r.UpdatePropertyInformation()
check('channel names', list(r.GetProperty('ChannelNames')) == names,
      list(r.GetProperty('ChannelNames')))
check('spacing unit', r.GetProperty('SpacingUnit').GetElement(0) == 'um')
check('time point range', list(r.GetProperty('TimePointRangeInfo')) == [0, 1])
check('channel range', list(r.GetProperty('ChannelRangeInfo')) == [-1, 1])

# Its two frames are ParaView time steps 0 and 1 (no interval in the file: the frame index).
check('time steps', list(r.TimestepValues) == [0.0, 1.0], list(r.TimestepValues))
r.Channel = 1
r.UpdatePipeline(time=1.0)
image = servermanager.Fetch(r)
check('Channel and the time step', np.array_equal(voxels(image)[:, 0], data[1, :, 1]))

r.OverrideSpacing = 1
r.DataSpacing = [0.1, 0.1, 0.5]
r.UpdatePipeline()
image = servermanager.Fetch(r)
check('OverrideSpacing', np.allclose(image.GetSpacing(), [0.1, 0.1, 0.5]), image.GetSpacing())
Delete(r)

# A numbered series through FilePattern and FileRange.
data, spacing, names = oracle('series/padded')
p = ConfocalStackReader(FilePattern=os.path.join(FIXTURES, 'series', 'padded_%03d.tif'),
                        FileRange=[0, 4])
p.UpdatePipeline()
image = servermanager.Fetch(p)
check('pattern extent', list(p.GetDataInformation().GetExtent()) == [0, 8, 0, 6, 0, 4])
check('pattern voxels', np.array_equal(voxels(image), data[0]))
Delete(p)

# Several files given as FileName form a series, in natural order.
data, spacing, names = oracle('series/slice')
files = [os.path.join(FIXTURES, 'series', f'slice_{k}.tif') for k in (11, 2, 0, 1, 3, 4, 5, 6,
                                                                       7, 8, 9, 10)]
s = ConfocalStackReader(FileName=files)
s.UpdatePipeline()
image = servermanager.Fetch(s)
check('file list voxels', np.array_equal(voxels(image), data[0]))
check('file list spacing', np.allclose(image.GetSpacing(), spacing), image.GetSpacing())
Delete(s)

# A Zeiss LSM time series: 3 stacks 2.5 s apart; the time requested selects the stack (the last
# one that starts at or before it), thumbnails are skipped, 12-bit data in 16-bit samples.
data, spacing, names = oracle('lsm_time')
lsm = ConfocalStackReader(FileName=os.path.join(FIXTURES, 'lsm_time.lsm'))
lsm.UpdatePipelineInformation()
check('LSM time steps', list(lsm.TimestepValues) == [0.0, 2.5, 5.0], list(lsm.TimestepValues))
for time, frame in ((0.0, 0), (2.5, 1), (5.0, 2), (3.0, 1)):
    lsm.UpdatePipeline(time=time)
    image = servermanager.Fetch(lsm)
    check(f'LSM stack at t = {time} s', np.array_equal(voxels(image), data[frame]))
check('LSM spacing', np.allclose(image.GetSpacing(), spacing, rtol=1e-9), image.GetSpacing())
check('LSM kind', lsm.GetProperty('StackKind').GetElement(0) == 'LSM')
Delete(lsm)

# Palette stacks: the stored indices are the values.
for name in ('pal_green16', 'pal_grey_ij'):
    data, spacing, names = oracle(name)
    pal = ConfocalStackReader(FileName=os.path.join(FIXTURES, name + '.tif'))
    pal.UpdatePipeline()
    image = servermanager.Fetch(pal)
    check(f'{name} voxels', np.array_equal(voxels(image), data[0]))
    check(f'{name} spacing', np.allclose(image.GetSpacing(), spacing, rtol=1e-9))
    Delete(pal)

# The channel colours the reader finds (field data "ChannelColors") are the plugin's
# ConfocalPseudocolor colours when ChannelColors is not set: with each channel windowed to its
# min-max and shown alone, the RGB maximum is the colour tifffile's reading gives it (a
# scrambled palette's brightest entry, an LSM ChannelColors block); ChannelColors overrides.
for name, suffix in (('pal_scrambled', '.tif'), ('lsm_tw_3ch', '.lsm')):
    colours = oracle_colours(name)
    src = ConfocalStackReader(FileName=os.path.join(FIXTURES, name + suffix))
    pc = ConfocalPseudocolor(Input=src, AutoWindow=0)
    for c, want in enumerate(colours):
        pc.ChannelVisibility = [int(k == c) for k in range(len(colours))]
        pc.UpdatePipeline()
        rgb = vtk_to_numpy(servermanager.Fetch(pc).GetPointData().GetArray('RGB'))
        check(f'{name} channel {c} in its file colour', np.allclose(rgb.max(axis=0), want,
                                                                    atol=1e-6),
              (rgb.max(axis=0), want))
    pc.ChannelColors = [1, 0.5, 0] * len(colours)
    pc.UpdatePipeline()
    rgb = vtk_to_numpy(servermanager.Fetch(pc).GetPointData().GetArray('RGB'))
    check(f'{name}: ChannelColors replaces the file colour',
          np.allclose(rgb.max(axis=0), [1, 0.5, 0]), rgb.max(axis=0))
    Delete(pc)
    Delete(src)

# A channel without a finite value says so in the reader's information.
data, spacing, names = oracle('ij_nan')
nan = ConfocalStackReader(FileName=os.path.join(FIXTURES, 'ij_nan.tif'))
nan.UpdatePipeline()
nan.UpdatePropertyInformation()
ranges = list(nan.GetProperty('ChannelValueRanges'))
finite = data[0, :, 0][np.isfinite(data[0, :, 0])]
check('value range of a finite channel', ranges[0] == f'{finite.min():.9g} .. {finite.max():.9g}',
      ranges)
check('value range of a channel without finite values', ranges[1] == 'no finite values', ranges)
Delete(nan)

# Bad input through the proxy: the reader reports "<file>: <problem>" (its ErrorEvent, as VTK
# reports errors; also printed by pvbatch) and passes no data off as the stack: no points.
bad_cases = (
    ('bad_lsm_slices.lsm', 'its CZ_LSMINFO record (tag 34412) describes 5 x 1 images '
     '(DimensionZ x DimensionTime) but the file has 4 full-resolution pages'),
    ('bad_lsm_size.lsm',
     'its CZ_LSMINFO record (tag 34412) says the images are 11x12, page 0 is 10x12'),
    ('bad_lsm_channels.lsm', 'its CZ_LSMINFO record (tag 34412) says DimensionChannels=3 but '
     'page 0 has 2 samples per pixel'),
    ('bad_lsm_thumbnail.lsm', "'s pixel data (a thumbnail) ends at byte"),
    ('bad_palette_short.tif',
     'page 0: its palette (ColorMap) has 16 entries, but 8-bit samples need 256'),
)
for name, problem in bad_cases:
    path = os.path.join(FIXTURES, name)
    bad = ConfocalStackReader()
    messages = []

    @calldata_type(VTK_STRING)
    def on_error(obj, event, text, messages=messages):
        messages.append(text)

    bad.GetClientSideObject().AddObserver('ErrorEvent', on_error)
    bad.FileName = path
    bad.UpdatePipeline()
    reported = [m for m in messages if f'{path}: ' in m and problem in m]
    check(f'{name}: the reader reports the file and the problem', reported, messages)
    check(f'{name}: no points', bad.GetDataInformation().GetNumberOfPoints() == 0,
          bad.GetDataInformation().GetNumberOfPoints())
    check(f'{name}: an empty image fetched', servermanager.Fetch(bad).GetNumberOfPoints() == 0)
    Delete(bad)

# The reader factory knows the extensions.
factory = servermanager.vtkSMProxyManager.GetProxyManager().GetReaderFactory()
for name in ('ome_xyczt_um.ome.tif', 'lsm_2ch.lsm'):
    check(f'reader factory: {name}',
          factory.CanReadFile(os.path.join(FIXTURES, name), servermanager.ActiveConnection.Session))

print(f'{passed} passed, {len(failures)} failed')
sys.exit(1 if failures else 0)
