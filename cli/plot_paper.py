#!/usr/bin/env python3
"""Figures 3-8 of the seed paper from `radreg paper`'s paper_timeseries.csv.

Usage: plot_paper.py OUT_DIR. Residual bias of radar R2 over its noise sigma against time,
one solid curve per baseline (the seed's pseudo-measurements, Jacobian at the fused position), the
dynamic estimator's curve dash-dotted in the same colour, the uncompensated level dashed.
"""
import csv
import pathlib
import sys
from collections import defaultdict

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

FIGURES = [  # figure number, case, component, title
    (3, "4.2", "range", "Sec. 4.2: residual range bias"),
    (4, "4.2", "azimuth", "Sec. 4.2: residual azimuth bias"),
    (5, "4.2", "elevation", "Sec. 4.2: residual elevation bias"),
    (6, "4.3", "azimuth", "Sec. 4.3 (azimuth bias only): residual azimuth bias"),
    (7, "4.3", "range", "Sec. 4.3 (azimuth bias only): spurious range bias"),
    (8, "4.3", "elevation", "Sec. 4.3 (azimuth bias only): spurious elevation bias"),
]


def main(out_dir):
    out = pathlib.Path(out_dir)
    series = defaultdict(lambda: ([], []))
    level = {}
    with open(out / "paper_timeseries.csv", newline="") as f:
        for row in csv.DictReader(f):
            if row["jacobian"] not in ("fused", "dynamic") or row["rms_over_sigma"] == "":
                continue
            key = (row["case"], row["component"], int(row["baseline_km"]), row["jacobian"])
            series[key][0].append(float(row["time_s"]))
            series[key][1].append(float(row["rms_over_sigma"]))
            level[(row["case"], row["component"])] = float(row["uncompensated_over_sigma"])
    for number, case, comp, title in FIGURES:
        fig, ax = plt.subplots(figsize=(7, 4.2))
        baselines = sorted({b for (c, k, b, _) in series if c == case and k == comp})
        for i, b in enumerate(baselines):
            color = f"C{i}"
            t, v = series[(case, comp, b, "fused")]
            ax.plot(t, v, color=color, label=f"L = {b} km, pseudo")
            if (case, comp, b, "dynamic") in series:
                t, v = series[(case, comp, b, "dynamic")]
                ax.plot(t, v, color=color, linestyle="-.", label=f"L = {b} km, dynamic")
        unc = level.get((case, comp), 0.0)
        if unc > 0.0:  # an unbiased component (Sec. 4.3) has no uncompensated level to show
            ax.axhline(unc, color="k", linestyle="--", label="uncompensated")
        ax.set_xlabel("time (s)")
        ax.set_ylabel("RMS residual bias / sensor sigma")
        ax.set_title(f"Fig. {number}. {title}, radar R2")
        # Logarithmic: the seed's method ends near 2 sigma on short baselines, the dynamic
        # estimator near 0.07; both must be readable on one axis.
        ax.set_yscale("log")
        ax.set_ylim(0.02, 20.0)
        ax.grid(True, alpha=0.3)
        ax.legend(fontsize=7, ncol=2, loc="upper right", framealpha=0.9)
        fig.tight_layout()
        fig.savefig(out / f"fig{number}_{case}_{comp}.png", dpi=110)
        plt.close(fig)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: plot_paper.py OUT_DIR")
    main(sys.argv[1])
