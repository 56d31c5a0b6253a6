"""Tests of the vamrmp Python module against independent references.

validate / validate_motion / first_conflict: the SIMD "vamrmp" backend against
the scalar "ss" backend (separate C++ code, same sphere model) on random
inputs, asserting that both answers occur. fk: a numpy re-implementation for
the point robots, the C++ scalar reference FK for the Panda. Bad inputs: each
raises with the C++ message.
"""

import inspect
import math
import os
import tempfile
import unittest

import numpy as np

import _vamrmp_testing
import vamrmp

RNG_SEED = 20261215


def uniform_config(rng, robot):
    lo, hi = robot.lower, robot.upper
    return (lo + (hi - lo) * rng.random(robot.dof, dtype=np.float32)).astype(np.float32)


def step_towards(rng, robot, q, max_step):
    """A configuration at most max_step from q (C-space), clipped to bounds."""
    d = rng.normal(size=robot.dof).astype(np.float32)
    d *= np.float32(max_step * rng.random() / max(np.linalg.norm(d), 1e-6))
    return np.clip(q + d, robot.lower, robot.upper).astype(np.float32)


def mixed_team():
    """A Panda, a mobile disc and a flying sphere among every obstacle type."""
    env = vamrmp.Environment()
    env.add_box([0.0, 0.6, 0.3], [0.2, 0.1, 0.3])
    c, s = math.cos(0.4), math.sin(0.4)
    env.add_box([-0.7, -0.5, 0.5], [0.1, 0.3, 0.05], rotation=[[c, -s, 0], [s, c, 0], [0, 0, 1]])
    env.add_cylinder([0.6, -0.6, 0.0], [0.6, -0.6, 1.2], 0.05)
    env.add_capsule([-0.5, 0.5, 0.8], [0.5, 0.5, 0.8], 0.04)
    env.add_sphere([0.3, 0.0, 1.1], 0.1)
    robots = [
        (vamrmp.panda(), vamrmp.Mount.floor([0.0, 0.0, 0.0], 0.3)),
        (vamrmp.mobile_sphere(0.2, [-1.0, -1.0], [1.0, 1.0]), vamrmp.Mount.floor([0.1, 0.2, 0.0])),
        (vamrmp.flying_sphere(0.1, [-1.0, -1.0, 0.0], [1.0, 1.0, 1.5]), vamrmp.Mount()),
    ]
    return vamrmp.Team(robots, env)


def random_motions(rng, team, count, max_step, anchors=()):
    """Straight-line composite motions: from uniform configurations or from
    given valid ones (anchors), to a nearby configuration."""
    robots = [team.robot(i) for i in range(len(team))]
    for k in range(count):
        if anchors and k % 2 == 0:
            a = [q.copy() for q in anchors[(k // 2) % len(anchors)]]
        else:
            a = [uniform_config(rng, r) for r in robots]
        b = [step_towards(rng, r, q, max_step) for r, q in zip(robots, a)]
        yield team.discretise(a, b)


class DifferentialTest(unittest.TestCase):
    """vamrmp (SIMD) and ss (scalar) must agree on every query."""

    def setUp(self):
        self.rng = np.random.default_rng(RNG_SEED)
        self.cage = vamrmp.scenario("cage-4")
        self.cage_anchors = [self.cage.task(seed).start for seed in range(1, 4)]

    def check_motions(self, team, anchors, count):
        answers = set()
        options = [
            dict(order=o, packing=p, check_environment=e, early_termination=t)
            for o in ("combined", "hierarchical")
            for p in ("rake", "linear")
            for e in (True, False)
            for t in (True, False)
        ]
        for k, paths in enumerate(random_motions(self.rng, team, count, 0.6, anchors)):
            opts = options[k % len(options)]
            ss = team.validate_motion(paths, backend="ss", **opts)
            simd = team.validate_motion(paths, backend="vamrmp", **opts)
            self.assertEqual(simd, ss, f"motion {k}, options {opts}")
            answers.add(ss)
            ffc_ss = team.first_conflict(paths, backend="ss")
            ffc_simd = team.first_conflict(paths, backend="vamrmp")
            self.assertEqual(ffc_simd, ffc_ss, f"motion {k}")
            answers.add(("ffc", ffc_ss is None))
        self.assertEqual(answers, {True, False, ("ffc", True), ("ffc", False)})

    def test_validate_motion_and_first_conflict_match_ss_in_the_cage(self):
        self.check_motions(self.cage.team, self.cage_anchors, 120)

    def test_validate_motion_and_first_conflict_match_ss_on_a_mixed_team(self):
        team = mixed_team()
        anchors = []
        rng = np.random.default_rng(7)
        while len(anchors) < 3:
            q = [uniform_config(rng, team.robot(i)) for i in range(len(team))]
            if team.validate(q, backend="ss"):
                anchors.append(q)
        self.check_motions(team, anchors, 120)

    def test_validate_and_state_valid_match_ss(self):
        for team in (self.cage.team, mixed_team()):
            composite, single = set(), set()
            for _ in range(200):
                q = [uniform_config(self.rng, team.robot(i)) for i in range(len(team))]
                ss = team.validate(q, backend="ss")
                self.assertEqual(team.validate(q), ss)
                composite.add(ss)
                for i, qi in enumerate(q):
                    ss_i = team.state_valid(i, qi, backend="ss")
                    self.assertEqual(team.state_valid(i, qi), ss_i)
                    single.add(ss_i)
            for start in self.cage_anchors if team is self.cage.team else []:
                self.assertTrue(team.validate(start))
                composite.add(True)
            self.assertEqual(single, {True, False})
            self.assertEqual(composite, {True, False})

    def test_effort_is_reported(self):
        paths = next(random_motions(self.rng, self.cage.team, 1, 0.5, self.cage_anchors))
        valid, executed, available = self.cage.team.validate_motion(
            paths, early_termination=False, return_effort=True)
        self.assertEqual(executed, available)
        # (timesteps) x (4 robot-environment + 6 robot-robot relations)
        self.assertEqual(available, len(paths[0]) * 10)


class FkTest(unittest.TestCase):
    def setUp(self):
        self.rng = np.random.default_rng(RNG_SEED + 1)

    def test_point_robots_match_numpy(self):
        team = mixed_team()
        for i, lift in ((1, lambda q: np.c_[q, np.zeros(len(q))]), (2, lambda q: q)):
            robot = team.robot(i)
            R, t = team.mount(i).pose
            q = np.stack([uniform_config(self.rng, robot) for _ in range(21)])
            centers, radii = team.fk(i, q)
            expected = lift(q.astype(np.float64)) @ R.T.astype(np.float64) + t
            self.assertEqual(centers.shape, (21, 1, 3))
            np.testing.assert_allclose(centers[:, 0, :], expected, rtol=0, atol=1e-6)
            np.testing.assert_array_equal(radii, robot.radii)
            one, _ = team.fk(i, q[5])
            np.testing.assert_array_equal(one, centers[5])

    def test_panda_matches_the_scalar_reference(self):
        # At the identity mount the batched FK and the scalar reference give
        # the same bits; at another mount, the same up to the rounding of the
        # world transform (done here in float64).
        identity = vamrmp.Team([(vamrmp.panda(), vamrmp.Mount())])
        team = mixed_team()
        R, t = team.mount(0).pose
        robot = team.robot(0)
        q = np.stack([uniform_config(self.rng, robot) for _ in range(19)])  # not a multiple of 8
        base, radii = identity.fk(0, q)
        world, _ = team.fk(0, q)
        self.assertEqual(base.shape, (19, robot.num_spheres, 3))
        self.assertEqual(radii.shape, (robot.num_spheres,))
        for k in range(len(q)):
            ref = _vamrmp_testing.panda_spheres_scalar(q[k])
            np.testing.assert_array_equal(base[k], ref)
            np.testing.assert_allclose(world[k], ref.astype(np.float64) @ R.T + t, rtol=0, atol=2e-6)
        # Different configurations give different spheres (no constant answer).
        self.assertGreater(np.abs(base[0] - base[1]).max(), 1e-3)


class ReachTest(unittest.TestCase):
    def test_every_sphere_lies_inside_the_reach(self):
        rng = np.random.default_rng(RNG_SEED + 2)
        for robot in (vamrmp.panda(), vamrmp.ur5()):
            center, radius = robot.reach
            self.assertEqual(center.shape, (3,))
            identity = vamrmp.Team([(robot, vamrmp.Mount())])
            q = np.stack([uniform_config(rng, robot) for _ in range(500)])
            spheres, radii = identity.fk(0, q)
            far = np.linalg.norm(spheres - center, axis=2) + radii
            self.assertLessEqual(far.max(), radius)
            # Not vacuous: the farthest sphere seen is well out towards it.
            self.assertGreater(far.max(), 0.6 * radius)


def fmt(v):
    """A float as absl::StrCat prints it (6 significant digits)."""
    return f"{float(v):g}"


class CageTestCase(unittest.TestCase):
    """The cage-4 team, three valid starts, and a generator seeded per class."""

    SEED = RNG_SEED

    def setUp(self):
        self.rng = np.random.default_rng(self.SEED)
        self.cage = vamrmp.scenario("cage-4")
        self.team = self.cage.team
        self.anchors = [self.cage.task(seed).start for seed in range(1, 4)]


class PathInputTest(CageTestCase):
    """Paths are read in place when they are C-contiguous float32 arrays and
    converted otherwise: the answers must not depend on which, nor on
    check_states; bad values anywhere raise, even past an early collision."""

    SEED = RNG_SEED + 1

    def test_every_layout_gives_the_answers_of_the_scalar_backend(self):
        answers = set()
        for paths in random_motions(self.rng, self.team, 40, 0.6, self.anchors):
            ss = self.team.validate_motion(paths, backend="ss")
            ffc = self.team.first_conflict(paths, backend="ss")
            fortran = [np.asfortranarray(p) for p in paths]
            strided = [np.repeat(p, 2, axis=1)[:, ::2] for p in paths]
            lists = [p.tolist() for p in paths]
            for layout in (paths, fortran, strided, lists):
                self.assertEqual(self.team.validate_motion(layout), ss)
                self.assertEqual(self.team.first_conflict(layout), ffc)
            self.assertEqual(self.team.validate_motion(paths, check_states=False), ss)
            self.assertEqual(self.team.first_conflict(paths, check_states=False), ffc)
            answers.add(ss)
        self.assertEqual(answers, {True, False})

    def test_a_bad_value_after_an_early_collision_still_raises(self):
        problem = self.cage.task(2)
        paths = [p.copy() for p in self.team.discretise(problem.start, problem.goal)]
        self.assertFalse(self.team.validate_motion(paths))
        _, executed, available = self.team.validate_motion(paths, return_effort=True)
        self.assertLess(executed, available // 10, "the motion should fail early")
        paths[2][-1, 6] = np.inf
        with self.assertRaises(ValueError) as cm:
            self.team.validate_motion(paths)
        self.assertEqual(str(cm.exception),
                         f"path of robot 2: path state {len(paths[2]) - 1}, coordinate 6 is inf")
        paths[2][-1, 6] = paths[2][-2, 6]
        paths[0][-2, 0] = self.team.robot(0).upper[0] + np.float32(1e-3)
        with self.assertRaises(ValueError) as cm:
            self.team.first_conflict(paths)
        self.assertIn(f"path of robot 0, timestep {len(paths[0]) - 2}: ", str(cm.exception))

    def test_the_arrays_are_not_changed(self):
        problem = self.cage.task(1)
        paths = self.team.discretise(problem.start, problem.goal)
        before = [p.copy() for p in paths]
        self.team.validate_motion(paths)
        self.team.first_conflict(paths)
        for p, q in zip(paths, before):
            np.testing.assert_array_equal(p, q)


class PathSetTest(CageTestCase):
    """Team.path_set: checked once, copied, then validated without a check;
    its answers are the arrays' (and so the scalar backend's)."""

    SEED = RNG_SEED + 2

    def test_a_path_set_gives_the_answers_of_the_scalar_backend(self):
        answers = set()
        for k, paths in enumerate(random_motions(self.rng, self.team, 40, 0.6, self.anchors)):
            path_set = self.team.path_set(paths)
            early = k % 2 == 0
            ss = self.team.validate_motion(paths, backend="ss", early_termination=early)
            self.assertEqual(self.team.validate_motion(path_set, early_termination=early), ss)
            self.assertEqual(
                self.team.validate_motion(path_set, backend="ss", early_termination=early), ss)
            self.assertEqual(self.team.validate_motion(path_set, return_effort=True),
                             self.team.validate_motion(paths, return_effort=True))
            self.assertEqual(self.team.first_conflict(path_set),
                             self.team.first_conflict(paths, backend="ss"))
            answers.add(ss)
        self.assertEqual(answers, {True, False})

    def test_it_holds_copies(self):
        problem = self.cage.task(3)
        paths = [p.copy() for p in self.team.discretise(problem.start, problem.goal)]
        path_set = self.team.path_set(paths)
        self.assertEqual(len(path_set), 4)
        self.assertEqual(path_set.timesteps, max(len(p) for p in paths))
        self.assertEqual(repr(path_set), f"PathSet(4 robots, {path_set.timesteps} timesteps)")
        for p, q in zip(path_set.paths, paths):
            np.testing.assert_array_equal(p, q)
        self.assertTrue(self.team.validate_motion(path_set))
        self.assertTrue(vamrmp.check_solution(problem, path_set))
        # Changing the arrays afterwards changes neither its states nor its answer.
        before = [p.copy() for p in paths]
        for p in paths:
            p[:] = np.nan
        with self.assertRaises(ValueError):
            self.team.validate_motion(paths)
        self.assertTrue(self.team.validate_motion(path_set))
        for p, q in zip(path_set.paths, before):
            np.testing.assert_array_equal(p, q)

    def test_bad_paths_raise_when_it_is_made(self):
        problem = self.cage.task(1)
        paths = [p.copy() for p in self.team.discretise(problem.start, problem.goal)]
        paths[1][3, 2] = np.nan
        with self.assertRaises(ValueError) as made:
            self.team.path_set(paths)
        with self.assertRaises(ValueError) as validated:
            self.team.validate_motion(paths)
        self.assertEqual(str(made.exception), str(validated.exception))
        self.assertEqual(str(made.exception), "path of robot 1: path state 3, coordinate 2 is nan")
        with self.assertRaises(ValueError):
            self.team.path_set(paths[:3])
        with self.assertRaises(TypeError):
            self.team.path_set("paths")

    def test_another_team_checks_it_against_its_own_robots(self):
        # A flying sphere in a box of side 2 and one of side 0.5: a path set
        # of the larger one is out of the smaller one's bounds.
        def team(half):
            return vamrmp.Team([(vamrmp.flying_sphere(0.05, [-half] * 3, [half] * 3),
                                 vamrmp.Mount())])
        big, small = team(1.0), team(0.25)
        path = np.array([[0.0, 0.0, 0.0], [0.9, 0.0, 0.0]], dtype=np.float32)
        path_set = big.path_set([path])
        self.assertTrue(big.validate_motion(path_set))
        with self.assertRaises(ValueError) as from_set:
            small.validate_motion(path_set)
        with self.assertRaises(ValueError) as from_array:
            small.validate_motion([path])
        self.assertEqual(str(from_set.exception), str(from_array.exception))
        self.assertIn("path of robot 0, timestep 1: ", str(from_set.exception))
        with self.assertRaises(ValueError):  # two robots expected, one given
            mixed_team().validate_motion(path_set)
        inside = big.path_set([path * np.float32(0.25)])
        self.assertTrue(small.validate_motion(inside))


class SaveHtmlTest(unittest.TestCase):
    """save_html writes the viewer page (its browser tests: //viewer:browser_test)."""

    def setUp(self):
        self.scenario = vamrmp.scenario("cage-4")
        self.dir = tempfile.mkdtemp(dir=os.environ.get("TEST_TMPDIR"))

    def read(self, path):
        with open(path, encoding="utf-8") as f:
            return f.read()

    def test_a_page_of_a_colliding_motion_names_its_first_conflict(self):
        for seed in range(1, 10):
            problem = self.scenario.task(seed)
            paths = problem.team.discretise(problem.start, problem.goal)
            conflict = problem.team.first_conflict(paths, backend="ss")
            if conflict is not None:
                break
        self.assertIsNotNone(conflict)
        path = os.path.join(self.dir, "motion.html")
        self.assertEqual(vamrmp.save_html(path, problem, paths, title="a <motion>"), path)
        html = self.read(path)
        self.assertIn("<title>a &lt;motion&gt;</title>", html)
        self.assertIn(f'"conflict":{{"t":{conflict.t},"robot_i":{conflict.robot_i},'
                      f'"robot_j":{conflict.robot_j},', html)
        self.assertIn(f'"timesteps":[0,1,2,', html)
        self.assertIn("var VAMRMP_THREE=", html)
        # A Team works as well as a Problem; lists as well as arrays.
        other = os.path.join(self.dir, "team.html")
        vamrmp.save_html(other, problem.team, [p.tolist() for p in paths], title="a <motion>")
        self.assertEqual(self.read(other), html)

    def test_bad_input(self):
        problem = self.scenario.task(1)
        paths = problem.team.discretise(problem.start, problem.goal)
        out = os.path.join(self.dir, "x.html")
        with self.assertRaises(TypeError):
            vamrmp.save_html(out, "cage-4", paths)
        with self.assertRaises(ValueError) as cm:
            vamrmp.save_html(out, problem, paths[:3])
        self.assertEqual(str(cm.exception), "3 paths given for a team of 4 robots")
        bad = [p.copy() for p in paths]
        bad[0][3, 1] = np.nan
        with self.assertRaises(ValueError):
            vamrmp.save_html(out, problem, bad)
        with self.assertRaises(RuntimeError) as cm:
            vamrmp.save_html(os.path.join(self.dir, "missing", "dir", "x.html"), problem, paths)
        self.assertIn("missing", str(cm.exception))
        self.assertFalse(os.path.exists(out))


class BadInputTest(unittest.TestCase):
    def setUp(self):
        self.team = vamrmp.scenario("cage-4").team
        self.problem = vamrmp.scenario("cage-4").task(1)
        self.paths = self.team.discretise(self.problem.start, self.problem.goal)
        self.panda = self.team.robot(0)

    def assertRaisesMessage(self, exc, message, fn, *args, **kwargs):
        with self.assertRaises(exc) as cm:
            fn(*args, **kwargs)
        self.assertEqual(str(cm.exception), message)

    def test_wrong_dtype_is_a_type_error(self):
        bad = [p.astype(np.float64) for p in self.paths]
        self.assertRaisesMessage(
            TypeError, "path of robot 0: dtype float64, expected float32 (use .astype(numpy.float32))",
            self.team.validate_motion, bad)
        with self.assertRaises(TypeError):
            self.team.first_conflict([["a", "b"]] * 4)
        with self.assertRaises(TypeError):
            self.team.fk(0, np.zeros(7, dtype=np.int32))

    def test_wrong_shape(self):
        paths = list(self.paths)
        paths[2] = paths[2][:, :6].copy()
        self.assertRaisesMessage(ValueError, "path of robot 2 has dimension 6, the robot has 7",
                                 self.team.validate_motion, paths)
        self.assertRaisesMessage(ValueError, "3 paths given for a team of 4 robots",
                                 self.team.first_conflict, paths[:3])
        self.assertRaisesMessage(ValueError, "path of robot 1: expected shape (T, dof), got shape (7,)",
                                 self.team.validate_motion, [paths[0], paths[1][0]] + paths[2:])
        empty = [np.zeros((0, 7), np.float32)] * 4
        self.assertRaisesMessage(ValueError, "path of robot 0: path has no states",
                                 self.team.validate_motion, empty)
        self.assertRaisesMessage(
            ValueError,
            "composite configuration has 3 robot configurations, the team has 4 robots",
            self.team.validate, self.problem.start[:3])
        self.assertRaisesMessage(ValueError, f"{self.panda.name}: configuration has 6 values, expected 7",
                                 self.team.fk, 0, self.problem.start[0][:6])

    def test_nan(self):
        paths = [p.copy() for p in self.paths]
        paths[3][4, 2] = np.nan
        self.assertRaisesMessage(ValueError, "path of robot 3: path state 4, coordinate 2 is nan",
                                 self.team.validate_motion, paths)
        q = [s.copy() for s in self.problem.start]
        q[1][5] = np.nan
        joint = self.panda.joint_names[5]
        self.assertRaisesMessage(ValueError, f"robot 1 ({self.panda.name}): {self.panda.name}: {joint} (index 5) is nan",
                                 self.team.validate, q)

    def test_out_of_bounds(self):
        paths = [p.copy() for p in self.paths]
        hi = self.panda.upper[3]
        paths[1][2, 3] = hi + np.float32(0.5)
        joint = self.panda.joint_names[3]
        cpp = (f"{self.panda.name}: {joint} (index 3) = {fmt(paths[1][2, 3])} is outside "
               f"[{fmt(self.panda.lower[3])}, {fmt(hi)}]")
        self.assertRaisesMessage(ValueError, f"path of robot 1, timestep 2: {cpp}",
                                 self.team.validate_motion, paths)
        self.assertRaisesMessage(ValueError, cpp, self.panda.check_configuration, paths[1][2])
        self.assertRaisesMessage(ValueError, cpp, self.team.fk, 1, paths[1][2])
        start = [s.copy() for s in self.problem.start]
        start[1] = paths[1][2]
        self.assertRaisesMessage(ValueError, f"robot 1 ({self.panda.name}): {cpp}",
                                 vamrmp.Problem, self.team, start, self.problem.goal)

    def test_a_bad_value_anywhere_is_caught(self):
        # The bounds pass reads values in blocks of 8 against a period of
        # 8 states; put each kind of bad value at every position of two
        # periods and of the tail, for arms and point robots, against numpy's
        # verdict (a value is good iff lower <= value <= upper).
        team = mixed_team()
        rng = np.random.default_rng(RNG_SEED)
        T = 8 * 2 + 5
        robots = [team.robot(i) for i in range(len(team))]
        good = [np.stack([uniform_config(rng, r) for _ in range(T)]) for r in robots]
        for i, r in enumerate(robots):
            lo, hi = r.lower, r.upper
            for k in range(T * r.dof):
                t, j = divmod(k, r.dof)
                for value in (np.nan, np.inf, -np.inf, np.nextafter(hi[j], np.float32(np.inf)),
                              np.nextafter(lo[j], np.float32(-np.inf)), lo[j], hi[j]):
                    paths = [p.copy() for p in good]
                    paths[i][t, j] = value
                    bad = not (lo[j] <= paths[i][t, j] <= hi[j])
                    if bad:
                        with self.assertRaises(ValueError, msg=f"robot {i} [{t}, {j}] = {value}"):
                            team.validate_motion(paths)
                    else:
                        team.validate_motion(paths)  # raises nothing

    def test_unknown_names(self):
        self.assertRaisesMessage(
            ValueError, "unknown planner 'nope' (known: " + ", ".join(vamrmp.planners()) + ")",
            vamrmp.plan, self.problem, planner="nope")
        self.assertRaisesMessage(
            ValueError,
            "unknown validation backend 'gpu' (known: " + ", ".join(vamrmp.validation_backends()) + ")",
            self.team.validate_motion, self.paths, backend="gpu")
        with self.assertRaises(ValueError) as cm:
            vamrmp.plan(self.problem, params={"rnage": 1.0})
        self.assertIn("rnage", str(cm.exception))
        with self.assertRaises(ValueError) as cm:
            vamrmp.scenario("cube-4")
        self.assertIn("cube", str(cm.exception))
        self.assertRaisesMessage(ValueError, "robot 4 out of range: the team has 4 robots",
                                 self.team.fk, 4, self.problem.start[0])

    def test_arguments_bind_as_in_python(self):
        # validate_motion and first_conflict bind their arguments themselves
        # (python/fast_method.h), as a Python function would.
        vm, ffc = self.team.validate_motion, self.team.first_conflict
        expected = vm(self.paths, backend="ss", early_termination=False, return_effort=True)
        self.assertEqual(vm(self.paths, "ss", "combined", "rake", True, False, True), expected)
        self.assertEqual(vm(paths=self.paths, return_effort=True, backend="ss",
                            early_termination=False), expected)
        self.assertEqual(ffc(self.paths, "ss", True), ffc(paths=self.paths))
        self.assertEqual(vm(self.paths, early_termination=np.bool_(False)), vm(self.paths))
        self.assertEqual(str(inspect.signature(ffc)), "(paths, backend='vamrmp', check_states=True)")
        self.assertIn("return_effort=False", str(inspect.signature(vm)))
        self.assertIn("MotionValidation (Alg. 1)", vm.__doc__)
        self.assertRaisesMessage(TypeError, "validate_motion() missing required argument 'paths'",
                                 vm)
        self.assertRaisesMessage(TypeError, "first_conflict() missing required argument 'paths'",
                                 ffc, backend="ss")
        self.assertRaisesMessage(TypeError, "validate_motion() takes at most 8 arguments (9 given)",
                                 vm, self.paths, "ss", "combined", "rake", True, True, False,
                                 True, 1)
        self.assertRaisesMessage(
            TypeError, "validate_motion() got an unexpected keyword argument 'early_terminate'",
            vm, self.paths, early_terminate=False)
        self.assertRaisesMessage(TypeError,
                                 "first_conflict() got multiple values for argument 'backend'",
                                 ffc, self.paths, "ss", backend="ss")
        self.assertRaisesMessage(TypeError,
                                 "validate_motion(): early_termination must be a bool, not int",
                                 vm, self.paths, early_termination=0)
        self.assertRaisesMessage(TypeError, "first_conflict(): backend must be a str, not NoneType",
                                 ffc, self.paths, backend=None)
        self.assertRaisesMessage(TypeError, "validate_motion(): order must be a str, not float",
                                 vm, self.paths, order=1.5)
        self.assertRaisesMessage(ValueError, "unknown MV order 'best' (known: combined, hierarchical)",
                                 vm, self.paths, order="best")
        with self.assertRaises(TypeError):  # not a Team
            vamrmp.Team.validate_motion(vamrmp.Environment(), self.paths)

    def test_bad_obstacle(self):
        env = vamrmp.Environment()
        with self.assertRaises(ValueError) as cm:
            env.add_sphere([0, 0, 0], -1.0)
        self.assertIn("-1", str(cm.exception))
        self.assertEqual(len(env), 0)
        with self.assertRaises(ValueError):
            env.add_cylinder([0, 0, 0], [0, 0, 0], 0.1)


class RobotFilesTest(unittest.TestCase):
    """Robots from their descriptions: load_robot gives the shipped models
    (the same spheres and FK bits), and broken files raise naming the file."""

    def setUp(self):
        self.rng = np.random.default_rng(RNG_SEED + 3)
        self.tmp = tempfile.TemporaryDirectory()
        self.addCleanup(self.tmp.cleanup)

    def test_load_robot_gives_the_shipped_panda_and_ur5(self):
        data = vamrmp.robot_data_path
        loaded = vamrmp.load_robot(data("panda/panda.urdf"), data("panda/panda_spherized.urdf"),
                                   data("panda/panda.srdf"), group="panda_arm")
        ur5 = vamrmp.load_robot(data("ur5/ur5.urdf"), data("ur5/ur5_spherized.urdf"),
                                data("ur5/ur5.srdf"), group="manipulator")
        for mine, shipped, dof, spheres in ((loaded, vamrmp.panda(), 7, 59),
                                            (ur5, vamrmp.ur5(), 6, None)):
            self.assertEqual((mine.dof, mine.num_spheres), (shipped.dof, shipped.num_spheres))
            self.assertEqual(mine.dof, dof)
            if spheres is not None:
                self.assertEqual(mine.num_spheres, spheres)
            np.testing.assert_array_equal(mine.lower, shipped.lower)
            np.testing.assert_array_equal(mine.upper, shipped.upper)
            np.testing.assert_array_equal(mine.radii, shipped.radii)
            q = np.stack([uniform_config(self.rng, mine) for _ in range(9)])
            a, _ = vamrmp.Team([(mine, vamrmp.Mount())]).fk(0, q)
            b, _ = vamrmp.Team([(shipped, vamrmp.Mount())]).fk(0, q)
            np.testing.assert_array_equal(a, b)
        self.assertEqual(vamrmp.panda("own50").num_spheres, 50)
        with self.assertRaises(ValueError) as cm:
            vamrmp.panda("vamp58")
        self.assertIn("vamp58", str(cm.exception))

    def test_a_team_of_pandas_and_ur5s_agrees_with_the_scalar_backend(self):
        panda, ur5 = vamrmp.panda(), vamrmp.ur5()
        cage = vamrmp.scenario("cage-4").team
        team = vamrmp.Team([(panda if i % 2 == 0 else ur5, cage.mount(i)) for i in range(4)],
                           cage.environment)
        self.assertEqual(team.dimensions, [7, 6, 7, 6])
        answers = set()
        for paths in random_motions(self.rng, team, 30, 0.6):
            ss = team.validate_motion(paths, backend="ss", early_termination=False)
            self.assertEqual(team.validate_motion(paths), ss)
            self.assertEqual(team.first_conflict(paths), team.first_conflict(paths, backend="ss"))
            answers.add(ss)
        for _ in range(100):
            q = [uniform_config(self.rng, team.robot(i)) for i in range(4)]
            answers.add(("state", team.validate(q, backend="ss")))
            self.assertEqual(team.validate(q), team.validate(q, backend="ss"))
        self.assertIn(False, answers)
        self.assertIn(("state", True), answers)

    def write(self, name, text):
        path = os.path.join(self.tmp.name, name)
        with open(path, "w") as f:
            f.write(text)
        return path

    def test_broken_files_raise_naming_the_file(self):
        missing = os.path.join(self.tmp.name, "nope.urdf")
        with self.assertRaises(ValueError) as cm:
            vamrmp.load_robot(missing)
        self.assertIn(missing, str(cm.exception))
        malformed = self.write("malformed.urdf", "<robot name='r'><link name='a'>")
        with self.assertRaises(ValueError) as cm:
            vamrmp.load_robot(malformed)
        self.assertIn(malformed, str(cm.exception))
        urdf = vamrmp.robot_data_path("panda/panda.urdf")
        with self.assertRaises(ValueError) as cm:
            vamrmp.load_robot(urdf, vamrmp.robot_data_path("panda/panda_spherized.urdf"),
                              base_link="panda_link0", tip_link="no_such_link")
        self.assertIn("no_such_link", str(cm.exception))
        with self.assertRaises(ValueError) as cm:
            vamrmp.load_robot(urdf, srdf=vamrmp.robot_data_path("panda/panda.srdf"),
                              group="no_such_group")
        self.assertIn("no_such_group", str(cm.exception))
        with self.assertRaises(ValueError) as cm:
            vamrmp.robot_data_path("panda/nope.urdf")
        self.assertIn("panda/nope.urdf", str(cm.exception))


class PlanTest(unittest.TestCase):
    def test_every_planner_solves_a_cage_task_and_the_checker_agrees(self):
        problem = vamrmp.scenario("cage-4").task(2)
        for name in ("composite_rrt_connect", "pp_st_rrt"):
            r = vamrmp.plan(problem, planner=name, seed=3, time_limit=30)
            self.assertTrue(r.solved, r.status)
            self.assertEqual(r.code, "OK")
            self.assertEqual(len(r.paths), 4)
            self.assertTrue(vamrmp.check_solution(problem, r.paths))
            np.testing.assert_array_equal(r.paths[0][0], problem.start[0])
            np.testing.assert_array_equal(r.paths[3][-1], problem.goal[3])
            self.assertGreater(r.stats["iterations"], 0)
            self.assertTrue(problem.team.validate_motion(r.paths, backend="ss"))
            # Same seed, same paths.
            again = vamrmp.plan(problem, planner=name, seed=3, time_limit=30)
            for a, b in zip(r.paths, again.paths):
                np.testing.assert_array_equal(a, b)

    def test_certify_is_fcls_exhaustive_verdict_on_the_meshes(self):
        # VAMP's spheres leave parts of Franka's meshes uncovered, so some
        # sphere-valid cage solutions collide as meshes; certify() must say
        # exactly what the FCL backend's exhaustive check says.
        verdicts = []
        for task in range(4):
            problem = vamrmp.scenario("cage-4").task(task)
            r = vamrmp.plan(problem, seed=1, time_limit=30)
            self.assertTrue(r.solved, r.status)
            valid, report = problem.team.certify(r.paths)
            fcl = problem.team.validate_motion(r.paths, backend="fcl", early_termination=False)
            self.assertEqual(valid, fcl, report)
            self.assertEqual(report == "mesh-valid", valid, report)
            verdicts.append(valid)
        self.assertIn(False, verdicts)
        # Robots without meshes are certified as their spheres.
        env = vamrmp.Environment()
        env.add_box([0.0, 0.6, 0.3], [0.2, 0.1, 0.3])
        env.add_cylinder([0.6, -0.6, 0.0], [0.6, -0.6, 1.2], 0.05)
        env.add_sphere([0.3, 0.0, 0.1], 0.3)
        team = vamrmp.Team([
            (vamrmp.mobile_sphere(0.2, [-1.0, -1.0], [1.0, 1.0]), vamrmp.Mount()),
            (vamrmp.flying_sphere(0.1, [-1.0, -1.0, 0.0], [1.0, 1.0, 1.5]), vamrmp.Mount()),
        ], env)
        rng = np.random.default_rng(RNG_SEED + 7)
        seen = set()
        for _ in range(30):
            paths = [np.repeat(uniform_config(rng, team.robot(i))[None, :], 3, axis=0)
                     for i in range(len(team))]
            valid, report = team.certify(paths)
            ss = team.validate_motion(paths, backend="ss", early_termination=False)
            self.assertEqual(valid, ss, report)
            seen.add(valid)
        self.assertEqual(seen, {True, False})

    def test_a_broken_solution_is_rejected(self):
        problem = vamrmp.scenario("cage-4").task(2)
        r = vamrmp.plan(problem, seed=3)
        paths = [p.copy() for p in r.paths]
        paths[0][len(paths[0]) // 2] = problem.start[0]  # a teleport
        with self.assertRaises(ValueError):
            vamrmp.check_solution(problem, paths)

    def test_a_failed_search_says_why(self):
        problem = vamrmp.scenario("cage-4").task(2)
        r = vamrmp.plan(problem, seed=3, max_iterations=1)
        self.assertFalse(r.solved)
        self.assertEqual(r.code, "RESOURCE_EXHAUSTED")
        self.assertNotEqual(r.status, "OK")


if __name__ == "__main__":
    unittest.main()
