"""examples/python/register_csv.py runs on a simulated file and writes its figure."""
from __future__ import annotations

import os
import subprocess
import sys

import radreg
from conftest import ROOT


def test_the_example_plots_each_radars_bias(scenarios, tmp_path):
    sc = scenarios / "paper-4.2-L5km.yaml"
    sim = radreg.simulate(sc, labels=True)
    csv = tmp_path / "r.csv"
    r = sim.reports
    with open(csv, "w") as f:
        f.write("time_s,radar,range_m,azimuth_deg,elevation_deg,target\n")
        for i in range(len(r["time_s"])):
            f.write(f"{r['time_s'][i]!r},{r['radar'][i]},{r['range_m'][i]!r},"
                    f"{r['azimuth_deg'][i]!r},{r['elevation_deg'][i]!r},{r['target'][i]}\n")
    png = tmp_path / "b.png"
    done = subprocess.run([sys.executable, str(ROOT / "examples" / "python" / "register_csv.py"),
                           str(sc), str(csv), "--out", str(png)], capture_output=True, text=True,
                          env=os.environ.copy())
    assert done.returncode == 0, done.stderr
    assert png.stat().st_size > 10000
    assert png.read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "R2: range_m" in done.stdout and "status observable" in done.stdout
