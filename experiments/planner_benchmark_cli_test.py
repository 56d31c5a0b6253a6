"""The planner_benchmark binary end to end: a sweep run as 3 shards and
merged equals the unsharded run's trial set; merges of different sweeps or
repeated shards are refused; bad output paths fail before any trial; an
interrupted log resumes; the OMPL logs load into ompl_benchmark_statistics'
SQLite database with every run property."""

import glob
import json
import os
import shutil
import sqlite3
import subprocess
import tempfile
import unittest

BINARY = os.path.join(os.environ.get("TEST_SRCDIR", ""), os.environ.get("TEST_WORKSPACE", ""),
                      "experiments", "planner_benchmark")
# 2 planners x 3 backends x 3 seeds on the 4-disc cross: milliseconds each.
SWEEP = ["--planners=composite_rrt_connect,pp_st_rrt", "--scenarios=cross-4", "--cross_seeds=3", "--cross_time_limit=2",
         "--backends=vamrmp,ss,fcl"]
LOCAL_SWEEP = os.path.join(os.path.dirname(BINARY), "sweep", "local_xargs.sh")
STATISTICS = shutil.which("ompl_benchmark_statistics") or "/usr/bin/ompl_benchmark_statistics"


def run(*args, ok=True):
    p = subprocess.run([BINARY] + list(args), capture_output=True, text=True)
    if ok and p.returncode != 0:
        raise AssertionError("planner_benchmark %s failed (%d): %s" %
                             (" ".join(args), p.returncode, p.stderr))
    return p


def keys(trials):
    return {(t["planner"], t["scenario"], t["backend"], t["task"], t["seed"]) for t in trials}


def log_trials(path):
    with open(path) as f:
        records = [json.loads(line) for line in f if line.strip()]
    return [r for r in records if r["record"] == "trial"]


class PlannerBenchmarkCliTest(unittest.TestCase):
    def setUp(self):
        self.dir = tempfile.mkdtemp(dir=os.environ.get("TEST_TMPDIR"))

    def path(self, name):
        return os.path.join(self.dir, name)

    def test_three_shards_merge_into_the_unsharded_trial_set(self):
        run(*SWEEP, "--output=" + self.path("whole.jsonl"), "--json=" + self.path("whole.json"))
        whole = json.load(open(self.path("whole.json")))["trials"]
        self.assertEqual(len(whole), 2 * 3 * 3)
        shards = []
        for i in range(3):
            shards.append(self.path("shard-%d.jsonl" % i))
            run(*SWEEP, "--shard_index=%d" % i, "--shard_count=3", "--output=" + shards[-1])
            self.assertEqual(len(log_trials(shards[-1])), 6)
        merged = run("--merge", *reversed(shards), "--json=" + self.path("merged.json"),
                     "--csv=" + self.path("merged.csv"))
        self.assertIn("18 of 18 trials", merged.stdout)
        self.assertIn("| pp_st_rrt", merged.stdout)
        merged_trials = json.load(open(self.path("merged.json")))["trials"]
        self.assertEqual(keys(merged_trials), keys(whole))
        self.assertEqual(len(merged_trials), len(whole))
        with open(self.path("merged.csv")) as f:
            self.assertEqual(len(f.read().strip().split("\n")), 1 + 18)
        # The shards of one sweep together, nothing else.
        run(*SWEEP, "--cross_seeds=2", "--shard_index=1", "--shard_count=3",
            "--output=" + self.path("other.jsonl"))
        p = run("--merge", shards[0], self.path("other.jsonl"), ok=False)
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("different sweeps", p.stderr)
        p = run("--merge", shards[0], shards[0], ok=False)
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("both hold shard 0", p.stderr)
        # A finished log is not overwritten by accident.
        p = run(*SWEEP, "--output=" + self.path("whole.jsonl"), ok=False)
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("--resume", p.stderr)

    def test_the_default_runs_the_five_team_planners(self):
        run("--scenarios=cross-4", "--cross_seeds=1", "--backends=vamrmp",
            "--json=" + self.path("default.json"))
        trials = json.load(open(self.path("default.json")))["trials"]
        self.assertEqual([t["planner"] for t in trials],
                         ["composite_rrt_connect", "pp_st_rrt", "mr_drrt", "arc", "st_cbs"])
        self.assertTrue(all(t["solved"] and t["checked"] for t in trials), trials)

    def test_scenario_trials(self):
        one = ["--scenarios=cross-4", "--planners=arc", "--backends=vamrmp"]
        # The default's entries name other scenarios: cross-4 keeps the family's 10 seeds.
        run(*one, "--json=" + self.path("family.json"))
        self.assertEqual(len(json.load(open(self.path("family.json")))["trials"]), 10)
        p = run(*one, "--scenario_trials=cross-4=2", "--json=" + self.path("own.json"))
        self.assertEqual([t["seed"] for t in json.load(open(self.path("own.json")))["trials"]],
                         [1, 2])
        self.assertIn("Per scenario (--scenario_trials): cross-4=2.", p.stdout)
        # Family counts given on the command line hold for the whole family: the
        # default's cage-4=5x10 gives way to --cage_tasks/--cage_seeds.
        run("--scenarios=cage-4", "--cage_tasks=1", "--cage_seeds=2", "--planners=arc",
            "--backends=vamrmp", "--json=" + self.path("cage.json"))
        self.assertEqual(
            [(t["task"], t["seed"]) for t in json.load(open(self.path("cage.json")))["trials"]],
            [(0, 1), (0, 2)])
        # Given on the command line, every label must be in the run.
        p = run(*one, "--scenario_trials=cross-32=5", ok=False)
        self.assertNotEqual(p.returncode, 0)
        self.assertIn("'cross-32', which is not in the sweep", p.stderr)

    def test_the_local_xargs_job_file_runs_and_merges_a_sweep(self):
        out = self.path("xargs")
        env = dict(os.environ, PLANNER_BENCHMARK=BINARY, JOBS="2")
        p = subprocess.run(["bash", LOCAL_SWEEP, "3", out] + SWEEP, capture_output=True,
                           text=True, env=env)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertIn("18 of 18 trials", p.stdout)
        run(*SWEEP, "--json=" + self.path("whole.json"))
        self.assertEqual(keys(json.load(open(os.path.join(out, "all.json")))["trials"]),
                         keys(json.load(open(self.path("whole.json")))["trials"]))
        # Run again: every shard is complete, so nothing runs and the merge is the same.
        p = subprocess.run(["bash", LOCAL_SWEEP, "3", out] + SWEEP, capture_output=True,
                           text=True, env=env)
        self.assertEqual(p.returncode, 0, p.stderr)
        self.assertIn("18 of 18 trials", p.stdout)

    def test_bad_outputs_fail_before_any_trial(self):
        for flag in ["--output=/nonexistent/dir/x.jsonl", "--json=/nonexistent/x.json",
                     "--csv=/nonexistent/x.csv", "--ompl_log=/nonexistent/x.log",
                     "--output=" + self.path("x.json"), "--ompl_log=" + self.path("x.txt")]:
            p = run(*SWEEP, flag, ok=False)
            self.assertNotEqual(p.returncode, 0, flag)
            self.assertNotIn("solved in", p.stderr, flag)  # no trial ran
            self.assertTrue(p.stderr.startswith("planner_benchmark: "), p.stderr)
        p = run(*SWEEP, "--paper", "--cross_seeds=4", ok=False)
        self.assertIn("--paper fixes --cross_seeds", p.stderr)
        p = run(*SWEEP, "--shard_index=3", "--shard_count=3", "--output=" + self.path("s.jsonl"),
                ok=False)
        self.assertIn("shard_index", p.stderr)

    def test_resume_skips_the_trials_in_the_log(self):
        log = self.path("run.jsonl")
        run(*SWEEP, "--output=" + log)
        with open(log) as f:
            lines = f.read().split("\n")
        # Interrupted after 5 trials, halfway through the sixth line.
        with open(log, "w") as f:
            f.write("\n".join(lines[:6]) + "\n" + lines[6][:40])
        p = run(*SWEEP, "--output=" + log, "--resume", "--json=" + self.path("r.json"))
        self.assertIn("resuming", p.stderr)
        self.assertEqual(p.stderr.count("solved in") + p.stderr.count("failed in"), 18 - 5)
        self.assertEqual(len(log_trials(log)), 18)
        self.assertEqual(len(json.load(open(self.path("r.json")))["trials"]), 18)

    def test_ompl_logs_load_into_the_planner_arena_database(self):
        self.assertTrue(os.path.exists(STATISTICS),
                        "ompl_benchmark_statistics is missing: run tools/setup.sh (ompl-demos)")
        run(*SWEEP[:-1], "--scenarios=cross-4,cross-8", "--json=" + self.path("r.json"),
            "--ompl_log=" + self.path("run.log"))
        logs = sorted(glob.glob(self.path("run.*.log")))
        self.assertEqual([os.path.basename(p) for p in logs], ["run.cross-4.log", "run.cross-8.log"])
        db = self.path("run.db")
        p = subprocess.run([STATISTICS] + logs + ["-d", db], capture_output=True, text=True)
        self.assertEqual(p.returncode, 0, p.stdout + p.stderr)
        trials = json.load(open(self.path("r.json")))["trials"]
        c = sqlite3.connect(db)
        experiments = c.execute("SELECT name, timelimit, scenario FROM experiments").fetchall()
        self.assertEqual(sorted(e[2] for e in experiments), ["cross-4", "cross-8"])
        self.assertTrue(all(e[1] == 2.0 for e in experiments))
        columns = {row[1] for row in c.execute("PRAGMA table_info(runs)")}
        for col in ["time", "solved", "correct_solution", "solution_length", "mv_ffc_time",
                    "primitive_time", "primitive_calls", "iterations", "graph_states", "seed"]:
            self.assertIn(col, columns)
        rows = c.execute(
            "SELECT p.name, e.scenario, r.seed, r.solved, r.time, r.primitive_calls, "
            "r.solution_length FROM runs r JOIN plannerConfigs p ON r.plannerid = p.id "
            "JOIN experiments e ON r.experimentid = e.id").fetchall()
        self.assertEqual(len(rows), len(trials))
        expected = {("%s [%s]" % (t["planner"], t["backend"]), t["scenario"], t["seed"]): t
                    for t in trials}
        solved = 0
        for name, scenario, seed, ok, time, calls, length in rows:
            t = expected[(name, scenario, seed)]
            self.assertEqual(bool(ok), t["solved"])
            self.assertAlmostEqual(time, t["wall_s"], delta=1e-6 * max(1, t["wall_s"]))
            self.assertEqual(calls, t["primitive_calls"])
            if t["solved"]:
                solved += 1
                self.assertAlmostEqual(length, t["path_length"], places=3)
        self.assertGreater(solved, 0)


if __name__ == "__main__":
    unittest.main()
