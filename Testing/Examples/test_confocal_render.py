"""End-to-end tests of confocal-render: exit codes, messages, and outputs checked against
independent computations (numpy on the volume tifffile reads back, tifffile's own metadata).

Run by CTest as: python3 test_confocal_render.py CONFOCAL_RENDER TEMP_DIR
"""
import json
import os
import subprocess
import sys
import unittest

import numpy as np
import PIL.Image
import tifffile

RENDER = None
TEMP = None


def run(*args, expect=0):
    result = subprocess.run([RENDER, *args], capture_output=True, text=True, timeout=300)
    if result.returncode != expect:
        raise AssertionError(
            f"confocal-render {' '.join(args)} exited {result.returncode}, expected {expect}\n"
            f"stdout: {result.stdout}\nstderr: {result.stderr}")
    return result


def temp(name):
    return os.path.join(TEMP, name)


class CommandLine(unittest.TestCase):
    def test_help_lists_every_option(self):
        out = run("--help").stdout
        for flag in ["--phantom", "--mode", "--axis", "--threshold", "--channel", "--colors",
                     "--window", "--info", "--write-volume", "--float", "--json", "--help"]:
            self.assertIn(flag, out)

    def test_usage_errors_exit_2_with_one_line(self):
        for args in (["--bogus"], ["--mode", "xip", "-o", temp("x.png")], ["--threads", "0"],
                     [], ["--axis"], ["--window", "1", "-o", temp("x.png")],
                     ["--view-angle", "0", "-o", temp("x.png")],
                     ["--view-angle", "180", "-o", temp("x.png")],
                     ["--step", "0", "-o", temp("x.png")], ["--size", "0x10", "-o", temp("x.png")],
                     ["--size", "100000x100000", "-o", temp("x.png")],
                     ["--elevation", "90", "-o", temp("x.png")],
                     ["--opacity", "10:2", "-o", temp("x.png")],
                     ["--light", "0,0,0", "-o", temp("x.png")],
                     ["--mode", "btf", "--axis", "z", "-o", temp("x.png")],
                     ["--range", "5,5", "-o", temp("x.png")]):
            result = run(*args, expect=2)
            self.assertTrue(result.stderr.startswith("confocal-render: "), result.stderr)

    def test_missing_file_exits_1_naming_it(self):
        result = run(temp("no-such-stack.tif"), "-o", temp("x.png"), expect=1)
        self.assertIn("no-such-stack.tif", result.stderr)
        self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)
        self.assertFalse(os.path.exists(temp("x.png")))

    def test_unwritable_output_leaves_nothing(self):
        target = temp("missing-dir/out.png")
        result = run("--phantom", "sphere", "-o", target, expect=1)
        self.assertIn("out.png", result.stderr)
        self.assertFalse(os.path.exists(target))
        self.assertFalse(os.path.isdir(temp("missing-dir")))


class VolumeRendering(unittest.TestCase):
    def test_parallel_mip_through_voxel_centres_equals_the_axis_projection(self):
        # Two independent code paths: the ray caster along -z with pixels on the voxel centres
        # (parallel projection, image size = slice size, view height = stack height) and the
        # column projection of Fig. 6.
        info = json.loads(run("--phantom", "euplotes-2x27", "--info").stdout)
        nx, ny, _ = info["dimensions"]
        dy = info["spacing"][1]
        # The default parallel scale depends on the picture's aspect ratio: probe at the size used.
        probe = json.loads(run("--phantom", "euplotes-2x27", "--projection", "parallel", "--json",
                               "--size", f"{nx}x{ny}", "-o", temp("probe.png")).stdout)
        zoom = probe["camera"]["parallel_scale"] / (ny * dy / 2)
        rendered = temp("dvr_parallel_mip.tif")
        report = json.loads(run("--phantom", "euplotes-2x27", "--projection", "parallel",
                                "--zoom", repr(zoom), "--size", f"{nx}x{ny}", "--mode", "mip",
                                "--range", "0,65535", "--float", "--json", "-o", rendered).stdout)
        self.assertAlmostEqual(report["camera"]["parallel_scale"], ny * dy / 2, places=6)
        projected = temp("axis_mip.tif")
        run("--phantom", "euplotes-2x27", "--axis", "z", "--mode", "mip", "--float", "-o", projected)
        ours = tifffile.imread(rendered).astype(np.float64) * 65535  # normalised by --range
        np.testing.assert_allclose(ours, tifffile.imread(projected), rtol=0, atol=1e-2)

    def test_compositing_modes_and_camera_inside(self):
        for args in (["--mode", "btf", "--threshold", "40"],
                     ["--mode", "ftb", "--shade", "--light", "1,1,1,0.5", "--phong", "0.2,0.2,0.4,0.4,10"],
                     ["--mode", "ftb", "--opacity", "30:0,255:0.2", "--traversal", "trilinear",
                      "--step", "0.5"],
                     ["--mode", "aip", "--traversal", "exact", "--azimuth", "40", "--elevation", "20"],
                     # a camera inside the stack, looking along +x (the paper's Fig. 18)
                     ["--mode", "btf", "--threshold", "40", "--camera-position", "60,100,20",
                      "--focal-point", "160,100,20", "--view-up", "0,0,1", "--view-angle", "40"]):
            out = temp("dvr_modes.tif")
            run(*args, "--size", "64x48", "--float", "-o", out)
            image = tifffile.imread(out)
            self.assertEqual(image.shape, (48, 64), args)
            self.assertTrue(np.isfinite(image).all(), args)
            self.assertGreater(image.max(), 0, args)

    def test_turntable_frames_are_the_views_at_their_azimuths(self):
        common = ["--mode", "mip", "--size", "96x64", "--window", "0,1", "--elevation", "20"]
        pattern = temp("turn_%02d.png")
        run(*common, "--turntable", "6", "-o", pattern)
        for k in range(6):
            single = temp("turn_single.png")
            run(*common, "--azimuth", repr(60.0 * k), "-o", single)
            frame = np.asarray(PIL.Image.open(pattern % k), dtype=np.int16)
            view = np.asarray(PIL.Image.open(single), dtype=np.int16)
            np.testing.assert_array_equal(frame, view, err_msg=f"frame {k}")
        gif = temp("turn.gif")
        run(*common, "--turntable", "6", "--fps", "10", "-o", gif)
        with PIL.Image.open(gif) as animation:
            self.assertEqual(animation.n_frames, 6)
            self.assertEqual(animation.info.get("loop"), 0)
            self.assertEqual(animation.info.get("duration"), 100)
            animation.seek(3)
            frame = np.asarray(animation.convert("RGB"), dtype=np.int16)
        # GIF quantises to a palette: frame 3 (composited by PIL) is close to the PNG frame.
        png = np.asarray(PIL.Image.open(pattern % 3).convert("RGB"), dtype=np.int16)
        self.assertLess(np.abs(frame - png).mean(), 2.0)
        for args in (["--turntable", "6", "--axis", "z", "-o", gif],
                     ["--turntable", "6", "-o", temp("turn.png")],
                     ["--turntable", "6", "-o", temp("turn_%s.png")]):
            run(*args, expect=2)

    def test_paper_presets_and_the_neighbourhood_filter(self):
        report = json.loads(run("--preset", "fig17", "--size", "48x40", "--json", "--float",
                                "--filter", "fast", "-o", temp("fig17.tif")).stdout)
        self.assertEqual(report["preset"], "fig17")
        self.assertEqual(report["mode"], "btf")
        hanning = dict(report["hanning"])
        self.assertGreater(hanning.pop("fast_error_bound"), 0.0)  # central projection
        self.assertGreater(hanning.pop("filtered_volume_bytes"), 0)
        self.assertEqual(hanning.pop("filter_work"),  # (weighed by auto only)
                         {"samples": 0, "voxels": 0})
        self.assertEqual(hanning, {"n": 3, "r_max": 3, "filter": "fast", "filter_used": "fast",
                                   "units": "physical", "filter_memory_limit_mib": 256,
                                   "filtered_bricks_freed": 0})
        self.assertEqual(report["camera"]["view_angle"], 15)
        # The camera inside (fig18): the fast path serves it too (exact bricks next to the eye).
        report = json.loads(run("--preset", "fig18", "--size", "12x10", "--json",
                                "--filter", "fast", "-o", temp("fig18.png")).stdout)
        self.assertEqual((report["hanning"]["filter"], report["hanning"]["filter_used"]),
                         ("fast", "fast"))
        self.assertGreater(report["hanning"]["filtered_volume_bytes"], 0)
        # The default, auto: at 12 x 10 the exact path costs less (its samples are few for the
        # voxels the fast path would filter), and the picture is exact's.
        auto = json.loads(run("--preset", "fig18", "--size", "12x10", "--json", "--float",
                              "-o", temp("fig18_auto.tif")).stdout)["hanning"]
        self.assertEqual((auto["filter"], auto["filter_used"]), ("auto", "exact"))
        work = auto["filter_work"]
        self.assertGreater(work["voxels"], 0)
        self.assertLess(work["samples"], 1.5 * work["voxels"])
        run("--preset", "fig18", "--size", "12x10", "--float", "--filter", "exact",
            "-o", temp("fig18_exact.tif"))
        np.testing.assert_array_equal(tifffile.imread(temp("fig18_auto.tif")),
                                      tifffile.imread(temp("fig18_exact.tif")))
        image = tifffile.imread(temp("fig17.tif"))
        self.assertEqual(image.shape, (40, 48, 2))
        self.assertTrue(np.isfinite(image).all())
        # Options after a preset change it.
        report = json.loads(run("--preset", "fig10-threshold20", "--threshold", "5", "--size",
                                "16x16", "--phantom", "sphere", "--json", "-o",
                                temp("fig10.png")).stdout)
        self.assertEqual((report["mode"], report["traversal"], report["threshold"]),
                         ("ftb", "exact", 5))
        # Fast and exact filtering agree in parallel projection (the fast path's construction
        # is exact there).
        common = ["--phantom", "euplotes-2x27", "--mode", "aip", "--projection", "parallel",
                  "--hanning", "2,1.5", "--size", "64x64", "--float"]
        run(*common, "--filter", "exact", "-o", temp("hanning_exact.tif"))
        run(*common, "--filter", "fast", "-o", temp("hanning_fast.tif"))
        exact = tifffile.imread(temp("hanning_exact.tif"))
        fast = tifffile.imread(temp("hanning_fast.tif"))
        np.testing.assert_allclose(fast, exact, rtol=1e-4, atol=1e-6)
        # A memory limit far below the filtered volume frees bricks and filters them again: the
        # same values, bit for bit.
        kept = {}
        for limit in ("0", "0.05"):
            report = json.loads(run(*common, "--filter", "fast", "--filter-memory", limit,
                                    "--json", "-o", temp("hanning_limited.tif")).stdout)
            kept[limit] = report["hanning"]["filtered_volume_bytes"]
            self.assertEqual(report["hanning"]["filtered_bricks_freed"] > 0, limit != "0")
        self.assertLess(kept["0.05"], kept["0"] - 2**20)  # (bricks and per-block bookkeeping)
        np.testing.assert_array_equal(tifffile.imread(temp("hanning_limited.tif")), fast)
        # The paper's "before" pictures: the intersection algorithm, no filter, no shading, 10
        # degrees, on the data of fig16 and fig17.
        for name, phantom, mode in (("fig11", "paramecium-56", "ftb"),
                                    ("fig12", "euplotes-2x27", "btf")):
            report = json.loads(run("--preset", name, "--size", "40x32", "--json", "--float",
                                    "-o", temp(name + ".tif")).stdout)
            self.assertEqual((report["preset"], report["mode"], report["traversal"]),
                             (name, mode, "exact"))
            self.assertNotIn("hanning", report)
            self.assertEqual(report["camera"]["view_angle"], 10)
            self.assertIn(phantom, report["input"])
            image = tifffile.imread(temp(name + ".tif"))
            self.assertEqual(image.shape[:2], (32, 40))
            self.assertTrue(np.isfinite(image).all())
            self.assertGreater(image.max(), 0)
        # The filter's units: physical by default, voxel on request; they differ on an
        # anisotropic stack (euplotes-2x27: 0.25 x 0.25 x 1.5 um) seen obliquely (along z the
        # distances across the line are in x and y only, where the two units are proportional).
        units = {}
        for flag in ("voxel", "physical", None):
            args = ["--hanning-units", flag] if flag else []
            report = json.loads(run(*common, *args, "--elevation", "40", "--json",
                                    "-o", temp(f"units_{flag}.tif")).stdout)
            self.assertEqual(report["hanning"]["units"], flag or "physical")
            units[flag] = tifffile.imread(temp(f"units_{flag}.tif"))
        np.testing.assert_array_equal(units["physical"], units[None])
        self.assertGreater(np.abs(units["voxel"] - units["physical"]).max(), 1e-3)
        for args in (["--preset", "fig99"], ["--hanning", "9"], ["--hanning", "2,-1"],
                     ["--filter", "slow"], ["--hanning-units", "metre"],
                     ["--filter-memory", "-1"], ["--filter-memory", "lots"]):
            run(*args, "-o", temp("x.png"), expect=2)

    def test_view_up_along_the_view_direction_is_an_error(self):
        result = run("--view-up", "0,0,1", "-o", temp("x.png"), expect=1)
        self.assertIn("view", result.stderr.lower())
        self.assertEqual(len(result.stderr.strip().splitlines()), 1, result.stderr)
        self.assertFalse(os.path.exists(temp("x.png")))

    def test_analytic_phantoms_are_clean_and_cells_noisy_unless_clean(self):
        # The sphere preset is 200 inside a radius, 0 outside, no noise: its MIP along z has
        # exactly those two values (confocal-render once added noise to it).
        out = temp("sphere_mip.tif")
        run("--phantom", "sphere", "--axis", "z", "--mode", "mip", "--float", "-o", out)
        self.assertEqual(sorted(set(np.unique(tifffile.imread(out)).tolist())), [0.0, 200.0])
        # The cell presets are noisy, and --clean gives the noise-free volume of the same cells.
        noisy, clean = temp("p18_noisy.tif"), temp("p18_clean.tif")
        run("--phantom", "paramecium-18", "--axis", "z", "--mode", "aip", "--float", "-o", noisy)
        run("--phantom", "paramecium-18", "--clean", "--axis", "z", "--mode", "aip", "--float",
            "-o", clean)
        a, b = tifffile.imread(noisy), tifffile.imread(clean)
        self.assertGreater(np.abs(a - b).max(), 1.0)
        self.assertLess(abs(float(a.mean()) - float(b.mean())), 0.05 * float(b.mean()))


class Outputs(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        # The euplotes phantom (two 16-bit channels) as an ImageJ hyperstack, read back by
        # tifffile: the oracle's copy of the volume.
        cls.volume_path = temp("cli_euplotes.tif")
        run("--phantom", "euplotes-2x27", "--write-volume", cls.volume_path, "--axis", "z",
            "--mode", "aip", "--float", "-o", temp("cli_euplotes_aip.tif"))
        with tifffile.TiffFile(cls.volume_path) as tif:
            cls.volume = tif.asarray()  # (Z, C, Y, X), top row first
            cls.imagej = tif.imagej_metadata

    def test_written_volume_is_an_imagej_hyperstack(self):
        self.assertEqual(self.volume.shape, (27, 2, 460, 450))
        self.assertEqual(self.volume.dtype, np.uint16)
        self.assertEqual(self.imagej["channels"], 2)
        self.assertEqual(self.imagej["slices"], 27)
        info = json.loads(run("--phantom", "euplotes-2x27", "--info").stdout)
        self.assertAlmostEqual(self.imagej["spacing"], info["spacing"][2], places=6)

    def test_projections_equal_numpy_on_the_written_volume(self):
        expected = {"aip": self.volume.mean(axis=0), "mip": self.volume.max(axis=0),
                    "sip": self.volume.astype(np.float64).sum(axis=0)}
        for mode, reference in expected.items():
            out = temp(f"cli_euplotes_{mode}.tif")
            run("--phantom", "euplotes-2x27", "--axis", "z", "--mode", mode, "--float", "-o", out)
            ours = tifffile.imread(out)  # (Y, X, C) float32
            self.assertEqual(ours.shape, (460, 450, 2))
            np.testing.assert_allclose(np.moveaxis(ours, -1, 0), reference, rtol=1e-6,
                                       err_msg=mode)

    def test_projection_along_x_and_a_slab(self):
        out = temp("cli_euplotes_x.tif")
        run("--phantom", "euplotes-2x27", "--mode", "mip", "--axis", "x", "--float",
            "--channel", "1", "-o", out)
        ours = tifffile.imread(out)  # (Z, Y) rows = z going up, i.e. last slice first
        reference = self.volume[:, 1].max(axis=2)  # (Z, Y), Y top row first
        # The picture's rows run along z, top row = highest z; columns along y upwards, i.e.
        # the file's rows bottom-up.
        np.testing.assert_array_equal(ours, reference[::-1, ::-1])
        out = temp("cli_euplotes_slab.tif")
        run("--phantom", "euplotes-2x27", "--axis", "z", "--mode", "sip", "--slab", "3,7",
            "--float", "-o", out)
        np.testing.assert_allclose(np.moveaxis(tifffile.imread(out), -1, 0),
                                   self.volume[3:8].astype(np.float64).sum(axis=0), rtol=1e-6)

    def test_png_and_json(self):
        out = temp("cli_paramecium.png")
        result = run("--axis", "z", "--mode", "mip", "--colors", "green", "--json", "-o", out)
        report = json.loads(result.stdout)
        self.assertEqual(report["mode"], "mip")
        self.assertIn("project", report["timings_s"])
        with open(out, "rb") as png:
            self.assertEqual(png.read(8), b"\x89PNG\r\n\x1a\n")
        # oiiotool (a third-party reader) sees an 8-bit RGB image of the stack's size.
        info = subprocess.run(["oiiotool", "--info", "-v", out], capture_output=True,
                              text=True).stdout
        self.assertIn("490 x  490, 3 channel, uint8", info)

    def test_info_of_a_tifffile_hyperstack(self):
        path = temp("cli_info.tif")
        data = np.arange(3 * 2 * 5 * 7, dtype=np.uint16).reshape(3, 2, 5, 7)
        tifffile.imwrite(path, data, imagej=True, resolution=(1 / 0.25, 1 / 0.25),
                         metadata={"spacing": 1.5, "unit": "um", "axes": "ZCYX"})
        info = json.loads(run(path, "--info").stdout)
        self.assertEqual(info["dimensions"], [7, 5, 3])
        np.testing.assert_allclose(info["spacing"], [0.25, 0.25, 1.5])
        self.assertEqual(info["unit"], "um")
        self.assertEqual(len(info["channels"]), 2)
        self.assertEqual(info["scalar_type"], "uint16")
        self.assertEqual(info["range"], [[float(data[:, 0].min()), float(data[:, 0].max())],
                                         [float(data[:, 1].min()), float(data[:, 1].max())]])

    def test_channel_selection_by_name_and_colour_count(self):
        info = json.loads(run("--phantom", "euplotes-2x27", "--info").stdout)
        name = info["channels"][0]
        run("--phantom", "euplotes-2x27", "--channel", name, "-o", temp("cli_nucleus.png"))
        result = run("--phantom", "euplotes-2x27", "--channel", "nope", "-o",
                     temp("cli_nope.png"), expect=2)
        self.assertIn("nope", result.stderr)
        run("--phantom", "euplotes-2x27", "--colors", "red", "-o", temp("cli_c.png"), expect=2)


if __name__ == "__main__":
    RENDER, TEMP = sys.argv[1], sys.argv[2]
    os.makedirs(TEMP, exist_ok=True)
    unittest.main(argv=[sys.argv[0], "-v"])
