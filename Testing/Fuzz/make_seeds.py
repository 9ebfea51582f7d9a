#!/usr/bin/env python3
"""Seed corpora of the fuzz targets, from Testing/Data and the test fixtures.

    make_seeds.py --fixtures DIR --out DIR

Writes OUT/tiff/ (every TIFF and LSM file of Testing/Data and of the fixtures directory and its
subdirectories, as they are: palette stacks, Zeiss LSM files (by hand and by TiffWriter), and
the ImageJ-written palettes of imagej/ when write_imagej_fixtures.py wrote them) and
OUT/description/ (for every fixture with an ImageDescription: the configuration byte of
FuzzStackDescription.cxx that gives a TIFF of the same number of pages (at most 8), type and
byte order, then the description with its OME SizeX/SizeY made the target's 5 x 3; plus hand-written OME-XML and ImageJ descriptions that
exercise TiffData, DimensionOrder, units and IJMetadata).
"""
import argparse
import hashlib
import logging
import os
import re
import struct
import sys

import tifffile

HERE = os.path.dirname(os.path.abspath(__file__))
DATA = os.path.join(HERE, '..', 'Data')
TIFF_MAX_LEN = 65536  # scripts/fuzz.sh's -max_len of the tiff target


def config(pages, kind, big_endian=False, ijmetadata=False, resolution=False):
    """The first byte of a FuzzStackDescription input (see its header comment)."""
    return bytes([(min(max(pages, 1), 8) - 1) | (kind << 3) | (0x20 if big_endian else 0) |
                  (0x40 if ijmetadata else 0) | (0x80 if resolution else 0)])


def ome(order='XYZCT', z=2, c=1, t=1, extra='', pixels_extra=''):
    return (f'<?xml version="1.0" encoding="UTF-8"?><OME xmlns="http://www.openmicroscopy.org/'
            f'Schemas/OME/2016-06"><Image ID="Image:0" Name="seed"><Pixels ID="Pixels:0" '
            f'DimensionOrder="{order}" Type="uint8" SizeX="5" SizeY="3" SizeZ="{z}" SizeC="{c}" '
            f'SizeT="{t}" PhysicalSizeX="0.5" PhysicalSizeXUnit="&#181;m" PhysicalSizeY="0.5" '
            f'PhysicalSizeZ="200" PhysicalSizeZUnit="nm"{pixels_extra}>{extra}</Pixels></Image>'
            f'</OME>')


def ijmetadata(labels, ranges):
    """IJMetadata (tag 50839) and its byte counts (50838), little-endian, as tifffile writes."""
    header = b'IJIJ'[::-1]  # 'JIJI': little-endian
    entries, blocks = [], []
    if labels:
        entries.append((b'labl'[::-1], len(labels)))
        blocks += [label.encode('utf-16-le') for label in labels]
    if ranges:
        entries.append((b'rang'[::-1], 1))
        blocks.append(struct.pack('<%dd' % len(ranges), *ranges))
    head = header + b''.join(code + struct.pack('<I', n) for code, n in entries)
    counts = [len(head)] + [len(b) for b in blocks]
    return counts, head + b''.join(blocks)


def description_input(text, cfg, counts=None, data=b''):
    raw = cfg + text.encode('utf-8')
    if counts is not None:
        raw += b'\0' + bytes([len(counts)]) + b''.join(struct.pack('<H', c) for c in counts)
        raw += data
    return raw


def save(directory, content):
    os.makedirs(directory, exist_ok=True)
    name = hashlib.sha1(content).hexdigest()
    with open(os.path.join(directory, name), 'wb') as f:
        f.write(content)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--fixtures', required=True)
    parser.add_argument('--out', required=True)
    args = parser.parse_args()
    logging.getLogger('tifffile').setLevel(logging.CRITICAL)  # (the bad fixtures' complaints)
    tiffs = []
    for d in (DATA, args.fixtures):
        for root, _, files in os.walk(d):
            tiffs += [os.path.join(root, f) for f in sorted(files)
                      if f.endswith(('.tif', '.tiff', '.lsm'))]
    kinds = {('uint8', 1): 0, ('uint16', 1): 1, ('float32', 1): 2, ('uint8', 3): 3}
    for path in tiffs:
        with open(path, 'rb') as f:
            save(os.path.join(args.out, 'tiff'), f.read())
        try:
            with tifffile.TiffFile(path) as t:
                page = t.pages[0]
                text = page.description
                kind = kinds.get((page.dtype.name if page.dtype else '', page.samplesperpixel), 0)
                pages = len(t.pages)
                big = t.byteorder == '>'
        except Exception:  # the bad fixtures
            continue
        if text:
            # The target's pages are 5 x 3: OME-XML that says otherwise would only ever fail.
            text = re.sub(r'SizeX="\d+"', 'SizeX="5"', re.sub(r'SizeY="\d+"', 'SizeY="3"', text))
            save(os.path.join(args.out, 'description'),
                 description_input(text, config(pages, kind, big, resolution=True)))
    # Hand-written descriptions: TiffData, orders, channels, units, several images, IJMetadata.
    seeds = [
        (ome(), config(2, 0)),
        (ome('XYCZT', z=2, c=2), config(4, 1)),
        (ome('XYTCZ', z=1, c=1, t=3), config(3, 2, big_endian=True)),
        (ome('XYZCT', z=1, c=3, pixels_extra=' Interleaved="false"',
             extra='<Channel ID="Channel:0:0" SamplesPerPixel="3" Name="rgb"/>'), config(1, 3)),
        (ome('XYZCT', z=4, extra=''.join(
            f'<TiffData IFD="{3 - k}" FirstZ="{k}" PlaneCount="1"/>' for k in range(4))),
         config(4, 0)),
        (ome('XYZCT', z=2, extra='<TiffData><UUID FileName="other.ome.tif">urn:uuid:1</UUID>'
             '</TiffData>'), config(2, 0)),
        (ome('XYZTC', z=2, c=2, extra='<Channel ID="Channel:0:0" Name="DAPI"/><Channel '
             'ID="Channel:0:1" Name="GFP"/><!-- a comment --><![CDATA[<x>]]>'), config(4, 1)),
        (ome() + '<Image ID="Image:1"><Pixels SizeX="1" SizeY="1" DimensionOrder="XYZCT"/>'
         '</Image>', config(2, 0)),
        ('ImageJ=1.53t\nimages=4\nchannels=2\nslices=2\nhyperstack=true\nmode=composite\n'
         'unit=micron\nspacing=0.5\nloop=false\nmin=0.0\nmax=4095.0\n', config(4, 1, True)),
        ('ImageJ=1.53t\nimages=6\nslices=3\nframes=2\nunit=\\u00B5m\nyunit=nm\nzunit=mm\n'
         'spacing=0.002\n', config(6, 0, resolution=True)),
        ('ImageJ=1.11a\nimages=2\nslices=2\nunit=pixel\n', config(2, 2)),
    ]
    for text, cfg in seeds:
        save(os.path.join(args.out, 'description'), description_input(text, cfg))
    counts, data = ijmetadata(['DAPI', 'GFP'], [0.0, 4095.0, 0.0, 255.0])
    save(os.path.join(args.out, 'description'), description_input(
        'ImageJ=1.53t\nimages=4\nchannels=2\nslices=2\nhyperstack=true\n',
        config(4, 1, ijmetadata=True), counts, data))
    counts, data = ijmetadata(['a', 'b', 'c', 'd'], [])
    save(os.path.join(args.out, 'description'), description_input(
        'ImageJ=1.53t\nimages=4\nchannels=2\nslices=2\n', config(4, 0, ijmetadata=True),
        counts, data))
    for target in ('tiff', 'description'):
        n = len(os.listdir(os.path.join(args.out, target)))
        print(f'make_seeds.py: {n} seeds in {os.path.join(args.out, target)}')
    # What the file seeds hold, and which ones scripts/fuzz.sh's -max_len cuts short.
    names = [os.path.relpath(p, args.fixtures) if p.startswith(args.fixtures) else
             os.path.basename(p) for p in tiffs]
    kinds = {'palette (tifffile)': [n for n in names if n.startswith(('pal_', 'bad_palette'))],
             'LSM': [n for n in names if n.endswith('.lsm')],
             'ImageJ-written palettes': [n for n in names if n.startswith('imagej' + os.sep)]}
    print('make_seeds.py: file seeds: ' + ', '.join(f'{len(v)} {k}' for k, v in kinds.items()))
    long = [n for n, p in zip(names, tiffs) if os.path.getsize(p) > TIFF_MAX_LEN]
    if long:
        print(f'make_seeds.py: {len(long)} file seeds are longer than the -max_len '
              f'{TIFF_MAX_LEN} of scripts/fuzz.sh (libFuzzer reads their first '
              f'{TIFF_MAX_LEN} bytes): ' + ', '.join(long))
    return 0


if __name__ == '__main__':
    sys.exit(main())
