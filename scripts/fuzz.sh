#!/usr/bin/env bash
# Fuzzes the scenario loader with libFuzzer (docs/RELIABILITY.md, "Fuzzing").
#
#   scripts/fuzz.sh [SECONDS]     default 60
#
# Configures build/fuzz with clang++ (-DTDEM_FUZZ=ON: libFuzzer + ASan + UBSan, toml++
# compiled in), builds tests/fuzz/fuzz_scenario.cpp and runs it for SECONDS on the corpus
# build/fuzz/corpus, seeded from examples/ and tests/fuzz/corpus/. Exits 0 when nothing was
# found; otherwise non-zero, with the failing input in build/fuzz/artifacts/ (reproduce:
# build/fuzz/fuzz_scenario build/fuzz/artifacts/crash-...). JOBS (default 2) sets the build
# parallelism.
set -euo pipefail

seconds="${1:-60}"
if ! [[ "$seconds" =~ ^[0-9]+$ ]] || [ "$seconds" -lt 1 ]; then
  echo "usage: scripts/fuzz.sh [SECONDS]   (a whole number of seconds >= 1)" >&2
  exit 2
fi
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="$root/build/fuzz"
jobs="${JOBS:-2}"

# clang (libFuzzer is in its runtime, libclang-rt-dev) and libomp from Debian when missing
if ! command -v clang++ >/dev/null 2>&1 || ! dpkg-query -W -f='${Status}' libclang-rt-dev \
  2>/dev/null | grep -q "install ok installed"; then
  echo "fuzz.sh: installing clang (Debian)"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  $SUDO apt-get install -y -qq --no-install-recommends clang libclang-rt-dev libomp-dev
fi

cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_COMPILER=clang++ -DTDEM_FUZZ=ON -DTDEM_BUILD_TESTS=OFF -DTDEM_BUILD_BENCH=OFF \
  >"$build.configure.log" 2>&1 || { cat "$build.configure.log" >&2; exit 2; }
cmake --build "$build" --target fuzz_scenario -j "$jobs"

seeds="$build/seeds"
rm -rf "$seeds"
mkdir -p "$seeds" "$build/corpus" "$build/artifacts"
cp "$root"/examples/*.toml "$root"/examples/studies/*.toml "$root"/tests/fuzz/corpus/*.toml \
  "$seeds"/

echo "fuzz.sh: fuzzing the scenario loader for ${seconds} s (corpus $build/corpus)"
# -timeout: an input that takes more than 10 s is a hang; -rss_limit_mb: more than 2 GB a
# runaway allocation. Leaks are reported at exit (LeakSanitizer).
status=0
"$build/fuzz_scenario" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
  -max_len=65536 -dict="$root/tests/fuzz/scenario.dict" -print_final_stats=1 \
  -artifact_prefix="$build/artifacts/" "$build/corpus" "$seeds" || status=$?
if [ "$status" -ne 0 ]; then
  echo "fuzz.sh: the fuzzer found a failure (exit $status); the input is in $build/artifacts/" >&2
  exit 1
fi
echo "fuzz.sh: no crash, leak, undefined behaviour or timeout in ${seconds} s"
