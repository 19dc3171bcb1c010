#!/usr/bin/env python3
"""Plots a field of a muppm run on the deformed configuration, one PNG per snapshot.

usage: plot_fields.py RUN_DIR [--field F] [--component C] [--magnification M] [--limits LO HI] [--out DIR]
                      [--pressure-unit kPa|MPa]

Defaults come from the run's case.yaml (output.plot), else velocity magnitude at magnification 1.
Positions are X + M u (the reference points displaced by M times the displacement). Components:
x, y, z, magnitude for vectors; xx, xy, yx, yy, zz, ... for tensors; micro_rotation is drawn in
degrees (about z in 2-D; its magnitude in 3-D unless a component is named); pore and fracture
pressures in kPa (or MPa). 3-D runs show the
points of the mid-plane z slice. The colour limits are the same for every snapshot: [0, 1] for
damage, else the 0.5 and 99.5 percentiles over all snapshots (a few detached, spinning points
would otherwise flatten the map), or --limits. Reads the files with VTK's XML reader.
"""
import argparse
import os
import sys
import xml.etree.ElementTree as ET

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import vtk  # noqa: E402
import yaml  # noqa: E402
from vtk.util.numpy_support import vtk_to_numpy  # noqa: E402

UNITS = {
    "displacement": "m",
    "velocity": "m/s",
    "micro_rotation": "deg",
    "angular_velocity": "rad/s",
    "stress": "MPa",
    "couple_stress": "N/m",
    "strain": "-",
    "strain_energy_density": "J/m$^3$",
    "volume": "m$^3$",
    "boundary_layer": "-",
    "damage": "-",
    "fractured": "-",
    "crack_width": "mm",
    "pore_pressure": "kPa",
    "fracture_pressure": "kPa",
    "saturation": "-",
}
SCALE = {"micro_rotation": 180.0 / np.pi, "stress": 1e-6, "crack_width": 1e3, "pore_pressure": 1e-3, "fracture_pressure": 1e-3}
VECTOR_COMPONENTS = {"x": 0, "y": 1, "z": 2}
TENSOR_COMPONENTS = {a + b: 3 * i + j for i, a in enumerate("xyz") for j, b in enumerate("xyz")}


def read_snapshots(run):
    pvd = os.path.join(run, "fields.pvd")
    if not os.path.exists(pvd):
        sys.exit(f"plot_fields: {pvd} not found (is {run} a muppm run directory?)")
    return [(float(d.get("timestep")), d.get("file")) for d in ET.parse(pvd).iter("DataSet")]


def read_vtu(path):
    reader = vtk.vtkXMLGenericDataObjectReader()  # a .vtu, or a distributed run's .pvtu
    reader.SetFileName(path)
    reader.Update()
    grid = reader.GetOutput()
    pd = grid.GetPointData()
    arrays = {pd.GetArrayName(k): vtk_to_numpy(pd.GetArray(k)) for k in range(pd.GetNumberOfArrays())}
    return vtk_to_numpy(grid.GetPoints().GetData()), arrays


def component(values, field, comp):
    if values.ndim == 1:
        return values
    ncomp = values.shape[1]
    if comp == "magnitude":
        return np.linalg.norm(values, axis=1)
    if ncomp == 9 and comp in TENSOR_COMPONENTS:
        return values[:, TENSOR_COMPONENTS[comp]]
    if ncomp in (2, 3) and comp in VECTOR_COMPONENTS and VECTOR_COMPONENTS[comp] < ncomp:
        return values[:, VECTOR_COMPONENTS[comp]]
    sys.exit(f"plot_fields: component '{comp}' does not apply to {field} ({ncomp} components)")


def plot_defaults(run):
    path = os.path.join(run, "case.yaml")
    plot, dim = {}, 2
    if os.path.exists(path):
        with open(path) as f:
            case = yaml.safe_load(f) or {}
        plot = (case.get("output") or {}).get("plot") or {}
        dim = int(case.get("dimension", 2))
    return plot, dim


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run")
    ap.add_argument("--field")
    ap.add_argument("--component")
    ap.add_argument("--magnification", type=float)
    ap.add_argument("--limits", nargs=2, type=float, metavar=("LO", "HI"))
    ap.add_argument("--out")
    ap.add_argument("--pressure-unit", choices=["kPa", "MPa"], default="kPa", help="unit of pore and fracture pressures")
    args = ap.parse_args()
    if args.pressure_unit == "MPa":
        for name in ("pore_pressure", "fracture_pressure"):
            UNITS[name], SCALE[name] = "MPa", 1e-6
    defaults, dim = plot_defaults(args.run)
    field = args.field or defaults.get("field", "velocity")
    comp = args.component or defaults.get("component", "magnitude")
    mag = args.magnification if args.magnification is not None else float(defaults.get("magnification", 1.0))
    out = args.out or os.path.join(args.run, "figures")
    os.makedirs(out, exist_ok=True)

    snapshots = read_snapshots(args.run)
    frames = []
    for t, name in snapshots:
        pts, arrays = read_vtu(os.path.join(args.run, name))
        if field not in arrays:
            sys.exit(f"plot_fields: field '{field}' not in {name} (has: {', '.join(sorted(arrays))})")
        u = arrays.get("displacement", np.zeros_like(pts))
        c = comp
        if field == "micro_rotation" and dim == 2 and comp in ("magnitude", "z"):
            c = "magnitude"
        value = component(arrays[field], field, c) * SCALE.get(field, 1.0)
        if field == "micro_rotation" and dim == 2:
            value = arrays[field] * SCALE[field]  # signed rotation about z
        xy = pts + mag * u
        keep = np.ones(len(pts), dtype=bool)
        if dim == 3:
            zmid = 0.5 * (pts[:, 2].min() + pts[:, 2].max())
            spacing = np.min(np.diff(np.unique(np.round(pts[:, 2], 12))))
            keep = np.abs(pts[:, 2] - zmid) <= 0.5 * spacing + 1e-12
        frames.append((t, name, xy[keep], value[keep]))
    every = np.concatenate([v for *_, v in frames])
    if args.limits:
        lo, hi = args.limits
    elif field == "damage":
        lo, hi = 0.0, 1.0
    else:
        lo, hi = (float(q) for q in np.nanpercentile(every, [0.5, 99.5]))  # NaN: no fracture space
    if hi <= lo:
        hi = lo + 1e-30
    written = []
    for t, name, xy, value in frames:
        width = np.ptp(xy[:, 0]) or 1.0
        height = np.ptp(xy[:, 1]) or 1.0
        fig, ax = plt.subplots(figsize=(8.0, max(2.5, 8.0 * height / width) + 0.6))
        marker = max(0.5, (72.0 * 6.5 / np.sqrt(len(xy) * width / height)) ** 2)
        sc = ax.scatter(xy[:, 0], xy[:, 1], c=value, s=marker, marker="s", cmap="jet", vmin=lo, vmax=hi, linewidths=0)
        ax.set_aspect("equal")
        ax.set_xlabel("x (m)")
        ax.set_ylabel("y (m)")
        label = f"{field} ({comp})" if value.ndim == 1 and comp != "magnitude" else field
        ax.set_title(f"{label}, t = {t:.4g} s, magnification {mag:g}")
        fig.colorbar(sc, ax=ax, label=f"{field.replace('_', ' ')} [{UNITS.get(field, '')}]")
        fig.tight_layout()
        png = os.path.join(out, f"{field}_{os.path.splitext(os.path.basename(name))[0]}.png")
        tmp = png + ".tmp.png"
        fig.savefig(tmp, dpi=110)
        os.replace(tmp, png)
        plt.close(fig)
        written.append(png)
    print(f"plot_fields: wrote {len(written)} figures to {out}")


if __name__ == "__main__":
    main()
