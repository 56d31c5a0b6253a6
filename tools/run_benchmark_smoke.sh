#!/usr/bin/env bash
# Runs a Google Benchmark binary once, briefly, as a smoke test: every
# benchmark must start, run and finish. Timings printed here mean nothing.
set -euo pipefail
binary="$1"
shift
exec "$binary" --benchmark_min_time=0.001 "$@"
