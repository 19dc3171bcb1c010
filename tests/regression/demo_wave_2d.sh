#!/usr/bin/env bash
# Smoke run of the demo case: the P-wave pulse front must travel at the P-wave speed, and the
# plotting tool must draw the snapshots.
set -u
muppm=$1; py=$2; root=$3; out=$4
rm -rf "$out"
"$muppm" run "$root/cases/demo-wave-2d.yaml" --out "$out" --quiet || { echo "FAIL: run"; exit 1; }
"$py" "$root/tests/regression/check_wave_front.py" "$out" || exit 1
"$py" "$root/tools/plot_fields.py" "$out" || { echo "FAIL: plot"; exit 1; }
n=$(ls "$out"/figures/*.png 2>/dev/null | wc -l)
[ "$n" -ge 6 ] || { echo "FAIL: $n figures"; exit 1; }
echo ok
