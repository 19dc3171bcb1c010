#!/usr/bin/env bash
# V8's neighbours (docs/validation.md, "V8 matrix"): the Terzaghi column of terzaghi.yaml with
# another width, fractional-step order, bulk solver, sides and drainage, run to the given
# consolidation times T_v and compared with the series solution (check_terzaghi.py): within the
# bound at every body point, or, where the run stops, stopped by the instability guard (status 3).
# No variant may exit 0 with fields that are not finite.
# Usage: terzaghi_matrix.sh MUPPM PY DIR OUT WIDTH ROWS ORDER BULK SIDES DRAINAGE "TV1 TV2 ..." [BOUND]
#   BULK explicit|implicit|petsc (implicit, solved by PETSc's KSP)
#   SIDES symmetry|free; DRAINAGE single (drained top, no-flow base) | double (drained top and base) |
#   base (an impermeable loaded top, a drained base)
set -u
muppm=$1; py=$2; here=$3; out=$4; width=$5; rows=$6; order=$7; bulk=$8; sides=$9; drainage=${10}; tvs=${11}; bound=${12:-0.05}
rm -rf "$out"; mkdir -p "$out"
"$py" - "$here/terzaghi.yaml" "$out/case.yaml" "$width" "$rows" "$order" "$bulk" "$sides" "$drainage" "$tvs" <<'PY' || exit 1
import sys
import yaml
base, target, width, rows, order, bulk, sides, drainage, tvs = sys.argv[1:]
case = yaml.safe_load(open(base))
width, rows = int(width), int(rows)
H = float(case["domain"]["box"]["max"][1])
case["name"] = f"terzaghi-{width}x{rows}-{order}-{bulk}-{sides}-{drainage}"
case["domain"] = {"box": {"min": [0, 0], "max": [width * H / rows, H]}, "points": [width, rows]}
case["fluid"]["order"], case["fluid"]["bulk_flow"] = order, "implicit" if bulk == "petsc" else bulk
if bulk == "petsc":  # the implicit step's solve through PETSc's KSP
    case["fluid"]["bulk_solver"] = "petsc"
top = [b for b in case["boundaries"] if b["face"] == "top"][0]
bottom = {"face": "bottom", "displacement": {"y": 0}, "pressure": 0} if drainage != "single" else {"face": "bottom", "symmetry": True}
if drainage == "base":  # loaded through an impermeable plate, drained through the base
    top = {"face": "top", "traction": top["traction"]}
case["boundaries"] = [bottom, top] + ([{"face": "left", "symmetry": True}, {"face": "right", "symmetry": True}] if sides == "symmetry" else [])
# The snapshot times of the requested T_v (c_v of check_terzaghi.py; drainage length H or H/2).
E, nu, phi = (float(case["material"][k]) for k in ("youngs_modulus", "poissons_ratio", "porosity"))
f = case["fluid"]
a_q = (1 + nu) * (1 - 2 * nu) / E
a_p = a_q / (1 - nu) if sides == "symmetry" else 2 * a_q  # 1 / (lambda + 2 mu), or free sides
cv = float(f["permeability"]) / float(f["water"]["viscosity"]) / (phi / float(f["water"]["bulk_modulus"]) + a_p)
length = H / 2 if drainage == "double" else H
times = [float(tv) * length**2 / cv for tv in tvs.split()]
case["time"] = {"end": max(times)}
case["output"] = {"times": times, "fields": ["pore_pressure"], "series_every": 1000}
yaml.safe_dump(case, open(target, "w"), sort_keys=False)
PY
"$muppm" run "$out/case.yaml" --out "$out/run" --quiet --threads 1 2> "$out/stderr"; rc=$?
cat "$out/stderr"
if [ $rc -eq 3 ]; then
  grep -q "UNSTABLE" "$out/run/run.log" || { echo "FAIL: exit 3 without the guard's reason in run.log"; exit 1; }
  echo "STOPPED by the instability guard (status 3): not a supported combination"; exit 1
fi
[ $rc -eq 0 ] || { echo "FAIL: exit status $rc"; exit 1; }
"$py" "$here/check_terzaghi.py" "$out/run" "$bound"
