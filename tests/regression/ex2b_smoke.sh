#!/usr/bin/env bash
# Smoke run of Example 2b (grid 1, first 1 ms), one scalar: the largest crack-tip speed over the
# Rayleigh speed. Bound from physics: a mode-I crack tip cannot outrun the Rayleigh wave (< 1);
# and the crack must have run (a speed above 0.2 c_R) under a load several times its
# initiation stress.
set -u
muppm=$1; py=$2; root=$3; out=$4
rm -rf "$out"
"$muppm" run "$root/cases/ex2b-smoke.yaml" --out "$out" --quiet || { echo "FAIL: run"; exit 1; }
"$py" - "$out" <<'PY'
import csv, re, sys
run = sys.argv[1]
c_r = float(re.search(r"Rayleigh ([0-9.e+]+) m/s", open(f"{run}/run.log").read()).group(1))
ratio = max(float(r["tip_speed"]) for r in csv.DictReader(open(f"{run}/series.csv"))) / c_r
print(f"largest tip speed / c_R = {ratio:.3f} (must lie in (0.2, 1))")
sys.exit(0 if 0.2 < ratio < 1.0 else 1)
PY
