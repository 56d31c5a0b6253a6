"""What calling VA-MRMP from Python costs over calling it from C++.

Runs //python:overhead_reference (the C++ side), then repeats every
measurement through the vamrmp module on the same tasks, motions and seeds
with the same timing method (experiments/timing.h: median over samples of
calls lasting >= 20 us each; the fastest of --plan_repeats runs of each
identical planning search), and prints a Markdown table of the ratios
Python / C++. "C++ copy+MV" also builds the PathSet from arrays
(RobotPath::FromStates), as a C++ caller holding its own states must. The
"paired" columns time C++ (Team._cpp_motion_validation_seconds: the C++ call
on a prebuilt PathSet, in this process) and Python alternately, sample by
sample, and report the median of the per-sample ratios: on a loaded machine
the separate-process columns can differ by several x, the pairs see the same
load, so the targets are judged on them. Python reads the arrays in place;
by default it checks every value against the joint bounds first (one
vectorised pass over all T x dof values, most of the cost of a motion that
fails in its first batch); check_states=False skips that pass, as C++ trusts
a PathSet. The "PathSet" columns validate a Team.path_set() of the same
paths, checked once when it was made, as a C++ PathSet is (the Python form of
the C++ call's argument); options at their defaults are left out of the call,
as a caller writes it:

    bazel run -c opt //python:overhead_benchmark -- --tasks=5 --plan_seeds=3

Planning is timed three ways: the first pass (C++ process, then Python);
--plan_rounds rounds of a C++ --plan_only process then Python; and in this
process, search by search, the C++ Plan() call (vamrmp._vamrmp._cpp_plan_seconds,
no Python in the clock) alternating with plan(). The planning target is
judged on the last, whose two sides see the same machine.

Targets: MotionValidation of a motion of >= 100 timesteps at most 2x the C++
call; the Composite RRT-C median within 10% of the C++ median. Timings are
wall-clock and noisy on a loaded machine: rerun and compare.
"""

import argparse
import json
import os
import statistics
import subprocess
import sys
import time

import vamrmp


def median_seconds(f, samples, min_sample_seconds=20e-6, max_calls=1 << 16):
    """experiments/timing.h's MedianSeconds, in Python."""
    t0 = time.perf_counter()
    f()
    if time.perf_counter() - t0 >= 2e-3:  # a long call: timed once more
        t0 = time.perf_counter()
        f()
        return time.perf_counter() - t0
    calls = 1
    while True:
        t0 = time.perf_counter()
        for _ in range(calls):
            f()
        s = time.perf_counter() - t0
        if s >= min_sample_seconds or calls >= max_calls:
            break
        calls = min(max_calls, calls * (2 if s > 0 else 16))
    per_call = []
    for _ in range(samples):
        t0 = time.perf_counter()
        for _ in range(calls):
            f()
        per_call.append((time.perf_counter() - t0) / calls)
    return sorted(per_call)[len(per_call) // 2]


def paired(py_call, cpp_seconds, samples, min_sample_seconds=200e-6):
    """Python and C++ timed alternately in this process: per sample, `calls`
    calls in C++ (cpp_seconds(calls), seconds per call) then the same number
    from Python. Returns the medians of C++ seconds, Python seconds and of the
    per-sample ratios Python / C++ (pairs see the same machine load)."""
    py_call()
    calls = 1
    while calls < (1 << 16):
        t0 = time.perf_counter()
        for _ in range(calls):
            py_call()
        if time.perf_counter() - t0 >= min_sample_seconds:
            break
        calls *= 2
    cpp, py, ratios = [], [], []
    for _ in range(samples):
        c = cpp_seconds(calls)
        t0 = time.perf_counter()
        for _ in range(calls):
            py_call()
        p = (time.perf_counter() - t0) / calls
        cpp.append(c)
        py.append(p)
        ratios.append(p / c)
    return statistics.median(cpp), statistics.median(py), statistics.median(ratios)


def reference_binary():
    """The C++ side, next to this script in the runfiles tree."""
    here = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
    path = os.path.join(here, "overhead_reference")
    if not os.path.isfile(path):
        sys.exit("overhead_benchmark: run it with `bazel run //python:overhead_benchmark`")
    return path


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--scenario", default="cage-4")
    parser.add_argument("--tasks", type=int, default=5)
    parser.add_argument("--plan_seeds", type=int, default=3)
    parser.add_argument("--time_limit", type=float, default=30.0)
    parser.add_argument("--samples", type=int, default=21)
    parser.add_argument("--plan_repeats", type=int, default=3,
                        help="runs of each (task, seed); the fastest counts")
    parser.add_argument("--paired_repeats", type=int, default=9,
                        help="in-process runs of each search on each side (the fastest counts)")
    parser.add_argument("--plan_rounds", type=int, default=7,
                        help="rounds of C++ (a --plan_only process) then Python planning on "
                             "the same seeds, reported beside the in-process pairs that the "
                             "planning target is judged on")
    args = parser.parse_args()

    flags = [f"--scenario={args.scenario}", f"--tasks={args.tasks}",
             f"--plan_seeds={args.plan_seeds}", f"--time_limit={args.time_limit}",
             f"--samples={args.samples}", f"--plan_repeats={args.plan_repeats}"]
    print("C++ side ...", file=sys.stderr)
    out = subprocess.run([reference_binary()] + flags, check=True, capture_output=True, text=True)
    cpp = [json.loads(line) for line in out.stdout.splitlines() if line.strip()]

    def plan_once(problem, seed):
        """Seconds of one vamrmp.plan() call, and its result."""
        t0 = time.perf_counter()
        r = vamrmp.plan(problem, planner="composite_rrt_connect", seed=seed,
                        time_limit=args.time_limit)
        return time.perf_counter() - t0, r

    def plan_in_python(problem, seed):
        """The fastest of --plan_repeats identical searches, and the last result."""
        runs = [plan_once(problem, seed) for _ in range(args.plan_repeats)]
        return min(s for s, _ in runs), runs[-1][1]

    print("Python side ...", file=sys.stderr)
    scenario = vamrmp.scenario(args.scenario)
    team = scenario.team
    problems = {t: scenario.task(t) for t in range(1, args.tasks + 1)}
    py_plan, solutions, rows = {}, {}, []
    for task_seed, problem in problems.items():
        for seed in range(1, args.plan_seeds + 1):
            best, r = plan_in_python(problem, seed)
            py_plan[(task_seed, seed)] = (best, r)
            if seed == 1 and r.solved:
                solutions[task_seed] = r.paths
        motions = {"straight": team.discretise(problem.start, problem.goal)}
        if task_seed in solutions:
            motions["solution"] = solutions[task_seed]
        for name, paths in motions.items():
            for early in (True, False):
                valid = team.validate_motion(paths, early_termination=early)
                s = median_seconds(lambda: team.validate_motion(paths, early_termination=early),
                                   args.samples)
                cpp_calls = lambda calls: team._cpp_motion_validation_seconds(
                    paths, early_termination=early, calls=calls)
                pair = paired(lambda: team.validate_motion(paths, early_termination=early),
                              cpp_calls, args.samples)
                pair_trusted = paired(
                    lambda: team.validate_motion(paths, early_termination=early,
                                                 check_states=False), cpp_calls, args.samples)
                path_set = team.path_set(paths)
                set_call = ((lambda: team.validate_motion(path_set)) if early else
                            (lambda: team.validate_motion(path_set, early_termination=False)))
                if set_call() != valid:
                    sys.exit(f"overhead_benchmark: task {task_seed} {name}: the PathSet's "
                             "answer differs from the arrays'")
                pair_set = paired(set_call, cpp_calls, args.samples)
                rows.append(dict(task=task_seed, motion=name, early_termination=early,
                                 timesteps=max(len(p) for p in paths), valid=valid, seconds=s,
                                 pair=pair, pair_trusted=pair_trusted, pair_set=pair_set))

    # MV: pair each Python row with its C++ row.
    cpp_mv = {(c["task"], c["motion"], c["early_termination"]): c for c in cpp if c["kind"] == "mv"}
    print(f"## Python overhead ({args.scenario}, {args.tasks} tasks, -c opt, median of "
          f"{args.samples} samples)\n")
    print("| task | motion | mode | timesteps | valid | C++ MV (us) | C++ copy+MV (us) "
          "| Python (us) | Python / C++ MV | paired: C++ (us) | Python (us) | ratio "
          "| paired, check_states=False: Python (us) | ratio | paired, PathSet: Python (us) "
          "| ratio |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    mv_ratios, trusted_ratios, set_ratios = [], [], []
    for row in rows:
        c = cpp_mv[(row["task"], row["motion"], row["early_termination"])]
        if c["timesteps"] != row["timesteps"] or c["valid"] != row["valid"]:
            sys.exit(f"overhead_benchmark: C++ and Python motions differ: {c} vs {row}")
        ratio = row["seconds"] / c["seconds"]
        pc, pp, pr = row["pair"]
        _, tp, tr = row["pair_trusted"]
        _, sp, sr = row["pair_set"]
        if row["timesteps"] >= 100:
            mv_ratios.append(pr)
            trusted_ratios.append(tr)
            set_ratios.append(sr)
        mode = "early" if row["early_termination"] else "exhaustive"
        print(f"| {row['task']} | {row['motion']} | {mode} | {row['timesteps']} | {row['valid']} "
              f"| {c['seconds'] * 1e6:.2f} | {c['seconds_with_copy'] * 1e6:.2f} "
              f"| {row['seconds'] * 1e6:.2f} | {ratio:.2f}x | {pc * 1e6:.2f} | {pp * 1e6:.2f} "
              f"| {pr:.2f}x | {tp * 1e6:.2f} | {tr:.2f}x | {sp * 1e6:.2f} | {sr:.2f}x |")

    cpp_plan = {(c["task"], c["seed"]): c for c in cpp if c["kind"] == "plan"}
    same_search = all(cpp_plan[k]["iterations"] == r.stats["iterations"]
                      and cpp_plan[k]["solved"] == r.solved for k, (_, r) in py_plan.items())
    cpp_med = statistics.median(c["seconds"] for c in cpp_plan.values())
    py_med = statistics.median(s for s, _ in py_plan.values())
    print()
    print(f"Composite RRT-C, {len(py_plan)} runs (tasks x seeds), identical searches "
          f"(same iterations and outcome): {same_search}")
    print(f"| C++ median (ms) | Python median (ms) | Python / C++ |")
    print(f"|---|---|---|")
    print(f"| {cpp_med * 1e3:.3f} | {py_med * 1e3:.3f} | {py_med / cpp_med:.3f} |")
    # Planning again in rounds, C++ then Python, so both sides of a round
    # see nearly the same machine (on a shared VM the speed of a process can
    # change by 1.5x from one minute to the next).
    print(f"\nPlanning in {args.plan_rounds} rounds (each: one C++ --plan_only process, then "
          f"Python; medians over the {len(py_plan)} searches)\n")
    print("| round | C++ median (ms) | Python median (ms) | Python / C++ |")
    print("|---|---|---|---|")
    round_ratios = []
    for k in range(1, args.plan_rounds + 1):
        out = subprocess.run([reference_binary()] + flags + ["--plan_only"], check=True,
                             capture_output=True, text=True)
        c_med = statistics.median(json.loads(line)["seconds"]
                                  for line in out.stdout.splitlines() if line.strip())
        p_med = statistics.median(plan_in_python(problems[t], seed)[0] for t, seed in py_plan)
        round_ratios.append(p_med / c_med)
        print(f"| {k} | {c_med * 1e3:.3f} | {p_med * 1e3:.3f} | {p_med / c_med:.3f} |")
    plan_ratio = statistics.median(round_ratios)

    # And in this process, search by search: the C++ Plan() call (no Python
    # in the clock) then plan(), alternately, --paired_repeats times each; the
    # ratio of their fastest runs per search.
    paired_ratios, paired_cpp, paired_py = [], [], []
    for (t, seed), (_, r) in py_plan.items():
        c_best = p_best = None
        for _ in range(args.paired_repeats):
            c, iterations = vamrmp._vamrmp._cpp_plan_seconds(
                problems[t], "composite_rrt_connect", seed, args.time_limit)
            if iterations != r.stats["iterations"]:
                sys.exit(f"overhead_benchmark: task {t} seed {seed}: the C++ search differs")
            p, _ = plan_once(problems[t], seed)
            c_best = c if c_best is None else min(c_best, c)
            p_best = p if p_best is None else min(p_best, p)
        paired_cpp.append(c_best)
        paired_py.append(p_best)
        paired_ratios.append(p_best / c_best)
    paired_of_medians = statistics.median(paired_py) / statistics.median(paired_cpp)
    print(f"\nIn one process, alternately, per search (fastest of {args.paired_repeats} each): "
          f"C++ Plan() median {statistics.median(paired_cpp) * 1e3:.3f} ms, plan() median "
          f"{statistics.median(paired_py) * 1e3:.3f} ms (ratio of the medians "
          f"{paired_of_medians:.3f}); per search, median ratio "
          f"{statistics.median(paired_ratios):.3f} (range {min(paired_ratios):.3f}-"
          f"{max(paired_ratios):.3f})")
    print()
    for label, ratios in (("arrays, checked", mv_ratios),
                          ("arrays, check_states=False", trusted_ratios),
                          ("PathSet", set_ratios)):
        worst = max(ratios) if ratios else float("nan")
        print(f"MV target, paired, {label} (<= 2x, motions of >= 100 timesteps): worst {worst:.2f}x, "
              f"median {statistics.median(ratios):.2f}x -> {'met' if worst <= 2 else 'NOT met'}")
    plan_ok = abs(paired_of_medians - 1) <= 0.10
    print(f"Planning target (medians within 10%; judged in one process, where both sides see "
          f"the same machine): {paired_of_medians - 1:+.1%} -> "
          f"{'met' if plan_ok else 'NOT met'} (per search: median "
          f"{statistics.median(paired_ratios) - 1:+.1%}; separate processes, median of the "
          f"rounds' ratios: {plan_ratio - 1:+.1%})")


if __name__ == "__main__":
    main()
