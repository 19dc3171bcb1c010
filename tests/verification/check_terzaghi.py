"""V8: the pore pressure of the Terzaghi column (terzaghi.yaml) against the series solution at
T_v = 0.05, 0.2, 0.5, within 5 % of the initial excess pressure p0 at every depth.

Undrained loading of a confined column: p0 = sigma / (1 + C M) with M = lambda + 2 mu and the
storage C = phi / K_w; consolidation coefficient c_v = (k / mu_w) / (1/M + C). The load ramps
over t_r: the reference is the step solution averaged over the ramp (superposition)."""
import sys
import xml.etree.ElementTree as ET

import numpy as np
import vtk
import yaml
from vtk.util.numpy_support import vtk_to_numpy

run = sys.argv[1]
case = yaml.safe_load(open(f"{run}/case.yaml"))
m, f = case["material"], case["fluid"]
E, nu, phi = (float(m[k]) for k in ("youngs_modulus", "poissons_ratio", "porosity"))  # YAML 1.1 reads 5.0e9 as text
lam, mu = E * nu / ((1 + nu) * (1 - 2 * nu)), E / (2 * (1 + nu))
M = lam + 2 * mu
C = phi / float(f["water"]["bulk_modulus"])
cv = float(f["permeability"]) / float(f["water"]["viscosity"]) / (1 / M + C)
load = case["boundaries"][3]["traction"]["y"]
sigma, ramp = -float(load["value"]), float(load["ramp_time"])
H = float(case["domain"]["box"]["max"][1])
p0 = sigma / (1 + C * M)


def step_solution(z, t):  # z: depth below the drained top
    if t <= 0:
        return 1.0
    k = np.arange(400)
    Mk = np.pi * (2 * k + 1) / 2
    return float(np.sum(2 / Mk * np.sin(Mk * z / H) * np.exp(-Mk**2 * cv * t / H**2)))


def reference(z, t):
    taus = np.linspace(0, min(t, ramp), 201)
    return p0 * np.mean([step_solution(z, t - s) for s in taus]) * min(t, ramp) / ramp


failed = False
for ds in ET.parse(f"{run}/fields.pvd").getroot().iter("DataSet"):
    t = float(ds.get("timestep"))
    if t == 0:
        continue
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(f"{run}/{ds.get('file')}")
    reader.Update()
    out = reader.GetOutput()
    X = vtk_to_numpy(out.GetPoints().GetData())
    p = vtk_to_numpy(out.GetPointData().GetArray("pore_pressure"))
    W = float(case["domain"]["box"]["max"][0])
    column = (X[:, 0] > 0) & (X[:, 0] < W) & (X[:, 1] > 0) & (X[:, 1] < H)
    errors = [abs(pp - reference(H - y, t)) / p0 for y, pp in zip(X[column, 1], p[column])]
    worst = max(errors)
    ok = worst <= 0.05
    failed |= not ok
    print(f"T_v = {cv * t / H**2:.3f}: largest |p - p_series| / p0 = {worst:.4f} over {len(errors)} depths "
          f"({'ok' if ok else 'FAIL'}, bound 0.05)")
print(f"p0 = {p0:.6g} Pa, c_v = {cv:.6g} m^2/s")
sys.exit(1 if failed else 0)
