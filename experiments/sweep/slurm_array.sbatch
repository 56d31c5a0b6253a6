#!/bin/bash
# The paper-size planner sweep as a Slurm job array: one shard per array task.
#
#   bazel build //experiments:planner_benchmark        # on a node that shares this checkout
#   mkdir -p sweep-out && sbatch experiments/sweep/slurm_array.sbatch
#   # when every task has finished:
#   bazel-bin/experiments/planner_benchmark --merge sweep-out/shard-*.jsonl \
#       --json=sweep-out/all.json --csv=sweep-out/all.csv --ompl_log=sweep-out/all.log
#
# Keep --array's size and --shard_count equal. A task that is preempted or
# requeued continues its own shard (--resume). One core per task: the
# planners are single-threaded, and timings stay comparable.
#SBATCH --job-name=vamrmp-sweep
#SBATCH --array=0-63
#SBATCH --cpus-per-task=1
#SBATCH --mem=2G
#SBATCH --time=08:00:00
#SBATCH --requeue
#SBATCH --output=sweep-out/slurm-%A_%a.err
set -euo pipefail
cd "${SLURM_SUBMIT_DIR}"
exec bazel-bin/experiments/planner_benchmark --paper \
  --shard_index="${SLURM_ARRAY_TASK_ID}" --shard_count=64 \
  --output="sweep-out/shard-${SLURM_ARRAY_TASK_ID}.jsonl" --resume
