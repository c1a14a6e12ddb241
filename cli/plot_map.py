#!/usr/bin/env python3
"""Map figure of a `radreg run ... --out DIR`: radars, coverage circles and target tracks, and
each radar's estimated bias beside its truth; of a `radreg register ... --out DIR`: radars, the
reports as reported and at their compensated positions, coloured by radar, and each radar's
estimated bias with its sigma.

With an association front end it also draws picture.png: the fused air picture of run 0 over
its last minute, before registration (raw positions, bias-unaware grouping: offset duplicates)
and after (compensated positions, confirmed associations: one track per aircraft).

Usage: plot_map.py OUT_DIR   (reads geometry.json and report.json, writes map.png)
"""
import json
import math
import pathlib
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

COMPONENTS = [("range", "range_m", "m"), ("azimuth", "azimuth_deg", "deg"),
              ("elevation", "elevation_deg", "deg")]


def colour(i):
    """The colour of radar i, the same for its site and its reports."""
    return plt.get_cmap("tab10" if i < 10 else "tab20")(i % 20)


def draw_sites(ax, geo):
    for i, r in enumerate(geo["radars"]):
        x, y = r["position_m"][0] / 1000, r["position_m"][1] / 1000
        ax.plot(x, y, "^", ms=8, color=colour(i),
                markeredgecolor="tab:red" if r.get("reference") else "k")
        ax.annotate(r["id"] + (" (reference)" if r.get("reference") else ""), (x, y),
                    textcoords="offset points", xytext=(4, 4), fontsize=8)
        if r.get("max_range_m") and math.isfinite(r["max_range_m"]):
            ax.add_patch(plt.Circle((x, y), r["max_range_m"] / 1000, fill=False, lw=0.6,
                                    color=colour(i), alpha=0.4))
    ax.set_aspect("equal")
    ax.set_xlabel("East (km)")
    ax.set_ylabel("North (km)")
    ax.grid(True, alpha=0.3)


def main(out_dir):
    out = pathlib.Path(out_dir)
    geo = json.loads((out / "geometry.json").read_text())
    rep = json.loads((out / "report.json").read_text())
    plots = geo.get("plots_m", [])
    name = rep.get("scenario", "register")
    if plots:  # register: the reports before and after, coloured by radar
        fig = plt.figure(figsize=(19, 6.5))
        maps = [fig.add_subplot(1, 3, 1), fig.add_subplot(1, 3, 2)]
        radar = geo.get("plots_radar", [0] * len(plots))
        for ax, points, title in ((maps[0], geo.get("plots_raw_m", []), "as reported"),
                                  (maps[1], plots, "compensated")):
            ax.scatter([p[0] / 1000 for p in points], [p[1] / 1000 for p in points], s=1,
                       c=[colour(i) for i in radar[:len(points)]])
            draw_sites(ax, geo)
            ax.set_title(f"{name}: reports {title} (colour: radar)")
        maps[1].sharex(maps[0])
        maps[1].sharey(maps[0])
        columns, first_bar = 3, 3
    else:  # run: the sites and the targets' tracks
        fig = plt.figure(figsize=(13, 6.5))
        ax = fig.add_subplot(1, 2, 1)
        for t in geo.get("targets", []):
            xs = [p[0] / 1000 for p in t["track_m"]]
            ys = [p[1] / 1000 for p in t["track_m"]]
            ax.plot(xs, ys, color="0.6", lw=0.8)
            ax.plot(xs[-1], ys[-1], marker=">", color="0.6", ms=3)
        draw_sites(ax, geo)
        ax.set_title(f"{name}: radars (colour: radar; red edge: reference), target tracks")
        columns, first_bar = 2, 2

    # The radars only (the atmosphere entry has no polar biases); a component a radar does not
    # have (the elevation of one that reports height) is an empty slot.
    radars = [r for r in rep["radars"] if r.get("measures") != "atmosphere"]
    for i, (comp, key, unit) in enumerate(COMPONENTS):
        axb = fig.add_subplot(3, columns, first_bar + columns * i)
        xs = range(len(radars))
        if "truth" in radars[0]:  # run: the mean over the runs beside the truth
            truth = [r["truth"].get(key, 0) for r in radars]
            est = [r["mean_estimate"].get(key) for r in radars]
            err = [r["rms_error"].get(key) for r in radars]
            axb.bar([x - 0.2 for x in xs], truth, width=0.4, label="truth", color="0.7")
            label = "mean estimate +- RMS error"
        else:  # register: the estimate and its sigma (null: not observable)
            est = [r["estimate"].get(key) for r in radars]
            err = [r["sigma"].get(key) for r in radars]
            label = "estimate +- sigma"
        axb.bar([x + 0.2 for x in xs], [e if e is not None else 0 for e in est], width=0.4,
                yerr=[e if e is not None else 0 for e in err], capsize=2, label=label,
                color="tab:blue")
        axb.set_ylabel(f"{comp} ({unit})")
        axb.set_xticks(list(xs))
        axb.set_xticklabels([r["id"] for r in radars], fontsize=7,
                            rotation=90 if len(radars) > 12 else 0)
        axb.axhline(0, color="k", lw=0.5)
        if i == 0:
            runs = f"{rep['runs']} runs" if "runs" in rep else "registered from reports"
            axb.set_title(f"bias per radar, {runs}, fusion {rep.get('fusion', '')}")
            axb.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(out / "map.png", dpi=100)


def picture(out):
    def read(name):
        path = out / name
        if not path.exists():
            return None
        rows = [line.split(",") for line in path.read_text().splitlines()[1:] if line]
        return [(float(r[0]), float(r[1]), float(r[2]), int(float(r[4]))) for r in rows]

    before, after = read("fused_picture_before.csv"), read("fused_picture.csv")
    if not before or not after:
        return
    t_end = max(r[0] for r in after)
    rep = json.loads((out / "report.json").read_text())
    fp = rep.get("fused_picture", {})
    fig, axes = plt.subplots(1, 2, figsize=(13, 6.5), sharex=True, sharey=True)
    for ax, rows, title, key in ((axes[0], before, "before registration", "before"),
                                 (axes[1], after, "after registration", "after")):
        last = [r for r in rows if r[0] >= t_end - 60.0]
        single = [r for r in last if r[3] == 1]
        fused = [r for r in last if r[3] > 1]
        ax.scatter([r[1] / 1000 for r in single], [r[2] / 1000 for r in single], s=3, c="tab:red",
                   label="one radar's track")
        ax.scatter([r[1] / 1000 for r in fused], [r[2] / 1000 for r in fused], s=3, c="tab:blue",
                   label="fused track")
        ax.set_title(f"{title}: GOSPA {fp.get('gospa_' + key, float('nan')):.0f} m, "
                     f"{fp.get('duplicates_' + key, float('nan')):.1f} duplicates per scan")
        ax.set_xlabel("east (km)")
        ax.set_aspect("equal")
        ax.legend(loc="upper right", markerscale=4)
    axes[0].set_ylabel("north (km)")
    fig.suptitle("Fused air picture of run 0, last 60 s (GOSPA and duplicates: mean over all runs)")
    fig.tight_layout()
    fig.savefig(out / "picture.png", dpi=110)


if __name__ == "__main__":
    if len(sys.argv) != 2:
        sys.exit("usage: plot_map.py OUT_DIR")
    main(sys.argv[1])
    picture(pathlib.Path(sys.argv[1]))
