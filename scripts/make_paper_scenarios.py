#!/usr/bin/env python3
"""Writes scenarios/paper-4.{2,3}-L*km.yaml: the seed paper's scenario (docs/model.md, sec. 6).

Two radars on a baseline of L km at (-L/2, 0, 0) and (+L/2, 0, 0); radar 1 unbiased. Section
4.2 biases radar 2 by +50 m, -0.30 deg, +0.30 deg; section 4.3 by -0.30 deg of azimuth only.
The files are committed; run this only to regenerate them.
"""
import pathlib

TARGETS = [  # id, speed km/h, course deg, altitude km, start E km, start N km
    ("T1", 936, 281, 11, 80, 40), ("T2", 150, 180, 0.5, 10, 30), ("T3", 150, 258, 1.5, 25, -15),
    ("T4", 800, 176, 11, -30, 120), ("T5", 1000, 250, 10, 120, 60), ("T6", 700, 60, 3.5, -90, -60),
    ("T7", 1000, 300, 10, 110, -50), ("T8", 800, 270, 4, 90, 10), ("T9", 800, 90, 4, -100, 20),
    ("T10", 50, 230, 2.5, -20, -25), ("T11", 900, 240, 1, 60, 90),
]
BIASES = {"4.2": (50, -0.30, 0.30), "4.3": (0, -0.30, 0)}
SIGMA = "{range_m: 50, azimuth_deg: 0.3, elevation_deg: 0.3}"


def fmt(x):
    return f"{x:g}"


def scenario(case, baseline_km):
    half = baseline_km * 500.0
    rb, ab, eb = BIASES[case]
    lines = [
        f"# Seed paper, section {case}: baseline {fmt(baseline_km)} km (docs/model.md, sec. 6).",
        f"name: paper-{case}-L{fmt(baseline_km)}km",
        "period_s: 4.0",
        "duration_s: 600",
        "seed: 7",
        "radars:",
        "  - id: R1",
        f"    position_m: [{fmt(-half)}, 0, 0]",
        f"    sigma: {SIGMA}",
        "    bias:  {range_m: 0, azimuth_deg: 0, elevation_deg: 0}",
        "  - id: R2",
        f"    position_m: [{fmt(half)}, 0, 0]",
        f"    sigma: {SIGMA}",
        f"    bias:  {{range_m: {fmt(rb)}, azimuth_deg: {fmt(ab)}, elevation_deg: {fmt(eb)}}}",
        "targets:  # level flight; course from North, clockwise",
    ]
    for tid, speed, course, alt, e, n in TARGETS:
        lines.append(f"  - {{id: {tid}, position_m: [{fmt(e * 1000)}, {fmt(n * 1000)}, "
                     f"{fmt(alt * 1000)}], speed_kmh: {speed}, course_deg: {course}}}")
    return "\n".join(lines) + "\n"


def main():
    out = pathlib.Path(__file__).resolve().parent.parent / "scenarios"
    for case in BIASES:
        for L in (1, 2, 3, 5, 10, 15):
            (out / f"paper-{case}-L{L}km.yaml").write_text(scenario(case, L))


if __name__ == "__main__":
    main()
