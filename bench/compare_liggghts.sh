#!/usr/bin/env bash
# Side-by-side benchmark: the confined dense FCC crystal with conduction (21,952 spheres,
# 123,984 contacts, 6 walls, 2,000 steps of 2e-7 s) in LIGGGHTS 3.8 and in tdem, on 1 and
# 2 processes / threads, in one run on the same machine. See docs/BENCHMARKS.md.
#
#   bench/compare_liggghts.sh            # tdem from build/release (TDEM=... to override)
#   PIN_CPU=0 bench/compare_liggghts.sh  # the 1-process and 1-thread runs both on core 0
#   ROUNDS=3 PIN_CPU=0 bench/compare_liggghts.sh  # every run 3 times, interleaved; ratios
#                                                 # of the fastest of each
#
# On a shared host one core can be much slower than the other for minutes (measured: the
# same binary 6.0 s on one vCPU, 7.6 s on the other; LIGGGHTS 17.7 s against 26.6 s), so an
# unpinned 1 against 1 comparison may put the two codes on different cores. PIN_CPU puts
# both single runs on the same core (taskset). The host's speed also changes from one
# minute to the next (the same tdem run 3.96 s, then 7.65 s two minutes later): ROUNDS
# repeats the whole set, interleaved, and the ratios compare the fastest run of each code,
# the one least disturbed by the host (the medians are printed beside them).
#
# Installs LIGGGHTS (Debian package `liggghts`) with apt-get when it is missing; where that
# is not possible it says so and runs tdem only.
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
TDEM=${TDEM:-build/release/tdem}
THREADS=${THREADS:-"1 2"}
ROUNDS=${ROUNDS:-1}
[[ $ROUNDS =~ ^[1-9][0-9]*$ ]] || { echo "ROUNDS=$ROUNDS: a whole number of rounds, 1 or more" >&2; exit 2; }
PIN=()
[[ -n ${PIN_CPU:-} ]] && PIN=(taskset -c "$PIN_CPU")
WORK=$(mktemp -d /tmp/tdem_compare.XXXXXX)
STEPS=2000
ATOMS=21952

[[ -x $TDEM ]] || { echo "no tdem binary at $TDEM: build it (make release) or set TDEM=" >&2; exit 1; }
[[ -f bench/dense_fcc_sites.csv ]] || python3 bench/gen_dense_fcc_sites.py

have_liggghts=1
if ! command -v liggghts >/dev/null; then
  echo "liggghts not found: trying apt-get install -y liggghts" >&2
  if ! { apt-get install -y liggghts >/dev/null 2>&1 ||
         { apt-get update >/dev/null 2>&1 && apt-get install -y liggghts >/dev/null 2>&1; }; }; then
    echo "LIGGGHTS could not be installed here: running tdem only" >&2
    have_liggghts=0
  fi
fi

rate() { python3 -c "print(f'{$ATOMS*$STEPS/$1:.3e}')"; }

declare -A LOOP   # "run" -> the loop times of its rounds [s]
run_liggghts() {  # $1 = processes, $2 = round; prints the row, appends to LOOP
  local np=$1 d=$WORK/liggghts_np${1}_r${2} loop ncont tall
  mkdir -p "$d"
  cp bench/liggghts-dense-fcc-thermal.in "$d/in.fcc"
  if ((np == 1)); then
    (cd "$d" && "${PIN[@]}" liggghts -in in.fcc > out.txt 2>&1) || { echo "liggghts failed: $d/out.txt" >&2; return; }
  else
    (cd "$d" && mpirun -np $np --allow-run-as-root --oversubscribe liggghts -in in.fcc > out.txt 2>&1) ||
      { echo "mpirun liggghts failed: $d/out.txt" >&2; return; }
  fi
  loop=$(awk '/^Loop time of/ {t=$4} END {print t}' "$d/out.txt")
  # last thermo row: step atoms ke c_ncont c_tprobe c_tall cpu (c_ncont counts each pair twice)
  read -r ncont tall < <(awk -v s=$STEPS '$1==s && NF==7 {c=$4; t=$6} END {print c/2, t}' "$d/out.txt")
  LOOP[liggghts_$np]+="$loop "
  printf '%-24s %10.2f %16s %10s %14s\n' "LIGGGHTS $np proc" "$loop" "$(rate "$loop")" "$ncont" "$tall"
}
run_tdem() {  # $1 = threads, $2 = round
  local nt=$1 d=$WORK/tdem_t${1}_r${2} loop stage ncont tall steps pin=()
  ((nt == 1)) && pin=("${PIN[@]}")
  OMP_NUM_THREADS=$nt "${pin[@]}" "$TDEM" run bench/dense_fcc_thermal.toml --out "$d" --force > "$d.log" 2>&1 ||
    { echo "tdem failed: $d.log" >&2; exit 1; }
  # the loop: the run stage's stepping (loop_clock), as LIGGGHTS' "Loop time" is its run's;
  # the stage's wall_clock adds its closing outputs (the last snapshot: LIGGGHTS writes none)
  read -r loop stage ncont tall steps < <(python3 - "$d/summary.json" <<'PY'
import json, sys
s = json.load(open(sys.argv[1]))
run = [st for st in s["stages"] if st["kind"] == "run"][0]
print(run["loop_clock"], run["wall_clock"], s["contacts"]["particle"], s["temperature"]["mean"],
      s["steps"])
PY
)
  [[ $steps == "$STEPS" ]] || echo "warning: tdem ran $steps steps" >&2
  LOOP[tdem_$nt]+="$loop "
  printf '%-24s %10.2f %16s %10s %14s   (stage with its outputs: %.2f s)\n' "tdem $nt thread(s)" \
    "$loop" "$(rate "$loop")" "$ncont" "$tall" "$stage"
}

printf '%-24s %10s %16s %10s %14s\n' "run" "loop [s]" "particle-steps/s" "contacts" "mean T [K]"
for ((round = 1; round <= ROUNDS; round++)); do
  ((ROUNDS > 1)) && echo "round $round/$ROUNDS ($(date -u +%H:%M:%S) UTC)"
  if ((have_liggghts)); then
    for np in 1 2; do run_liggghts $np $round; done
  fi
  for nt in $THREADS; do run_tdem $nt $round; done
done
echo
# a run's time over the rounds: the fastest (the least disturbed by the host) or the median
best() { tr ' ' '\n' <<<"$1" | sed '/^$/d' | sort -g | head -1; }
median() { tr ' ' '\n' <<<"$1" | sed '/^$/d' | sort -g | awk '{v[NR] = $1} END {print NR % 2 ? v[(NR + 1) / 2] : (v[NR / 2] + v[NR / 2 + 1]) / 2}'; }
ratio() { python3 -c "print(f'{$1/$2:.2f}')"; }
declare -A BEST
for k in "${!LOOP[@]}"; do BEST[$k]=$(best "${LOOP[$k]}"); done
if ((ROUNDS > 1)); then
  echo "over $ROUNDS rounds: fastest / median loop [s], and the ratios below are of the fastest runs"
  for k in liggghts_1 liggghts_2 tdem_1 tdem_2; do
    [[ -n ${LOOP[$k]:-} ]] && printf '  %-12s %8.2f / %8.2f   (%s)\n' "$k" "${BEST[$k]}" "$(median "${LOOP[$k]}")" \
      "$(printf '%.2f ' ${LOOP[$k]})"
  done
  echo
fi
for nt in $THREADS; do
  for np in 1 2; do
    [[ -n ${BEST[liggghts_$np]:-} && -n ${BEST[tdem_$nt]:-} ]] &&
      echo "tdem $nt thread(s) vs LIGGGHTS $np proc: $(ratio "${BEST[liggghts_$np]}" "${BEST[tdem_$nt]}")x"
  done
done
[[ -n ${BEST[tdem_1]:-} && -n ${BEST[tdem_2]:-} ]] &&
  echo "tdem 1 -> 2 threads: $(ratio "${BEST[tdem_1]}" "${BEST[tdem_2]}")x"
[[ -n ${BEST[liggghts_1]:-} && -n ${BEST[liggghts_2]:-} ]] &&
  echo "LIGGGHTS 1 -> 2 procs: $(ratio "${BEST[liggghts_1]}" "${BEST[liggghts_2]}")x"
echo "machine: $(lscpu | sed -n 's/^Model name: *//p' | head -1), $(nproc) cores; tdem: $TDEM; outputs in $WORK"
