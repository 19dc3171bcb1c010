"""What the shell-driven verification checks share (kgd_toughness.sh, penny.sh, penny_symmetry.sh):
a run's series.csv as rows of floats, one "ok:" / "FAIL:" line per check, and the least-squares
slope of log(y) against log(x) (a power law's exponent, fitted over every row so that one row
landing a step earlier or later cannot flip it)."""
import csv
import math
import sys


def series_rows(run):
    return [{k: float(v) for k, v in r.items()} for r in csv.DictReader(open(f"{run}/series.csv"))]


class Checks:
    """check(good, text) prints the line; finish() exits 1 if any check failed."""

    def __init__(self):
        self.ok = True

    def __call__(self, good, text):
        self.ok &= bool(good)
        print(("ok: " if good else "FAIL: ") + text)

    def finish(self):
        sys.exit(0 if self.ok else 1)


def loglog_slope(xs, ys):
    lx, ly = [math.log(x) for x in xs], [math.log(y) for y in ys]
    mx, my = sum(lx) / len(lx), sum(ly) / len(ly)
    return sum((x - mx) * (y - my) for x, y in zip(lx, ly)) / sum((x - mx) ** 2 for x in lx)
