#!/usr/bin/env bash
# A confined hydraulic fracture keeps its damage on its line (issue 13; docs/hydraulic-fracture.md,
# "V14"): kgd_viscosity_confined.yaml (10 MPa across the crack, 15 MPa along it) for its first
# 20 s. With the breakdown reference counted over the confinement (fracture.confining_stress, (46a))
# the fractured points stay on the two rows beside the crack line and the crack grows past the
# pre-crack; counted from the whole crack pressure (confining_stress 0) the bonds beside the faces
# take half of a reference of the confinement's size and the damage spreads along the faces
# (13 rows by 20 s): that run must spread over more than 6 rows, or the check could not tell.
set -u
muppm=$1; py=$2; dir=$3; out=$4
rm -rf "$out"; mkdir -p "$out"
for variant in over whole; do
  value=$([ $variant = over ] && echo 1.0e7 || echo 0)
  sed -e 's/^  end: 64.0$/  end: 20.0/' -e 's/^  times: \[32.0, 48.0, 64.0\]$/  times: [20.0]/' \
      -e "s/^  confining_stress: 1.0e7$/  confining_stress: $value/" "$dir/kgd_viscosity_confined.yaml" > "$out/$variant.yaml"
  grep -q "confining_stress: $value" "$out/$variant.yaml" && grep -q "end: 20.0" "$out/$variant.yaml" ||
    { echo "FAIL: kgd_viscosity_confined.yaml's lines changed"; exit 1; }
  "$muppm" run "$out/$variant.yaml" --out "$out/$variant" --quiet || { echo "FAIL: the run ($variant)"; exit 1; }
done
"$py" - "$out" <<'PY'
import glob, sys
import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy
out = sys.argv[1]
def fractured(variant):
    r = vtk.vtkXMLUnstructuredGridReader(); r.SetFileName(sorted(glob.glob(f"{out}/{variant}/fields/step_*.vtu"))[-1]); r.Update()
    g = r.GetOutput()
    X = vtk_to_numpy(g.GetPoints().GetData())
    return X[vtk_to_numpy(g.GetPointData().GetArray("fractured")) > 0]
ok = True
for variant, most, least in (("over", 2, 1), ("whole", None, 7)):
    X = fractured(variant)
    rows = len(np.unique(np.round(X[:, 1], 6)))
    tip = X[:, 0].max()
    good = (most is None or rows <= most) and rows >= least
    if variant == "over":
        good = good and tip > 0.45 + 0.05  # past the pre-crack's last row of points
    counted = "over the confinement" if variant == "over" else "from the whole crack pressure"
    print(("ok: " if good else "FAIL: ") + f"reference {counted}: {len(X)} fractured points on {rows} rows, "
          f"the farthest at x = {tip:.3f} m")
    ok &= good
sys.exit(0 if ok else 1)
PY
