#!/usr/bin/env python3
"""Writes palette (LUT) stacks with ImageJ itself, and what they must read as.

    python3 write_imagej_fixtures.py --out DIR --xvfb-run PATH --java PATH --ij-jar PATH

ImageJ 1.53t, headless under Xvfb, runs a macro that makes 8- and 16-bit stacks, gives them
lookup tables (run("Green"), "Fire", per-channel "Magenta"/"Cyan" of a composite, an inverted
grey LUT) and a calibration, and saves them with saveAs("Tiff"): ImageJ writes an 8-bit image
with a non-grey LUT as a palette TIFF, a 16-bit one as grey pages with a ColorMap, and a
composite's channel LUTs in its IJMetadata tag. Next to each file NAME.tif the oracle of
write_fixtures.py (NAME.raw, NAME.expect): the voxels as tifffile reads them (the stored
indices), the calibration the macro set, the channel colours computed from the LUTs tifffile
reads (the brightest entry, none for a grey LUT).
"""
import argparse
import os
import subprocess
import sys

import numpy as np
import tifffile

import write_fixtures as wf

MACRO = r'''
dir = getArgument();
micro = fromCharCode(181) + "m";
// An 8-bit stack with ImageJ's green LUT, calibrated in µm (ImageJ escapes the micro sign).
newImage("green8", "8-bit ramp", 20, 16, 5);
run("Add Specified Noise...", "stack standard=40");
run("Green");
setVoxelSize(0.0225, 0.0225, 0.125, micro);
saveAs("Tiff", dir + "/ij_green8.tif");
close();
// One 8-bit image with the Fire LUT (not monotonic in any channel).
newImage("fire8", "8-bit ramp", 20, 16, 1);
run("Add Specified Noise...", "standard=30");
run("Fire");
saveAs("Tiff", dir + "/ij_fire8.tif");
close();
// A 16-bit stack with the green LUT: grey pages with a ColorMap.
newImage("green16", "16-bit ramp", 20, 16, 3);
run("Add Specified Noise...", "stack standard=3000");
run("Green");
setVoxelSize(0.1, 0.1, 0.4, "micron");
saveAs("Tiff", dir + "/ij_green16.tif");
close();
// A composite of 2 channels x 3 slices, magenta and cyan.
newImage("composite8", "8-bit ramp", 20, 16, 6);
run("Add Specified Noise...", "stack standard=40");
run("Stack to Hyperstack...", "order=xyczt(default) channels=2 slices=3 frames=1 display=Composite");
Stack.setChannel(1);
run("Magenta");
Stack.setChannel(2);
run("Cyan");
saveAs("Tiff", dir + "/ij_composite8.tif");
close();
// An inverted grey LUT: a palette, but grey (no colour).
newImage("inverted8", "8-bit ramp", 20, 16, 2);
run("Add Specified Noise...", "stack standard=40");
run("Grays");
run("Invert LUT");
saveAs("Tiff", dir + "/ij_inverted8.tif");
close();
'''


def oracle(name, spacing, unit, colours_from):
    """NAME.raw/.expect from tifffile's reading; colours from page 0's ColorMap ('colormap')
    or the IJMetadata LUTs ('luts'). A calibrated file's pixel size is 1/XResolution,
    1/YResolution of the rationals ImageJ stored (`spacing` the macro set, to 1e-6), the z step
    its spacing=."""
    with tifffile.TiffFile(wf.path(name + '.tif')) as t:
        if unit == 'um':
            (xn, xd), (yn, yd) = (t.pages[0].tags[tag].value for tag in (282, 283))
            stored = (xd / xn, yd / yn, t.imagej_metadata['spacing'])
            assert np.allclose(stored, spacing, rtol=1e-6), (name, stored, spacing)
            spacing = stored
        series = t.series[0]
        data, axes = series.asarray(), series.axes
        if colours_from == 'luts':
            colours = [wf.palette_color(lut) for lut in t.imagej_metadata['LUTs']]
        else:
            colours = [wf.palette_color(t.pages[0].colormap)]
    for ax in 'TZCYX':
        if ax not in axes:
            data, axes = data[np.newaxis], ax + axes
    data = np.transpose(data, [axes.index(ax) for ax in 'TZCYX'])
    channels = [f'channel {c}' for c in range(data.shape[2])]
    wf.expect(name, data, spacing, unit, channels, data.dtype.itemsize * 8, 'ImageJ hyperstack',
              colors=colours)


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument('--out', required=True)
    parser.add_argument('--xvfb-run', required=True)
    parser.add_argument('--java', required=True)
    parser.add_argument('--ij-jar', required=True)
    args = parser.parse_args()
    os.makedirs(args.out, exist_ok=True)
    wf.OUT = args.out
    macro = os.path.join(args.out, 'write_palettes.ijm')
    with open(macro, 'w', encoding='utf-8') as f:
        f.write(MACRO)
    subprocess.run([args.xvfb_run, '-a', args.java, '-jar', args.ij_jar, '-batch', macro,
                    os.path.abspath(args.out)], check=True, timeout=300,
                   stdout=subprocess.DEVNULL)
    oracle('ij_green8', (0.0225, 0.0225, 0.125), 'um', 'colormap')
    oracle('ij_fire8', (1, 1, 1), 'pixel', 'colormap')
    oracle('ij_green16', (0.1, 0.1, 0.4), 'um', 'colormap')
    oracle('ij_composite8', (1, 1, 1), 'pixel', 'luts')
    oracle('ij_inverted8', (1, 1, 1), 'pixel', 'colormap')
    # What ImageJ wrote, as the reader's documentation says it does.
    with tifffile.TiffFile(wf.path('ij_green8.tif')) as t:
        assert t.pages[0].photometric == tifffile.PHOTOMETRIC.PALETTE
        assert '\\u00B5m' in t.pages[0].description, t.pages[0].description
    with tifffile.TiffFile(wf.path('ij_green16.tif')) as t:
        assert t.pages[0].photometric == tifffile.PHOTOMETRIC.MINISBLACK
        assert t.pages[0].colormap is not None
    print(f'write_imagej_fixtures.py: 5 ImageJ palette stacks in {args.out}')
    return 0


if __name__ == '__main__':
    sys.exit(main())
