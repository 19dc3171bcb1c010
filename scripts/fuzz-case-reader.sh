#!/usr/bin/env bash
# Builds the case reader's fuzz target with clang (libFuzzer + AddressSanitizer + UBSan, in
# build-fuzz/) and runs it for a fixed budget (FUZZ_SECONDS, default 120) over a corpus made of the
# shipped cases and the broken ones of tests/cli/broken. Exit status non-zero on any crash; the
# input that crashed is left in build-fuzz/ (crash-*).
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=${FUZZ_SECONDS:-120}
build=build-fuzz
mkdir -p "$build"
cmake -S . -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ -DMUPPM_FUZZ=ON \
  -DMUPPM_TESTS=OFF -DMUPPM_BENCH=OFF > "$build/build.log" 2>&1 || { cat "$build/build.log"; exit 1; }
cmake --build "$build" --target muppm_fuzz_case_reader >> "$build/build.log" 2>&1 || { tail -40 "$build/build.log"; exit 1; }
corpus="$build/corpus"
rm -rf "$corpus"; mkdir -p "$corpus"
cp cases/*.yaml tests/cli/broken/*.yaml tests/verification/*.yaml "$corpus"/
cd "$build"
echo "fuzz: the case reader for ${seconds} s over $(ls corpus | wc -l) seed cases"
ASAN_OPTIONS=detect_leaks=1 ./bin/muppm_fuzz_case_reader -max_total_time="$seconds" -max_len=16384 -timeout=10 \
  -rss_limit_mb=4096 -print_final_stats=1 corpus 2>&1 | tail -25
