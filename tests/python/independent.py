"""A small generator of radar reports written apart from radreg's simulator (sim/), from the
measurement model of docs/model.md alone: eq. 1 (polar coordinates in a flat East-North-Up
frame) and eq. 4 (y = h(p) + b + w). An error shared by sim/ and the estimators would cancel
out in radreg's own Monte Carlo; it does not here."""
from __future__ import annotations

import json
import math

import numpy as np

SIGMA = {"range_m": 30.0, "azimuth_deg": 0.1, "elevation_deg": 0.1}


def network(n_radars: int = 3) -> dict:
    """The sites of a network of 3-D radars on a line, 40 km apart; R1 is the reference
    (its biases known to be zero)."""
    radars = []
    for i in range(n_radars):
        r = {"id": f"R{i + 1}", "position_m": [40000.0 * i - 40000.0, 5000.0 * (i % 2), 0.0],
             "sigma": dict(SIGMA)}
        if i == 0:
            r["estimate"] = []
        radars.append(r)
    return {"radars": radars}


BIAS = [(0.0, 0.0, 0.0), (60.0, -0.25, 0.15), (-40.0, 0.2, -0.1), (25.0, 0.1, 0.05)]


def polar(radar_enu: np.ndarray, p: np.ndarray) -> np.ndarray:
    """Eq. 1: range, azimuth (from North, clockwise) and elevation of p seen from a radar, in
    metres and degrees."""
    x, y, z = (p - radar_enu).T
    horizontal = np.hypot(x, y)
    return np.stack([np.sqrt(x * x + y * y + z * z), np.degrees(np.arctan2(x, y)),
                     np.degrees(np.arctan2(z, horizontal))], axis=1)


def reports(sites: dict, seed: int, scans: int = 120, period_s: float = 5.0,
            targets: int = 8) -> tuple[dict, dict]:
    """Every radar sees every target at every scan time (one time for all radars). Returns the
    reports as the CSV's columns (numpy arrays, rows by time then radar) and the true biases
    per radar."""
    rng = np.random.default_rng(seed)
    start = rng.uniform([-120e3, 40e3, 2e3], [120e3, 160e3, 11e3], size=(targets, 3))
    course = rng.uniform(0.0, 2.0 * math.pi, size=targets)
    speed = rng.uniform(100.0, 250.0, size=targets)
    velocity = np.stack([speed * np.sin(course), speed * np.cos(course),
                         np.zeros(targets)], axis=1)
    cols = {k: [] for k in ("time_s", "radar", "range_m", "azimuth_deg", "elevation_deg",
                            "target")}
    truth = {}
    sigma = np.array([SIGMA["range_m"], SIGMA["azimuth_deg"], SIGMA["elevation_deg"]])
    for i, r in enumerate(sites["radars"]):
        truth[r["id"]] = dict(zip(("range_m", "azimuth_deg", "elevation_deg"), BIAS[i]))
    for k in range(scans):
        t = 10.0 + k * period_s
        p = start + velocity * t
        for i, r in enumerate(sites["radars"]):
            y = polar(np.array(r["position_m"]), p) + np.array(BIAS[i])
            y = y + rng.normal(size=y.shape) * sigma
            y[:, 1] = (y[:, 1] + 180.0) % 360.0 - 180.0
            cols["time_s"] += [t] * targets
            cols["radar"] += [r["id"]] * targets
            cols["range_m"] += list(y[:, 0])
            cols["azimuth_deg"] += list(y[:, 1])
            cols["elevation_deg"] += list(y[:, 2])
            cols["target"] += list(range(targets))
    out = {k: np.asarray(v) for k, v in cols.items()}
    return out, truth


def write_csv(path, columns: dict, labels: bool = True) -> None:
    """The reports CSV (docs/cli.md), numbers with 17 significant digits."""
    names = ["time_s", "radar", "range_m", "azimuth_deg", "elevation_deg"]
    if labels:
        names.append("target")
    with open(path, "w", encoding="ascii") as f:
        f.write(",".join(names) + "\n")
        for i in range(len(columns["time_s"])):
            f.write(",".join(
                str(columns[n][i]) if n in ("radar", "target") else repr(float(columns[n][i]))
                for n in names) + "\n")


def write_sites(path, sites: dict) -> None:
    with open(path, "w", encoding="ascii") as f:
        json.dump(sites, f)
