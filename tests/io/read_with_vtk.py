"""Reads a muppm run directory with VTK's XML reader and checks what it finds:
every snapshot of fields.pvd loads, arrays have their documented shapes, point ids run 0..N-1,
and the translational kinetic energy integrated from the VTU fields equals series.csv's."""
import csv
import os
import sys
import xml.etree.ElementTree as ET

import numpy as np
import vtk
from vtk.util.numpy_support import vtk_to_numpy

run, density = sys.argv[1], float(sys.argv[2])
snapshots = [(float(d.get("timestep")), d.get("file")) for d in ET.parse(os.path.join(run, "fields.pvd")).iter("DataSet")]
assert len(snapshots) >= 3, snapshots
series = {}
with open(os.path.join(run, "series.csv")) as f:
    for row in csv.DictReader(f):
        series[int(float(row["step"]))] = row

checked = 0
for t, name in snapshots:
    reader = vtk.vtkXMLUnstructuredGridReader()
    reader.SetFileName(os.path.join(run, name))
    reader.Update()
    grid = reader.GetOutput()
    n = grid.GetNumberOfPoints()
    assert n > 0 and grid.GetNumberOfCells() == n, name
    pd = grid.GetPointData()
    arrays = {pd.GetArrayName(k): vtk_to_numpy(pd.GetArray(k)) for k in range(pd.GetNumberOfArrays())}
    shapes = {"displacement": 3, "velocity": 3, "micro_rotation": 1, "stress": 9, "strain_energy_density": 1, "volume": 1}
    for key, comps in shapes.items():
        a = arrays[key]
        got = 1 if a.ndim == 1 else a.shape[1]
        assert got == comps and a.shape[0] == n, (key, a.shape)
        assert np.all(np.isfinite(a)), key
    assert np.array_equal(arrays["point_id"], np.arange(n)), "point ids"
    assert set(np.unique(arrays["boundary_layer"])) <= {-1, 0}
    pts = vtk_to_numpy(grid.GetPoints().GetData())
    assert np.allclose(pts[:, 2], 0.0) and pts[:, 0].min() < 0.0  # 2-D, with the left layer outside x = 0
    step = int(name.split("_")[-1].split(".")[0])
    kinetic = 0.5 * density * np.sum(arrays["volume"] * np.sum(arrays["velocity"] ** 2, axis=1))
    row = series[step]
    expected = float(row["kinetic"]) - float(row["kinetic_rotation"])
    assert abs(float(row["time"]) - t) <= 1e-12 * max(t, 1.0), (row["time"], t)
    assert abs(kinetic - expected) <= 1e-6 * max(expected, 1e-30), (step, kinetic, expected)
    checked += 1
print(f"VTK read {checked} snapshots of {n} points; kinetic energy from the fields matches series.csv")
