#!/usr/bin/env python3
"""Writes scenarios/association-*.yaml: four asynchronous radars (periods 4, 5, 10 and 12 s, not
aligned) with large biases (up to 500 m, 1.5 deg azimuth, 0.5 deg elevation), detection
probability 0.8 and clutter, over dense traffic in which some aircraft fly in pairs 1-2 km
apart. The files are committed; run only to regenerate.
"""
import math
import pathlib
import random

RADARS = [  # id, E km, N km, bias range m, az deg, el deg, period s, phase s
    ("R1", -50, -50, 200, 0.5, 0.2, 4.0, 0.7),
    ("R2", 50, -50, -500, -1.5, 0.5, 5.0, 2.3),
    ("R3", 50, 50, 350, 1.0, -0.3, 10.0, 4.1),
    ("R4", -50, 50, -150, -0.8, -0.5, 12.0, 9.5),
]


# Three more dense networks that the front end was not tuned on: other sites, scan periods,
# biases and clutter. id, E km, N km, bias range m, az deg, el deg, period s, phase s
RADARS_LINE = [  # four radars on a 180 km line
    ("R1", -90, 0, -300, 1.2, 0.4, 4.5, 1.1),
    ("R2", -30, 10, 450, -0.6, -0.2, 6.0, 3.7),
    ("R3", 30, -10, -100, 1.5, 0.3, 9.5, 0.2),
    ("R4", 90, 0, 250, -1.1, -0.4, 12.0, 7.3),
]
RADARS_TRIANGLE = [  # a triangle and its centre, scanning fast and slow
    ("R1", 0, 90, 500, -1.4, 0.5, 3.0, 0.4),
    ("R2", -78, -45, -400, 0.9, -0.5, 7.5, 5.2),
    ("R3", 78, -45, 150, 1.5, 0.2, 11.0, 2.9),
    ("R4", 0, 0, -250, -0.7, -0.3, 5.0, 1.6),
]


def targets(n, pairs, seed, extent=110):
    rng = random.Random(seed)
    out = []
    while len(out) < n:
        e, nn = rng.uniform(-extent, extent), rng.uniform(-extent, extent)
        alt = rng.uniform(2, 12)
        speed, course = rng.uniform(300, 900), rng.uniform(0, 360)
        out.append((e, nn, alt, speed, course))
        if len(out) < 2 * pairs:  # a close pair: parallel tracks 1-2 km apart
            d = rng.uniform(1.0, 2.0)
            c = math.radians(course + 90)
            out.append((e + d * math.sin(c), nn + d * math.cos(c), alt, speed, course))
    return out[:n]


def write(name, title, n_targets, pairs, clutter=10, silent=None, duration=480, seed=21,
          radars=RADARS, extent=110):
    lines = [f"# {title}", f"name: {name}", "period_s: 4.0", f"duration_s: {duration}",
             f"seed: {seed}", "radars:"]
    for rid, e, n, br, ba, be, period, phase in radars:
        lines += [f"  - id: {rid}", f"    position_m: [{e * 1000}, {n * 1000}, 0]",
                  "    sigma: {range_m: 50, azimuth_deg: 0.1, elevation_deg: 0.1}",
                  f"    bias:  {{range_m: {br}, azimuth_deg: {ba}, elevation_deg: {be}}}",
                  "    max_range_m: 200000", "    detection_probability: 0.8",
                  f"    period_s: {period}", f"    phase_s: {phase}",
                  f"    clutter_per_scan: {clutter}"]
        if silent and rid == silent[0]:
            lines.append(f"    silent: [{{from_s: {silent[1]}, to_s: {silent[2]}}}]")
    lines.append("targets:")
    for i, (e, n, alt, speed, course) in enumerate(targets(n_targets, pairs, seed, extent)):
        lines.append(f"  - {{id: T{i + 1}, position_m: [{e * 1000:.0f}, {n * 1000:.0f}, "
                     f"{alt * 1000:.0f}], speed_kmh: {speed:.0f}, course_deg: {course:.1f}}}")
    out = pathlib.Path(__file__).resolve().parent.parent / "scenarios" / f"{name}.yaml"
    out.write_text("\n".join(lines) + "\n")


write("association-dense", "Four asynchronous radars, 300 targets (30 close pairs), Pd 0.8, "
      "clutter 10 per scan.", 300, 30)
write("association-small", "association-dense with 40 targets (4 close pairs): a quick check.",
      40, 4, duration=240)
write("association-silent", "association-small with R2 silent from 100 s to 160 s.", 40, 4,
      silent=("R2", 100, 160), duration=240)
write("association-dense-clutter", "association-dense's radars with 20 clutter reports per scan "
      "and other traffic: 300 targets (40 close pairs).", 300, 40, clutter=20, seed=57)
write("association-dense-line", "Four asynchronous radars on a 180 km line (periods 4.5, 6, 9.5 "
      "and 12 s), 300 targets (30 close pairs), clutter 15 per scan.", 300, 30, clutter=15,
      seed=83, radars=RADARS_LINE, extent=130)
write("association-dense-triangle", "A triangle of radars and one at its centre (periods 3, 7.5, "
      "11 and 5 s), 300 targets (40 close pairs), clutter 20 per scan.", 300, 40, clutter=20,
      seed=101, radars=RADARS_TRIANGLE, extent=120)
