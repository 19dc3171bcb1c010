#!/usr/bin/env bash
# Smoke run of an example case (Examples 2-4: the first 1-1.5 ms; Example 1: the first 30-40 s) checked
# (tests/regression/check_crack_smoke.py says which bound and why).
set -u
muppm=$1; py=$2; root=$3; out=$4; case_name=$5; check=$6
rm -rf "$out"
"$muppm" run "$root/cases/$case_name.yaml" --out "$out" --quiet || { echo "FAIL: run"; exit 1; }
"$py" "$root/tests/regression/check_crack_smoke.py" "$out" "$check"
