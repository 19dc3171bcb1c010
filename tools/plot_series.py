#!/usr/bin/env python3
"""Plots time series of a muppm run (series.csv), one PNG per call.

usage: plot_series.py RUN_DIR [--columns C1 C2 ...] [--tip-speed-ratio] [--out FILE]

--tip-speed-ratio draws tip_speed / c_R (the Rayleigh speed from run.log) with the line 1, and the
branch count on a second axis: the check that cracks stay below the Rayleigh speed.
"""
import argparse
import csv
import os
import re
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("run")
    ap.add_argument("--columns", nargs="+", default=["kinetic", "strain", "external_work"])
    ap.add_argument("--tip-speed-ratio", action="store_true")
    ap.add_argument("--out")
    a = ap.parse_args()
    rows = list(csv.DictReader(open(os.path.join(a.run, "series.csv"))))
    if not rows:
        sys.exit("plot_series: series.csv is empty")
    t = [float(r["time"]) * 1e3 for r in rows]
    fig, ax = plt.subplots(figsize=(7, 4))
    if a.tip_speed_ratio:
        if "tip_speed" not in rows[0]:
            sys.exit("plot_series: this run has no crack measures (no fracture section)")
        c_r = float(re.search(r"Rayleigh ([0-9.e+]+) m/s", open(os.path.join(a.run, "run.log")).read()).group(1))
        ax.plot(t, [float(r["tip_speed"]) / c_r for r in rows], label="tip speed / $c_R$")
        ax.axhline(1.0, color="k", lw=0.8, ls="--", label=f"$c_R$ = {c_r:.0f} m/s")
        ax.set_ylabel("tip speed / Rayleigh speed")
        ax2 = ax.twinx()
        ax2.step(t, [int(r["branch_count"]) for r in rows], where="post", color="tab:red", label="branch count")
        ax2.set_ylabel("branch count (bands)", color="tab:red")
        out = a.out or os.path.join(a.run, "figures", "tip_speed_ratio.png")
    else:
        for c in a.columns:
            if c not in rows[0]:
                sys.exit(f"plot_series: no column '{c}' (has: {', '.join(rows[0])})")
            ax.plot(t, [float(r[c]) for r in rows], label=c)
        ax.set_ylabel("J" if all(c in ("kinetic", "strain", "external_work", "dissipated", "energy_balance") for c in a.columns) else "")
        out = a.out or os.path.join(a.run, "figures", "series_" + "_".join(a.columns) + ".png")
    ax.set_xlabel("time (ms)")
    ax.legend(loc="upper left")
    fig.tight_layout()
    os.makedirs(os.path.dirname(out), exist_ok=True)
    tmp = out + ".tmp.png"
    fig.savefig(tmp, dpi=110)
    os.replace(tmp, out)
    print(f"plot_series: wrote {out}")


if __name__ == "__main__":
    main()
