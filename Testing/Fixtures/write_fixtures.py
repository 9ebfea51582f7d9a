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


def expect(name, tczyx, spacing, unit, channels, bits, kind):
    """Writes NAME.raw and NAME.expect for an array with axes (T, Z, C, Y, X)."""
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
    assert np.array_equal(data, tczyx), name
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
    # Unsupported samples: 1-bit, palette, complex.
    tifffile.imwrite(path('bad_1bit.tif'), a[0] > 30000)
    tifffile.imwrite(path('bad_palette.tif'), (a[0] >> 8).astype(np.uint8),
                     photometric='palette', colormap=np.zeros((3, 256), np.uint16))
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
    series_fixtures()
    bad_fixtures()
    data_fixtures()
    count = sum(1 for _, _, files in os.walk(OUT) for f in files if f.endswith('.tif'))
    print(f'write_fixtures.py: {count} TIFF fixtures in {OUT}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
