"""A scenario given as a Python dict (the content of a scenario file)."""
SCENARIO = {
    "name": "dict-scenario", "period_s": 4.0, "duration_s": 400, "seed": 3,
    "radars": [
        {"id": "A", "position_m": [-5000, 0, 0],
         "sigma": {"range_m": 30, "azimuth_deg": 0.1, "elevation_deg": 0.1}},
        {"id": "B", "position_m": [5000, 0, 0],
         "sigma": {"range_m": 30, "azimuth_deg": 0.1, "elevation_deg": 0.1},
         "bias": {"range_m": 40, "azimuth_deg": -0.2, "elevation_deg": 0.1}},
    ],
    "targets": [
        {"id": "T1", "position_m": [60000, 40000, 9000], "speed_kmh": 800, "course_deg": 270},
        {"id": "T2", "position_m": [-50000, 70000, 4000], "speed_kmh": 600, "course_deg": 120},
        {"id": "T3", "position_m": [20000, -80000, 7000], "speed_kmh": 700, "course_deg": 10},
    ],
}
