#!/usr/bin/env python3
"""What registering through Python costs over the radreg tool, on the same reports.

  bench/python_overhead.py [--build build] [--reports 1000000] [--repeats 5] [--out DIR]

A network of 4 radars (3-D, 40 km apart) and targets on circles, written as a labelled
reports CSV by this script (numpy, apart from radreg's simulator). Then, interleaved, each
`--repeats` times:
  cli     `radreg register --sites S reports.csv --json` (a process: start, read, register,
          print the document), wall clock;
  python  `radreg.register(sites, radreg.read_reports(csv, sites))` in this process, the
          document parsed into a dict, wall clock;
  arrays  `radreg.register(sites, arrays)` on the arrays already in memory.
Printed: the medians and the ratios python/cli and arrays/cli measured in this run, and
whether the two documents are equal. The issue's bound is python/cli <= 1.10.
"""
import argparse
import json
import math
import os
import statistics
import subprocess
import sys
import tempfile
import time

import numpy as np


def generate(path_csv, path_sites, n_reports, seed=5):
    radars = [{"id": f"R{i + 1}", "position_m": [x, y, 0.0],
               "sigma": {"range_m": 30.0, "azimuth_deg": 0.1, "elevation_deg": 0.1}}
              for i, (x, y) in enumerate([(-20e3, -20e3), (20e3, -20e3), (20e3, 20e3),
                                          (-20e3, 20e3)])]
    radars[0]["estimate"] = []
    bias = np.array([[0, 0, 0], [40, -0.2, 0.1], [-30, 0.15, -0.05], [20, 0.1, 0.1]], float)
    targets = 50
    scans = math.ceil(n_reports / (targets * len(radars)))
    rng = np.random.default_rng(seed)
    centre = rng.uniform(-60e3, 60e3, size=(targets, 2))
    radius = rng.uniform(10e3, 40e3, size=targets)
    omega = rng.uniform(150.0, 250.0, size=targets) / radius * rng.choice([-1, 1], targets)
    phase = rng.uniform(0, 2 * math.pi, targets)
    height = rng.uniform(2e3, 11e3, targets)
    rows = []
    for k in range(scans):
        t = 4.0 * (k + 1)
        a = phase + omega * t
        p = np.stack([centre[:, 0] + radius * np.sin(a), centre[:, 1] + radius * np.cos(a),
                      height], axis=1)
        for i, r in enumerate(radars):
            d = p - np.array(r["position_m"])
            rng_ = np.linalg.norm(d, axis=1)
            az = np.degrees(np.arctan2(d[:, 0], d[:, 1]))
            el = np.degrees(np.arctan2(d[:, 2], np.hypot(d[:, 0], d[:, 1])))
            y = np.stack([rng_, az, el], axis=1) + bias[i]
            y += rng.normal(size=y.shape) * np.array([30.0, 0.1, 0.1])
            for j in range(targets):
                rows.append(f"{t!r},{r['id']},{y[j, 0]!r},{y[j, 1]!r},{y[j, 2]!r},{j}")
    with open(path_csv, "w") as f:
        f.write("time_s,radar,range_m,azimuth_deg,elevation_deg,target\n")
        f.write("\n".join(rows[:n_reports]) + "\n")
    with open(path_sites, "w") as f:
        json.dump({"radars": radars}, f)
    return min(n_reports, len(rows))


def main():
    ap = argparse.ArgumentParser()
    here = os.path.dirname(os.path.abspath(__file__))
    ap.add_argument("--build", default=os.path.join(here, "..", "build"))
    ap.add_argument("--reports", type=int, default=1_000_000)
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--out", default=None, help="folder for the CSV (default: a temporary one)")
    a = ap.parse_args()
    sys.path.insert(0, os.path.join(a.build, "python"))
    import radreg
    tool = os.path.join(a.build, "cli", "radreg")
    out = a.out or tempfile.mkdtemp(prefix="radreg-python-bench-")
    os.makedirs(out, exist_ok=True)
    csv, sites_path = os.path.join(out, "reports.csv"), os.path.join(out, "sites.json")
    n = generate(csv, sites_path, a.reports)
    print(f"{n} reports of 4 radars in {csv}")
    sites = radreg.load_sites(sites_path)
    arrays = radreg.read_reports(csv, sites)
    times = {"cli": [], "python": [], "arrays": []}
    docs = {}
    for _ in range(a.repeats):
        t0 = time.perf_counter()
        done = subprocess.run([tool, "register", "--sites", sites_path, csv, "--json"],
                              capture_output=True, text=True, check=True)
        times["cli"].append(time.perf_counter() - t0)
        docs["cli"] = json.loads(done.stdout)
        t0 = time.perf_counter()
        docs["python"] = radreg.register(sites, radreg.read_reports(csv, sites)).to_dict()
        times["python"].append(time.perf_counter() - t0)
        t0 = time.perf_counter()
        radreg.register(sites, arrays)
        times["arrays"].append(time.perf_counter() - t0)
    med = {k: statistics.median(v) for k, v in times.items()}
    for k, v in times.items():
        print(f"{k:>7}: median {med[k]:.3f} s  ({', '.join(f'{x:.3f}' for x in v)})")
    print(f"python/cli = {med['python'] / med['cli']:.3f}   arrays/cli = "
          f"{med['arrays'] / med['cli']:.3f}   documents equal: {docs['cli'] == docs['python']}")


if __name__ == "__main__":
    main()
