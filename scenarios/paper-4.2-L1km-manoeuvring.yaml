# Seed paper, section 4.2, baseline 1 km, with manoeuvres (docs/model.md, sec. 12.6): three
# targets turn at 3 deg/s for 60 s, the others accelerate at random (0.5 m/s^2 horizontal,
# a new draw every 4 s period).
name: paper-4.2-L1km-manoeuvring
period_s: 4.0
duration_s: 600
seed: 7
radars:
  - id: R1
    position_m: [-500, 0, 0]
    sigma: {range_m: 50, azimuth_deg: 0.3, elevation_deg: 0.3}
    bias:  {range_m: 0, azimuth_deg: 0, elevation_deg: 0}
  - id: R2
    position_m: [500, 0, 0]
    sigma: {range_m: 50, azimuth_deg: 0.3, elevation_deg: 0.3}
    bias:  {range_m: 50, azimuth_deg: -0.3, elevation_deg: 0.3}
targets:  # level flight; course from North, clockwise
  - {id: T1, position_m: [80000, 40000, 11000], speed_kmh: 936, course_deg: 281,
     turns: [{from_s: 100, to_s: 160, rate_deg_s: 3}]}
  - {id: T2, position_m: [10000, 30000, 500], speed_kmh: 150, course_deg: 180, random_acceleration_mps2: 0.5}
  - {id: T3, position_m: [25000, -15000, 1500], speed_kmh: 150, course_deg: 258, random_acceleration_mps2: 0.5}
  - {id: T4, position_m: [-30000, 120000, 11000], speed_kmh: 800, course_deg: 176,
     turns: [{from_s: 220, to_s: 280, rate_deg_s: 3}]}
  - {id: T5, position_m: [120000, 60000, 10000], speed_kmh: 1000, course_deg: 250,
     turns: [{from_s: 340, to_s: 400, rate_deg_s: 3}]}
  - {id: T6, position_m: [-90000, -60000, 3500], speed_kmh: 700, course_deg: 60, random_acceleration_mps2: 0.5}
  - {id: T7, position_m: [110000, -50000, 10000], speed_kmh: 1000, course_deg: 300, random_acceleration_mps2: 0.5}
  - {id: T8, position_m: [90000, 10000, 4000], speed_kmh: 800, course_deg: 270, random_acceleration_mps2: 0.5}
  - {id: T9, position_m: [-100000, 20000, 4000], speed_kmh: 800, course_deg: 90, random_acceleration_mps2: 0.5}
  - {id: T10, position_m: [-20000, -25000, 2500], speed_kmh: 50, course_deg: 230, random_acceleration_mps2: 0.5}
  - {id: T11, position_m: [60000, 90000, 1000], speed_kmh: 900, course_deg: 240, random_acceleration_mps2: 0.5}
