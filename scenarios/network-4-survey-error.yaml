# network-4 with R3's surveyed position 200 m off (east).
name: network-4-survey-error
period_s: 4.0
duration_s: 600
seed: 11
radars:
  - id: R1
    position_m: [-20000, -20000, 0]
    sigma: {range_m: 50, azimuth_deg: 0.3, elevation_deg: 0.3}
    bias:  {range_m: 0, azimuth_deg: 0, elevation_deg: 0}
    max_range_m: 200000
    detection_probability: 0.9
  - id: R2
    position_m: [20000, -20000, 0]
    sigma: {range_m: 50, azimuth_deg: 0.3, elevation_deg: 0.3}
    bias:  {range_m: 50, azimuth_deg: -0.3, elevation_deg: 0.3}
    max_range_m: 200000
    detection_probability: 0.9
  - id: R3
    position_m: [20000, 20000, 0]
    sigma: {range_m: 50, azimuth_deg: 0.3, elevation_deg: 0.3}
    bias:  {range_m: -40, azimuth_deg: 0.2, elevation_deg: -0.2}
    max_range_m: 200000
    detection_probability: 0.9
    survey_error_m: [200, 0, 0]
  - id: R4
    position_m: [-20000, 20000, 0]
    sigma: {range_m: 50, azimuth_deg: 0.3, elevation_deg: 0.3}
    bias:  {range_m: 30, azimuth_deg: 0.4, elevation_deg: 0.1}
    max_range_m: 200000
    detection_probability: 0.9
targets:
  - {id: T1, position_m: [80000, 40000, 11000], speed_kmh: 936, course_deg: 281}
  - {id: T2, position_m: [10000, 30000, 500], speed_kmh: 150, course_deg: 180}
  - {id: T3, position_m: [25000, -15000, 1500], speed_kmh: 150, course_deg: 258}
  - {id: T4, position_m: [-30000, 120000, 11000], speed_kmh: 800, course_deg: 176}
  - {id: T5, position_m: [120000, 60000, 10000], speed_kmh: 1000, course_deg: 250}
  - {id: T6, position_m: [-90000, -60000, 3500], speed_kmh: 700, course_deg: 60}
  - {id: T7, position_m: [110000, -50000, 10000], speed_kmh: 1000, course_deg: 300}
  - {id: T8, position_m: [90000, 10000, 4000], speed_kmh: 800, course_deg: 270}
  - {id: T9, position_m: [-100000, 20000, 4000], speed_kmh: 800, course_deg: 90}
  - {id: T10, position_m: [-20000, -25000, 2500], speed_kmh: 50, course_deg: 230}
  - {id: T11, position_m: [60000, 90000, 1000], speed_kmh: 900, course_deg: 240}
  - {id: T12, position_m: [-80000, 80000, 9000], speed_kmh: 850, course_deg: 135}
  - {id: T13, position_m: [40000, -100000, 6000], speed_kmh: 700, course_deg: 20}
  - {id: T14, position_m: [70000, -70000, 3000], speed_kmh: 400, course_deg: 315}
  - {id: T15, position_m: [-110000, -30000, 10000], speed_kmh: 900, course_deg: 100}
  - {id: T16, position_m: [0, 110000, 7000], speed_kmh: 600, course_deg: 200}
  - {id: T17, position_m: [-60000, -90000, 2000], speed_kmh: 300, course_deg: 45}
  - {id: T18, position_m: [100000, -110000, 12000], speed_kmh: 950, course_deg: 350}
  - {id: T19, position_m: [-40000, 60000, 5000], speed_kmh: 500, course_deg: 160}
  - {id: T20, position_m: [120000, -10000, 8000], speed_kmh: 750, course_deg: 270}
