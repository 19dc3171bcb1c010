#!/usr/bin/env bash
# Breakdown of a Griffith crack of half-length A (docs/hydraulic-fracture.md, "Breakdown"), V11's
# rock and grid in a 3 x 4 m block: under remote tension its first bond must break at the LEFM
# stress K_Ic / (F (pi a)^1/2) within 10 % (F = sec(pi a / 2W)^1/2, W = 3 m, for a <= 0.5 m; W_cr
# off by a factor f moves it by f^1/2) and the crack then run through the plate (load control); loaded by a crack
# pressure instead (a dry skeleton, the same time function), it must first break at the same value
# within 5 %: by superposition both have the same stress intensity. With saturated, undrained pore
# water and its crack sealed, it breaks later (the suction's shielding) and runs through (the
# crack's water cavitates, formulation.md §5). Confined by 5 MPa on every face (contact (50) on) and
# pressurised beyond that, it breaks at about the same net pressure (10 %).
# Usage: griffith_breakdown.sh MUPPM PYTHON DIR OUT A S0 END (S0: the load reached at 4 s, Pa).
set -u
muppm=$1; py=$2; dir=$3; out=$4; a=$5; s0=$6; end=$7
rm -rf "$out"; mkdir -p "$out"
s1=$("$py" -c "print($s0 + 1.0e6)")
sed -e "s/@A@/$a/g" -e "s/@S0@/$s0/g" -e "s/@S1@/$s1/g" -e "s/@END@/$end/g" "$dir/griffith_tension.yaml" > "$out/tension.yaml"
# The variants of the remote-tension case: the crack pressurised by the same time function in a
# dry skeleton (faces free), the same confined, and the tension case with saturated, undrained pore
# water (a sealed, water-filled crack pulled open: its water must cavitate, not stop the run). The
# pressurised and confined runs are checked only at their first breakage: they stop there
# (time.stop_at_breakage).
"$py" - "$out" <<'PY'
import sys, yaml
out = sys.argv[1]
case = yaml.safe_load(open(f"{out}/tension.yaml"))
pressure = dict(case, name="griffith-pressure")
pressure["fluid"] = {"bulk_water": False, "retention": {"model": "saturated"},
                     "crack_pressure": case["boundaries"][1]["traction"]["y"]}
pressure["boundaries"] = case["boundaries"][:1]
# The pressurised crack in a rock confined by SC on every face: the confinement and the crack's
# water rise together to SC over the first second (the crack stays shut, its faces held by contact
# (50)), and from 2.4 s on the crack pressure rises as the unconfined one's. The net pressure
# p - SC must break it about where the unconfined one broke.
sc, delay = 5.0e6, 2.4
rise = case["boundaries"][1]["traction"]["y"]["points"]
def ramp(value): return {"function": "table", "points": [[0.0, 0.0], [1.0, value], [1000.0, value]]}
confined = dict(case, name="griffith-confined")
confined["fluid"] = {"bulk_water": False, "retention": {"model": "saturated"},
                     "crack_pressure": {"function": "table", "points": [[0.0, 0.0], [1.0, sc]] + [[t + delay, sc + p] for t, p in rise]}}
confined["fracture"] = dict(case["fracture"], contact=True)
confined["boundaries"] = [case["boundaries"][0], {"face": "top", "traction": {"y": ramp(-sc)}},
                          {"face": "bottom", "traction": {"y": ramp(sc)}}, {"face": "right", "traction": {"x": ramp(-sc)}}]
confined["time"] = dict(case["time"], end=case["time"]["end"] + delay, stop_at_breakage=True)
confined["output"] = dict(case["output"], times=[case["time"]["end"] + delay])
pressure["time"] = dict(case["time"], stop_at_breakage=True)
sealed = dict(case, name="griffith-sealed")
sealed["fluid"] = {"hydraulic_conductivity": 1.0e-14, "retention": {"model": "saturated"}, "order": "fluid_first"}
for name, variant in (("pressure", pressure), ("sealed", sealed), ("confined", confined)):
    yaml.safe_dump(variant, open(f"{out}/{name}.yaml", "w"), sort_keys=False)
PY
for kind in tension pressure sealed confined; do
  "$muppm" run "$out/$kind.yaml" --out "$out/$kind" --quiet || { echo "FAIL: run $kind"; exit 1; }
done
"$py" - "$out" "$a" "$s0" <<'PY'
import csv, math, sys
out, a, s0 = sys.argv[1], float(sys.argv[2]), float(sys.argv[3])
K, G, g_cr, rate, width = 1.42e10, 1.13e10, 100.0, 6.25e4, 3.0
E, nu = 9 * K * G / (3 * K + G), (3 * K - 2 * G) / (2 * (3 * K + G))
lefm = math.sqrt(g_cr * E / (1 - nu * nu)) / (math.sqrt(1 / math.cos(math.pi * a / (2 * width))) * math.sqrt(math.pi * a))
def load(t): return s0 * t / 4.0 if t <= 4.0 else s0 + rate * (t - 4.0)
def run(kind, delay=0.0):
    rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(open(f"{out}/{kind}/series.csv"))]
    start = rows[1]["broken_bonds"]
    first = next((r for r in rows if r["broken_bonds"] > start), None)
    if first is None:
        print(f"FAIL: the {kind}-loaded crack never grew (its run ends at {rows[-1]['time']:.1f} s, "
              f"{load(max(0.0, rows[-1]['time'] - delay)) / 1e6:.4f} MPa)"); sys.exit(1)
    return load(max(0.0, first["time"] - delay)), rows[-1]
ok = True
def check(good, text):
    global ok
    ok &= bool(good)
    print(("ok: " if good else "FAIL: ") + text)
sigma, last = run("tension")
# F holds for the plate's width; its height (2 x 2 m) adds to K_I once a/H is no longer small, so
# the LEFM stress is a check only for a <= 0.5 m (a/H <= 1/4); the pressure/tension ratio is exact.
text = f"a = {a} m: remote tension first breaks at {sigma / 1e6:.4f} MPa, LEFM {lefm / 1e6:.4f} MPa ({100 * (sigma / lefm - 1):+.1f} %"
if a <= 0.5:
    check(abs(sigma / lefm - 1) < 0.10, text + "; 10 %)")
else:
    print("info: " + text + "; the block's height adds to K_I, not checked)")
check(last["tip_x"] > 0.9 * width, f"the crack under tension runs through: tip at {last['tip_x']:.3f} m of {width} m")
# The runs that stop at their first breakage (time.stop_at_breakage) end on it: their last row is
# the first with more broken bonds than at the start, and run.log says so.
for kind in ("pressure", "confined"):
    rows = [float(r["broken_bonds"]) for r in csv.DictReader(open(f"{out}/{kind}/series.csv"))]
    stopped = "(time.stop_at_breakage)" in open(f"{out}/{kind}/run.log").read()
    check(stopped and rows[-1] > rows[0] and rows[-2] == rows[0], f"the {kind} run stopped at its first breakage")
p, _ = run("pressure")
check(abs(p / sigma - 1) < 0.05, f"the pressurised crack first breaks at {p / 1e6:.4f} MPa: {p / sigma:.3f} x the remote "
      f"tension's ({p / lefm:.3f} x LEFM; 1.00 +- 0.05)")
# Confined by SC and pressurised beyond it: by superposition the net pressure has the unconfined
# crack's stress intensity. Measured 1.085 x (the bonds ahead of the tip start compressed by SC and
# the bond work counts from there; 1.089 x without contact: here the crack's water holds the faces).
net, _ = run("confined", 2.4)
check(abs(net / p - 1) < 0.10, f"confined by 5 MPa, the crack first breaks at a net pressure of {net / 1e6:.4f} MPa: "
      f"{net / p:.3f} x the unconfined one's (1.00 +- 0.10)")
# The undrained pore water's suction shields the tip (the bond work sees effective states): the
# sealed crack breaks later than the dry one, by less than the tension the suction could take
# (Skempton's B = 0.45 of the mean stress), and then runs through with its water cavitated.
wet, last = run("sealed")
check(1.02 < wet / sigma < 1.45, f"the sealed, saturated crack first breaks at {wet / 1e6:.4f} MPa: {wet / sigma:.3f} x the "
      f"dry one's (the undrained suction's shielding; 1.02 .. 1.45)")
check(last["tip_x"] > 0.9 * width, f"the sealed crack runs through: tip at {last['tip_x']:.3f} m of {width} m")
sys.exit(0 if ok else 1)
PY
