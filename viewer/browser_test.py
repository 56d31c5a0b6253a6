"""The viewer's pages in a real browser: headless Chromium (Debian's
`chromium`, installed by tools/setup.sh) opens pages written by
vamrmp.save_html from file://, renders WebGL in software (SwiftShader), and
the test reads what the page shows (the screenshot) and says (the DOM text of
#status and #message).

Skipped, saying why, only when no chromium is installed.
"""

import colorsys
import os
import re
import shutil
import subprocess
import tempfile
import unittest
from xml.etree import ElementTree

import numpy as np
from PIL import Image

import vamrmp

WIDTH, HEIGHT = 1200, 800
CLEAR = (0xE9, 0xED, 0xF2)  # the 3D view's clear colour (not the page's #f4f5f7)
# The page's robot colours (viewer/solution_page.cc), as hues.
ROBOT_COLORS = ["#1f77b4", "#2ca02c", "#ff9f1c", "#9467bd"]
PANEL = (0, 0, 470, 230)   # the info panel, top left (x0, y0, x1, y1), generously
TIMELINE_HEIGHT = 52       # the bar at the bottom

CHROMIUM = shutil.which("chromium") or shutil.which("chromium-browser")


def hue(hex_color):
    r, g, b = (int(hex_color[k:k + 2], 16) / 255 for k in (1, 3, 5))
    return colorsys.rgb_to_hsv(r, g, b)[0]


def hue_saturation(pixels):
    """HSV hue and saturation in [0, 1) of N x 3 uint8 pixels (colorsys's formulas)."""
    p = pixels.astype(float) / 255
    r, g, b = p[:, 0], p[:, 1], p[:, 2]
    mx, mn = p.max(axis=1), p.min(axis=1)
    span = np.where(mx > mn, mx - mn, 1)
    h = np.where(mx == r, (g - b) / span, np.where(mx == g, 2 + (b - r) / span, 4 + (r - g) / span))
    h = np.where(mx > mn, (h / 6) % 1.0, 0)
    return h, np.where(mx > 0, (mx - mn) / np.maximum(mx, 1e-9), 0)


@unittest.skipIf(CHROMIUM is None,
                 "no chromium on PATH: install Debian's chromium (tools/setup.sh does) to run "
                 "the viewer's browser tests")
class BrowserTest(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.mkdtemp(dir=os.environ.get("TEST_TMPDIR"))
        cls.scenario = vamrmp.scenario("cage-4")
        cls.problem = cls.scenario.task(1)
        result = vamrmp.plan(cls.problem, planner="composite_rrt_connect", seed=1)
        assert result.solved, result.status
        cls.solution = result.paths
        cls.solution_page = vamrmp.save_html(
            os.path.join(cls.tmp, "solution.html"), cls.problem, cls.solution,
            title="cage-4 task 1, Composite RRT-C seed 1")
        # A straight start -> goal motion with a robot-robot conflict.
        cls.conflict = None
        for seed in range(2, 12):
            p = cls.scenario.task(seed)
            paths = p.team.discretise(p.start, p.goal)
            c = p.team.first_conflict(paths)
            if c is not None and c.t > 0:
                cls.conflict, cls.conflict_paths = c, paths
                break
        assert cls.conflict is not None, "no straight motion with a conflict among the tasks"
        cls.conflict_page = vamrmp.save_html(
            os.path.join(cls.tmp, "conflict.html"), cls.problem.team, cls.conflict_paths,
            title="a colliding motion")
        team = cls.problem.team
        cls.spheres = sum(len(team.fk(i, cls.solution[i][0])[1]) for i in range(len(team)))
        # Mesh parts: the <collision><mesh>es of the Panda's URDF, per Panda.
        urdf = ElementTree.parse(vamrmp.robot_data_path("panda/panda.urdf"))
        cls.mesh_parts = len(team) * len(urdf.findall("./link/collision/geometry/mesh"))
        assert cls.mesh_parts >= 4 * 9, cls.mesh_parts

    def chromium(self, page, fragment, *flags, screenshot=None):
        """Runs headless Chromium on file://page#fragment; returns the DOM it
        dumps (and writes the screenshot when asked). Chromium exits 0 even
        when the page fails, so callers check what it produced."""
        home = tempfile.mkdtemp(dir=self.tmp)
        args = [CHROMIUM, "--headless=new", "--no-sandbox", "--no-first-run",
                "--enable-unsafe-swiftshader", f"--user-data-dir={home}/profile",
                f"--window-size={WIDTH},{HEIGHT}", "--hide-scrollbars",
                "--virtual-time-budget=8000", *flags]
        args += [f"--screenshot={screenshot}"] if screenshot else ["--dump-dom"]
        args.append(f"file://{page}#{fragment}")
        env = dict(os.environ, HOME=home)  # chromium writes into $HOME
        out = subprocess.run(args, env=env, capture_output=True, text=True, timeout=120)
        if screenshot:
            self.assertTrue(os.path.isfile(screenshot),
                            f"no screenshot; chromium said:\n{out.stderr[-2000:]}")
        return out.stdout

    def status(self, dom):
        m = re.search(r'<p id="status"([^>]*)>([^<]*)</p>', dom)
        self.assertIsNotNone(m, f"no #status in the DOM:\n{dom[:2000]}")
        attributes = dict(re.findall(r'data-([a-z-]+)="([^"]*)"', m.group(1)))
        return attributes, m.group(2)

    def screenshot(self, page, fragment, *flags):
        path = os.path.join(self.tmp, f"shot-{len(os.listdir(self.tmp))}.png")
        self.chromium(page, fragment, *flags, screenshot=path)
        image = np.asarray(Image.open(path).convert("RGB"))
        self.assertEqual(image.shape, (HEIGHT, WIDTH, 3))
        return image

    def scene_pixels(self, image):
        """The pixels of the 3D view outside the panel and the timeline."""
        mask = np.ones(image.shape[:2], bool)
        x0, y0, x1, y1 = PANEL
        mask[y0:y1, x0:x1] = False
        mask[HEIGHT - TIMELINE_HEIGHT:, :] = False
        return image[mask]

    def test_the_status_reports_frame_robots_and_spheres(self):
        frames = len(self.solution[0])
        for fragment, frame in (("frame=57", 57), ("frame=0", 0), (f"frame={10 * frames}",
                                                                   frames - 1)):
            attributes, text = self.status(self.chromium(self.solution_page, fragment))
            self.assertEqual(attributes["frame"], str(frame), fragment)
            self.assertEqual(attributes["timestep"], str(frame))
            self.assertEqual(attributes["frames"], str(frames))
            self.assertEqual(attributes["robots"], "4")
            self.assertEqual(attributes["spheres"], str(self.spheres))
            self.assertEqual(attributes["meshes"], str(self.mesh_parts))
            self.assertEqual(attributes["webgl"], "1", "SwiftShader should provide WebGL")
            self.assertEqual(text, f"frame {frame} of {frames}, timestep {frame}, 4 robots, "
                                   f"{self.spheres} spheres, {self.mesh_parts} mesh parts")
        # #meshes=0 starts with the meshes hidden.
        attributes, text = self.status(self.chromium(self.solution_page, "frame=3&meshes=0"))
        self.assertEqual(attributes["meshes"], "0")
        self.assertEqual(text, f"frame 3 of {frames}, timestep 3, 4 robots, {self.spheres} spheres")

    def test_the_scene_is_drawn(self):
        # As it opens (meshes and translucent spheres), with the meshes alone and
        # with the spheres alone: each shows every robot.
        for fragment in ("frame=300", "frame=300&spheres=0", "frame=300&meshes=0"):
            with self.subTest(fragment):
                self.check_scene(fragment)
        # The meshes and the spheres draw different pictures.
        meshes = self.screenshot(self.solution_page, "frame=300&spheres=0")
        spheres = self.screenshot(self.solution_page, "frame=300&meshes=0")
        self.assertGreater(np.any(meshes != spheres, axis=2).mean(), 0.01)

    def check_scene(self, fragment):
        image = self.screenshot(self.solution_page, fragment)
        scene = self.scene_pixels(image)
        background = np.all(scene == CLEAR, axis=1).mean()
        self.assertLess(background, 0.97, "the view is (nearly) all background")
        self.assertGreater(background, 0.2, "no cleared 3D view: nothing was rendered")
        colours = len(np.unique(scene.reshape(-1, 3), axis=0))
        self.assertGreater(colours, 1000, "too few colours for a lit 3D scene")
        # Every robot's colour (any shade of its hue, saturated) is on screen.
        h, sat = hue_saturation(scene)
        for colour in ROBOT_COLORS:
            d = np.abs(h - hue(colour))
            near = (np.minimum(d, 1 - d) < 0.03) & (sat > 0.35)
            self.assertGreater(near.sum(), 300, f"robot colour {colour} is not on screen")
        # No conflict in a solution: nothing drawn in the conflict's red.
        self.assertEqual(self.red_pixels(image), 0)

    def red_pixels(self, image):
        scene = self.scene_pixels(image).astype(int)
        return int(np.sum((scene[:, 0] > 200) & (scene[:, 1] < 40) & (scene[:, 2] < 40)))

    def test_the_first_conflict_is_drawn_red_at_its_timestep(self):
        t = self.conflict.t
        attributes, text = self.status(self.chromium(self.conflict_page, f"frame={t}"))
        self.assertEqual(attributes["conflict-shown"], "1")
        self.assertIn("first conflict shown", text)
        self.assertGreater(self.red_pixels(self.screenshot(self.conflict_page, f"frame={t}")), 30)
        attributes, _ = self.status(self.chromium(self.conflict_page, f"frame={t - 1}"))
        self.assertEqual(attributes["conflict-shown"], "0")
        self.assertEqual(self.red_pixels(self.screenshot(self.conflict_page, f"frame={t - 1}")), 0)
        dom = self.chromium(self.conflict_page, "frame=0")
        self.assertIn(f"robots {self.conflict.robot_i} and {self.conflict.robot_j} at timestep "
                      f"{t}", dom)

    def test_without_webgl_the_page_says_so(self):
        dom = self.chromium(self.solution_page, "frame=12", "--disable-webgl", "--disable-3d-apis")
        m = re.search(r'<div id="message"( hidden="")?>([^<]*)</div>', dom)
        self.assertIsNotNone(m, dom[:2000])
        self.assertIsNone(m.group(1), "the message is hidden")
        self.assertIn("needs WebGL", m.group(2))
        attributes, text = self.status(dom)
        self.assertEqual(attributes["webgl"], "0")
        self.assertEqual(attributes["frame"], "12", "the timeline works without WebGL")
        self.assertIn("no WebGL", text)
        # Nothing drawn: no pixel of the 3D view's clear colour, few colours.
        scene = self.scene_pixels(self.screenshot(self.solution_page, "frame=12",
                                                  "--disable-webgl", "--disable-3d-apis"))
        self.assertEqual(np.all(scene == CLEAR, axis=1).sum(), 0)
        self.assertLess(len(np.unique(scene.reshape(-1, 3), axis=0)), 1000)
        # With WebGL the message stays hidden.
        dom = self.chromium(self.solution_page, "frame=12")
        self.assertRegex(dom, r'<div id="message" hidden="">')


if __name__ == "__main__":
    unittest.main()
