"""Figures of the paper from the experiments' JSON results (matplotlib).

The C++ binaries write the data; this draws it:

  bazel run //experiments:plots -- planners.json validation.json --out_dir=plots

- a planner_benchmark JSON (--json=..., or --merge ... --json=...) gives
  runtime_cdf.png/.svg: all-trial runtime CDFs, one row of panels per
  planner and one column per scenario (by default the paper's 16-robot
  cross, 4-Panda cage and 4 Pandas + 8 spheres), solid / dashed / dotted for
  vamrmp / ss / fcl, a log time axis and a line at 1 s;
- a cage_validation JSON (--output=....json) gives validation_table.png/.svg:
  the validation table coloured by the log of the speedup over FCL, the
  best value of each setting and mode in bold.

Relative paths are taken from the directory `bazel run` was typed in. The
output folder is checked (and created) before anything is read or drawn.
"""

import argparse
import json
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")  # files only, no display
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib import colors as mcolors  # noqa: E402

# Text stays text in the SVG (searchable, editable).
matplotlib.rcParams["svg.fonttype"] = "none"
# No timestamps or random ids: the same data gives the same files.
matplotlib.rcParams["svg.hashsalt"] = "vamrmp"

DEFAULT_CDF_SCENARIOS = ["cross-16", "cage-4", "hetero-4+8"]
BACKEND_STYLES = {"vamrmp": "-", "ss": "--", "fcl": ":"}
BACKEND_COLOURS = {"vamrmp": "#1f77b4", "ss": "#ff7f0e", "fcl": "#2ca02c"}
FORMATS = ("png", "svg")


class PlotError(Exception):
    """A problem with the input or output, reported as one line."""


def user_path(path):
    """A path as typed by the user (bazel run starts us in the runfiles tree)."""
    base = os.environ.get("BUILD_WORKING_DIRECTORY")
    if base and not os.path.isabs(path):
        return os.path.join(base, path)
    return path


def check_out_dir(out_dir):
    try:
        os.makedirs(out_dir, exist_ok=True)
    except OSError as e:
        raise PlotError("cannot write into '%s': %s" % (out_dir, e.strerror or e))
    if not os.path.isdir(out_dir) or not os.access(out_dir, os.W_OK):
        raise PlotError("cannot write into '%s': not a writable directory" % out_dir)


def load(path):
    try:
        with open(path) as f:
            data = json.load(f)
    except OSError as e:
        raise PlotError("cannot read '%s': %s" % (path, e.strerror or e))
    except ValueError as e:
        raise PlotError("'%s' is not JSON: %s" % (path, e))
    if not isinstance(data, dict) or data.get("experiment") not in (
            "planner_benchmark", "cage_validation"):
        raise PlotError(
            "'%s' is neither a planner_benchmark nor a cage_validation result "
            "(its \"experiment\" field is %r)" %
            (path, data.get("experiment") if isinstance(data, dict) else None))
    return data


def cdf_steps(solved_times, num_trials):
    """The all-trial CDF as step points (x, y): y rises by 1/num_trials at
    each solved trial's time, so the last height is the success rate."""
    if num_trials <= 0:
        raise PlotError("a CDF needs at least one trial")
    xs, ys = [], []
    for k, t in enumerate(sorted(solved_times)):
        xs.append(t)
        ys.append((k + 1) / num_trials)
    return xs, ys


def ordered(values):
    seen = []
    for v in values:
        if v not in seen:
            seen.append(v)
    return seen


def runtime_cdf(data, scenarios, out_dir, dpi=150):
    trials = data.get("trials", [])
    present = ordered(t["scenario"] for t in trials)
    chosen = [s for s in scenarios if s in present]
    missing = [s for s in scenarios if s not in present]
    if missing:
        print("plots: no trials of %s in this result; drawing %s" %
              (", ".join(missing), ", ".join(chosen) or "nothing"), file=sys.stderr)
    if not chosen:
        raise PlotError("none of the scenarios %s is in the result (it has %s)" %
                        (", ".join(scenarios), ", ".join(present) or "no trials"))
    planners = ordered(t["planner"] for t in trials)
    limits = data.get("time_limits", {})
    fig, axes = plt.subplots(len(planners), len(chosen), squeeze=False, sharey=True,
                             figsize=(3.6 * len(chosen), 2.3 * len(planners) + 0.9))
    handles = {}
    for col, scenario in enumerate(chosen):
        # One time range per column: from a decade below the fastest solve
        # to past the time limit.
        of_scenario = [t for t in trials if t["scenario"] == scenario]
        solved = [t["wall_s"] for t in of_scenario if t["solved"] and t["wall_s"] > 0]
        # Unsolved trials are not drawn, so the limit (not their times, a
        # little past it) bounds the axis.
        slowest = max(solved + [limits.get(scenario) or 0, 1.0])
        left = 10 ** math.floor(math.log10(min(solved + [0.1]))) if solved else 0.01
        right = 10 ** math.ceil(math.log10(slowest))
        for row, planner in enumerate(planners):
            ax = axes[row][col]
            mine = [t for t in of_scenario if t["planner"] == planner]
            backends = ordered(t["backend"] for t in mine)
            n = 0
            for backend in sorted(backends, key=lambda b: list(BACKEND_STYLES).index(b)
                                  if b in BACKEND_STYLES else len(BACKEND_STYLES)):
                runs = [t for t in mine if t["backend"] == backend]
                n = max(n, len(runs))
                xs, ys = cdf_steps([t["wall_s"] for t in runs if t["solved"]], len(runs))
                # From zero at the left edge, up each step, flat to the right edge.
                (line,) = ax.step([left] + xs + [right], [0.0] + ys + [ys[-1] if ys else 0.0],
                                  where="post", linestyle=BACKEND_STYLES.get(backend, "-."),
                                  color=BACKEND_COLOURS.get(backend, "#7f7f7f"), linewidth=1.6,
                                  label=backend)
                handles.setdefault(backend, line)
            ax.axvline(1.0, color="#555555", linewidth=0.8)
            ax.set_xscale("log")
            ax.set_xlim(left, right)
            ax.set_ylim(0, 1.05)
            ax.grid(True, which="major", alpha=0.3)
            ax.set_title("%s, %s (N=%d)" % (planner, scenario, n), fontsize=9)
            if col == 0:
                ax.set_ylabel("solved (of all trials)", fontsize=8)
            if row == len(planners) - 1:
                ax.set_xlabel("runtime (s)", fontsize=8)
            ax.tick_params(which="both", labelsize=7)
    fig.legend(list(handles.values()), list(handles.keys()), loc="lower center",
               ncol=len(handles), fontsize=8, frameon=False)
    fig.suptitle("Runtime CDFs (all trials; the vertical line marks 1 s)", fontsize=10)
    fig.tight_layout(rect=(0, 0.05, 1, 1))
    return save(fig, out_dir, "runtime_cdf", dpi)


def validation_table(data, out_dir, dpi=150):
    rows = data.get("summary")
    if not rows:
        raise PlotError("the cage_validation result has no summary rows")
    settings = ordered(r["setting"] for r in rows)
    keys = ordered((r["mode"], r["method"]) for r in rows)
    cell = {(r["mode"], r["method"], r["setting"]): r for r in rows}

    def finite(x):
        return isinstance(x, (int, float)) and math.isfinite(x) and x > 0

    logs = [math.log10(r["vs_fcl"]) for r in rows if finite(r.get("vs_fcl"))]
    top = max(logs + [1.0])
    if min(logs + [0.0]) < 0:  # something slower than FCL: red below 1x
        norm = mcolors.TwoSlopeNorm(vmin=min(logs), vcenter=0.0, vmax=top)
        cmap = plt.get_cmap("RdYlGn")
    else:
        norm = mcolors.Normalize(vmin=0.0, vmax=top)
        cmap = plt.get_cmap("YlGn")
    # The best speedup over FCL per (setting, mode), FCL itself aside.
    best = {}
    for r in rows:
        if r["method"] != "fcl" and finite(r.get("vs_fcl")):
            k = (r["setting"], r["mode"])
            best[k] = max(best.get(k, 0), r["vs_fcl"])

    fig_w = 1.9 + 1.45 * len(settings)
    fig_h = 0.9 + 0.42 * (len(keys) + 1)
    fig, ax = plt.subplots(figsize=(fig_w, fig_h))
    ax.set_xlim(0, len(settings))
    ax.set_ylim(len(keys) + 1, 0)
    ax.axis("off")
    for c, setting in enumerate(settings):
        first = next(r for r in rows if r["setting"] == setting)
        ax.text(c + 0.5, 0.5, "%s\n%d/%d valid" % (setting, first["valid"], first["motions"]),
                ha="center", va="center", fontsize=7, fontweight="bold")
    for k, (mode, method) in enumerate(keys):
        y = k + 1
        ax.text(-0.05, y + 0.5, "%s %s" % (method, mode), ha="right", va="center", fontsize=7)
        for c, setting in enumerate(settings):
            r = cell.get((mode, method, setting))
            if r is None:
                continue
            vs_fcl = r.get("vs_fcl")
            colour = cmap(norm(math.log10(vs_fcl))) if finite(vs_fcl) else "#dddddd"
            ax.add_patch(plt.Rectangle((c, y), 1, 1, facecolor=colour, edgecolor="white"))
            text = "%s FCL\n%s SS, e %s" % (
                fmt_ratio(vs_fcl), fmt_ratio(r.get("vs_ss")),
                "%.3f" % r["effort"] if finite(r.get("effort")) else "-")
            bold = method != "fcl" and finite(vs_fcl) and vs_fcl == best.get((setting, mode))
            r_, g_, b_ = mcolors.to_rgb(colour)
            dark = 0.299 * r_ + 0.587 * g_ + 0.114 * b_ < 0.45  # white text on dark cells
            ax.text(c + 0.5, y + 0.5, text, ha="center", va="center", fontsize=6,
                    fontweight="bold" if bold else "normal", color="white" if dark else "black")
    sm = plt.cm.ScalarMappable(norm=norm, cmap=cmap)
    bar = fig.colorbar(sm, ax=ax, fraction=0.03, pad=0.01)
    bar.set_label("log10 speedup over FCL", fontsize=7)
    bar.ax.tick_params(labelsize=6)
    ax.set_title("Validation: %d motions per setting, SIMD target %s" %
                 (data.get("motions_per_setting", 0), data.get("simd_target", "?")), fontsize=9)
    fig.subplots_adjust(left=1.8 / fig_w, right=0.93, top=1 - 0.45 / fig_h, bottom=0.02)
    return save(fig, out_dir, "validation_table", dpi)


def fmt_ratio(x):
    if not (isinstance(x, (int, float)) and math.isfinite(x) and x > 0):
        return "-"
    return "%.0fx" % x if x >= 100 else "%.1fx" % x


def save(fig, out_dir, stem, dpi):
    written = []
    for ext in FORMATS:
        path = os.path.join(out_dir, "%s.%s" % (stem, ext))
        try:
            fig.savefig(path, dpi=dpi, metadata={"Date": None} if ext == "svg" else None)
        except OSError as e:
            raise PlotError("cannot write '%s': %s" % (path, e.strerror or e))
        written.append(path)
    plt.close(fig)
    return written


def main(argv=None):
    parser = argparse.ArgumentParser(
        prog="plots", description=__doc__.split("\n\n")[0],
        epilog="Inputs: the JSON of planner_benchmark (--json) or of cage_validation (--output).")
    parser.add_argument("inputs", nargs="+", metavar="IN", help="result JSON files")
    parser.add_argument("--out_dir", default="plots", help="folder for the PNG and SVG files")
    parser.add_argument("--cdf_scenarios", default=",".join(DEFAULT_CDF_SCENARIOS),
                        help="scenario labels of the runtime CDF columns, comma-separated")
    parser.add_argument("--dpi", type=float, default=150,
                        help="PNG resolution (dots per inch; e.g. 80 for small images in docs)")
    args = parser.parse_args(argv)
    try:
        if not (args.dpi >= 20 and args.dpi <= 1200):
            raise PlotError("--dpi: %g is not in [20, 1200]" % args.dpi)
        out_dir = user_path(args.out_dir)
        check_out_dir(out_dir)
        scenarios = [s for s in args.cdf_scenarios.split(",") if s]
        results = [(p, load(user_path(p))) for p in args.inputs]
        for path, data in results:
            if data["experiment"] == "planner_benchmark":
                files = runtime_cdf(data, scenarios, out_dir, args.dpi)
            else:
                files = validation_table(data, out_dir, args.dpi)
            print("plots: %s -> %s" % (path, ", ".join(files)))
    except PlotError as e:
        print("plots: %s" % e, file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main())
