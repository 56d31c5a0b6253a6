#!/usr/bin/env bash
# A planner_benchmark sweep as N shards on this machine, `xargs -P` running
# as many at once as there are cores, then the merge.
#
#   bazel build //experiments:planner_benchmark
#   experiments/sweep/local_xargs.sh 8 sweep-out --paper        # any planner_benchmark flags
#
# Each shard writes OUT_DIR/shard-I.jsonl (its progress to shard-I.err);
# rerunning the script resumes unfinished shards (--resume). The merge writes
# OUT_DIR/all.json, all.csv, the OMPL logs all.<scenario>.log and prints the
# table (also in OUT_DIR/table.md). Plots: bazel run //experiments:plots --
# OUT_DIR/all.json --out_dir=OUT_DIR/plots
# PLANNER_BENCHMARK names the binary (default bazel-bin/experiments/planner_benchmark);
# JOBS the number of shards at once (default: the number of cores).
set -euo pipefail
if [ $# -lt 2 ]; then
  echo "usage: $0 NUM_SHARDS OUT_DIR [planner_benchmark flags...]" >&2
  exit 2
fi
shards=$1
out=$2
shift 2
bin=${PLANNER_BENCHMARK:-bazel-bin/experiments/planner_benchmark}
jobs=${JOBS:-$(nproc)}
if [ ! -x "$bin" ]; then
  echo "$0: no binary at $bin: run bazel build //experiments:planner_benchmark (or set PLANNER_BENCHMARK)" >&2
  exit 2
fi
mkdir -p "$out"
export bin out shards
seq 0 $((shards - 1)) | xargs -P "$jobs" -I{} sh -c \
  '"$bin" --shard_index={} --shard_count="$shards" --output="$out/shard-{}.jsonl" --resume "$@" \
     > "$out/shard-{}.md" 2> "$out/shard-{}.err" || { echo "shard {} failed: see $out/shard-{}.err" >&2; exit 255; }' \
  sh "$@"
"$bin" --merge "$out"/shard-*.jsonl --json="$out/all.json" --csv="$out/all.csv" \
  --ompl_log="$out/all.log" | tee "$out/table.md"
