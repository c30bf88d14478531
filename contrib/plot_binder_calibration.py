#!/usr/bin/env python3
"""Stress-strain curves of the binder calibration scenes (paper Fig. 9).

Usage: plot_binder_calibration.py RESULT_DIR [RESULT_DIR ...] [-o FILE]

Each RESULT_DIR is a run's results folder holding stress_strain.csv
(columns time,strain,stress,...; SI units, compression positive; stress is
the area average of the nominal stress). The curves are
drawn as nominal stress (MPa) against nominal strain (%), labelled with the
folder name, together with the only binder loading number the paper prints
(Table 1: 0.77 MPa at 10 % strain, 296 K, 2200 1/s; see doc/viscoelastic.md).
"""

import argparse
import csv
import os
import sys


def read_curve(folder):
    path = os.path.join(folder, "stress_strain.csv")
    strain, stress = [], []
    with open(path, newline="") as f:
        reader = csv.DictReader(f)
        for row in reader:
            strain.append(100.0 * float(row["strain"]))
            stress.append(1e-6 * float(row["stress"]))
    return strain, stress


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("folders", nargs="+", help="results/<scene> folders")
    parser.add_argument("-o", "--output", default="binder_calibration.png",
                        help="image file to write (default: %(default)s)")
    parser.add_argument("--log", action="store_true",
                        help="logarithmic stress axis (233-296 K span "
                             "two orders of magnitude)")
    args = parser.parse_args()

    try:
        import matplotlib
        matplotlib.use("Agg")
        import matplotlib.pyplot as plt
    except ImportError:
        sys.exit("plot_binder_calibration.py needs matplotlib")

    fig, ax = plt.subplots(figsize=(6, 4.5))
    for folder in args.folders:
        strain, stress = read_curve(folder)
        ax.plot(strain, stress, label=os.path.basename(os.path.normpath(folder)))
    ax.plot([10.0], [0.77], "k*", markersize=10,
            label="paper Table 1 (296 K, 2200 1/s)")
    ax.set_xlabel("nominal strain (%)")
    ax.set_ylabel("nominal stress (MPa)")
    if args.log:
        ax.set_yscale("log")
    ax.grid(True, alpha=0.3)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(args.output, dpi=150)
    print("wrote", args.output)


if __name__ == "__main__":
    main()
