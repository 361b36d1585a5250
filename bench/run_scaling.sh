#!/usr/bin/env bash
# Scaling in N (docs/BENCHMARKS.md, "Scaling in N"): builds bench_scaling_3d in build/bench,
# runs it on one thread for N = 1e3 ... 1e6 in the three particle orders, writes the CSV to
# docs/figures/scaling_n.csv and plots docs/figures/scaling_n.png.
#
#   bench/run_scaling.sh                       # everything (~5 min on an idle machine)
#   ORDER=lattice bench/run_scaling.sh         # one order only (or a list: lattice,cells)
#   bench/run_scaling.sh --sizes 1000,10000    # extra arguments go to bench_scaling_3d
#   ROUNDS=3 bench/run_scaling.sh              # the sweep 3 times; each point its fastest
#
# BUILD=dir picks the build directory (default build/bench, configured Release if missing).
set -euo pipefail
cd "$(dirname "$0")/.."
BUILD=${BUILD:-build/bench}
ORDER=${ORDER:-all}
ROUNDS=${ROUNDS:-1}
CSV=${CSV:-docs/figures/scaling_n.csv}
PNG=${PNG:-docs/figures/scaling_n.png}

[[ -f $BUILD/build.ninja ]] ||
  cmake -S . -B "$BUILD" -G Ninja -DCMAKE_BUILD_TYPE=Release -DTDEM_BUILD_TESTS=OFF >/dev/null
cmake --build "$BUILD" -j2 --target bench_scaling_3d >/dev/null

mkdir -p "$(dirname "$CSV")"
echo "# $(date -u '+%F %H:%M UTC'), $(lscpu | sed -n 's/^Model name: *//p'), load $(cut -d' ' -f1 /proc/loadavg)" >&2
OMP_NUM_THREADS=1 "$BUILD/bench/bench_scaling_3d" --order "$ORDER" --rounds "$ROUNDS" "$@" | tee "$CSV.tmp"
mv "$CSV.tmp" "$CSV"
/usr/bin/python3 bench/plot_scaling.py "$CSV" "$PNG"
