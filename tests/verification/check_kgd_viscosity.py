"""V14 (docs/hydraulic-fracture.md): a viscosity-dominated KGD fracture against the M vertex.
Over the rows with the crack longer than 5 horizons: length and wellbore width within their
tolerances of the M vertex (means over the rows: the crack advances a spacing at a time); at each
snapshot in that range the net pressure along the crack over 0.2 l - 0.8 l (l the vertex's length)
within its tolerance of the vertex's first-order profile (Adachi & Detournay 2002, docs/kgd.md).
Usage: check_kgd_viscosity.py RUN SPACING HORIZON LEN_TOL WIDTH_TOL P_TOL [CONFINEMENT]
(CONFINEMENT, Pa: the compression across the crack line; the net pressure is the fracture
pressure less it)"""
import csv
import math
import os
import sys
import xml.etree.ElementTree as ET

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

run, dx, horizon, len_tol, width_tol, p_tol = sys.argv[1], *map(float, sys.argv[2:7])
confinement = float(sys.argv[7]) if len(sys.argv) > 7 else 0.0
rows = [{k: float(v) for k, v in r.items()} for r in csv.DictReader(open(os.path.join(run, "series.csv")))]
ok = True


def check(good, text):
    global ok
    ok &= bool(good)
    print(("ok: " if good else "FAIL: ") + text)


# The M vertex's net pressure in units of eps E' (kgd_viscosity_vertex_shape_pressure; the C++
# value at the source, the series' kgd_m_pressure, cross-checks this copy below).
A0, A1, B = math.sqrt(3.0), -0.15601, 0.066322
BETA = math.gamma(0.5) * math.gamma(2.0 / 3.0) / math.gamma(7.0 / 6.0)


def f21(a, z):
    term = total = 1.0
    for k in range(100000):
        term *= (a + k) / (0.5 + k) * z
        total += term
        if abs(term) < 1e-16 * abs(total):
            break
    return total


def shape_pressure(xi):
    return (A0 * BETA / (3 * math.pi) * f21(-1 / 6, xi * xi) + A1 * 10 * BETA / (21 * math.pi) * f21(-7 / 6, xi * xi)
            + B * (2 - math.pi * xi))


# The rows where the vertex's fracture is longer than 5 horizons (before, the 3-horizon pre-crack
# is most of the crack) and so is the model's.
long = [r for r in rows if r["kgd_m_length"] > 5 * horizon and r["tip_x"] > 5 * horizon]
check(len(long) >= 3, f"{len(long)} rows with the M vertex's fracture longer than 5 horizons")
dls, dws = [], []
for r in long:
    length = r["tip_x"] + 0.5 * dx
    dls.append(length / r["kgd_m_length"] - 1)
    dws.append(r["wellbore_width"] / r["kgd_m_width"] - 1)
    print(f"t = {r['time']:.1f} s: length {length:.3f} m ({100 * dls[-1]:+.1f} % of the M vertex), wellbore width "
          f"{1e6 * r['wellbore_width']:.1f} um ({100 * dws[-1]:+.1f} %), pressure {1e-6 * r['pf_wellbore']:.3f} MPa "
          f"(M vertex at the source {1e-6 * r['kgd_m_pressure']:.3f} MPa)")
mean_dl, mean_dw = sum(dls) / len(dls), sum(dws) / len(dws)
check(abs(mean_dl) < len_tol, f"length {100 * mean_dl:+.1f} % ({100 * min(dls):+.1f} .. {100 * max(dls):+.1f}) of the M vertex over the rows ({100 * len_tol:.0f} %)")
check(abs(mean_dw) < width_tol, f"wellbore width {100 * mean_dw:+.1f} % of the M vertex over the rows ({100 * width_tol:.0f} %)")

# The pressure profile at the snapshots: the fracture pressure of the fractured points on the two
# rows either side of the crack line, per column, against eps E' Pi(x / l_M).
line = rows[0]["tip_y"]
snaps = [(float(d.get("timestep")), d.get("file")) for d in ET.parse(os.path.join(run, "fields.pvd")).iter("DataSet")]
checked = 0
for t, name in snaps:
    r = min(rows, key=lambda row: abs(row["time"] - t))
    if abs(r["time"] - t) > 1e-9 * max(1.0, t) or r not in long:
        continue
    scale = r["kgd_m_pressure"] / shape_pressure(0.0)  # eps E'
    reader = vtk.vtkXMLGenericDataObjectReader()  # a .vtu, or a distributed run's .pvtu
    reader.SetFileName(os.path.join(run, name))
    reader.Update()
    grid = reader.GetOutput()
    X = vtk_to_numpy(grid.GetPoints().GetData())
    pf = vtk_to_numpy(grid.GetPointData().GetArray("fracture_pressure"))
    cracked = vtk_to_numpy(grid.GetPointData().GetArray("fractured")) > 0
    near = cracked & (np.abs(X[:, 1] - line) < dx)
    l_m = r["kgd_m_length"]
    errors, text = [], []
    for x in np.unique(np.round(X[near, 0], 9)):
        if not 0.2 * l_m <= x <= 0.8 * l_m:
            continue
        model = float(np.mean(pf[near & (np.abs(X[:, 0] - x) < 1e-9)])) - confinement
        vertex = scale * shape_pressure(x / l_m)
        errors.append(model / vertex - 1)
        text.append(f"x/l = {x / l_m:.2f}: {1e-6 * model:.3f} MPa, M vertex {1e-6 * vertex:.3f} ({100 * errors[-1]:+.1f} %)")
    # Where the crack's water turns to suction, against the vertex's own turn (reported, not held).
    columns = sorted((x, float(np.mean(pf[near & (np.abs(X[:, 0] - x) < 1e-9)])) - confinement)
                     for x in np.unique(np.round(X[near, 0], 9)))
    wet = next((x for x, p in columns if p < 0.0), float("nan"))
    turn = next(xi for xi in np.arange(0.5, 1.0, 1e-4) if shape_pressure(xi) < 0.0)
    text.append(f"suction from x = {wet:.3f} m on (M vertex: {turn * l_m:.3f} m, xi = {turn:.3f}); "
                f"the crack's tip at {r['tip_x'] + 0.5 * dx:.3f} m (M vertex {l_m:.3f} m)")
    print(f"t = {t:g} s:\n  " + "\n  ".join(text))
    worst = max(abs(e) for e in errors)
    check(worst < p_tol, f"t = {t:g} s: net pressure over 0.2 l - 0.8 l within {100 * worst:.1f} % of the M vertex's profile "
          f"(mean {100 * sum(errors) / len(errors):+.1f} %; {100 * p_tol:.0f} %)")
    checked += 1
check(checked >= 1, f"{checked} snapshots with the crack longer than 5 horizons")
sys.exit(0 if ok else 1)
