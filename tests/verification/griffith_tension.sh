#!/usr/bin/env bash
# Quasi-static toughness of the bond-work criterion (44)-(45): a Griffith crack under slowly
# ramped remote tension must start to grow at the LEFM stress K_Ic / (F (pi a)^1/2), within 10 %
# (K_Ic = (G_cr E')^1/2, F = sec(pi a / 2W)^1/2 for the plate's width 2W), and then run through
# the plate (load control: unstable once it grows). W_cr off by a factor f moves it by f^1/2.
set -u
muppm=$1; py=$2; dir=$3; out=$4
rm -rf "$out"
"$muppm" run "$dir/griffith_tension.yaml" --out "$out" --quiet || { echo "FAIL: run"; exit 1; }
"$py" - "$out" <<'PY'
import csv, math, sys
out = sys.argv[1]
rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(open(f"{out}/series.csv"))]
K, G, g_cr, rate, a, width = 1.42e10, 1.13e10, 100.0, 6.25e4, 0.45, 3.0
E, nu = 9 * K * G / (3 * K + G), (3 * K - 2 * G) / (2 * (3 * K + G))
k_ic = math.sqrt(g_cr * E / (1 - nu * nu))
lefm = k_ic / (math.sqrt(1 / math.cos(math.pi * a / (2 * width))) * math.sqrt(math.pi * a))
start = rows[1]["broken_bonds"]
first = next((r for r in rows if r["broken_bonds"] > start), None)
if first is None:
    print("FAIL: the crack never grew"); sys.exit(1)
sigma = rate * first["time"]
ok = abs(sigma / lefm - 1) < 0.10
print(("ok: " if ok else "FAIL: ") + f"first growth at sigma = {sigma / 1e6:.3f} MPa, LEFM {lefm / 1e6:.3f} MPa "
      f"({100 * (sigma / lefm - 1):+.1f} %; 10 %)")
through = rows[-1]["tip_x"] > 0.9 * width
print(("ok: " if through else "FAIL: ") + f"the crack runs through: tip at {rows[-1]['tip_x']:.3f} m of {width} m")
sys.exit(0 if ok and through else 1)
PY
