#!/usr/bin/env bash
# Do this machine's two cores compute independently? Runs two micro-benchmarks of
# bench_contact_kernel alone on core 0, alone on core 1, then one copy on each core at the
# same time, and prints how much each core slows down when the other one works too:
#   - the vectorised contact law on one chunk in L1 (evaluate_chunks<HertzMindlinLaw, 3>/64:
#     floating-point bound, what most of a tdem step is);
#   - the scalar law (evaluate_lanes<HertzMindlinLaw, 3>/16384: latency bound, like
#     LIGGGHTS' kernels).
# Two independent cores give ~1.0 for both. Two hyper-threads of one physical core (which a
# VM's two vCPUs can be, without the guest being told: lscpu then shows 1 thread per core)
# give ~2 for the vector law (both copies share one core's floating-point units) and less
# for the scalar one, so that a 1 -> 2 thread speed-up of tdem cannot approach 2x there,
# while a latency-bound code still gains. Then it runs a memory-bound pass shaped like the
# step's records pass (bench_stream_pass, 21,952 particles, each thread its own half) on 1
# and 2 threads: the speed-up a particle pass can have on this machine now. Last, how long
# a cache line takes to move from one core to the other (line_handover). On a shared
# host the answers change over time. See docs/BENCHMARKS.md.
#
#   bench/check_cores.sh            # BIN=path/to/bench_contact_kernel to override
set -euo pipefail
cd "$(dirname "$0")/.."
BIN=${BIN:-build/release/bench/bench_contact_kernel}
STREAM=${STREAM:-build/release/bench/bench_stream_pass}
[[ -x $BIN ]] || { echo "no $BIN: build it (cmake --build --preset release --target bench_contact_kernel)" >&2; exit 1; }
[[ -x $STREAM ]] || { echo "no $STREAM: build it (cmake --build --preset release --target bench_stream_pass)" >&2; exit 1; }
(($(nproc) >= 2)) || { echo "one core only: nothing to compare" >&2; exit 1; }

ns() {  # ns per contact of one benchmark on core $2
  taskset -c "$2" "$BIN" --benchmark_filter="^$1\$" --benchmark_min_time=2 2>/dev/null |
    sed -n 's/.*ns_per_contact=\([0-9.]*\)ns.*/\1/p'
}
printf '%-44s %18s %18s %16s\n' "benchmark" "alone 0 / 1 [ns]" "both 0 / 1 [ns]" "slowdown 0 / 1"
for b in 'evaluate_chunks<HertzMindlinLaw, 3>/64' 'evaluate_lanes<HertzMindlinLaw, 3>/16384'; do
  alone0=$(ns "$b" 0)
  alone1=$(ns "$b" 1)
  ns "$b" 1 >/tmp/tdem_check_cores.$$ &
  both0=$(ns "$b" 0)
  wait
  both1=$(cat /tmp/tdem_check_cores.$$)
  rm -f /tmp/tdem_check_cores.$$
  python3 - "$b" "$alone0" "$alone1" "$both0" "$both1" <<'PY'
import sys
b, a0, a1, b0, b1 = sys.argv[1], *map(float, sys.argv[2:])
print(f"{b:<44} {a0:8.2f} / {a1:7.2f} {b0:8.2f} / {b1:7.2f} {b0 / a0:9.2f} / {b1 / a1:4.2f}")
PY
done
pass_ns() {  # ns per particle of the records-like pass on $1 threads
  "$STREAM" --benchmark_filter="^stream_pass/21952/$1/" --benchmark_min_time=1 2>/dev/null |
    sed -n 's/.*ns_per_particle=\([0-9.]*\)ns.*/\1/p'
}
p1=$(pass_ns 1)
p2=$(pass_ns 2)
python3 - "$p1" "$p2" <<'PY'
import sys
p1, p2 = map(float, sys.argv[1:])
print(f"records-like pass, 21,952 particles: {p1:.2f} ns per particle on 1 thread, "
      f"{p2:.2f} on 2: {p1 / p2:.2f}x")
PY
handover=$("$STREAM" --benchmark_filter='^line_handover' 2>/dev/null |
  sed -n 's/.*ns_per_handover=\([0-9.]*\)ns.*/\1/p')
echo "a cache line from one core to the other: ${handover} ns (tens: a shared cache; hundreds: separate dies)"
echo "machine: $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores, $(date -u '+%F %H:%M UTC')"
