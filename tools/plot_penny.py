#!/usr/bin/env python3
"""Radius, centre width and wellbore pressure of a 3-D radial hydraulic-fracture run against the
radial K vertex muppm writes with it (series.csv columns crack_radius, wellbore_width,
pf_<probe>, radial_k_*; docs/kgd.md), one PNG each.

usage: plot_penny.py RUN_DIR [--out DIR] [--probe NAME]

Radius: the fractured area's radius plus half a spacing (the fractured points stop about half a
spacing short of the front; tests/verification/penny.sh). The vertex is that of the whole fracture
(8 x the rate of an octant, as run.log states).
"""
import argparse
import csv
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import yaml  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run")
    ap.add_argument("--out", default=None)
    ap.add_argument("--probe", default="wellbore")
    a = ap.parse_args()
    out = a.out or os.path.join(a.run, "figures")
    os.makedirs(out, exist_ok=True)
    spacing = float(yaml.safe_load(open(os.path.join(a.run, "case.yaml")))["domain"]["spacing"])
    rows = [r for r in csv.DictReader(open(os.path.join(a.run, "series.csv"))) if float(r["time"]) > 0]
    col = lambda key: np.array([float(r[key]) for r in rows])  # noqa: E731
    t = col("time")
    plots = {
        "radius": ("crack radius (m)", col("crack_radius") + 0.5 * spacing, col("radial_k_radius"), 1.0),
        "centre-width": ("centre width (mm)", col("wellbore_width"), col("radial_k_width"), 1e3),
        "wellbore-pressure": ("wellbore net pressure (MPa)", col(f"pf_{a.probe}"), col("radial_k_pressure"), 1e-6),
    }
    for name, (label, measured, vertex, scale) in plots.items():
        fig, ax = plt.subplots(figsize=(5, 3.6))
        ax.plot(t, scale * measured, lw=1.2, label="muppm")
        ax.plot(t, scale * vertex, "k--", lw=1.0, label="radial K vertex")
        ax.set_xlabel("time (s)")
        ax.set_ylabel(label)
        ax.legend()
        ax.grid(alpha=0.3)
        fig.tight_layout()
        fig.savefig(os.path.join(out, f"penny-{name}.png"), dpi=110)
        plt.close(fig)
    print(f"figures in {out}")


if __name__ == "__main__":
    main()
