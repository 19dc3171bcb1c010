#!/usr/bin/env python3
"""Copies the figures of the snapshot nearest each time (ms) into docs/figures as CASE-FIELD-Tms.png.

usage: pick_figures.py RUN_DIR CASE TIME_MS...   (after scripts/validate-examples.sh drew RUN_DIR/figures)
"""
import os
import re
import shutil
import sys

FIELDS = {"damage": "damage", "pore_pressure": "pore-pressure", "micro_rotation": "micro-rotation"}


def main():
    run, case, times = sys.argv[1], sys.argv[2], [float(t) for t in sys.argv[3:]]
    pvd = open(os.path.join(run, "fields.pvd")).read()
    snaps = [(float(t) * 1e3, f) for t, f in re.findall(r'timestep="([^"]+)" part="0" file="fields/(step_\d+)\.p?vtu"', pvd)]
    target = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "docs", "figures")
    for t in times:
        shown, step = min(snaps, key=lambda s: abs(s[0] - t))
        for field, label in FIELDS.items():
            src = os.path.join(run, "figures", f"{field}_{step}.png")
            if os.path.exists(src):
                shutil.copy(src, os.path.join(target, f"{case}-{label}-{t:.1f}ms.png"))
                print(f"{case} {label} {t:.1f} ms <- {step} ({shown:.3f} ms)")


if __name__ == "__main__":
    main()
