"""End-to-end tests of confocal-compare (surface fitting vs DVR), under xvfb-run.

Oracles: scikit-image's threshold_otsu on the same voxels (read back with tifffile); the closed
form of the sphere preset's Marching Cubes vertices (one per voxel edge that crosses the
iso-value, at the interpolated point) and their distance to the sphere; a pinhole projection of
a known point with the camera the program reports, which both the OpenGL surface and the ray
caster must put in the same place. Plus the outputs' structure and the exit codes.

Run by CTest as: xvfb-run -a python3 test_confocal_compare.py CONFOCAL_COMPARE CONFOCAL_RENDER TMP
[TEST ...] (unittest names, e.g. Otsu or ExitCodes.test_help_and_version; default all).
"""
import json
import os
import subprocess
import sys
import unittest

import numpy as np
import tifffile
from PIL import Image
from skimage.filters import threshold_otsu

COMPARE = RENDER = TEMP = None


def temp(name):
    return os.path.join(TEMP, name)


def run(*args, expect=0, env=None):
    result = subprocess.run([COMPARE, *args], capture_output=True, text=True, timeout=300,
                            env=env)
    if result.returncode != expect:
        raise AssertionError(
            f"confocal-compare {' '.join(args)} exited {result.returncode}, expected {expect}\n"
            f"stdout: {result.stdout}\nstderr: {result.stderr}")
    return result


def report(*args):
    """Runs the program with a JSON report and returns it."""
    out = temp("report.json")
    run(*args, "--json", out, "--no-progress")
    with open(out, encoding="utf-8") as f:
        return json.load(f)


def png(path):
    return np.asarray(Image.open(path).convert("RGB")).astype(np.float64)


def write_stack(name, volume, spacing):
    """volume (z, c, y, x) or (z, y, x) as an ImageJ hyperstack with the given spacing."""
    path = temp(name)
    axes = "ZCYX" if volume.ndim == 4 else "ZYX"
    tifffile.imwrite(path, volume, imagej=True, resolution=(1 / spacing[0], 1 / spacing[1]),
                     metadata={"spacing": spacing[2], "unit": "um", "axes": axes})
    return path


class Otsu(unittest.TestCase):
    def test_phantom_against_skimage(self):
        stack = temp("paramecium.tif")
        subprocess.run([RENDER, "--phantom", "paramecium-18", "--write-volume", stack, "--axis",
                        "z", "-o", temp("paramecium-mip.png"), "--no-progress"], check=True)
        voxels = tifffile.imread(stack)
        r = report("--phantom", "paramecium-18", "--size", "96x96", "-o", temp("p.png"))
        self.assertEqual(r["surface"]["otsu"], float(threshold_otsu(voxels)))
        # The iso-value separates Otsu's classes: halfway to the next value present.
        above = voxels[voxels > r["surface"]["otsu"]].min()
        self.assertEqual(r["surface"]["iso"], (r["surface"]["otsu"] + above) / 2)
        self.assertEqual(r["surface"]["iso_source"], "otsu")

    def test_uint16_channel_against_skimage(self):
        rng = np.random.default_rng(3)
        volume = rng.normal(300, 60, size=(6, 2, 30, 40))
        volume[:, 1, 8:20, 10:30] += rng.normal(2000, 300, size=(6, 12, 20))
        volume = np.clip(volume, 0, 4095).astype(np.uint16)
        path = write_stack("otsu16.tif", volume, (0.5, 0.5, 1.0))
        r = report(path, "--channel", "1", "--size", "96x96", "-o", temp("o16.png"))
        self.assertEqual(r["surface"]["otsu"], float(threshold_otsu(volume[:, 1])))
        r = report(path, "--channel", "0", "--size", "96x96", "-o", temp("o16.png"))
        self.assertEqual(r["surface"]["otsu"], float(threshold_otsu(volume[:, 0])))

    def test_float_against_skimage(self):
        rng = np.random.default_rng(5)
        volume = np.concatenate([rng.normal(0.2, 0.05, 3000), rng.normal(0.7, 0.1, 1800)])
        volume = rng.permutation(volume).reshape(12, 20, 20).astype(np.float32)
        path = write_stack("otsu32.tif", volume, (1.0, 1.0, 1.0))
        r = report(path, "--size", "96x96", "-o", temp("o32.png"))
        self.assertAlmostEqual(r["surface"]["otsu"], float(threshold_otsu(volume)), places=6)

    def test_user_iso_and_threshold(self):
        r = report("--phantom", "sphere", "--iso", "50", "--threshold", "20", "--size", "96x96",
                   "-o", temp("u.png"))
        self.assertEqual(r["surface"]["iso"], 50)
        self.assertEqual(r["surface"]["iso_source"], "user")
        self.assertEqual(r["dvr"]["threshold"], 20)


class SphereClosedForm(unittest.TestCase):
    def test_surface_distance_and_vertex_count(self):
        r = report("--phantom", "sphere", "--size", "96x96", "-o", temp("sphere.png"))
        iso = r["surface"]["iso"]
        self.assertEqual(iso, 100.0)  # Otsu's t = 0 (the background), next value 200
        i = np.arange(64) - 31.5
        f = np.where(i[:, None, None] ** 2 + i[None, :, None] ** 2 + i[None, None, :] ** 2
                     <= 576, 200.0, 0.0)  # (x, y, z): symmetric, the order does not matter
        vertices = []
        for axis in range(3):
            a = np.moveaxis(f, axis, 0)
            f0, f1 = a[:-1], a[1:]
            crossing = (f0 >= iso) != (f1 >= iso)
            k, j, m = np.nonzero(crossing)
            t = (iso - f0[crossing]) / (f1[crossing] - f0[crossing])
            moved = np.stack([k + t, j.astype(float), m.astype(float)], axis=1)
            p = np.empty_like(moved)  # back to the order of f's axes
            p[:, [axis] + [b for b in range(3) if b != axis]] = moved
            vertices.append(p)
        v = np.concatenate(vertices)
        d = np.abs(np.linalg.norm(v - 31.5, axis=1) - 24.0)
        truth = r["ground_truth"]["surface_distance_um"]
        self.assertEqual(r["surface"]["points"], len(v))
        self.assertEqual(truth["points"], len(v))
        self.assertAlmostEqual(truth["mean"], d.mean(), delta=1e-9)
        self.assertAlmostEqual(truth["max"], d.max(), delta=1e-9)
        self.assertAlmostEqual(truth["rms"], np.sqrt((d ** 2).mean()), delta=1e-9)
        self.assertIsNone(r["ground_truth"]["dvr_psnr_db"])  # a noise-free preset

    def test_smoothing_moves_points_and_keeps_the_count(self):
        plain = report("--phantom", "sphere", "--size", "96x96", "-o", temp("s0.png"))
        smooth = report("--phantom", "sphere", "--size", "96x96", "--smooth", "20", "-o",
                        temp("s20.png"))
        self.assertEqual(smooth["surface"]["triangles"], plain["surface"]["triangles"])
        self.assertEqual(smooth["surface"]["smoothing_iterations"], 20)
        # Windowed sinc smoothing takes the staircase of a voxelised sphere closer to the sphere.
        self.assertLess(smooth["ground_truth"]["surface_distance_um"]["rms"],
                        plain["ground_truth"]["surface_distance_um"]["rms"])


class Hanning(unittest.TestCase):
    def test_filter_reported_and_closer_to_the_clean_volume(self):
        r = report("--phantom", "paramecium-18", "--size", "96x96", "--zoom", "1.8",
                   "--neighbourhood", "2", "--radius", "2.5", "-o", temp("hanning.png"))
        self.assertEqual(r["dvr"]["hanning"], {"neighbourhood": 2, "activity_radius": 2.5})
        truth = r["ground_truth"]
        # The paper's claim (§4): the filter removes noise, so the noisy stack's rendering comes
        # closer to the clean volume's.
        self.assertGreater(truth["dvr_psnr_db"], truth["dvr_psnr_unfiltered_db"] + 1.0, truth)


class SameCamera(unittest.TestCase):
    def test_known_point_lands_on_the_same_pixel_in_both(self):
        nx, ny, nz, spacing = 24, 20, 12, (0.5, 0.5, 1.0)
        volume = np.zeros((nz, ny, nx), dtype=np.uint8)
        i0, j0, k0 = 10, 5, 4  # the 3 x 3 x 3 block's first voxel (VTK indices)
        volume[k0:k0 + 3, ny - 1 - (j0 + 2):ny - j0, i0:i0 + 3] = 255  # file rows are flipped
        path = write_stack("block.tif", volume, spacing)
        w, h = 160, 120
        r = report(path, "--iso", "127.5", "--mode", "mip", "--no-shade", "--size", f"{w}x{h}",
                   "--azimuth", "25", "--elevation", "-30", "--zoom", "1.5", "--panels",
                   temp("block"), "-o", temp("block.png"))
        camera = r["camera"]
        eye, focal = np.array(camera["position"]), np.array(camera["focal_point"])
        forward = (focal - eye) / np.linalg.norm(focal - eye)
        right = np.cross(forward, camera["view_up"])
        right /= np.linalg.norm(right)
        up = np.cross(right, forward)
        centre = np.array([(i0 + 1) * spacing[0], (j0 + 1) * spacing[1], (k0 + 1) * spacing[2]])
        d = centre - eye
        tan = np.tan(np.radians(camera["view_angle"]) / 2)
        x = (d @ right) / (d @ forward) / (tan * w / h)
        y = (d @ up) / (d @ forward) / tan
        expected = ((x + 1) * w / 2, (1 - y) * h / 2)  # (column, row from the top), continuous
        centroids = []
        for panel in ("surface", "dvr"):
            picture = png(temp(f"block-{panel}.png")).max(axis=2)
            rows, columns = np.nonzero(picture > 4)  # lit or not (ambient light)
            self.assertGreater(rows.size, 10, panel)
            centroid = (columns.mean() + 0.5, rows.mean() + 0.5)
            self.assertLess(abs(centroid[0] - expected[0]), 1.0, (panel, centroid, expected))
            self.assertLess(abs(centroid[1] - expected[1]), 1.0, (panel, centroid, expected))
            centroids.append(centroid)
        self.assertLess(np.hypot(*np.subtract(*centroids)), 0.75, centroids)  # SF vs DVR


class Outputs(unittest.TestCase):
    def test_documented_structure(self):
        w, h = 128, 96
        out, md, js = temp("structure.png"), temp("structure.md"), temp("structure.json")
        run("--phantom", "paramecium-18", "--size", f"{w}x{h}", "-o", out,
            "--markdown", md, "--json", js, "--panels", temp("structure"), "--no-progress")
        self.assertEqual(png(out).shape, (2 * h, 2 * w, 3))
        for panel in ("surface", "dvr", "aip", "mip"):
            self.assertEqual(png(temp(f"structure-{panel}.png")).shape, (h, w, 3), panel)
        with open(js, encoding="utf-8") as f:
            r = json.load(f)
        for key in ("input", "channel", "dimensions", "spacing_um", "volume_memory_bytes",
                    "surface", "dvr", "projections_time_s", "ground_truth", "camera", "light",
                    "panel_size", "output", "threads", "peak_rss_bytes", "timings_s"):
            self.assertIn(key, r)
        self.assertEqual(r["dimensions"], [490, 490, 18])
        self.assertEqual(r["channel"], 0)
        for key in ("iso", "otsu", "triangles", "points", "memory_bytes", "time_s"):
            self.assertIn(key, r["surface"])
        self.assertGreater(r["surface"]["triangles"], 1000)
        self.assertGreater(r["ground_truth"]["dvr_psnr_db"], 10)  # noisy vs clean, finite
        self.assertGreater(r["ground_truth"]["surface_distance_um"]["points"], 0)
        for key in ("marching_cubes", "smoothing", "first_frame", "frame"):
            self.assertGreaterEqual(r["surface"]["time_s"][key], 0)
        with open(md, encoding="utf-8") as f:
            lines = f.read().splitlines()
        self.assertTrue(lines[0].startswith("| phantom:paramecium-18, channel 0"), lines[0])
        self.assertEqual(lines[1], "| --- | --- | --- |")
        rows = [line for line in lines if line.startswith("| ")]
        self.assertEqual(len(rows), 6)
        self.assertTrue(all(line.count("|") == 4 for line in rows), rows)

    def test_surface_file(self):
        surface = temp("sphere.vtp")
        run("--phantom", "sphere", "--size", "64x64", "-o", temp("sphere-file.png"),
            "--write-surface", surface, "--no-progress")
        with open(surface, encoding="utf-8", errors="replace") as f:
            head = f.read(4000)
        self.assertIn('type="PolyData"', head)
        self.assertIn('Name="SignedDistance"', head)

    def test_markdown_to_stdout(self):
        result = run("--phantom", "sphere", "--size", "64x64", "-o", temp("stdout.png"),
                     "--markdown", "-", "--no-progress")
        self.assertIn("| size |", result.stdout)


class ExitCodes(unittest.TestCase):
    def test_help_and_version(self):
        self.assertIn("--iso", run("--help").stdout)
        self.assertTrue(run("--version").stdout.startswith("confocal-compare "))

    def test_usage_errors_exit_2(self):
        for args in (["--bogus"], [], ["-o", temp("x.jpg")], ["--size", "10x10", "-o", "x.png"],
                     ["--phantom", "nope", "-o", temp("x.png")],
                     ["--phantom", "sphere", "--channel", "3", "-o", temp("x.png")],
                     ["--light", "0,0,0", "-o", "x.png"]):
            result = run(*args, expect=2)
            self.assertTrue(result.stderr.startswith("confocal-compare: "), result.stderr)

    def test_missing_file_exits_1_naming_it(self):
        out = temp("missing.png")
        result = run(temp("no-such-stack.tif"), "-o", out, expect=1)
        self.assertIn("no-such-stack.tif", result.stderr)
        self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)
        self.assertFalse(os.path.exists(out))

    def test_no_display_exits_1(self):
        env = {k: v for k, v in os.environ.items() if k != "DISPLAY"}
        result = run("--phantom", "sphere", "-o", temp("nodisplay.png"), expect=1, env=env)
        self.assertIn("xvfb-run", result.stderr)

    def test_constant_channel_exits_1(self):
        path = write_stack("constant.tif", np.full((3, 8, 8), 7, dtype=np.uint8), (1, 1, 1))
        result = run(path, "-o", temp("constant.png"), expect=1)
        self.assertIn("constant", result.stderr)


if __name__ == "__main__":
    COMPARE, RENDER, TEMP = sys.argv[1], sys.argv[2], sys.argv[3]
    os.makedirs(TEMP, exist_ok=True)
    unittest.main(argv=sys.argv[:1] + sys.argv[4:], verbosity=2)
