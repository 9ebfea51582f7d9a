#!/usr/bin/env python3
"""The error of float pictures (confocal-render --float) against a reference picture.

    scripts/compare-float-pictures.py REFERENCE.tif PICTURE.tif [PICTURE.tif ...]

For each picture: the RMS of its difference to the reference relative to the reference's RMS,
and the largest difference relative to the reference's largest value (all channels), as the
tables of docs/hanning.md give them.
"""
import sys

import numpy as np
import tifffile


def main(argv):
    if len(argv) < 3:
        sys.exit(__doc__)
    reference = tifffile.imread(argv[1]).astype(np.float64)
    for name in argv[2:]:
        picture = tifffile.imread(name).astype(np.float64)
        if picture.shape != reference.shape:
            sys.exit(f"{name}: {picture.shape} pixels, the reference {reference.shape}")
        difference = picture - reference
        rms = np.sqrt((difference ** 2).mean() / (reference ** 2).mean())
        largest = np.abs(difference).max() / np.abs(reference).max()
        print(f"{name}: RMS {100 * rms:.3f} %, largest {100 * largest:.2f} %")


if __name__ == "__main__":
    main(sys.argv)
