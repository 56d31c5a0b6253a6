"""Performance guard: SIMD/scalar speed ratios of the micro-benchmarks against floors.

Runs each benchmark binary named in the floors table once, briefly (a few
short repetitions, median CPU time), and compares, for every row, the ratio
scalar time / SIMD time measured in that one run with the row's floor. Fails
(exit 1) naming the benchmark, the measured ratio and the floor when a ratio
is below its floor. Ratios within one run, never absolute times, so a loaded
machine slows both sides and does not fail the guard.

    bazel run //tools:perf_guard                       # the checked-in table
    bazel run //tools:perf_guard -- --floors=my.txt    # another table

Table rows (tools/perf_floors.txt): binary, SIMD benchmark, scalar
benchmark, floor. A row whose benchmarks the binary does not have (a target
this CPU lacks, or a build with one static target) is reported as skipped.
"""

import argparse
import json
import os
import statistics
import subprocess
import sys


def read_floors(path):
    rows = []
    with open(path) as f:
        for n, line in enumerate(f, 1):
            line = line.split("#", 1)[0].strip()
            if not line:
                continue
            parts = line.split()
            if len(parts) != 4:
                raise ValueError(f"{path}:{n}: expected 4 fields (binary, SIMD benchmark, "
                                 f"scalar benchmark, floor), got {len(parts)}: {line!r}")
            try:
                floor = float(parts[3])
            except ValueError:
                raise ValueError(f"{path}:{n}: floor {parts[3]!r} is not a number")
            if not floor > 0:
                raise ValueError(f"{path}:{n}: floor {floor} must be positive")
            rows.append({"binary": parts[0], "simd": parts[1], "scalar": parts[2],
                         "floor": floor, "line": n})
    if not rows:
        raise ValueError(f"{path}: no rows")
    return rows


def escape(name):
    """A benchmark name as a literal in Google Benchmark's (POSIX) filter
    regex. < and > stay bare: escaped they are GNU word anchors."""
    out = []
    for c in name:
        out.append("\\" + c if c in "()[]{}.*+?^$|\\" else c)
    return "".join(out)


def run_binary(binary, names, repetitions, min_time):
    """Median CPU time (ns) of each benchmark named, from one run of the binary."""
    regex = "^(" + "|".join(escape(n) for n in sorted(names)) + ")$"
    # Interleaved repetitions, so a change of load hits both sides of a ratio.
    cmd = [binary, f"--benchmark_filter={regex}", f"--benchmark_repetitions={repetitions}",
           f"--benchmark_min_time={min_time}", "--benchmark_enable_random_interleaving=true",
           "--benchmark_format=json"]
    env = dict(os.environ)
    # Under `bazel run` the binaries' data (robot files) is in this
    # program's runfiles tree; Bazel's runfiles library finds it from here.
    runfiles = os.environ.get("RUNFILES_DIR") or os.environ.get("PYTHON_RUNFILES")
    if runfiles:
        env.setdefault("RUNFILES_DIR", runfiles)
    proc = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, env=env)
    if proc.returncode != 0:
        raise RuntimeError(f"{binary} exited with {proc.returncode}: {proc.stderr.strip()[-500:]}")
    try:
        report = json.loads(proc.stdout)
    except json.JSONDecodeError as e:
        raise RuntimeError(f"{binary}: its output is not benchmark JSON ({e})")
    times = {}
    for b in report.get("benchmarks", []):
        if b.get("run_type", "iteration") != "iteration":
            continue
        if b.get("error_occurred"):
            raise RuntimeError(f"{binary}: {b['name']}: {b.get('error_message', 'error')}")
        scale = {"ns": 1.0, "us": 1e3, "ms": 1e6, "s": 1e9}[b.get("time_unit", "ns")]
        times.setdefault(b["name"], []).append(b["cpu_time"] * scale)
    return {k: statistics.median(v) for k, v in times.items()}


def main(argv):
    here = os.path.dirname(os.path.abspath(__file__))
    p = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    p.add_argument("--floors", default=os.path.join(here, "perf_floors.txt"))
    p.add_argument("--repetitions", type=int, default=5)
    p.add_argument("--min_time", type=float, default=0.05,
                   help="seconds per repetition of each benchmark")
    # The workspace root of this program's runfiles (tools/..), where Bazel
    # puts the benchmark binaries it depends on.
    p.add_argument("--bin_dir", default=os.path.dirname(here),
                   help="directory the table's binary paths are relative to")
    args = p.parse_args(argv)
    if args.repetitions < 1:
        p.error(f"--repetitions={args.repetitions}: give at least 1")
    if not args.min_time > 0:
        p.error(f"--min_time={args.min_time}: give a positive time")

    try:
        rows = read_floors(args.floors)
    except (OSError, ValueError) as e:
        print(f"perf guard: {e}", file=sys.stderr)
        return 2
    by_binary = {}
    for r in rows:
        by_binary.setdefault(r["binary"], set()).update([r["simd"], r["scalar"]])
    times = {}
    for binary, names in sorted(by_binary.items()):
        path = os.path.join(args.bin_dir, binary)
        if not os.access(path, os.X_OK):
            print(f"perf guard: {path}: no such benchmark binary", file=sys.stderr)
            return 2
        print(f"perf guard: running {binary} ({len(names)} benchmarks)", flush=True)
        try:
            times[binary] = run_binary(path, names, args.repetitions, args.min_time)
        except RuntimeError as e:
            print(f"perf guard: {e}", file=sys.stderr)
            return 2

    failures, checked = [], 0
    for r in rows:
        t = times[r["binary"]]
        if r["simd"] not in t or r["scalar"] not in t:
            print(f"  skipped  {r['simd']} (not in this build or on this CPU)")
            continue
        ratio = t[r["scalar"]] / t[r["simd"]]
        checked += 1
        ok = ratio >= r["floor"]
        print(f"  {'ok' if ok else 'BELOW':7}  {r['simd']}: {ratio:.2f}x {r['scalar']} "
              f"(floor {r['floor']:.2f}x)")
        if not ok:
            failures.append(f"{r['simd']}: SIMD/scalar ratio {ratio:.2f} is below its floor "
                            f"{r['floor']:.2f} (vs {r['scalar']}, {r['binary']}; "
                            f"{args.floors}:{r['line']})")
    if checked == 0:
        print("perf guard: no row of the table ran on this build and CPU", file=sys.stderr)
        return 2
    for f in failures:
        print(f"perf guard: FAILED {f}", file=sys.stderr)
    print(f"perf guard: {checked - len(failures)} of {checked} ratios at or above their floors")
    return 1 if failures else 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
