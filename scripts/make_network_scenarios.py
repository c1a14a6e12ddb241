#!/usr/bin/env python3
"""Writes scenarios/network-4*.yaml: four radars on a 40 km square, every target seen by 3-4 of
them (detection probability 0.9), the seed paper's 11 targets plus 9 more. Variants: R1
declared a reference, and cooperative targets. The files are committed; run only to regenerate.
"""
import pathlib

RADARS = [  # id, E km, N km, bias range m, azimuth deg, elevation deg
    ("R1", -20, -20, 0, 0, 0), ("R2", 20, -20, 50, -0.3, 0.3),
    ("R3", 20, 20, -40, 0.2, -0.2), ("R4", -20, 20, 30, 0.4, 0.1),
]
TARGETS = [  # id, speed km/h, course deg, altitude km, start E km, start N km
    ("T1", 936, 281, 11, 80, 40), ("T2", 150, 180, 0.5, 10, 30), ("T3", 150, 258, 1.5, 25, -15),
    ("T4", 800, 176, 11, -30, 120), ("T5", 1000, 250, 10, 120, 60), ("T6", 700, 60, 3.5, -90, -60),
    ("T7", 1000, 300, 10, 110, -50), ("T8", 800, 270, 4, 90, 10), ("T9", 800, 90, 4, -100, 20),
    ("T10", 50, 230, 2.5, -20, -25), ("T11", 900, 240, 1, 60, 90),
    ("T12", 850, 135, 9, -80, 80), ("T13", 700, 20, 6, 40, -100), ("T14", 400, 315, 3, 70, -70),
    ("T15", 900, 100, 10, -110, -30), ("T16", 600, 200, 7, 0, 110), ("T17", 300, 45, 2, -60, -90),
    ("T18", 950, 350, 12, 100, -110), ("T19", 500, 160, 5, -40, 60), ("T20", 750, 270, 8, 120, -10),
]


def write(name, title, reference_radar=False, cooperative=(), scale_km=1.0, fault=None):
    lines = [f"# {title}", f"name: {name}", "period_s: 4.0", "duration_s: 600", "seed: 11", "radars:"]
    for rid, e, n, br, ba, be in RADARS:
        lines += [f"  - id: {rid}", f"    position_m: [{e * 1000 * scale_km:g}, {n * 1000 * scale_km:g}, 0]",
                  "    sigma: {range_m: 50, azimuth_deg: 0.3, elevation_deg: 0.3}",
                  f"    bias:  {{range_m: {br}, azimuth_deg: {ba}, elevation_deg: {be}}}",
                  "    max_range_m: 200000", "    detection_probability: 0.9"]
        if reference_radar and rid == "R1":
            lines.append("    reference: true")
        if fault and rid == "R3":
            lines.append(f"    {fault}")
    lines.append("targets:")
    for tid, speed, course, alt, e, n in TARGETS:
        ref = ", reference: {sigma_m: 30}" if tid in cooperative else ""
        lines.append(f"  - {{id: {tid}, position_m: [{e * 1000}, {n * 1000}, {alt * 1000:g}], "
                     f"speed_kmh: {speed}, course_deg: {course}{ref}}}")
    out = pathlib.Path(__file__).resolve().parent.parent / "scenarios" / f"{name}.yaml"
    out.write_text("\n".join(lines) + "\n")


write("network-4", "Four radars on a 40 km square; every target seen by 3-4 radars.")
write("network-4-reference", "network-4 with R1 declared bias-free (a reference radar).",
      reference_radar=True)
write("network-4-cooperative", "network-4 with three cooperative targets (ADS-B-like, 30 m).",
      cooperative=("T2", "T10", "T19"))
# Faults for the consistency checks, both on R3.
write("network-4-bias-jump", "network-4 with R3's azimuth bias jumping by +0.3 deg at 300 s.",
      fault="bias_change: {time_s: 300, azimuth_deg: 0.5}")
write("network-4-survey-error", "network-4 with R3's surveyed position 200 m off (east).",
      fault="survey_error_m: [200, 0, 0]")
# On a 2 km square the relative biases are well seen but the absolute ones hardly: the gauge
# must come from a reference radar or from cooperative targets.
write("network-4-short", "Four radars on a 2 km square: absolute biases weakly observable.",
      scale_km=0.05)
write("network-4-short-reference", "network-4-short with R1 declared bias-free.",
      reference_radar=True, scale_km=0.05)
write("network-4-short-cooperative", "network-4-short with three cooperative targets (30 m).",
      cooperative=("T2", "T10", "T19"), scale_km=0.05)
