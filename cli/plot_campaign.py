#!/usr/bin/env python3
"""The summary figure of `radreg campaign --out DIR`, from its summary.csv.

Usage: plot_campaign.py OUT_DIR. Top: every estimated bias component's RMS error over the
radar's noise sigma, one marker per component, with its Cramer-Rao bound (the static one for
the pseudo-measurements, the dynamic one for the estimators with a motion model) as a bar.
Bottom: the mean NEES over its degrees of freedom per scenario, with the 95 % interval.
Writes summary.png.
"""
import csv
import math
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


def number(text):
    return float(text) if text not in ("", None) else math.nan


def main(out_dir):
    out = pathlib.Path(out_dir)
    folders, rows = [], []
    with open(out / "summary.csv", newline="") as f:
        for row in csv.DictReader(f):
            if row["folder"] not in folders:
                folders.append(row["folder"])
            rows.append(row)
    x_of = {name: i for i, name in enumerate(folders)}
    width = max(6.0, 0.5 * len(folders) + 2.0)
    fig, (top, bottom) = plt.subplots(2, 1, figsize=(width, 7.5), sharex=True)
    components = sorted({(r["radar"], r["component"]) for r in rows})
    markers = "o^svDP*Xh<>"
    for n, (radar, comp) in enumerate(components):
        xs, rms, bound = [], [], []
        for r in rows:
            if (r["radar"], r["component"]) != (radar, comp):
                continue
            xs.append(x_of[r["folder"]] + 0.06 * (n - len(components) / 2))
            rms.append(number(r["rms_over_sigma"]))
            dynamic = r["estimator"] != "pseudo"
            bound.append(number(r["crlb_dynamic_over_sigma" if dynamic else "crlb_over_sigma"]))
        line = top.plot(xs, rms, markers[n % len(markers)], label=f"{radar} {comp}",
                        linestyle="none")[0]
        top.plot(xs, bound, "_", color=line.get_color(), markersize=14)
    top.set_yscale("log")
    top.set_ylabel("RMS error / noise sigma  (bars: CRLB)")
    top.legend(fontsize="x-small", ncol=4)
    top.grid(True, which="both", alpha=0.3)
    seen = set()
    for r in rows:
        if r["folder"] in seen or r["nees_mean"] == "":
            continue
        seen.add(r["folder"])
        dof = float(r["nees_dof"])
        mean, lo, hi = number(r["nees_mean"]), number(r["nees_lo"]), number(r["nees_hi"])
        x = x_of[r["folder"]]
        bottom.errorbar([x], [1.0], yerr=[[1.0 - lo / dof], [hi / dof - 1.0]], fmt="none",
                        ecolor="0.6", capsize=4)
        bottom.plot([x], [mean / dof], "ko")
    bottom.axhline(1.0, color="0.4", linewidth=0.8)
    bottom.set_ylabel("mean NEES / dof  (bars: 95 % interval)")
    bottom.set_xticks(range(len(folders)))
    bottom.set_xticklabels(folders, rotation=60, ha="right", fontsize="small")
    bottom.grid(True, alpha=0.3)
    fig.tight_layout()
    fig.savefig(out / "summary.png", dpi=110)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: plot_campaign.py OUT_DIR")
    main(sys.argv[1])
