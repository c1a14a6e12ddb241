# The seed's two radars on a 5 km baseline for an hour, R2's azimuth bias drifting by
# +0.5 deg/h (from -0.3 to +0.2 deg; a radar warming up). Eleven targets circle in holding
# patterns 20-120 km out (0.5-1 deg/s turns), so that the geometry stays the seed's.
# Without --window-s the estimate is the hour's average and cannot follow; with --window-s 600
# it holds the last 5-10 minutes (docs/model.md sec. 13). Hand-written.
name: paper-4.2-L5km-drift
period_s: 4.0
duration_s: 3600
seed: 11
radars:
  - id: R1
    position_m: [-2500, 0, 0]
    sigma: {range_m: 50, azimuth_deg: 0.3, elevation_deg: 0.3}
    bias:  {range_m: 0, azimuth_deg: 0, elevation_deg: 0}
  - id: R2
    position_m: [2500, 0, 0]
    sigma: {range_m: 50, azimuth_deg: 0.3, elevation_deg: 0.3}
    bias:  {range_m: 50, azimuth_deg: -0.3, elevation_deg: 0.3}
    bias_drift: {azimuth_deg_per_h: 0.5}
targets:  # level flight; course from North, clockwise; turn rate right positive
  - {id: T1, position_m: [80000, 40000, 11000], speed_kmh: 800, course_deg: 281, turns: [{from_s: 0, to_s: 3600, rate_deg_s: 0.5}]}
  - {id: T2, position_m: [10000, 30000, 1500], speed_kmh: 400, course_deg: 180, turns: [{from_s: 0, to_s: 3600, rate_deg_s: -1.0}]}
  - {id: T3, position_m: [25000, -15000, 2500], speed_kmh: 400, course_deg: 258, turns: [{from_s: 0, to_s: 3600, rate_deg_s: 1.0}]}
  - {id: T4, position_m: [-30000, 100000, 11000], speed_kmh: 700, course_deg: 176, turns: [{from_s: 0, to_s: 3600, rate_deg_s: -0.5}]}
  - {id: T5, position_m: [100000, 60000, 10000], speed_kmh: 800, course_deg: 250, turns: [{from_s: 0, to_s: 3600, rate_deg_s: 0.6}]}
  - {id: T6, position_m: [-80000, -60000, 3500], speed_kmh: 600, course_deg: 60, turns: [{from_s: 0, to_s: 3600, rate_deg_s: -0.7}]}
  - {id: T7, position_m: [100000, -50000, 10000], speed_kmh: 800, course_deg: 300, turns: [{from_s: 0, to_s: 3600, rate_deg_s: 0.5}]}
  - {id: T8, position_m: [90000, 10000, 4000], speed_kmh: 700, course_deg: 270, turns: [{from_s: 0, to_s: 3600, rate_deg_s: -0.6}]}
  - {id: T9, position_m: [-90000, 20000, 4000], speed_kmh: 700, course_deg: 90, turns: [{from_s: 0, to_s: 3600, rate_deg_s: 0.6}]}
  - {id: T10, position_m: [-20000, -25000, 2500], speed_kmh: 400, course_deg: 230, turns: [{from_s: 0, to_s: 3600, rate_deg_s: -1.0}]}
  - {id: T11, position_m: [60000, 90000, 1000], speed_kmh: 700, course_deg: 240, turns: [{from_s: 0, to_s: 3600, rate_deg_s: 0.7}]}
