"""Helpers shared by the scripts in contrib/ that run pbx-cfem scenes."""

import csv
import math
import os
import sys


def python_with_matplotlib():
    """Run the calling script with Debian's python3 when the python3 first
    on the PATH has no matplotlib: contrib/install-dependencies installs
    python3-matplotlib for Debian's."""
    try:
        import matplotlib  # noqa: F401
    except ImportError:
        debian = "/usr/bin/python3"
        if (os.path.realpath(sys.executable) != os.path.realpath(debian)
                and os.access(debian, os.X_OK)):
            os.execv(debian, [debian] + sys.argv)


def summary(folder):
    """The key: value lines of a run's summary.txt ({} if there is none)."""
    values = {}
    try:
        with open(os.path.join(folder, "summary.txt")) as f:
            for line in f:
                if ":" in line:
                    key, value = line.split(":", 1)
                    values[key.strip()] = value.strip()
    except OSError:
        pass
    return values


def worst_residual(folder):
    """Worst |residual| / external work over the rows of a run's energy.csv
    (rows below 1 % of the final work left out) and the time of it; inf if
    a row is not finite, nan without rows."""
    try:
        rows = list(csv.DictReader(open(os.path.join(folder, "energy.csv"))))
    except OSError:
        return float("nan"), 0.0
    if not rows:
        return float("nan"), 0.0
    final = float(rows[-1]["external_work"])
    worst, at = 0.0, 0.0
    for row in rows:
        work, residual = float(row["external_work"]), float(row["residual"])
        if not (math.isfinite(work) and math.isfinite(residual)):
            return float("inf"), float(row["time"])
        if work <= 0 or work < 0.01 * final:
            continue
        if abs(residual) / work > worst:
            worst, at = abs(residual) / work, float(row["time"])
    return worst, at
