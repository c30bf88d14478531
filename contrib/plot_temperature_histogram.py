#!/usr/bin/python3
"""Temperature histograms of a run (paper Fig. 16).

Usage: plot_temperature_histogram.py RESULT_DIR [-o FILE] [--times N]

Reads RESULT_DIR/temperature_histogram.csv (time,phase,bin_low,bin_high,
volume_fraction; written at every field output when heat is on) and draws,
for binder and grain side by side, the volume fraction of the phase per
temperature bin at the last N output times (default 4).
"""

import argparse
import csv
import os
import sys


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folder", help="results/<scene> folder")
    parser.add_argument("-o", "--output", default=None,
                        help="image file (default: FOLDER/temperature_histogram.png)")
    parser.add_argument("--times", type=int, default=4,
                        help="number of output times to draw (default 4)")
    args = parser.parse_args()
    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        sys.exit("plot_temperature_histogram.py needs matplotlib "
                 "(apt-get install python3-matplotlib)")

    rows = {}
    with open(os.path.join(args.folder, "temperature_histogram.csv"),
              newline="") as f:
        for row in csv.DictReader(f):
            key = (float(row["time"]), row["phase"])
            rows.setdefault(key, []).append(
                (0.5 * (float(row["bin_low"]) + float(row["bin_high"])),
                 float(row["volume_fraction"])))
    times = sorted({t for t, _ in rows})[-args.times:]
    phases = sorted({p for _, p in rows})
    fig, axes = plt.subplots(1, len(phases), figsize=(5 * len(phases), 4),
                             squeeze=False)
    for ax, phase in zip(axes[0], phases):
        for t in times:
            data = sorted(rows.get((t, phase), []))
            if data:
                ax.plot([d[0] for d in data], [d[1] for d in data],
                        marker=".", label="t = %.2f us" % (t * 1e6))
        ax.set_title(phase)
        ax.set_xlabel("temperature (K)")
        ax.set_ylabel("volume fraction of the phase")
        ax.set_yscale("log")
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=8)
    fig.tight_layout()
    out = args.output or os.path.join(args.folder, "temperature_histogram.png")
    fig.savefig(out, dpi=120)
    print("wrote", out)


if __name__ == "__main__":
    main()
