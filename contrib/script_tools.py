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


def energy_rows(folder):
    """The rows of a run's energy.csv and its final external work, or
    (None, nan) without a readable row."""
    try:
        rows = list(csv.DictReader(open(os.path.join(folder, "energy.csv"))))
    except OSError:
        return None, float("nan")
    if not rows:
        return None, float("nan")
    return rows, float(rows[-1]["external_work"])


def counted(work, final):
    """Whether a row with external work WORK counts against targets relative
    to W: rows below 1 % of the final work FINAL are left out."""
    return work > 0 and work >= 0.01 * final


def worst_residual(folder):
    """Worst |residual| / external work over the rows of a run's energy.csv
    (rows below 1 % of the final work left out) and the time of it; inf if
    a row is not finite, nan without rows."""
    rows, final = energy_rows(folder)
    if rows is None:
        return float("nan"), 0.0
    worst, at = 0.0, 0.0
    for row in rows:
        work, residual = float(row["external_work"]), float(row["residual"])
        if not (math.isfinite(work) and math.isfinite(residual)):
            return float("inf"), float(row["time"])
        if not counted(work, final):
            continue
        if abs(residual) / work > worst:
            worst, at = abs(residual) / work, float(row["time"])
    return worst, at


def lowest_contact_work(folder):
    """The lowest (contact_loss + frictional work) / external work over the
    rows of a run's energy.csv (rows below 1 % of the final work left out):
    what contact took out of the mechanics, which no scene measured has
    seen below zero (doc/contact.md, Energy); nan without rows."""
    rows, final = energy_rows(folder)
    if rows is None:
        return float("nan")
    lowest = 0.0
    for row in rows:
        work = float(row["external_work"])
        if not (math.isfinite(work) and counted(work, final)):
            continue
        taken = float(row["contact_loss"]) + sum(
            float(row[k]) for k in row if k.startswith("friction_"))
        lowest = min(lowest, taken / work)
    return lowest


def run_environment(build):
    """The environment for running build/pbx-cfem: the build folder first on
    LD_LIBRARY_PATH, so that a binary copied with its libpbx-core.so next to
    it finds that library (harmless for a normal build folder)."""
    env = dict(os.environ)
    env["LD_LIBRARY_PATH"] = build + (
        ":" + env["LD_LIBRARY_PATH"] if env.get("LD_LIBRARY_PATH") else "")
    return env


def git_commit(top):
    """Short commit of the source tree at top ('unknown' outside git), with
    '+changes' when tracked files differ from it."""
    import subprocess
    try:
        commit = subprocess.run(["git", "-C", top, "rev-parse", "--short", "HEAD"],
                                capture_output=True, text=True, check=True).stdout.strip()
        dirty = subprocess.run(["git", "-C", top, "status", "--porcelain",
                                "--untracked-files=no"],
                               capture_output=True, text=True).stdout.strip()
        return commit + ("+changes" if dirty else "")
    except (OSError, subprocess.CalledProcessError):
        return "unknown"


def read_table(path):
    """A CSV file as a dict of column name -> list of floats ({} if absent);
    cells that are not numbers become nan."""
    try:
        rows = list(csv.DictReader(open(path)))
    except OSError:
        return {}
    columns = {}
    for row in rows:
        for key, value in row.items():
            try:
                number = float(value)
            except (TypeError, ValueError):
                number = float("nan")
            columns.setdefault(key, []).append(number)
    return columns


def _vtu_array(element, text, compressed):
    """The values of one VTU DataArray (ascii, or deal.II's base64 binary,
    zlib-compressed or not, with a UInt32 header)."""
    import base64
    import re
    import struct
    import zlib
    kind = re.search(r'type="(\w+)"', element).group(1)
    code = {"Float32": "f", "Float64": "d", "Int32": "i", "Int64": "q",
            "UInt8": "B", "UInt32": "I", "UInt64": "Q"}[kind]
    if 'format="ascii"' in element:
        cast = float if code in "fd" else int
        return [cast(v) for v in text.split()]
    text = "".join(text.split())
    if not text:
        return []
    size = struct.calcsize(code)
    if compressed:
        first = base64.b64decode(text[:24])
        blocks = struct.unpack("<I", first[:4])[0]
        header_chars = 4 * ((4 * (3 + blocks) + 2) // 3)
        header = struct.unpack(f"<{3 + blocks}I", base64.b64decode(text[:header_chars]))
        data = base64.b64decode(text[header_chars:])
        raw, at = b"", 0
        for length in header[3:]:
            raw += zlib.decompress(data[at:at + length])
            at += length
    else:
        first = base64.b64decode(text[:8])
        length = struct.unpack("<I", first[:4])[0]
        raw = base64.b64decode(text)[4:4 + length]
    return list(struct.unpack(f"<{len(raw) // size}{code}", raw))


def read_vtu(path):
    """A serial .vtu file as written by deal.II or pbx-cfem's crack output:
    {"points": [(x, y, z)...], "connectivity": [...], "offsets": [...],
    "point": {name: values}, "cell": {name: values}, "time": t or None}.
    Arrays with several components are lists of tuples."""
    import re
    text = open(path).read()
    compressed = "vtkZLibDataCompressor" in text[:2000]
    out = {"points": [], "connectivity": [], "offsets": [], "point": {},
           "cell": {}, "time": None}
    section = None
    pattern = re.compile(r"<(/?)(PointData|CellData|Points|Cells|FieldData)\b[^>]*>"
                         r"|(<DataArray\b[^>]*>)(.*?)</DataArray>", re.S)
    for match in pattern.finditer(text):
        if match.group(2):
            section = None if match.group(1) else match.group(2)
            continue
        element, body = match.group(3), match.group(4)
        values = _vtu_array(element, body, compressed)
        name = re.search(r'Name="([^"]*)"', element)
        name = name.group(1) if name else ""
        components = re.search(r'NumberOfComponents="(\d+)"', element)
        n = int(components.group(1)) if components else 1
        if n > 1:
            values = [tuple(values[i:i + n]) for i in range(0, len(values), n)]
        if section == "Points":
            out["points"] = values
        elif section == "Cells" and name in ("connectivity", "offsets"):
            out[name] = values
        elif section == "PointData":
            out["point"][name] = values
        elif section == "CellData":
            out["cell"][name] = values
        elif section == "FieldData" and name == "TIME" and values:
            out["time"] = float(values[0])
    return out


def pvd_frames(path):
    """(time, file) pairs of a .pvd collection, file relative to its folder."""
    import re
    try:
        text = open(path).read()
    except OSError:
        return []
    return [(float(t), f) for t, f in
            re.findall(r'<DataSet\s+timestep="([^"]+)"[^>]*file="([^"]+)"', text)]


class Progress:
    """A progress line per finished job with the elapsed time and an ETA
    from the estimated cost of the jobs left, scaled by what the finished
    ones took against their estimate."""

    def __init__(self, estimates, jobs=1):
        import time
        self.estimates = dict(estimates)
        self.jobs = max(1, jobs)
        self.start = time.time()
        self.done = {}

    def finished(self, key, wall):
        import time
        self.done[key] = wall
        spent = sum(self.estimates[k] for k in self.done)
        factor = sum(self.done.values()) / spent if spent > 0 else 1.0
        left = sum(v for k, v in self.estimates.items() if k not in self.done)
        return (f"[{len(self.done)}/{len(self.estimates)}] elapsed "
                f"{time.time() - self.start:.0f} s, ETA {factor * left / self.jobs:.0f} s")
