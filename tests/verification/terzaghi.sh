#!/usr/bin/env bash
# V8: run the Terzaghi column and compare it with the series solution.
set -u
muppm=$1; py=$2; here=$3; out=$4
rm -rf "$out"
# One thread: ctest -j2 runs another test beside it.
"$muppm" run "$here/terzaghi.yaml" --out "$out" --quiet --threads 1 || { echo "FAIL: run"; exit 1; }
"$py" "$here/check_terzaghi.py" "$out"
