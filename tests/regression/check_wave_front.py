"""Demo smoke check, one scalar: the speed of the pulse peak between two snapshots, along the
plate's mid-line, against the P-wave speed sqrt((lambda + 2 mu) / rho) (within 5 %)."""
import os
import sys
import xml.etree.ElementTree as ET

import numpy as np
import vtk
import yaml
from vtk.util.numpy_support import vtk_to_numpy

run = sys.argv[1]
case = yaml.safe_load(open(os.path.join(run, "case.yaml")))
m = case["material"]
E, nu = float(m["youngs_modulus"]), float(m["poissons_ratio"])
lam, mu = E * nu / ((1 + nu) * (1 - 2 * nu)), E / (2 * (1 + nu))
rho = (1 - float(m["porosity"])) * float(m["solid_density"])
cp = np.sqrt((lam + 2 * mu) / rho)


def peak(name):
    r = vtk.vtkXMLGenericDataObjectReader()  # a .vtu, or a distributed run's .pvtu
    r.SetFileName(os.path.join(run, name))
    r.Update()
    g = r.GetOutput()
    x = vtk_to_numpy(g.GetPoints().GetData())
    v = vtk_to_numpy(g.GetPointData().GetArray("velocity"))[:, 0]
    ymid = 0.5 * (x[:, 1].min() + x[:, 1].max())
    line = np.abs(x[:, 1] - ymid) < 0.003
    k = np.argmax(v[line])
    return x[line][k, 0]


snaps = [(float(d.get("timestep")), d.get("file")) for d in ET.parse(os.path.join(run, "fields.pvd")).iter("DataSet")]
(t1, f1), (t2, f2) = [s for s in snaps if 7e-5 < s[0] < 1.9e-4][:2]
speed = (peak(f2) - peak(f1)) / (t2 - t1)
print(f"pulse peak speed {speed:.1f} m/s, P-wave speed {cp:.1f} m/s ({100 * (speed / cp - 1):+.2f} %)")
sys.exit(0 if abs(speed / cp - 1) < 0.05 else 1)
