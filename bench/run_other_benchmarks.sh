#!/usr/bin/env bash
# The "other benchmarks" of docs/BENCHMARKS.md in one command: builds them in build/bench
# (Release with the project's default flags: native since 2026-12-15; BUILD=dir picks
# another build), then runs
#   1. bench_compact_2d (100,160 disks) on 1 and 2 threads, REPEAT times each;
#   2. bench/run_scaling.sh (1e3 ... 1e6 spheres, three orders; CSV + docs/figures/scaling_n.png);
#   3. bench_pair_loop and bench_contact_kernel (Google Benchmark, REPEAT repetitions, min).
# Logs go to runs/bench/ (git-ignored); run it on an otherwise idle machine (~10 min).
#
#   bench/run_other_benchmarks.sh            # REPEAT=3 by default
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build/bench}
REPEAT=${REPEAT:-3}
LOG=runs/bench
mkdir -p "$LOG"

[[ -f $BUILD/build.ninja ]] ||
  cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release -DTDEM_BUILD_TESTS=OFF >/dev/null
cmake --build "$BUILD" -j2 --target bench_compact_2d bench_scaling_3d bench_pair_loop \
  bench_contact_kernel >/dev/null

stamp() { echo "# $(date -u '+%F %H:%M UTC'), $(lscpu | sed -n 's/^Model name: *//p'), load $(cut -d' ' -f1 /proc/loadavg)"; }

echo "== bench_compact_2d ($REPEAT runs per thread count; take the fastest) =="
for t in 1 2; do
  for r in $(seq "$REPEAT"); do
    stamp
    OMP_NUM_THREADS=$t "$BUILD/bench/bench_compact_2d" --threads "$t" | tee "$LOG/compact_2d_t${t}_$r.txt" |
      grep -E '^(particle-steps|ns per|contacts|setup|csv,[0-9])'
  done
done

echo "== scaling in N =="
BUILD=$BUILD bench/run_scaling.sh 2> >(tee "$LOG/scaling_stamp.txt" >&2) | tee "$LOG/scaling_n.csv"

echo "== bench_pair_loop =="
stamp
OMP_NUM_THREADS=1 "$BUILD/bench/bench_pair_loop" --benchmark_repetitions="$REPEAT" \
  --benchmark_report_aggregates_only=true | tee "$LOG/pair_loop.txt" | grep -E '_min|Run on|CPU'
echo "== bench_contact_kernel =="
stamp
"$BUILD/bench/bench_contact_kernel" --benchmark_repetitions="$REPEAT" \
  --benchmark_report_aggregates_only=true | tee "$LOG/contact_kernel.txt" | grep -E '_mean|_min'
