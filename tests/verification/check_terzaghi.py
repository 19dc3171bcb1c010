"""V8: the pore pressure of a Terzaghi column (terzaghi.yaml and the matrix of terzaghi_matrix.sh)
against the series solution at the snapshot times, within a bound (default 5 %) of the initial
excess pressure p0 at every body point.

The column is read from the run's case.yaml: its width, whether its sides are symmetry layers
(confined, the 1-D oedometer) or free (plane strain with zero lateral total stress), and whether
its base is drained too (a pressure face: drainage length H/2) or a no-flow symmetry plane, or
the load comes through an impermeable top and the water leaves through the base.
With the volumetric strain e_v = a_q q - a_p p under the top load q (compression positive),
  confined: a_q = a_p = 1/M, M = lambda + 2 mu;
  free:     a_q = (1 + nu)(1 - 2 nu)/E, a_p = 2 a_q (sigma_xx = 0, sigma_zz from plane strain),
and the storage C = phi / K_w, the mass balance is (C + a_p) dp/dt = a_q dq/dt + (k / mu_w) p'':
undrained p0 = a_q q / (C + a_p), consolidation coefficient c_v = (k / mu_w) / (C + a_p). The load
ramps over t_r: the reference is the step solution averaged over the ramp (superposition).

Usage: check_terzaghi.py RUN [BOUND]; prints one line per snapshot and exits 1 when one is off."""
import sys
import xml.etree.ElementTree as ET

import numpy as np
import vtk
import yaml
from vtk.util.numpy_support import vtk_to_numpy

run = sys.argv[1]
bound = float(sys.argv[2]) if len(sys.argv) > 2 else 0.05
case = yaml.safe_load(open(f"{run}/case.yaml"))
m, f = case["material"], case["fluid"]
E, nu, phi = (float(m[k]) for k in ("youngs_modulus", "poissons_ratio", "porosity"))  # YAML 1.1 reads 5.0e9 as text
lam, mu = E * nu / ((1 + nu) * (1 - 2 * nu)), E / (2 * (1 + nu))
faces = {b["face"]: b for b in case["boundaries"]}
confined = faces.get("left", {}).get("symmetry", False)
top_drained = "pressure" in faces["top"]
double_drained = top_drained and "pressure" in faces.get("bottom", {})
if confined:
    a_q = a_p = 1 / (lam + 2 * mu)
else:
    a_q = (1 + nu) * (1 - 2 * nu) / E
    a_p = 2 * a_q
C = phi / float(f["water"]["bulk_modulus"])
cv = float(f["permeability"]) / float(f["water"]["viscosity"]) / (C + a_p)
load = faces["top"]["traction"]["y"]
sigma, ramp = -float(load["value"]), float(load["ramp_time"])
box = case["domain"]["box"]
W, H = float(box["max"][0]), float(box["max"][1])
drainage = H / 2 if double_drained else H  # the longest path to a drained face
p0 = a_q * sigma / (C + a_p)


MODES = np.pi * (2 * np.arange(400) + 1) / 2  # M_k of the series


def reference(y, t):
    """The pressures at heights y (an array) under the ramped load: the step load's series
    p / p0 = sum_k 2 / M_k sin(M_k z / L) exp(-M_k^2 c_v t / L^2), z the distance from the nearest
    drained face, averaged over the ramp's start times (superposition; 1 where t - s <= 0)."""
    z = np.minimum(H - y, y) if double_drained else (H - y if top_drained else y)
    lags = t - np.linspace(0, min(t, ramp), 201)
    running = lags[lags > 0]
    decay = (2 / MODES * np.exp(-np.outer(running, MODES**2) * cv / drainage**2)).sum(axis=0)
    mean = (np.sin(np.outer(z, MODES) / drainage) @ decay + (len(lags) - len(running))) / len(lags)
    return p0 * mean * min(t, ramp) / ramp


failed = False
for ds in ET.parse(f"{run}/fields.pvd").getroot().iter("DataSet"):
    t = float(ds.get("timestep"))
    if t == 0:
        continue
    reader = vtk.vtkXMLGenericDataObjectReader()  # a .vtu, or a distributed run's .pvtu
    reader.SetFileName(f"{run}/{ds.get('file')}")
    reader.Update()
    out = reader.GetOutput()
    X = vtk_to_numpy(out.GetPoints().GetData())
    p = vtk_to_numpy(out.GetPointData().GetArray("pore_pressure"))
    body = (X[:, 0] > 0) & (X[:, 0] < W) & (X[:, 1] > 0) & (X[:, 1] < H)
    errors = np.abs(p[body] - reference(X[body, 1].astype(float), t)) / p0
    worst = errors.max()
    ok = worst <= bound
    failed |= not ok
    print(f"T_v = {cv * t / drainage**2:.3f}: largest |p - p_series| / p0 = {worst:.4f} over {len(errors)} points "
          f"({'ok' if ok else 'FAIL'}, bound {bound})")
print(f"{'confined' if confined else 'free sides'}, {'double' if double_drained else 'top' if top_drained else 'base'} drainage: "
      f"p0 = {p0:.6g} Pa, c_v = {cv:.6g} m^2/s")
sys.exit(1 if failed else 0)
