#!/usr/bin/env python3
"""Writes the TIFF fixtures of the IO tests with third-party writers, and what they must read as.

    python3 write_fixtures.py --out DIR --oiiotool PATH

Files are written by tifffile (numpy) and by oiiotool (LZW, PackBits, which tifffile cannot
encode here), a few by hand with struct where neither writer can (12-bit packed samples, a
corrupt compressed page, OME-XML that disagrees with the pages). Next to each readable fixture
NAME.tif the script writes the oracle:

- NAME.raw: the voxels, little-endian, C order, axes (T, Z, C, Y, X) with Y the file's row order
  (row 0 = top); for tifffile-written files these are what tifffile reads back from the file.
- NAME.expect: text lines "key value": dtype, shape (T Z C Y X), spacing (dx dy dz), unit
  ("um"/"pixel"), bits (SignificantBits), kind, and one "channel NAME" line per channel.

Expected spacings are computed here from what was written (1/resolution, ImageJ spacing,
OME PhysicalSize in its unit), not by the reader's code. The files of Testing/Data (from
scikit-image) get their oracle too, prefixed "data_". Bad inputs get no oracle: the tests
check the error message.
"""
import argparse
import logging
import os
import shutil
import struct
import subprocess
import sys
import zlib

import numpy as np
import tifffile

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, '..', 'Data')
RNG = np.random.default_rng(20240607)

OUT = ''
OIIOTOOL = 'oiiotool'


def path(name):
    return os.path.join(OUT, name)


def rand(shape, dtype, high=None):
    dtype = np.dtype(dtype)
    if dtype.kind == 'f':
        return (RNG.random(shape) * 1000 - 100).astype(dtype)
    info = np.iinfo(dtype)
    return RNG.integers(info.min, (high if high else info.max), shape, endpoint=True,
                        dtype=dtype)


def expect(name, tczyx, spacing, unit, channels, bits, kind, colors=None, interval=0.0):
    """Writes NAME.raw and NAME.expect for an array with axes (T, Z, C, Y, X). `colors`: one
    (r, g, b) in [0, 1] or None per channel (None: no colour in the file); `interval`: seconds
    between time points (0: the file does not say)."""
    a = np.ascontiguousarray(tczyx)
    assert a.ndim == 5, a.shape
    assert len(channels) == a.shape[2], (channels, a.shape)
    a.astype(a.dtype.newbyteorder('<')).tofile(path(name + '.raw'))
    with open(path(name + '.expect'), 'w', encoding='utf-8') as f:
        f.write(f'dtype {a.dtype.name}\n')
        f.write('shape ' + ' '.join(str(n) for n in a.shape) + '\n')
        f.write('spacing ' + ' '.join(repr(float(s)) for s in spacing) + '\n')
        f.write(f'unit {unit}\n')
        f.write(f'bits {bits}\n')
        f.write(f'kind {kind}\n')
        for c in channels:
            f.write(f'channel {c}\n')
        for rgb in colors or [None] * len(channels):
            f.write('color none\n' if rgb is None else
                    'color ' + ' '.join(repr(float(v)) for v in rgb) + '\n')
        f.write(f'interval {float(interval)!r}\n')


def check_tifffile(name, tczyx, axes_of_file, by_pages=False):
    """Asserts that tifffile reads back the oracle (axes of the file's series as tifffile
    names them, e.g. 'TZCYX', 'ZYXS', 'ZYX'; with by_pages, 'Z' + the axes of one page, each
    page read on its own) and returns what it read, as (T, Z, C, Y, X)."""
    if by_pages:
        with tifffile.TiffFile(path(name + '.tif')) as t:
            data = np.stack([p.asarray() for p in t.pages])
    else:
        data = tifffile.imread(path(name + '.tif'))
    target = 'TZCYX'
    axes = axes_of_file.replace('S', 'C')
    for ax in target:
        if ax not in axes:
            data = data[np.newaxis]
            axes = ax + axes
    data = np.transpose(data, [axes.index(ax) for ax in target])
    assert data.shape == tczyx.shape, (name, data.shape, tczyx.shape)
    assert np.array_equal(data, tczyx, equal_nan=data.dtype.kind == 'f'), name
    return data


def oiiotool(*args):
    subprocess.run([OIIOTOOL, *args], check=True, stdout=subprocess.DEVNULL)


# --- ImageJ hyperstacks --------------------------------------------------------------------

def imagej_fixtures():
    # 2 channels, 3 slices, 2 frames, uint16, calibrated in microns (XYCZT pages).
    a = rand((2, 3, 2, 24, 20), np.uint16)  # T Z C Y X
    tifffile.imwrite(path('ij_hyperstack.tif'), a, imagej=True,
                     resolution=(1 / 0.2, 1 / 0.25),
                     metadata={'axes': 'TZCYX', 'spacing': 1.5, 'unit': 'micron',
                               'Labels': ['DAPI', 'GFP']})
    a = check_tifffile('ij_hyperstack', a, 'TZCYX')
    expect('ij_hyperstack', a, (0.2, 0.25, 1.5), 'um', ['DAPI', 'GFP'], 16, 'ImageJ hyperstack')

    # ImageJ's escaped micro sign, uint8 z-stack, big-endian (as ImageJ itself writes).
    a = rand((1, 5, 1, 16, 12), np.uint8)
    tifffile.imwrite(path('ij_micro_be.tif'), a[0, :, 0], imagej=True, byteorder='>',
                     resolution=(10.0, 10.0),
                     metadata={'axes': 'ZYX', 'spacing': 0.5, 'unit': '\\u00B5m'})
    a = check_tifffile('ij_micro_be', a, 'ZYX')
    expect('ij_micro_be', a, (0.1, 0.1, 0.5), 'um', ['channel 0'], 8, 'ImageJ hyperstack')

    # Nanometres, 3 channels, Deflate compressed, float32.
    a = rand((1, 4, 3, 10, 14), np.float32)
    tifffile.imwrite(path('ij_nm_float.tif'), a[0], imagej=True, compression='zlib',
                     resolution=(1 / 50.0, 1 / 50.0),
                     metadata={'axes': 'ZCYX', 'spacing': 200.0, 'unit': 'nm'})
    a = check_tifffile('ij_nm_float', a, 'ZCYX')
    expect('ij_nm_float', a, (0.05, 0.05, 0.2), 'um', ['channel 0', 'channel 1', 'channel 2'],
           0, 'ImageJ hyperstack')

    # 12-bit camera data in 16-bit samples: display range 0..4095 marks it.
    a = rand((1, 3, 1, 9, 11), np.uint16, high=4095)
    tifffile.imwrite(path('ij_12bit.tif'), a[0, :, 0], imagej=True,
                     resolution=(1 / 0.3, 1 / 0.3),
                     metadata={'axes': 'ZYX', 'spacing': 0.7, 'unit': 'um', 'min': 0.0,
                               'max': 4095.0})
    a = check_tifffile('ij_12bit', a, 'ZYX')
    expect('ij_12bit', a, (0.3, 0.3, 0.7), 'um', ['channel 0'], 12, 'ImageJ hyperstack')

    # An RGB ImageJ stack: samples are the channels red, green, blue.
    a = rand((1, 3, 7, 9, 3), np.uint8)  # T Z Y X S
    tifffile.imwrite(path('ij_rgb.tif'), a[0], imagej=True, photometric='rgb',
                     resolution=(2.0, 2.0), metadata={'axes': 'ZYXS', 'unit': 'mm',
                                                      'spacing': 0.002})
    a = np.transpose(a, (0, 1, 4, 2, 3))
    a = check_tifffile('ij_rgb', a, 'ZYXS')
    expect('ij_rgb', a, (500.0, 500.0, 2.0), 'um', ['red', 'green', 'blue'], 8,
           'ImageJ hyperstack')

    # Uncalibrated ImageJ stack (no unit): spacing 1 1 1 "pixel".
    a = rand((1, 4, 1, 6, 5), np.int16)
    tifffile.imwrite(path('ij_uncalibrated_int16.tif'), a[0, :, 0], imagej=True,
                     metadata={'axes': 'ZYX'})
    a = check_tifffile('ij_uncalibrated_int16', a, 'ZYX')
    expect('ij_uncalibrated_int16', a, (1, 1, 1), 'pixel', ['channel 0'], 16,
           'ImageJ hyperstack')


# --- OME-TIFF ------------------------------------------------------------------------------

def ome_fixtures():
    # XYCZT (tifffile axes ZCYX), physical sizes in micrometres, channel names.
    a = rand((1, 4, 3, 12, 10), np.uint16)
    tifffile.imwrite(path('ome_xyczt_um.ome.tif'), a[0], metadata={
        'axes': 'ZCYX', 'PhysicalSizeX': 0.125, 'PhysicalSizeY': 0.15, 'PhysicalSizeZ': 0.8,
        'Channel': {'Name': ['nucleus', 'actin', 'membrane']}})
    a = check_tifffile('ome_xyczt_um.ome', a, 'ZCYX')
    expect('ome_xyczt_um.ome', a, (0.125, 0.15, 0.8), 'um', ['nucleus', 'actin', 'membrane'],
           16, 'OME-TIFF')

    # XYZCT (axes CZYX) with PhysicalSize in nm, 2 time points, LZW is not writable here:
    # Deflate, tiled.
    a = rand((2, 3, 2, 40, 36), np.uint8)  # T Z C Y X
    tifffile.imwrite(path('ome_xyzct_nm.ome.tif'), np.transpose(a, (0, 2, 1, 3, 4)),
                     tile=(16, 16), compression='zlib', metadata={
                         'axes': 'TCZYX', 'PhysicalSizeX': 65.0, 'PhysicalSizeXUnit': 'nm',
                         'PhysicalSizeY': 65.0, 'PhysicalSizeYUnit': 'nm',
                         'PhysicalSizeZ': 250.0, 'PhysicalSizeZUnit': 'nm'})
    a = check_tifffile('ome_xyzct_nm.ome', a, 'TCZYX')
    expect('ome_xyzct_nm.ome', a, (0.065, 0.065, 0.25), 'um', ['channel 0', 'channel 1'], 8,
           'OME-TIFF')

    # RGB samples in one OME channel (SamplesPerPixel 3), planar, big-endian uint16.
    a = rand((1, 2, 3, 6, 8), np.uint16)  # T Z C(=S) Y X
    tifffile.imwrite(path('ome_rgb_planar_be.ome.tif'), a[0], photometric='rgb',
                     planarconfig='separate', byteorder='>', metadata={
                         'axes': 'ZSYX', 'PhysicalSizeX': 0.5, 'PhysicalSizeY': 0.5,
                         'PhysicalSizeZ': 2.0})
    a = check_tifffile('ome_rgb_planar_be.ome', a, 'ZCYX')
    expect('ome_rgb_planar_be.ome', a, (0.5, 0.5, 2.0), 'um', ['red', 'green', 'blue'], 16,
           'OME-TIFF')

    # Hand-written OME-XML: TiffData puts the slices in reverse page order.
    z = 5
    a = rand((1, z, 1, 4, 6), np.uint8)
    xml = ('<?xml version="1.0" encoding="UTF-8"?>'
           '<OME xmlns="http://www.openmicroscopy.org/Schemas/OME/2016-06">'
           '<Image ID="Image:0"><Pixels ID="Pixels:0" DimensionOrder="XYZCT" Type="uint8" '
           'SizeX="6" SizeY="4" SizeZ="5" SizeC="1" SizeT="1" PhysicalSizeX="1.5" '
           'PhysicalSizeY="1.5" PhysicalSizeZ="3" PhysicalSizeXUnit="&#181;m">'
           '<Channel ID="Channel:0:0" Name="GFP &amp; RFP" SamplesPerPixel="1"/>')
    for k in range(z):
        xml += f'<TiffData IFD="{k}" FirstZ="{z - 1 - k}" PlaneCount="1"/>'
    xml += '</Pixels></Image></OME>'
    with tifffile.TiffWriter(path('ome_tiffdata_reversed.ome.tif')) as w:
        for k in range(z):
            w.write(a[0, z - 1 - k, 0], description=xml if k == 0 else None,
                    metadata=None, contiguous=False)
    expect('ome_tiffdata_reversed.ome', a, (1.5, 1.5, 3.0), 'um', ['GFP & RFP'], 8, 'OME-TIFF')


# --- plain TIFF: compression, layout, byte order, types -------------------------------------

def plain_fixtures():
    # Deflate, LZW, PackBits of the same uint16 stack (LZW/PackBits by oiiotool from an
    # uncompressed tifffile original: the original array is the oracle, oiiotool is lossless).
    a = rand((1, 4, 1, 13, 17), np.uint16)
    tifffile.imwrite(path('plain_none.tif'), a[0, :, 0], photometric='minisblack')
    check_tifffile('plain_none', a, 'ZYX')
    expect('plain_none', a, (1, 1, 1), 'pixel', ['channel 0'], 16, 'TIFF')
    tifffile.imwrite(path('plain_deflate.tif'), a[0, :, 0], photometric='minisblack',
                     compression='zlib', predictor=True)
    check_tifffile('plain_deflate', a, 'ZYX')
    expect('plain_deflate', a, (1, 1, 1), 'pixel', ['channel 0'], 16, 'TIFF')
    for comp in ('lzw', 'packbits'):
        oiiotool(path('plain_none.tif'), '-a', '--compression', comp,
                 '-o', path(f'plain_{comp}.tif'))
        if comp == 'packbits':
            check_tifffile('plain_packbits', a, 'ZYX')
        expect(f'plain_{comp}', a, (1, 1, 1), 'pixel', ['channel 0'], 16, 'TIFF')

    # Tiles whose size does not divide the image, big-endian float32.
    a = rand((1, 3, 1, 37, 45), np.float32)
    tifffile.imwrite(path('plain_tiles_be_float.tif'), a[0, :, 0], photometric='minisblack',
                     tile=(16, 16), byteorder='>')
    check_tifffile('plain_tiles_be_float', a, 'ZYX')
    expect('plain_tiles_be_float', a, (1, 1, 1), 'pixel', ['channel 0'], 0, 'TIFF')

    # Planar and contiguous RGB uint8, resolution tags in centimetres / inches.
    a = rand((1, 3, 3, 10, 12), np.uint8)  # T Z C Y X
    tifffile.imwrite(path('plain_rgb_planar_cm.tif'), a[0], photometric='rgb',
                     planarconfig='separate', resolution=(1000.0, 500.0),
                     resolutionunit='CENTIMETER')
    check_tifffile('plain_rgb_planar_cm', a, 'ZCYX')
    expect('plain_rgb_planar_cm', a, (10.0, 20.0, 10.0), 'um', ['red', 'green', 'blue'], 8,
           'TIFF')
    tifffile.imwrite(path('plain_rgb_contig_inch.tif'), np.transpose(a[0], (0, 2, 3, 1)),
                     photometric='rgb', planarconfig='contig', resolution=(2540.0, 2540.0),
                     resolutionunit='INCH')
    check_tifffile('plain_rgb_contig_inch', a, 'ZYXC')
    expect('plain_rgb_contig_inch', a, (10.0, 10.0, 10.0), 'um', ['red', 'green', 'blue'], 8,
           'TIFF')

    # Types the reader supports beyond the brief: int8, int32, uint32, float16 (as float32).
    for dtype in (np.int8, np.int32, np.uint32):
        a = rand((1, 2, 1, 5, 7), dtype)
        name = f'plain_{np.dtype(dtype).name}'
        tifffile.imwrite(path(name + '.tif'), a[0, :, 0], photometric='minisblack')
        check_tifffile(name, a, 'ZYX')
        expect(name, a, (1, 1, 1), 'pixel', ['channel 0'], np.dtype(dtype).itemsize * 8, 'TIFF')
    a = rand((1, 2, 1, 5, 7), np.float16)
    tifffile.imwrite(path('plain_float16.tif'), a[0, :, 0], photometric='minisblack')
    check_tifffile('plain_float16', a, 'ZYX')
    expect('plain_float16', a.astype(np.float32), (1, 1, 1), 'pixel', ['channel 0'], 0, 'TIFF')

    # Min-is-white grey: values are kept as stored (tifffile does not invert them either).
    a = rand((1, 2, 1, 5, 7), np.uint8)
    tifffile.imwrite(path('plain_miniswhite.tif'), a[0, :, 0], photometric='miniswhite')
    check_tifffile('plain_miniswhite', a, 'ZYX')
    expect('plain_miniswhite', a, (1, 1, 1), 'pixel', ['channel 0'], 8, 'TIFF')

    # BigTIFF.
    a = rand((1, 3, 1, 6, 5), np.uint16)
    tifffile.imwrite(path('plain_bigtiff.tif'), a[0, :, 0], photometric='minisblack',
                     bigtiff=True)
    check_tifffile('plain_bigtiff', a, 'ZYX')
    expect('plain_bigtiff', a, (1, 1, 1), 'pixel', ['channel 0'], 16, 'TIFF')

    # 12-bit samples packed in the file (BitsPerSample 12), assembled by hand: tifffile needs
    # imagecodecs to pack them. Rows are packed MSB first and padded to a byte (TIFF 6.0).
    a = rand((1, 2, 1, 3, 5), np.uint16, high=4095)
    packed_12bit_tiff(path('plain_packed12.tif'), a[0, :, 0])
    expect('plain_packed12', a, (1, 1, 1), 'pixel', ['channel 0'], 12, 'TIFF')

    # A stack written by oiiotool (a third writer): a 4-page uint8 stack with Deflate.
    a = rand((1, 4, 1, 9, 8), np.uint8)
    pages = []
    for z in range(4):
        tifffile.imwrite(path(f'_oiio_page{z}.tif'), a[0, z, 0])
        pages.append(path(f'_oiio_page{z}.tif'))
    oiiotool(*pages, '--siappendall', '--compression', 'zip', '-o', path('oiio_stack.tif'))
    for p in pages:
        os.remove(p)
    check_tifffile('oiio_stack', a, 'ZYX', by_pages=True)
    expect('oiio_stack', a, (1, 1, 1), 'pixel', ['channel 0'], 8, 'TIFF')


def packed_12bit_tiff(filename, zyx):
    """A little-endian TIFF with BitsPerSample 12, one strip per page, no compression."""
    z, h, w = zyx.shape
    strips = []
    for k in range(z):
        row_bytes = (w * 12 + 7) // 8
        data = bytearray()
        for y in range(h):
            bits = ''.join(format(int(v), '012b') for v in zyx[k, y])
            bits += '0' * (row_bytes * 8 - len(bits))
            data += int(bits, 2).to_bytes(row_bytes, 'big')
        strips.append(bytes(data))
    out = bytearray(b'II*\x00\x00\x00\x00\x00')
    entries_per_ifd = 9
    ifd_size = 2 + entries_per_ifd * 12 + 4
    offset = 8
    ifd_offsets = []
    for k in range(z):
        ifd_offsets.append(offset)
        offset += ifd_size + len(strips[k])
    struct.pack_into('<I', out, 4, ifd_offsets[0])
    for k in range(z):
        data_offset = ifd_offsets[k] + ifd_size
        tags = [(256, 3, 1, w), (257, 3, 1, h), (258, 3, 1, 12), (259, 3, 1, 1),
                (262, 3, 1, 1), (273, 4, 1, data_offset), (277, 3, 1, 1), (278, 3, 1, h),
                (279, 4, 1, len(strips[k]))]
        ifd = struct.pack('<H', len(tags))
        for tag, typ, count, value in tags:
            ifd += struct.pack('<HHI', tag, typ, count)
            ifd += struct.pack('<HH', value, 0) if typ == 3 else struct.pack('<I', value)
        nxt = ifd_offsets[k + 1] if k + 1 < z else 0
        ifd += struct.pack('<I', nxt)
        out += ifd + strips[k]
    with open(filename, 'wb') as f:
        f.write(out)


# --- palette (colour lookup table) stacks -------------------------------------------------

def palette_color(colormap):
    """The channel colour the reader must give a TIFF ColorMap (3, N): None for a grey one
    (r = g = b everywhere), else its brightest entry (largest r + g + b, the last of equals)
    divided by the largest value of the map."""
    cm = np.asarray(colormap, dtype=np.float64)
    if np.array_equal(cm[0], cm[1]) and np.array_equal(cm[1], cm[2]):
        return None
    total = cm.sum(axis=0)
    k = len(total) - 1 - int(np.argmax(total[::-1]))
    return tuple(cm[:, k] / cm.max())


def palette_fixtures():
    # An 8-bit ImageJ stack with a grey LUT, calibrated with ImageJ's escaped micro sign: the
    # stored indices are the intensities (ImageJ, tifffile and napari read them so).
    a = rand((1, 5, 1, 12, 16), np.uint8)
    grey = np.tile((np.arange(256) * 257).astype(np.uint16), (3, 1))
    tifffile.imwrite(path('pal_grey_ij.tif'), a[0, :, 0], imagej=True, photometric='palette',
                     colormap=grey, resolution=(1 / 0.0225, 1 / 0.0225),
                     metadata={'axes': 'ZYX', 'spacing': 0.125, 'unit': '\\u00B5m'})
    a = check_tifffile('pal_grey_ij', a, 'ZYX')
    expect('pal_grey_ij', a, (0.0225, 0.0225, 0.125), 'um', ['channel 0'], 8,
           'ImageJ hyperstack', colors=[None])

    # A 16-bit plain TIFF whose LUT is a green ramp: the channel's colour is green.
    a = rand((1, 3, 1, 9, 7), np.uint16)
    green = np.zeros((3, 65536), np.uint16)
    green[1] = np.arange(65536)
    tifffile.imwrite(path('pal_green16.tif'), a[0, :, 0], photometric='palette',
                     colormap=green)
    a = check_tifffile('pal_green16', a, 'ZYX')
    expect('pal_green16', a, (1, 1, 1), 'pixel', ['channel 0'], 16, 'TIFF',
           colors=[palette_color(green)])

    # A LUT that is neither monotonic nor grey (a scrambled "fire"): the values are still the
    # stored indices, the colour the brightest entry (not the last one).
    a = rand((1, 2, 1, 6, 5), np.uint8)
    lut = np.stack([np.arange(256) * 256, (255 - np.arange(256)) * 256,
                    (np.arange(256) * 37 % 256) * 256]).astype(np.uint16)
    tifffile.imwrite(path('pal_scrambled.tif'), a[0, :, 0], photometric='palette', colormap=lut,
                     compression='zlib')
    a = check_tifffile('pal_scrambled', a, 'ZYX')
    expect('pal_scrambled', a, (1, 1, 1), 'pixel', ['channel 0'], 8, 'TIFF',
           colors=[palette_color(lut)])

    # A grey 16-bit page that carries a ColorMap anyway (ImageJ writes its LUT so for 16-bit
    # images): a display LUT, the colour of the channel.
    a = rand((1, 2, 1, 5, 6), np.uint16)
    cyan = np.zeros((3, 256), np.uint16)
    cyan[1] = cyan[2] = np.arange(256) * 256
    tifffile.imwrite(path('pal_lut_on_grey16.tif'), a[0, :, 0], photometric='minisblack',
                     extratags=[(320, 'H', cyan.size, cyan.ravel().tolist(), True)])
    a = check_tifffile('pal_lut_on_grey16', a, 'ZYX')
    expect('pal_lut_on_grey16', a, (1, 1, 1), 'pixel', ['channel 0'], 16, 'TIFF',
           colors=[palette_color(cyan)])


def patch_tag_count(filename, page, tag, count):
    """Rewrites the count of one tag of one page in place (little-endian classic TIFF)."""
    with tifffile.TiffFile(filename) as t:
        entry = t.pages[page].tags[tag].offset  # the 12-byte directory entry
    with open(filename, 'r+b') as f:
        f.seek(entry + 4)
        f.write(struct.pack('<I', count))


# --- Zeiss LSM -------------------------------------------------------------------------------

LSM_MAGIC = 67127628  # CZ_LSMINFO MagicNumber of LSM 3.0 and later (50350412: 1.3)


def lsm_record(**fields):
    """CZ_LSMINFO (tag 34412) as tifffile describes it (TIFF.CZ_LSMINFO), little-endian."""
    record = np.zeros((), np.dtype(tifffile.TIFF.CZ_LSMINFO))
    record['MagicNumber'] = LSM_MAGIC
    record['StructureSize'] = record.dtype.itemsize
    for key, value in fields.items():
        record[key] = value
    return record


def lsm_channel_colors(colors, names):
    """The ChannelColors block of an LSM file (as tifffile's read_lsm_channelcolors reads it):
    six uint32 (size, colours, names, colour offset, name offset, mono), the colours as RGBA
    bytes, the names as (uint32 length with the NUL, text, NUL)."""
    colour_bytes = b''.join(bytes([r, g, b, 0]) for r, g, b in colors)
    name_bytes = b''.join(struct.pack('<I', len(n) + 1) + n.encode() + b'\0' for n in names)
    head = 24
    size = head + len(colour_bytes) + len(name_bytes)
    return struct.pack('<6I', size, len(colors), len(names), head, head + len(colour_bytes),
                       0) + colour_bytes + name_bytes


def lsm_layout(tzcyx, scan_type, voxel, interval, data_type, thumbnail):
    """The (t, z) planes of an LSM stack in the order of `scan_type`, and the CZ_LSMINFO fields
    that describe it."""
    nt, nz, nc, ny, nx = tzcyx.shape
    order = tifffile.TIFF.CZ_LSMINFO_SCANTYPE[scan_type].replace('C', '')[2:]  # 'ZT' or 'TZ'
    planes = [(t, z) for t in range(nt) for z in range(nz)] if order == 'ZT' else \
        [(t, z) for z in range(nz) for t in range(nt)]
    fields = dict(DimensionX=nx, DimensionY=ny, DimensionZ=nz, DimensionChannels=nc,
                  DimensionTime=nt, DataType=data_type, ThumbnailX=thumbnail[0],
                  ThumbnailY=thumbnail[1], VoxelSizeX=voxel[0], VoxelSizeY=voxel[1],
                  VoxelSizeZ=voxel[2], ScanType=scan_type, TimeIntervall=interval)
    return planes, fields


def write_lsm(filename, tzcyx, scan_type=0, voxel=(0.2e-6, 0.2e-6, 1e-6), interval=0.0,
              data_type=1, colors=None, names=None, record=None, thumbnail=(8, 6)):
    """An LSM file laid out as Zeiss writes them, assembled by hand (tifffile's TiffWriter
    cannot write a two-sample RGB page without ExtraSamples): for every (t, z), in the order of
    `scan_type`, a full-resolution page holding the channels as planar samples (Photometric RGB
    when there are several, as Zeiss's software writes them, with 2 samples too), each followed
    by an 8-bit RGB thumbnail (NewSubfileType 1); CZ_LSMINFO (tifffile's TIFF.CZ_LSMINFO
    layout) on the first page; a ChannelColors block when `colors` are given. Two-channel pages
    get the BitsPerSample of old LSM writers: the two values stored apart, their offset in the
    entry's value field (tifffile's _fix_lsm_bitspersample reads them so). `record` overrides
    fields of CZ_LSMINFO (for files whose record disagrees with the pages)."""
    nt, nz, nc, ny, nx = tzcyx.shape
    planes, fields = lsm_layout(tzcyx, scan_type, voxel, interval, data_type, thumbnail)
    fields.update(record or {})
    info = lsm_record(**fields)
    item = tzcyx.dtype.itemsize
    out = bytearray(b'II*\0\0\0\0\0')

    def align():
        out.extend(b'\0' * (len(out) % 2))

    def put(data):
        align()
        at = len(out)
        out.extend(data)
        return at

    colors_at = put(lsm_channel_colors(colors, names or [])) if colors is not None else 0
    info['OffsetChannelColors'] = colors_at
    info_at = put(info.tobytes())
    previous_next = 4  # where the offset of the next directory goes

    def directory(width, height, samples, bits, photometric, reduced, strips, extra=()):
        # The directory and its arrays first, then the strips (as Zeiss's software does): a
        # file cut inside the last strips keeps every directory.
        nonlocal previous_next
        bits_value = (struct.pack('<H', bits) + b'\0\0' if samples == 1 else
                      struct.pack('<I', put(struct.pack(f'<{samples}H', *[bits] * samples))))
        counts = [len(strip) for strip in strips]
        offsets_at = put(b'\0' * 4 * samples) if samples > 1 else None
        counts_value = struct.pack('<I', counts[0] if samples == 1 else
                                   put(struct.pack(f'<{samples}I', *counts)))
        entries = [(254, 4, 1, struct.pack('<I', 1 if reduced else 0)),
                   (256, 4, 1, struct.pack('<I', width)), (257, 4, 1, struct.pack('<I', height)),
                   (258, 3, samples, bits_value), (259, 3, 1, struct.pack('<HH', 1, 0)),
                   (262, 3, 1, struct.pack('<HH', photometric, 0)),
                   (273, 4, samples, struct.pack('<I', offsets_at or 0)),
                   (277, 3, 1, struct.pack('<HH', samples, 0)),
                   (278, 4, 1, struct.pack('<I', height)), (279, 4, samples, counts_value),
                   (284, 3, 1, struct.pack('<HH', 2, 0))] + list(extra)
        at = put(struct.pack('<H', len(entries)) + b''.join(
            struct.pack('<HHI', tag, typ, count) + value for tag, typ, count, value in entries) +
            b'\0\0\0\0')
        struct.pack_into('<I', out, previous_next, at)
        previous_next = at + 2 + 12 * len(entries)
        offsets = [put(strip) for strip in strips]
        if offsets_at is None:
            struct.pack_into('<I', out, at + 2 + 12 * 6 + 8, offsets[0])  # entry 273's value
        else:
            struct.pack_into(f'<{samples}I', out, offsets_at, *offsets)

    for k, (t, z) in enumerate(planes):
        plane = tzcyx[t, z].astype(tzcyx.dtype.newbyteorder('<'))
        extra = [(34412, 1, info.nbytes, struct.pack('<I', info_at))] if k == 0 else []
        directory(nx, ny, nc, 8 * item, 2 if nc > 1 else 1, False,
                  [plane[c].tobytes() for c in range(nc)], extra)
        # A thumbnail as Zeiss's: RGB, planar, 8-bit (its contents do not matter here).
        thumb = (plane.astype(np.float64).mean(axis=0) % 256).astype(np.uint8)
        thumb = np.resize(thumb, (thumbnail[1], thumbnail[0]))
        directory(thumbnail[0], thumbnail[1], 3, 8, 2, True, [thumb.tobytes()] * 3)
    with open(filename, 'wb') as f:
        f.write(out)


def write_lsm_tiffwriter(filename, tzcyx, scan_type=0, voxel=(0.2e-6, 0.2e-6, 1e-6),
                         interval=0.0, data_type=1, colors=None, names=None, thumbnail=(8, 6)):
    """An LSM file written by tifffile's TiffWriter (where it can: one channel, or three as an
    RGB-photometric planar page; not two): for every (t, z), in the order of `scan_type`, a
    full-resolution page, then an 8-bit planar RGB thumbnail (subfiletype 1); CZ_LSMINFO (the
    bytes of tifffile.TIFF.CZ_LSMINFO) as tag 34412 of the first page. A ChannelColors block,
    when `colors` are given, cannot go through TiffWriter (its offset is a file offset inside
    the record): it is appended to the written file and its offset patched into the record."""
    nt, nz, nc, ny, nx = tzcyx.shape
    assert nc in (1, 3), 'TiffWriter cannot write a two-sample page without ExtraSamples'
    planes, fields = lsm_layout(tzcyx, scan_type, voxel, interval, data_type, thumbnail)
    info = lsm_record(**fields)
    with tifffile.TiffWriter(filename) as w:
        for k, (t, z) in enumerate(planes):
            plane = tzcyx[t, z]
            extra = [(34412, 'B', info.nbytes, info.tobytes(), True)] if k == 0 else []
            if nc == 1:
                w.write(plane[0], photometric='minisblack', metadata=None, contiguous=False,
                        extratags=extra)
            else:
                w.write(plane, photometric='rgb', planarconfig='separate', metadata=None,
                        contiguous=False, extratags=extra)
            thumb = (plane.astype(np.float64).mean(axis=0) % 256).astype(np.uint8)
            thumb = np.resize(thumb, (thumbnail[1], thumbnail[0]))
            w.write(np.stack([thumb] * 3), photometric='rgb', planarconfig='separate',
                    subfiletype=1, metadata=None, contiguous=False)
    if colors is not None:
        with tifffile.TiffFile(filename) as t:
            record_at = t.pages[0].tags[34412].valueoffset
        with open(filename, 'r+b') as f:
            f.seek(0, os.SEEK_END)
            if f.tell() % 2:
                f.write(b'\0')
            colors_at = f.tell()
            f.write(lsm_channel_colors(colors, names or []))
            f.seek(record_at + info.dtype.fields['OffsetChannelColors'][1])
            f.write(struct.pack('<I', colors_at))


def check_lsm(name, tzcyx):
    """Asserts that tifffile's LSM parser reads the file as an LSM series of these voxels
    (its axes, e.g. TZCYX, ZCYX, TCYX), and returns its CZ_LSMINFO as tifffile parses it."""
    # (tifffile logs a warning for every BitsPerSample it corrects: expected here)
    logging.getLogger('tifffile').setLevel(logging.ERROR)
    with tifffile.TiffFile(path(name + '.lsm')) as t:
        assert t.is_lsm, name
        series = t.series[0]
        data, axes = series.asarray(), series.axes
        meta = t.lsm_metadata
    for ax in 'TZCYX':
        if ax not in axes:
            data, axes = data[np.newaxis], ax + axes
    data = np.transpose(data, [axes.index(ax) for ax in 'TZCYX'])
    assert data.shape == tzcyx.shape, (name, data.shape, tzcyx.shape, axes)
    assert np.array_equal(data, tzcyx), name
    return meta


def lsm_fixtures():
    um = 1e-6
    # Two 8-bit channels (the BitsPerSample of old writers), 5 slices, colours and names.
    a = rand((1, 5, 2, 24, 20), np.uint8)
    write_lsm(path('lsm_2ch.lsm'), a, voxel=(0.0225 * um, 0.0225 * um, 0.125 * um),
              colors=[(0, 255, 0), (255, 0, 255)], names=['Ch1-T1', 'Ch2-T2'])
    meta = check_lsm('lsm_2ch', a)
    colors = [tuple(v / 255 for v in c[:3]) for c in meta['ChannelColors']['Colors']]
    expect('lsm_2ch', a, [meta[f'VoxelSize{x}'] / um for x in 'XYZ'], 'um',
           meta['ChannelColors']['ColorNames'], 8, 'LSM', colors=colors)

    # 12-bit data (DataType 2) in 16-bit samples, one channel, a time series of stacks
    # (ScanType 6: pages z fastest), 2.5 s between stacks, no ChannelColors block.
    a = rand((3, 2, 1, 10, 12), np.uint16, high=4095)
    write_lsm(path('lsm_time.lsm'), a, scan_type=6, data_type=2, interval=2.5,
              voxel=(0.1 * um, 0.1 * um, 0.5 * um))
    meta = check_lsm('lsm_time', a)
    expect('lsm_time', a, [meta[f'VoxelSize{x}'] / um for x in 'XYZ'], 'um', ['channel 0'], 12,
           'LSM', interval=meta['TimeIntervall'])

    # Three channels (RGB-photometric pages, as all multi-channel LSM pages): the samples are the
    # detector channels, not red, green and blue; a plane time series (ScanType 3, pages t
    # fastest) of two slices.
    a = rand((3, 2, 3, 8, 9), np.uint8)
    write_lsm(path('lsm_rgb_tz.lsm'), a, scan_type=3, interval=0.75,
              colors=[(255, 0, 0), (0, 255, 0), (0, 0, 255)], names=['A', 'B', 'C'])
    meta = check_lsm('lsm_rgb_tz', a)
    colors = [tuple(v / 255 for v in c[:3]) for c in meta['ChannelColors']['Colors']]
    expect('lsm_rgb_tz', a, [meta[f'VoxelSize{x}'] / um for x in 'XYZ'], 'um', ['A', 'B', 'C'],
           8, 'LSM', colors=colors, interval=meta['TimeIntervall'])

    # The same kinds of file written by tifffile's TiffWriter (pages, thumbnail pages and
    # CZ_LSMINFO; see write_lsm_tiffwriter): one 16-bit channel of 12-bit data, 4 time points
    # of 3 slices (ScanType 6: z fastest), 1.25 s apart; three 8-bit channels with colours and
    # names, 4 slices.
    a = rand((4, 3, 1, 11, 13), np.uint16, high=4095)
    write_lsm_tiffwriter(path('lsm_tw_time.lsm'), a, scan_type=6, data_type=2, interval=1.25,
                         voxel=(0.15 * um, 0.15 * um, 0.6 * um), thumbnail=(10, 8))
    meta = check_lsm('lsm_tw_time', a)
    expect('lsm_tw_time', a, [meta[f'VoxelSize{x}'] / um for x in 'XYZ'], 'um', ['channel 0'],
           12, 'LSM', interval=meta['TimeIntervall'])
    a = rand((1, 4, 3, 9, 14), np.uint8)
    write_lsm_tiffwriter(path('lsm_tw_3ch.lsm'), a, voxel=(0.05 * um, 0.05 * um, 0.3 * um),
                         colors=[(255, 0, 255), (0, 255, 255), (255, 255, 0)],
                         names=['Cy5', 'FITC', 'TRITC'])
    meta = check_lsm('lsm_tw_3ch', a)
    colors = [tuple(v / 255 for v in c[:3]) for c in meta['ChannelColors']['Colors']]
    expect('lsm_tw_3ch', a, [meta[f'VoxelSize{x}'] / um for x in 'XYZ'], 'um',
           meta['ChannelColors']['ColorNames'], 8, 'LSM', colors=colors)
    with tifffile.TiffFile(path('lsm_tw_3ch.lsm')) as t:
        assert [p.is_reduced for p in t.pages[:4]] == [False, True, False, True]
        assert t.pages[0].photometric == tifffile.PHOTOMETRIC.RGB
        assert t.pages[0].planarconfig == tifffile.PLANARCONFIG.SEPARATE

    # Bad LSM files: records that disagree with the pages, a truncated thumbnail.
    a = rand((1, 4, 2, 12, 10), np.uint8)
    write_lsm(path('bad_lsm_slices.lsm'), a, record={'DimensionZ': 5})
    write_lsm(path('bad_lsm_size.lsm'), a, record={'DimensionX': 11})
    write_lsm(path('bad_lsm_channels.lsm'), a, record={'DimensionChannels': 3})
    write_lsm(path('_whole.lsm'), a)
    with tifffile.TiffFile(path('_whole.lsm')) as t:
        last = t.pages[-1]
        assert last.is_reduced
        end = last.dataoffsets[-1] + last.databytecounts[-1] // 2
    with open(path('_whole.lsm'), 'rb') as f:
        data = f.read()
    with open(path('bad_lsm_thumbnail.lsm'), 'wb') as f:
        f.write(data[:end])
    os.remove(path('_whole.lsm'))


# --- time series and honest metadata ------------------------------------------------------

def time_and_metadata_fixtures():
    # OME-TIFF time series with TimeIncrement in milliseconds: 0.25 s between frames.
    a = rand((3, 2, 1, 6, 5), np.uint16)
    tifffile.imwrite(path('ome_time_ms.ome.tif'), a[:, :, 0], metadata={
        'axes': 'TZYX', 'TimeIncrement': 250.0, 'TimeIncrementUnit': 'ms',
        'PhysicalSizeX': 0.5, 'PhysicalSizeY': 0.5, 'PhysicalSizeZ': 1.0})
    a = check_tifffile('ome_time_ms.ome', a, 'TZYX')
    expect('ome_time_ms.ome', a, (0.5, 0.5, 1.0), 'um', ['channel 0'], 16, 'OME-TIFF',
           interval=0.25)

    # ImageJ hyperstack with a frame interval in minutes (finterval=, tunit=).
    a = rand((4, 2, 1, 5, 4), np.uint8)
    tifffile.imwrite(path('ij_time_min.tif'), a[:, :, 0], imagej=True,
                     metadata={'axes': 'TZYX', 'finterval': 1.5, 'tunit': 'min'})
    a = check_tifffile('ij_time_min', a, 'TZYX')
    expect('ij_time_min', a, (1, 1, 1), 'pixel', ['channel 0'], 8, 'ImageJ hyperstack',
           interval=90.0)

    # ImageJ channel LUTs (IJMetadata "luts", as ImageJ stores a composite's colours).
    a = rand((1, 3, 2, 6, 7), np.uint16)
    ramp = np.arange(256, dtype=np.uint8)
    zero = np.zeros(256, np.uint8)
    luts = [np.stack([zero, ramp, zero]), np.stack([ramp, zero, ramp])]
    tifffile.imwrite(path('ij_luts.tif'), a[0], imagej=True,
                     metadata={'axes': 'ZCYX', 'LUTs': luts, 'mode': 'composite'})
    a = check_tifffile('ij_luts', a, 'ZCYX')
    with tifffile.TiffFile(path('ij_luts.tif')) as t:
        stored = t.imagej_metadata['LUTs']  # tifffile's reading of the luts entries
    expect('ij_luts', a, (1, 1, 1), 'pixel', ['channel 0', 'channel 1'], 16,
           'ImageJ hyperstack', colors=[palette_color(lut) for lut in stored])

    # Float channels without a finite value: channel 1 all NaN, channel 0 with NaN and
    # infinities among finite values.
    a = rand((1, 3, 2, 4, 5), np.float32)
    a[:, :, 1] = np.nan
    a[0, 0, 0, 0, :2] = np.nan
    a[0, 1, 0, 1, 1] = np.inf
    a[0, 2, 0, 2, 2] = -np.inf
    tifffile.imwrite(path('ij_nan.tif'), a[0], imagej=True, metadata={'axes': 'ZCYX'})
    a = check_tifffile('ij_nan', a, 'ZCYX')
    expect('ij_nan', a, (1, 1, 1), 'pixel', ['channel 0', 'channel 1'], 0, 'ImageJ hyperstack')

    # OME Channel Color (a signed 32-bit RGBA integer): red, green; the third channel has none.
    a = rand((1, 2, 3, 4, 6), np.uint8)
    rgba = [(255, 0, 0, 255), (0, 255, 0, 255)]
    signed = [int.from_bytes(bytes(c), 'big', signed=True) for c in rgba]  # -16776961, 16711935
    xml = ('<?xml version="1.0" encoding="UTF-8"?>'
           '<OME xmlns="http://www.openmicroscopy.org/Schemas/OME/2016-06">'
           '<Image ID="Image:0"><Pixels ID="Pixels:0" DimensionOrder="XYCZT" Type="uint8" '
           'SizeX="6" SizeY="4" SizeZ="2" SizeC="3" SizeT="1">'
           f'<Channel ID="Channel:0:0" Name="mCherry" Color="{signed[0]}"/>'
           f'<Channel ID="Channel:0:1" Name="GFP" Color="{signed[1]}"/>'
           '<Channel ID="Channel:0:2" Name="DIC"/>'
           '<TiffData IFD="0" PlaneCount="6"/></Pixels></Image></OME>')
    with tifffile.TiffWriter(path('ome_colors.ome.tif')) as w:
        for z in range(2):
            for c in range(3):
                w.write(a[0, z, c], description=xml if (z, c) == (0, 0) else None,
                        metadata=None, contiguous=False)
    expect('ome_colors.ome', a, (1, 1, 1), 'pixel', ['mCherry', 'GFP', 'DIC'], 8, 'OME-TIFF',
           colors=[(1.0, 0.0, 0.0), (0.0, 1.0, 0.0), None])

    # A single-page 48-bit RGB page described as an ImageJ composite of 3 channels (no images=
    # line), as ImageJ opens a 48-bit RGB TIFF: the samples are the 3 channels.
    a = rand((1, 1, 3, 6, 8), np.uint16)
    desc = 'ImageJ=1.53t\nchannels=3\nmode=composite\nunit=micron\nloop=false\n'
    tifffile.imwrite(path('ij_rgb48_composite.tif'), np.moveaxis(a[0, 0], 0, -1),
                     photometric='rgb', description=desc, metadata=None, resolution=(4.0, 4.0))
    with tifffile.TiffFile(path('ij_rgb48_composite.tif')) as t:
        assert t.pages[0].description == desc.strip() and len(t.pages) == 1
        assert np.array_equal(np.moveaxis(t.pages[0].asarray(), -1, 0), a[0, 0])
    expect('ij_rgb48_composite', a, (0.25, 0.25, 1.0), 'um', ['red', 'green', 'blue'], 16,
           'ImageJ hyperstack')


# --- file series ---------------------------------------------------------------------------

def series_fixtures():
    os.makedirs(path('series'), exist_ok=True)
    a = rand((1, 12, 1, 8, 6), np.uint16)
    # Single-page ImageJ files with a calibration (pixel 0.4 um, z 2 um) in slice_000.tif,
    # numbered 0..11 so that natural order differs from plain string order.
    for k in range(12):
        tifffile.imwrite(path(f'series/slice_{k}.tif'), a[0, k, 0], imagej=True,
                         resolution=(2.5, 2.5),
                         metadata={'unit': 'micron', 'spacing': 2.0})
    expect('series/slice', a, (0.4, 0.4, 2.0), 'um', ['channel 0'], 16, 'file series')
    # Zero-padded names for the pattern slice_%03d.tif, plain TIFF without calibration.
    b = rand((1, 5, 1, 7, 9), np.uint8)
    for k in range(5):
        tifffile.imwrite(path(f'series/padded_{k:03d}.tif'), b[0, k, 0])
    expect('series/padded', b, (1, 1, 1), 'pixel', ['channel 0'], 8, 'file series')
    # A series with a gap: 0, 1, 2, 4.
    for k in (0, 1, 2, 4):
        tifffile.imwrite(path(f'series/gap_{k:02d}.tif'), b[0, k % 5, 0])
    # A series whose third file has another size.
    for k in range(3):
        tifffile.imwrite(path(f'series/sizes_{k}.tif'),
                         b[0, k, 0] if k != 2 else b[0, k, 0, :6])


# --- bad input -----------------------------------------------------------------------------

def bad_fixtures():
    a = rand((6, 16, 12), np.uint16)
    # Pages of different sizes, pages of different types.
    with tifffile.TiffWriter(path('bad_page_sizes.tif')) as w:
        for k in range(6):
            w.write(a[k] if k != 4 else a[k, :15], contiguous=False)
    with tifffile.TiffWriter(path('bad_page_types.tif')) as w:
        for k in range(3):
            w.write(a[k] if k != 2 else a[k].astype(np.uint8), contiguous=False)
    # Truncated: 60 % of a 6-page file.
    tifffile.imwrite(path('_whole.tif'), a, photometric='minisblack')
    with open(path('_whole.tif'), 'rb') as f:
        data = f.read()
    with open(path('bad_truncated.tif'), 'wb') as f:
        f.write(data[: len(data) * 6 // 10])
    os.remove(path('_whole.tif'))
    # Truncated inside the last page's pixels, every directory intact (each page's directory
    # is written before its pixels with contiguous=False).
    with tifffile.TiffWriter(path('_whole.tif')) as w:
        for k in range(6):
            w.write(a[k], contiguous=False)
    with tifffile.TiffFile(path('_whole.tif')) as t:
        last = t.pages[-1]
        assert last.offset < last.dataoffsets[0]
        end = last.dataoffsets[0] + last.databytecounts[0] // 2
    with open(path('_whole.tif'), 'rb') as f:
        data = f.read()
    with open(path('bad_truncated_pixels.tif'), 'wb') as f:
        f.write(data[:end])
    os.remove(path('_whole.tif'))
    # Not TIFF: a PNG and a text file named .tif, an empty file.
    oiiotool('--create', '8x8', '3', '-o', path('_image.png'))
    shutil.move(path('_image.png'), path('bad_png.tif'))
    with open(path('bad_text.tif'), 'w') as f:
        f.write('these are not the pixels you are looking for\n')
    open(path('bad_empty.tif'), 'wb').close()
    # Unsupported samples: 1-bit, complex.
    tifffile.imwrite(path('bad_1bit.tif'), a[0] > 30000)
    # A palette whose ColorMap has 16 entries where 8-bit samples need 256.
    tifffile.imwrite(path('bad_palette_short.tif'), (a[0] >> 8).astype(np.uint8),
                     photometric='palette', colormap=np.zeros((3, 256), np.uint16))
    patch_tag_count(path('bad_palette_short.tif'), 0, 320, 3 * 16)
    tifffile.imwrite(path('bad_complex.tif'), a[:2].astype(np.complex64),
                     photometric='minisblack')
    # OME-XML with more planes than pages (SizeZ=8, 6 pages).
    xml = ('<?xml version="1.0"?><OME xmlns="http://www.openmicroscopy.org/Schemas/OME/2016-06">'
           '<Image ID="Image:0"><Pixels ID="Pixels:0" DimensionOrder="XYZCT" Type="uint16" '
           'SizeX="12" SizeY="16" SizeZ="8" SizeC="1" SizeT="1"/></Image></OME>')
    with tifffile.TiffWriter(path('bad_ome_pages.ome.tif')) as w:
        for k in range(6):
            w.write(a[k], description=xml if k == 0 else None, metadata=None,
                    contiguous=False)
    # ImageJ description claiming 10 images in a 6-page file.
    desc = 'ImageJ=1.53t\nimages=10\nslices=10\nunit=micron\nspacing=1.0\nloop=false\n'
    with tifffile.TiffWriter(path('bad_imagej_pages.tif')) as w:
        for k in range(6):
            w.write(a[k], description=desc if k == 0 else None, metadata=None,
                    contiguous=False)
    # A Deflate stack whose page 4 has garbage instead of compressed data: reading slices
    # 0..3 must work, reading slice 4 must fail.
    b = rand((1, 6, 1, 16, 12), np.uint16)
    tifffile.imwrite(path('corrupt_page4.tif'), b[0, :, 0], photometric='minisblack',
                     compression='zlib')
    t = tifffile.TiffFile(path('corrupt_page4.tif'))
    offset, count = t.pages[4].dataoffsets[0], t.pages[4].databytecounts[0]
    t.close()
    with open(path('corrupt_page4.tif'), 'r+b') as f:
        f.seek(offset)
        f.write(bytes((k * 37 + 11) % 256 for k in range(count)))
    expect('corrupt_page4', b, (1, 1, 1), 'pixel', ['channel 0'], 16, 'TIFF')


# --- the third-party files of Testing/Data -------------------------------------------------

def data_fixtures():
    # _blobs_3d_fiji_skeleton.tif: ImageJ 1.53c, big-endian, "unit=" empty: uncalibrated.
    a = tifffile.imread(os.path.join(DATA, '_blobs_3d_fiji_skeleton.tif'))  # Z Y X
    expect('data_blobs', a[np.newaxis, :, np.newaxis], (1, 1, 1), 'pixel', ['channel 0'], 8,
           'ImageJ hyperstack')
    for name in ('chessboard_GRAY_U16', 'chessboard_GRAY_U16B'):
        a = tifffile.imread(os.path.join(DATA, name + '.tif'))  # Y X
        expect('data_' + name, a[np.newaxis, np.newaxis, np.newaxis], (1, 1, 1), 'pixel',
               ['channel 0'], 16, 'TIFF')
    # multipage.tif: two uint8 pages, 72 dpi (ResolutionUnit inch): 25400/72 um, z = x.
    with tifffile.TiffFile(os.path.join(DATA, 'multipage.tif')) as t:
        a = t.asarray()  # Z Y X
        num, den = t.pages[0].tags['XResolution'].value
        assert t.pages[0].tags['ResolutionUnit'].value == 2
    dx = 25400.0 * den / num
    expect('data_multipage', a[np.newaxis, :, np.newaxis], (dx, dx, dx), 'um', ['channel 0'], 8,
           'TIFF')
    # multipage_rgb.tif: float64, planar RGB, two pages.
    with tifffile.TiffFile(os.path.join(DATA, 'multipage_rgb.tif')) as t:
        a = np.stack([p.asarray() for p in t.pages])  # Z C Y X (planar pages)
        assert t.pages[0].planarconfig == 2 and a.dtype == np.float64, (a.shape, a.dtype)
    expect('data_multipage_rgb', a[np.newaxis], (1, 1, 1), 'pixel', ['red', 'green', 'blue'],
           0, 'TIFF')


def main():
    global OUT, OIIOTOOL
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--out', required=True)
    parser.add_argument('--oiiotool', default='oiiotool')
    args = parser.parse_args()
    OUT, OIIOTOOL = args.out, args.oiiotool
    if os.path.isdir(OUT):
        shutil.rmtree(OUT)
    os.makedirs(OUT)
    imagej_fixtures()
    ome_fixtures()
    plain_fixtures()
    palette_fixtures()
    lsm_fixtures()
    time_and_metadata_fixtures()
    series_fixtures()
    bad_fixtures()
    data_fixtures()
    count = sum(1 for _, _, files in os.walk(OUT) for f in files if f.endswith(('.tif', '.lsm')))
    print(f'write_fixtures.py: {count} TIFF and LSM fixtures in {OUT}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
