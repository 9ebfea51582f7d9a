"""The stacks microscopes and ImageJ write, through confocal-render: --info (time points and
interval, channel colours, the range of channels without finite values), --colors auto (the
file's channel colours), side projections written with the physical aspect ratio, and bad input
(an LSM whose record disagrees with its pages, a short palette, a truncated thumbnail) refused
with a message naming the file and the problem. Every value is checked against tifffile's
reading of the fixture (write_fixtures.py) and numpy/PIL computations on it.

Run by CTest as: python3 test_reader_cli.py CONFOCAL_RENDER FIXTURES_DIR TEMP_DIR [imagej]
With "imagej", only the palette stacks ImageJ saved (write_imagej_fixtures.py, FIXTURES_DIR/
imagej); without, everything else.
"""
import json
import os
import subprocess
import sys
import unittest

import numpy as np
import PIL.Image
import tifffile

RENDER = FIXTURES = TEMP = None


def run(*args, expect=0):
    """Runs confocal-render; `expect`: its exit status, or None for any failure (not 0)."""
    result = subprocess.run([RENDER, *args], capture_output=True, text=True, timeout=120)
    if (result.returncode == 0) if expect is None else (result.returncode != expect):
        raise AssertionError(
            f"confocal-render {' '.join(args)} exited {result.returncode}, expected {expect}\n"
            f"stdout: {result.stdout}\nstderr: {result.stderr}")
    return result


def fixture(name):
    return os.path.join(FIXTURES, name)


def temp(name):
    return os.path.join(TEMP, name)


def tczyx(name):
    """The oracle's voxels (axes T Z C Y X, Y top row first) and its .expect lines."""
    meta, colors = {}, []
    with open(fixture(name + '.expect'), encoding='utf-8') as f:
        for line in f:
            key, _, value = line.rstrip('\n').partition(' ')
            if key == 'color':
                colors.append(None if value == 'none' else [float(v) for v in value.split()])
            else:
                meta.setdefault(key, value)
    shape = [int(n) for n in meta['shape'].split()]
    data = np.fromfile(fixture(name + '.raw'), dtype=np.dtype(meta['dtype']).newbyteorder('<'))
    return data.reshape(shape), meta, colors


def picture(path):
    return np.asarray(PIL.Image.open(path).convert('RGB'), dtype=np.float64)


def expected_mip(name, colours, window):
    """The z MIP of frame 0 in the given colours, windowed, as an 8-bit RGB picture."""
    data, _, _ = tczyx(name)
    mip = data[0].astype(np.float64).max(axis=0)  # (C, Y, X)
    values = np.clip((mip - window[0]) / (window[1] - window[0]), 0, 1)
    rgb = np.einsum('cyx,ck->yxk', values, np.asarray(colours, dtype=np.float64))
    return np.round(np.clip(rgb, 0, 1) * 255)


def assert_colours(test, got_colours, colours, name):
    """--info's colours against tifffile's (None: the channel has none)."""
    test.assertEqual(len(got_colours), len(colours), name)
    for got, want in zip(got_colours, colours):
        if want is None:
            test.assertIsNone(got, name)
        else:
            np.testing.assert_allclose(got, want, atol=1e-6, err_msg=name)


class Info(unittest.TestCase):
    def test_lsm_time_series(self):
        data, meta, _ = tczyx('lsm_time')
        for frame in (0, 2):
            info = json.loads(run(fixture('lsm_time.lsm'), '--info', '--frame',
                                  str(frame)).stdout)
            self.assertEqual(info['dimensions'], [12, 10, 2])
            np.testing.assert_allclose(info['spacing'], [0.1, 0.1, 0.5], rtol=1e-9)
            self.assertEqual(info['time_points'], 3)
            self.assertEqual(info['time_interval_s'], 2.5)
            self.assertEqual(info['significant_bits'], 12)
            self.assertEqual(info['range'], [[float(data[frame].min()), float(data[frame].max())]])

    def test_time_points_without_an_interval(self):
        info = json.loads(run(fixture('ij_hyperstack.tif'), '--info').stdout)
        self.assertEqual(info['time_points'], 2)
        self.assertNotIn('time_interval_s', info)

    def test_channels_without_finite_values_have_a_null_range(self):
        data, _, _ = tczyx('ij_nan')
        info = json.loads(run(fixture('ij_nan.tif'), '--info').stdout)
        finite = data[0, :, 0][np.isfinite(data[0, :, 0])]
        self.assertIsNone(info['range'][1])
        # (JSON numbers with 10 significant digits: the same float32)
        np.testing.assert_array_equal(np.float32(info['range'][0]),
                                      [finite.min(), finite.max()])

    def test_single_page_rgb_composite_reads_without_a_warning(self):
        result = run(fixture('ij_rgb48_composite.tif'), '--info')
        self.assertEqual(result.stderr, '')
        info = json.loads(result.stdout)
        self.assertEqual(info['channels'], ['red', 'green', 'blue'])
        np.testing.assert_allclose(info['spacing'], [0.25, 0.25, 1.0])

    def test_channel_colours_of_palette_lsm_and_ome_files(self):
        for name, suffix in (('pal_green16', '.tif'), ('lsm_2ch', '.lsm'),
                             ('ome_colors.ome', '.tif'), ('pal_grey_ij', '.tif')):
            _, _, colors = tczyx(name)
            info = json.loads(run(fixture(name + suffix), '--info').stdout)
            assert_colours(self, info['colors'], colors, name)


class Colours(unittest.TestCase):
    def expected_mip(self, name, colours, window):
        return expected_mip(name, colours, window)

    def test_auto_uses_the_files_colours(self):
        for name, suffix in (('lsm_2ch', '.lsm'), ('pal_green16', '.tif')):
            _, meta, colors = tczyx(name)
            top = 255 if meta['dtype'] == 'uint8' else 65535
            for flag in ([], ['--colors', 'auto']):  # auto is the default
                out = temp(f'auto_{name}{len(flag)}.png')
                run(fixture(name + suffix), '--axis', 'z', '--mode', 'mip', '--window',
                    f'0,{top}', *flag, '-o', out)
                np.testing.assert_allclose(picture(out), self.expected_mip(name, colors,
                                                                           (0, top)),
                                           atol=1, err_msg=name)

    def test_channels_without_a_colour_fall_back_to_the_defaults(self):
        # mCherry red and GFP green from OME Color; DIC has none: the third default, blue.
        out = temp('auto_ome_colors.png')
        run(fixture('ome_colors.ome.tif'), '--axis', 'z', '--mode', 'mip', '--window', '0,255',
            '-o', out)
        expected = self.expected_mip('ome_colors.ome', [(1, 0, 0), (0, 1, 0), (0, 0, 1)],
                                     (0, 255))
        np.testing.assert_allclose(picture(out), expected, atol=1)

    def test_named_colours_replace_the_files(self):
        out = temp('named_lsm.png')
        run(fixture('lsm_2ch.lsm'), '--axis', 'z', '--mode', 'mip', '--window', '0,255',
            '--colors', 'red,auto', '-o', out)
        expected = self.expected_mip('lsm_2ch', [(1, 0, 0), (1, 0, 1)], (0, 255))
        np.testing.assert_allclose(picture(out), expected, atol=1)


class BadInput(unittest.TestCase):
    """Refused: a nonzero exit, "confocal-render: <file>: <problem>" on stderr, nothing on
    stdout, no picture written (the messages of the C++ reader tests)."""
    CASES = (
        ('bad_lsm_slices.lsm', 'its CZ_LSMINFO record (tag 34412) describes 5 x 1 images '
         '(DimensionZ x DimensionTime) but the file has 4 full-resolution pages'),
        ('bad_lsm_size.lsm',
         'its CZ_LSMINFO record (tag 34412) says the images are 11x12, page 0 is 10x12'),
        ('bad_lsm_channels.lsm', 'its CZ_LSMINFO record (tag 34412) says DimensionChannels=3 '
         'but page 0 has 2 samples per pixel'),
        ('bad_lsm_thumbnail.lsm', "'s pixel data (a thumbnail) ends at byte"),
        ('bad_palette_short.tif',
         'page 0: its palette (ColorMap) has 16 entries, but 8-bit samples need 256'),
    )

    def test_info_and_render_refuse_with_the_file_and_the_problem(self):
        for name, problem in self.CASES:
            path = fixture(name)
            out = temp('bad_' + name + '.png')
            if os.path.exists(out):
                os.remove(out)
            for args in (['--info'], ['--axis', 'z', '--mode', 'mip', '-o', out]):
                result = run(path, *args, expect=None)
                self.assertIn(f'confocal-render: {path}: ', result.stderr, (name, args))
                self.assertIn(problem, result.stderr, (name, args))
                self.assertEqual(result.stdout, '', (name, args))
            self.assertFalse(os.path.exists(out), name)


class ImageJPalettes(unittest.TestCase):
    """Palette stacks ImageJ 1.53t saved (write_imagej_fixtures.py), against tifffile's reading:
    --info's colours (the LUTs' brightest entries; none for the inverted grey), spacing, range,
    and --colors auto pictures."""
    NAMES = ('ij_green8', 'ij_fire8', 'ij_green16', 'ij_composite8', 'ij_inverted8')

    def test_info(self):
        for name in self.NAMES:
            data, meta, colors = tczyx('imagej/' + name)
            info = json.loads(run(fixture(f'imagej/{name}.tif'), '--info').stdout)
            self.assertEqual(info['dimensions'], [data.shape[4], data.shape[3], data.shape[1]])
            np.testing.assert_allclose(info['spacing'],
                                       [float(v) for v in meta['spacing'].split()], rtol=1e-9)
            self.assertEqual(info['unit'], meta['unit'], name)
            self.assertEqual(info['range'], [[float(data[0, :, c].min()),
                                              float(data[0, :, c].max())]
                                             for c in range(data.shape[2])], name)
            assert_colours(self, info['colors'], colors, name)

    def test_auto_colours(self):
        for name in ('ij_composite8', 'ij_green8', 'ij_fire8'):
            _, _, colors = tczyx('imagej/' + name)
            out = temp(f'auto_{name}.png')
            run(fixture(f'imagej/{name}.tif'), '--axis', 'z', '--mode', 'mip', '--window',
                '0,255', '-o', out)
            expected = expected_mip('imagej/' + name, colors, (0, 255))
            np.testing.assert_allclose(picture(out), expected, atol=1, err_msg=name)


class SideProjections(unittest.TestCase):
    """pal_grey_ij: 16 x 12 pixels of 0.0225 um, 5 slices of 0.125 um."""

    def expected(self, axis, height):
        data, _, _ = tczyx('pal_grey_ij')
        volume = data[0, :, 0].astype(np.float32)  # (Z, Y, X), Y top row first
        if axis == 'y':
            plane = volume.max(axis=1)  # (Z, X)
        else:
            plane = volume.max(axis=2)[:, ::-1]  # (Z, Y) with columns along y upwards
        plane = np.ascontiguousarray(plane[::-1])  # the picture's top row is the last slice
        resized = np.asarray(PIL.Image.fromarray(plane, mode='F').resize(
            (plane.shape[1], height), PIL.Image.BILINEAR))
        grey = np.round(np.clip(resized / 255.0, 0, 1) * 255)
        return np.repeat(grey[:, :, np.newaxis], 3, axis=2)

    def test_rows_resampled_to_the_pixel_size(self):
        # 5 slices of 0.125 um are 0.625 um: 27.8, i.e. 28 rows of 0.0225 um.
        height = round(5 * 0.125 / 0.0225)
        for axis, width in (('y', 16), ('x', 12)):
            out = temp(f'side_{axis}.png')
            report = json.loads(run(fixture('pal_grey_ij.tif'), '--axis', axis, '--mode', 'mip',
                                    '--window', '0,255', '--json', '-o', out).stdout)
            got = picture(out)
            self.assertEqual(got.shape, (height, width, 3), axis)
            self.assertEqual(report['picture_size'], [width, height])
            np.testing.assert_allclose(got, self.expected(axis, height), atol=1, err_msg=axis)

    def test_raw_voxels_keeps_one_pixel_per_voxel(self):
        out = temp('side_raw.png')
        run(fixture('pal_grey_ij.tif'), '--axis', 'y', '--mode', 'mip', '--window', '0,255',
            '--raw-voxels', '-o', out)
        np.testing.assert_allclose(picture(out), self.expected('y', 5), atol=1)

    def test_float_output_and_z_projections_are_not_resampled(self):
        out = temp('side_float.tif')
        run(fixture('pal_grey_ij.tif'), '--axis', 'y', '--mode', 'mip', '--float', '-o', out)
        self.assertEqual(tifffile.imread(out).shape, (5, 16))
        out = temp('top.png')
        run(fixture('pal_grey_ij.tif'), '--axis', 'z', '--mode', 'mip', '-o', out)
        self.assertEqual(picture(out).shape, (12, 16, 3))

    def test_help_says_so(self):
        text = run('--help').stdout
        self.assertIn('--raw-voxels', text)
        self.assertIn('aspect', text)


if __name__ == '__main__':
    RENDER, FIXTURES, TEMP = sys.argv[1], sys.argv[2], sys.argv[3]
    imagej = sys.argv[4:] == ['imagej']
    os.makedirs(TEMP, exist_ok=True)
    loader = unittest.defaultTestLoader
    classes = [ImageJPalettes] if imagej else [Info, Colours, BadInput, SideProjections]
    suite = unittest.TestSuite(loader.loadTestsFromTestCase(c) for c in classes)
    result = unittest.TextTestRunner(verbosity=2).run(suite)
    sys.exit(0 if result.wasSuccessful() else 1)
