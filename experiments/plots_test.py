"""Renders each plot from a small result file and checks the files."""

import json
import os
import struct
import sys
import tempfile
import unittest
import xml.etree.ElementTree as ET

import matplotlib.image

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import plots  # noqa: E402

TESTDATA = os.path.join(os.path.dirname(os.path.abspath(__file__)), "testdata")


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    assert head[:8] == b"\x89PNG\r\n\x1a\n", "%s is not a PNG" % path
    assert head[12:16] == b"IHDR"
    return struct.unpack(">II", head[16:24])


def distinct_colours(path):
    pixels = matplotlib.image.imread(path)
    flat = (pixels.reshape(-1, pixels.shape[-1]) * 255).round().astype("uint8")
    return len({tuple(p) for p in flat[:: max(1, len(flat) // 200000)]})


class PlotsTest(unittest.TestCase):
    def setUp(self):
        self.out = tempfile.mkdtemp(dir=os.environ.get("TEST_TMPDIR"))

    def check_files(self, stem, texts):
        png = os.path.join(self.out, stem + ".png")
        svg = os.path.join(self.out, stem + ".svg")
        width, height = png_size(png)
        self.assertGreater(width, 400)
        self.assertGreater(height, 300)
        # Not blank: lines, fills and text in many colours (a blank or
        # single-colour image has one or two).
        self.assertGreater(distinct_colours(png), 20)
        root = ET.parse(svg).getroot()
        self.assertTrue(root.tag.endswith("svg"), root.tag)
        svg_text = open(svg).read()
        for t in texts:
            self.assertIn(t, svg_text)

    def test_runtime_cdf(self):
        self.assertEqual(plots.main([os.path.join(TESTDATA, "planner_benchmark_small.json"),
                                     "--out_dir", self.out]), 0)
        self.check_files("runtime_cdf", ["composite_rrt_connect, cross-16 (N=3)",
                                         "pp_st_rrt, hetero-4+8 (N=2)", "vamrmp", "fcl"])

    def test_validation_table(self):
        self.assertEqual(plots.main([os.path.join(TESTDATA, "cage_validation_small.json"),
                                     "--out_dir", self.out]), 0)
        self.check_files("validation_table", ["cage-8-empty", "combined-rake early",
                                              "log10 speedup over FCL"])

    def test_dpi_scales_the_png(self):
        small = os.path.join(self.out, "small")
        self.assertEqual(plots.main([os.path.join(TESTDATA, "cage_validation_small.json"),
                                     "--out_dir", self.out]), 0)
        self.assertEqual(plots.main([os.path.join(TESTDATA, "cage_validation_small.json"),
                                     "--out_dir", small, "--dpi", "75"]), 0)
        w150, h150 = png_size(os.path.join(self.out, "validation_table.png"))
        w75, h75 = png_size(os.path.join(small, "validation_table.png"))
        self.assertAlmostEqual(w75 / w150, 0.5, delta=0.02)
        self.assertAlmostEqual(h75 / h150, 0.5, delta=0.02)
        self.assertEqual(plots.main([os.path.join(TESTDATA, "cage_validation_small.json"),
                                     "--out_dir", small, "--dpi", "0"]), 2)

    def test_cdf_steps_match_a_direct_count(self):
        times = [0.5, 0.01, 3.0, 0.2]
        xs, ys = plots.cdf_steps(times, 10)
        self.assertEqual(xs, sorted(times))
        for x, y in zip(xs, ys):
            self.assertAlmostEqual(y, sum(t <= x for t in times) / 10)
        self.assertEqual(plots.cdf_steps([], 3), ([], []))
        with self.assertRaises(plots.PlotError):
            plots.cdf_steps([1.0], 0)

    def test_the_cdf_uses_all_trials_as_denominator(self):
        data = json.load(open(os.path.join(TESTDATA, "planner_benchmark_small.json")))
        # pp_st_rrt on hetero-4+8 with fcl: 0 of 2 solved (its one solution
        # failed the check), so its curve stays at 0.
        runs = [t for t in data["trials"] if t["planner"] == "pp_st_rrt" and
                t["scenario"] == "hetero-4+8" and t["backend"] == "fcl"]
        self.assertEqual(len(runs), 2)
        xs, ys = plots.cdf_steps([t["wall_s"] for t in runs if t["solved"]], len(runs))
        self.assertEqual(ys, [])

    def test_errors_are_one_clear_line(self):
        bad = os.path.join(self.out, "bad.json")
        with open(bad, "w") as f:
            json.dump({"experiment": "something_else"}, f)
        self.assertEqual(plots.main([bad, "--out_dir", self.out]), 2)
        self.assertEqual(plots.main([os.path.join(self.out, "missing.json"),
                                     "--out_dir", self.out]), 2)
        # The output folder is checked before any input is read.
        blocker = os.path.join(self.out, "a_file")
        open(blocker, "w").close()
        self.assertEqual(plots.main([os.path.join(TESTDATA, "cage_validation_small.json"),
                                     "--out_dir", os.path.join(blocker, "sub")]), 2)
        self.assertEqual(plots.main([os.path.join(TESTDATA, "planner_benchmark_small.json"),
                                     "--out_dir", self.out, "--cdf_scenarios", "cage-16"]), 2)


if __name__ == "__main__":
    unittest.main()
