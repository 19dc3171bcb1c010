"""The opening of a pressurised Griffith crack against Sneddon's (tests/verification/griffith_breakdown.sh):
w(x) = 4 p (1 - nu^2) / E (a^2 - x^2)^1/2 over |x| < 0.8 a, from the displacements of the two
rows next to the crack line (their jump less the strain of the half-spacing between each row and
its face, sigma_xx = sigma_yy = -p there: eps_yy = -p (1 + nu)(1 - 2 nu) / E).
Usage: check_griffith_pressure.py RUN TIME PRESSURE HALF_LENGTH LINE_Y SPACING E NU TOLERANCE"""
import os
import sys
import xml.etree.ElementTree as ET

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

run, time, p, a, line, dx, E, nu, tol = sys.argv[1], *map(float, sys.argv[2:])
snaps = [(float(d.get("timestep")), d.get("file")) for d in ET.parse(os.path.join(run, "fields.pvd")).iter("DataSet")]
t, name = min(snaps, key=lambda s: abs(s[0] - time))
reader = vtk.vtkXMLGenericDataObjectReader()  # a .vtu, or a distributed run's .pvtu
reader.SetFileName(os.path.join(run, name))
reader.Update()
grid = reader.GetOutput()
X = vtk_to_numpy(grid.GetPoints().GetData())
u = vtk_to_numpy(grid.GetPointData().GetArray("displacement"))
face_strain = p * (1 + nu) * (1 - 2 * nu) / E
worst, rows = 0.0, []
for x in np.unique(np.round(X[:, 0], 9)):
    if x < 0 or x > 0.8 * a:
        continue
    above = np.where((np.abs(X[:, 0] - x) < 1e-9) & (np.abs(X[:, 1] - (line + 0.5 * dx)) < 1e-9))[0]
    below = np.where((np.abs(X[:, 0] - x) < 1e-9) & (np.abs(X[:, 1] - (line - 0.5 * dx)) < 1e-9))[0]
    opening = u[above[0], 1] - u[below[0], 1] + face_strain * dx
    sneddon = 4 * p * (1 - nu * nu) / E * np.sqrt(a * a - x * x)
    worst = max(worst, abs(opening / sneddon - 1))
    rows.append(f"x = {x:.3f} m: {1e6 * opening:.2f} um, Sneddon {1e6 * sneddon:.2f} um ({100 * (opening / sneddon - 1):+.1f} %)")
print("\n".join(rows))
ok = worst < tol
print(("ok: " if ok else "FAIL: ") + f"opening at t = {t:g} s (p = {p / 1e6:.3f} MPa) within {100 * worst:.1f} % of Sneddon's "
      f"over |x| < 0.8 a ({100 * tol:.0f} %)")
sys.exit(0 if ok else 1)
