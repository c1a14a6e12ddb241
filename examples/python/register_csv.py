#!/usr/bin/env python3
"""Registers a reports CSV from Python and plots each radar's bias over time.

  examples/python/register_csv.py SITES REPORTS.csv [--step-s 60] [--out biases.png]

The CSV (radreg's reports format) is loaded with numpy alone; the reports go into a
radreg.Pipeline a time step at a time, and the estimate after each step is plotted per radar
and component with its one-sigma band (matplotlib). The final estimate is printed as
`radreg register` prints it. Try it on a simulated file:

  radreg simulate scenarios/paper-4.2-L5km.yaml --labels --reports /tmp/r.csv
  examples/python/register_csv.py scenarios/paper-4.2-L5km.yaml /tmp/r.csv --out /tmp/b.png
"""
import argparse
import os
import tempfile

import matplotlib

matplotlib.use("Agg")  # files, no display
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

import radreg  # noqa: E402


def load_csv(path):
    """The reports as a dict of column arrays (numpy's CSV reader)."""
    table = np.genfromtxt(path, delimiter=",", names=True, dtype=None, encoding="utf-8")
    return {name: np.atleast_1d(table[name]) for name in table.dtype.names}


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("sites", help="sites file (a scenario file is one)")
    ap.add_argument("reports", help="reports CSV")
    ap.add_argument("--step-s", type=float, default=60.0, help="time between estimates, s")
    ap.add_argument("--estimator", default="pseudo", choices=["pseudo", "dynamic"])
    ap.add_argument("--out", default="biases.png", help="the figure (PNG)")
    a = ap.parse_args()

    reports = load_csv(a.reports)
    order = np.argsort(reports["time_s"], kind="stable")  # each radar's rows keep their order
    reports = {k: v[order] for k, v in reports.items()}
    sites = radreg.load_sites(a.sites)
    pipeline = radreg.Pipeline(sites, estimator=a.estimator, labelled="target" in reports)

    t = reports["time_s"]
    series = []  # (time, Result)
    start = 0
    for edge in np.arange(t[0] + a.step_s, t[-1] + a.step_s, a.step_s):
        end = int(np.searchsorted(t, edge, side="left"))
        if end > start:
            pipeline.add({k: v[start:end] for k, v in reports.items()})
            series.append((float(t[end - 1]), pipeline.estimate()))
            start = end
    final = pipeline.finish()

    radars = final.radars
    keys = []  # every component estimated, in the document's order
    for rid in radars:
        keys += [k for k in final.estimate[rid] if k not in keys]
    fig, axes = plt.subplots(len(keys), 1, figsize=(8, 2.6 * len(keys)), sharex=True,
                             squeeze=False)
    for ax, key in zip(axes[:, 0], keys):
        for rid in radars:
            pts = [(time, r.estimate[rid][key], r.sigma[rid][key]) for time, r in series
                   if key in r.estimate.get(rid, {}) and r.sigma[rid][key] > 0]
            if not pts:
                continue
            x, y, s = map(np.asarray, zip(*pts))
            ax.plot(x, y, label=rid)
            ax.fill_between(x, y - s, y + s, alpha=0.2)
        ax.set_ylabel(key)
        ax.grid(True, alpha=0.3)
        ax.legend(loc="upper right", fontsize="small")
    axes[-1, 0].set_xlabel("report time, s")
    fig.suptitle(f"radreg: bias estimates over time ({a.estimator}; band: one sigma)")
    fig.tight_layout()
    # Written beside the target and renamed onto it: an interrupted run leaves no partial file.
    out_dir = os.path.dirname(os.path.abspath(a.out))
    with tempfile.NamedTemporaryFile(dir=out_dir, suffix=".png", delete=False) as tmp:
        fig.savefig(tmp, format="png", dpi=110)
    os.replace(tmp.name, a.out)
    for rid in radars:
        parts = [f"{k} {final.estimate[rid][k]:+.4g} +- {final.sigma[rid][k]:.2g}"
                 for k in final.estimate[rid] if final.sigma[rid][k] > 0]
        print(f"{rid}: {', '.join(parts) or 'reference (not estimated)'}")
    print(f"status {final.status}; {final.intake['received']} reports; figure {a.out}")


if __name__ == "__main__":
    main()
