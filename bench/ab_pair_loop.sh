#!/usr/bin/env bash
# Interleaved A/B of bench_pair_loop binaries on a shared machine: runs each binary in turn,
# ROUNDS times, and prints the fastest time per binary and benchmark (the least disturbed
# measurement). Build the old binary from a worktree: git worktree add /tmp/old <commit>.
#
#   bench/ab_pair_loop.sh 'step_fcc3d/28|step_compact2d/316' 6 /tmp/old/build/release/bench/bench_pair_loop build/release/bench/bench_pair_loop
#
# T=threads (default 1; bench_pair_loop itself runs one engine thread).
set -euo pipefail
filter=$1
rounds=$2
shift 2
for ((i = 0; i < rounds; i++)); do
  for b in "$@"; do
    OMP_NUM_THREADS=${T:-1} "$b" --benchmark_filter="$filter" --benchmark_min_time=0.3 2>&1 |
      grep -E "^(step|forces)" | awk -v b="$b" '{print b, $1, $2}'
  done
done | awk '{k = $1 " " $2; if (!(k in m) || $3 < m[k]) m[k] = $3} END {for (k in m) print k, m[k], "ms"}' | sort
