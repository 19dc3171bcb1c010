#!/usr/bin/env bash
# Smoke run of Example 2a (grid 1, first 1 ms), one scalar: the leading crack tip's x at 1 ms.
# Bounds from physics: 10 MPa is several times the static initiation stress of the 0.5 m edge
# crack, so the crack must have run past x = 0.8 m; no crack tip outruns the Rayleigh wave, so
# tip_x <= 0.5 m + c_R t.
set -u
muppm=$1; py=$2; root=$3; out=$4
rm -rf "$out"
"$muppm" run "$root/cases/ex2a-smoke.yaml" --out "$out" --quiet || { echo "FAIL: run"; exit 1; }
"$py" - "$out" <<'PY'
import csv, re, sys
run = sys.argv[1]
c_r = float(re.search(r"Rayleigh ([0-9.e+]+) m/s", open(f"{run}/run.log").read()).group(1))
last = list(csv.DictReader(open(f"{run}/series.csv")))[-1]
t, x = float(last["time"]), float(last["tip_x"])
bound = 0.5 + c_r * t
print(f"tip x at t = {t:.3e} s: {x:.3f} m (must lie in (0.8, {bound:.3f}])")
sys.exit(0 if 0.8 < x <= bound else 1)
PY
