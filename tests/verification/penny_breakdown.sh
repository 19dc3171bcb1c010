#!/usr/bin/env bash
# The penny crack's breakdown at 3 delta (docs/hydraulic-fracture.md, "V15"): V15's octant, rock
# and pre-crack (radius 0.93 m) without the injection, dry, loaded by the same time function
# (1 MPa at 2 s, then 50 kPa/s) once as a remote tension on the far face z = 4.2 m and once as a
# prescribed crack pressure, each run stopped at its first breakage (time.stop_at_breakage). The
# remote tension must first break within 10 % of LEFM's 2 sigma (a/pi)^1/2 = K_Ic, the crack
# pressure at 1.00 +- 0.05 x the remote tension's (by superposition the same stress intensity).
# Usage: penny_breakdown.sh MUPPM PYTHON DIR OUT (two one-thread runs side by side, ~5 min).
set -u
muppm=$1; py=$2; dir=$3; out=$4
rm -rf "$out"; mkdir -p "$out"
"$py" - "$dir/penny.yaml" "$out" <<'PY'
import sys, yaml
penny, out = yaml.safe_load(open(sys.argv[1])), sys.argv[2]
load = {"function": "table", "points": [[0.0, 0.0], [2.0, 1.0e6], [50.0, 3.4e6]]}
tension = dict(penny, name="penny-tension")
tension.pop("fluid")
tension["fracture"] = {"energy_release_rate": penny["fracture"]["energy_release_rate"], "precracks": penny["fracture"]["precracks"]}
tension["boundaries"] = penny["boundaries"] + [{"face": "front", "traction": {"z": load}}]
tension["time"] = {"end": 20.0, "step": 0.05, "quasi_static": {}, "stop_at_breakage": True}
tension["output"] = {"times": [20.0], "series_every": 20, "fields": ["damage"]}
pressure = dict(tension, name="penny-pressure", boundaries=penny["boundaries"],
                fluid={"bulk_water": False, "retention": {"model": "saturated"}, "crack_pressure": load})
for name, case in (("tension", tension), ("pressure", pressure)):
    yaml.safe_dump(case, open(f"{out}/{name}.yaml", "w"), sort_keys=False)
PY
for kind in tension pressure; do
  OMP_NUM_THREADS=1 "$muppm" run "$out/$kind.yaml" --out "$out/$kind" --quiet > "$out/$kind.out" 2>&1 &
done
wait
"$py" - "$out" <<'PY'
import csv, math, sys
out = sys.argv[1]
K, G, g_cr, a = 1.42e10, 1.13e10, 100.0, 0.93
E, nu = 9 * K * G / (3 * K + G), (3 * K - 2 * G) / (2 * (3 * K + G))
lefm = math.sqrt(g_cr * E / (1 - nu * nu)) * math.sqrt(math.pi) / (2 * math.sqrt(a))
def load(t): return 1e6 * t / 2.0 if t <= 2.0 else 1e6 + 5e4 * (t - 2.0)
def first_breakage(kind):
    rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(open(f"{out}/{kind}/series.csv"))]
    first = next((r for r in rows if r["broken_bonds"] > rows[0]["broken_bonds"]), None)
    if first is None:
        print(f"FAIL: the {kind}-loaded penny never broke (to {load(rows[-1]['time']) / 1e6:.3f} MPa)"); sys.exit(1)
    return load(first["time"])
ok = True
sigma, p = first_breakage("tension"), first_breakage("pressure")
for good, text in ((abs(sigma / lefm - 1) < 0.10, f"remote tension first breaks at {sigma / 1e6:.4f} MPa: {sigma / lefm:.3f} x LEFM's {lefm / 1e6:.4f} MPa (1.00 +- 0.10)"),
                   (abs(p / sigma - 1) < 0.05, f"the crack pressure first breaks at {p / 1e6:.4f} MPa: {p / sigma:.3f} x the remote tension's (1.00 +- 0.05)")):
    ok &= good
    print(("ok: " if good else "FAIL: ") + text)
sys.exit(0 if ok else 1)
PY
