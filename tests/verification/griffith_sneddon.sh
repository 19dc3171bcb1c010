#!/usr/bin/env bash
# A pressurised Griffith crack opens as Sneddon's ellipse within 5 % over |x| < 0.8 a
# (griffith_sneddon.yaml, check_griffith_pressure.py).
set -u
muppm=$1; py=$2; dir=$3; out=$4
rm -rf "$out"
"$muppm" run "$dir/griffith_sneddon.yaml" --out "$out" --quiet || { echo "FAIL: run"; exit 1; }
read -r E nu <<< "$("$py" -c "K, G = 1.42e10, 1.13e10; print(9 * K * G / (3 * K + G), (3 * K - 2 * G) / (2 * (3 * K + G)))")"
"$py" "$dir/check_griffith_pressure.py" "$out" 4.0 1.0e6 0.45 4.0 0.05 "$E" "$nu" 0.05
