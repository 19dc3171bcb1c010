#!/usr/bin/env python3
"""Crack length, wellbore width and wellbore pressure of hydraulic-fracture runs against the KGD
solutions that muppm writes with them (series.csv columns kgd_*, docs/kgd.md), one PNG each.

usage: plot_kgd.py RUN_DIR [RUN_DIR ...] [--out DIR] [--probe NAME]

Length: the leading tip's distance from the injection face (tip_x; a one-wing model measures from
its symmetry plane). Wellbore pressure: the fracture pressure of the probe (default `wellbore`).
Wellbore width: at every snapshot, the jump of u_y between the two body points nearest the
injection point on either side of the crack (the crack is horizontal there). The analytical
curves are for the full fracture (Q0 = 2q for a one-wing model, as the run states in run.log).
"""
import argparse
import csv
import glob
import os
import re

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import vtk  # noqa: E402
import yaml  # noqa: E402
from vtk.util.numpy_support import vtk_to_numpy  # noqa: E402


def series(run):
    return list(csv.DictReader(open(os.path.join(run, "series.csv"))))


def column(rows, key):
    return np.array([float(r[key]) for r in rows])


def wellbore_widths(run):
    """(t, jump of u_y across the crack at the injection point) at every snapshot."""
    case = yaml.safe_load(open(os.path.join(run, "case.yaml")))
    at = np.array(case["fluid"]["injection"]["at"], dtype=float)
    pvd = open(os.path.join(run, "fields.pvd")).read()
    out = []
    for t, f in re.findall(r'timestep="([^"]+)" part="0" file="([^"]+)"', pvd):
        r = vtk.vtkXMLGenericDataObjectReader()  # a .vtu, or a distributed run's .pvtu
        r.SetFileName(os.path.join(run, f))
        r.Update()
        g = r.GetOutput()
        x = vtk_to_numpy(g.GetPoints().GetData())[:, :2]
        u = vtk_to_numpy(g.GetPointData().GetArray("displacement"))
        layer = vtk_to_numpy(g.GetPointData().GetArray("boundary_layer")) if g.GetPointData().HasArray("boundary_layer") else None
        body = np.ones(len(x), bool) if layer is None else layer < 0
        d = np.hypot(x[:, 0] - at[0], x[:, 1] - at[1]) + np.where(body, 0.0, 1e9)
        above = np.where(x[:, 1] > at[1], d, np.inf).argmin()
        below = np.where(x[:, 1] < at[1], d, np.inf).argmin()
        out.append((float(t), u[above, 1] - u[below, 1]))
    return np.array(out)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("runs", nargs="+")
    ap.add_argument("--out", default=None)
    ap.add_argument("--probe", default="wellbore")
    a = ap.parse_args()
    out = a.out or os.path.join(a.runs[0], "figures")
    os.makedirs(out, exist_ok=True)
    rows0 = series(a.runs[0])
    t0 = column(rows0, "time")
    keep = t0 > 0
    minutes = t0[keep] / 60.0
    plots = {
        "length": ("crack length (m)", "kgd_k_length", "kgd_m_length", lambda run, rows: (column(rows, "time"), column(rows, "tip_x"))),
        "wellbore-pressure": ("wellbore net pressure (MPa)", "kgd_k_pressure", None,
                              lambda run, rows: (column(rows, "time"), column(rows, f"pf_{a.probe}"))),
        "wellbore-width": ("wellbore width (mm)", "kgd_k_width", "kgd_m_width",
                           lambda run, rows: (column(rows, "time"), column(rows, "wellbore_width")) if "wellbore_width" in rows[0]
                           else tuple(wellbore_widths(run).T)),
    }
    scale = {"length": 1.0, "wellbore-pressure": 1e-6, "wellbore-width": 1e3}
    for name, (label, k_col, m_col, measured) in plots.items():
        fig, ax = plt.subplots(figsize=(6, 4))
        ax.plot(minutes, column(rows0, k_col)[keep] * scale[name], "k-", label="KGD toughness vertex (Q0 = 2q)")
        if m_col:
            ax.plot(minutes, column(rows0, m_col)[keep] * scale[name], "k--", label="KGD viscosity vertex (Q0 = 2q)")
        for run in a.runs:
            t, v = measured(run, series(run))
            ax.plot(np.asarray(t) / 60.0, np.asarray(v) * scale[name], "o-", ms=3, label=os.path.basename(os.path.normpath(run)))
        ax.set_xlabel("time (min)")
        ax.set_ylabel(label)
        ax.grid(alpha=0.3)
        ax.legend(fontsize=8)
        fig.tight_layout()
        path = os.path.join(out, f"kgd-{name}.png")
        fig.savefig(path, dpi=120)
        plt.close(fig)
        print(f"plot_kgd: wrote {path}")


if __name__ == "__main__":
    main()
