#!/usr/bin/env python3
"""G_cr calibration study for Example 2 (docs/examples.md): runs a case with each G_cr given and
prints, per run, what the crack analysis measured: the largest branch count (bands met by one
vertical line), when 2 and 3 bands first appear, the leading tip's final x, the largest tip speed
over the Rayleigh speed, the final crack length.

usage: calibrate_gcr.py MUPPM CASE.yaml OUTDIR G1 [G2 ...]
"""
import csv
import os
import re
import subprocess
import sys

muppm, case, outdir, values = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4:]
os.makedirs(outdir, exist_ok=True)
text = open(case).read()
print(f"{'G_cr':>8} {'max bands':>9} {'t(2 bands)':>11} {'t(3 bands)':>11} {'tip x end':>9} {'v_tip/c_R':>9} {'length':>7}")
for g in values:
    variant = re.sub(r"energy_release_rate: [0-9.eE+-]+", f"energy_release_rate: {g}", text)
    path = os.path.join(outdir, f"gcr-{g}.yaml")
    open(path, "w").write(variant)
    run = os.path.join(outdir, f"gcr-{g}")
    subprocess.run([muppm, "run", path, "--out", run, "--quiet"], check=True, stdout=subprocess.DEVNULL)
    log = open(os.path.join(run, "run.log")).read()
    c_r = float(re.search(r"Rayleigh ([0-9.e+]+) m/s", log).group(1))
    rows = list(csv.DictReader(open(os.path.join(run, "series.csv"))))
    bands = [int(r["branch_count"]) for r in rows]
    times = [float(r["time"]) for r in rows]
    first = lambda k: next((f"{t:.2e}" for t, b in zip(times, bands) if b >= k), "-")
    vmax = max(float(r["tip_speed"]) for r in rows)
    print(f"{g:>8} {max(bands):>9} {first(2):>11} {first(3):>11} {float(rows[-1]['tip_x']):>9.3f} "
          f"{vmax / c_r:>9.2f} {float(rows[-1]['crack_length']):>7.3f}")
