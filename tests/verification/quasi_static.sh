#!/usr/bin/env bash
# Quasi-static solid (time.quasi_static: mass scaling with adaptive damping): a plane-strain plate
# with symmetry on the left and bottom faces under an end traction ramped to 1 MPa over 0.5 s, run
# at a step 684 times the dynamic stable limit, must end at the static elastic solution
# (eps_xx = sigma (1 - nu^2)/E, eps_yy = -sigma nu (1 + nu)/E, u_x = eps_xx x) with its kinetic
# energy gone.
set -u
muppm=$1; py=$2; dir=$3; out=$4
rm -rf "$out"
"$muppm" run "$dir/quasi_static.yaml" --out "$out" --quiet || { echo "FAIL: run"; exit 1; }
grep -q "quasi-static solid: masses and micro-inertias x" "$out/run.log" || { echo "FAIL: run.log lacks the mass scaling"; exit 1; }
"$py" - "$out" <<'PY' || exit 1
import csv, glob, re, sys
import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy
out = sys.argv[1]
E, nu, sigma = 2.0e10, 0.2, 1.0e6
r = vtk.vtkXMLUnstructuredGridReader(); r.SetFileName(sorted(glob.glob(f"{out}/fields/step_*.vtu"))[-1]); r.Update()
g = r.GetOutput()
X = vtk_to_numpy(g.GetPoints().GetData()); u = vtk_to_numpy(g.GetPointData().GetArray("displacement"))
eps = vtk_to_numpy(g.GetPointData().GetArray("strain"))
body = (X[:, 0] > 0) & (X[:, 0] < 0.2) & (X[:, 1] > 0) & (X[:, 1] < 0.05)
mid = body & (X[:, 0] > 0.05) & (X[:, 0] < 0.15) & (X[:, 1] > 0.015) & (X[:, 1] < 0.035)
exx, eyy = sigma * (1 - nu**2) / E, -sigma * nu * (1 + nu) / E
edge = body & (np.abs(X[:, 0] - 0.1975) < 1e-4)
ux = u[edge, 0].mean()
rows = list(csv.DictReader(open(f"{out}/series.csv")))
kin, strain = float(rows[-1]["kinetic"]), float(rows[-1]["strain"])
checks = [("eps_xx (mid)", eps[mid, 0].mean(), exx, 0.01), ("eps_yy (mid)", eps[mid, 4].mean(), eyy, 0.02),
          ("u_x at x = 0.1975 m", ux, exx * 0.1975, 0.02)]
ok = True
for name, got, want, tol in checks:
    good = abs(got / want - 1) < tol
    ok &= good
    print(f"{'ok' if good else 'FAIL'}: {name} {got:.5g}, static {want:.5g} ({100 * (got / want - 1):+.2f} %, within {100 * tol:.0f} %)")
# run.log's crossing time: the plate's 0.2 m at the S wave slowed by the mass scaling's square root.
log = open(f"{out}/run.log").read()
c_s = float(re.search(r"S ([0-9.e+-]+) m/s", log).group(1))
scale = float(re.search(r"micro-inertias x ([0-9.e+-]+)", log).group(1))
crossing = float(re.search(r"\(0.2 m\) in ([0-9.e+-]+) s", log).group(1))
good = abs(crossing / (0.2 * scale**0.5 / c_s) - 1) < 1e-3
ok &= good
print(f"{'ok' if good else 'FAIL'}: run.log: the scaled S wave crosses the plate in {crossing:.4g} s (0.2 m x {scale:.4g}^1/2 / {c_s:.6g} m/s)")
good = kin < 1e-4 * strain
ok &= good
print(f"{'ok' if good else 'FAIL'}: kinetic energy at the end {kin:.3g} J against the strain energy {strain:.3g} J (< 1e-4)")
sys.exit(0 if ok else 1)
PY

# Quasi-static fracture: after every step that breaks bonds the solid relaxes at the frozen load
# until a relaxation step breaks nothing; the edge crack must run through the plate, and no step
# may end still breaking bonds after the cap.
"$muppm" run "$dir/quasi_static_crack.yaml" --out "$out-crack" --quiet || { echo "FAIL: crack run"; exit 1; }
"$py" - "$out-crack" <<'PY'
import csv, re, sys
out = sys.argv[1]
log = open(f"{out}/run.log").read()
m = re.search(r"quasi-static breakage: (\d+) relaxation pseudo-steps in all, at most (\d+) after one step; (\d+) step\(s\) still breaking", log)
if not m:
    print("FAIL: run.log lacks the breakage line"); sys.exit(1)
total, most, capped = map(int, m.groups())
rows = list(csv.DictReader(open(f"{out}/series.csv")))
precut, end = int(rows[0]["broken_bonds"]), rows[-1]
ok = True
for name, good in [(f"relaxation pseudo-steps {total} (most {most} after one step) > 0", total > 0),
                   (f"steps still breaking after the cap: {capped}", capped == 0),
                   (f"broken bonds {precut} -> {end['broken_bonds']}, tip x at the end {float(end['tip_x']):.4f} m > 0.19", int(end["broken_bonds"]) > precut and float(end["tip_x"]) > 0.19)]:
    print(f"{'ok' if good else 'FAIL'}: {name}")
    ok &= good
sys.exit(0 if ok else 1)
PY
