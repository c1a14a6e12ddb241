# Three 2-D SSR radars (range, azimuth and the aircraft's Mode S flight level) on a hot,
# high-pressure day: +15 K and QNH 1030 hPa. The registration is not told the atmosphere
# (known: false) and estimates it beside the range and azimuth biases (docs/model.md sec. 22).
name: ssr-3-flight-levels
period_s: 5.0
duration_s: 450
seed: 29
atmosphere: {qnh_hpa: 1030, temperature_offset_k: 15, known: false}
radars:
  - id: S1
    sac_sic: [25, 1]
    position_m: [0, 0, 60]
    measures: [range, azimuth]
    sigma: {range_m: 40, azimuth_deg: 0.06}
    bias:  {range_m: 120, azimuth_deg: 0.15}
    max_range_m: 250000
  - id: S2
    sac_sic: [25, 2]
    position_m: [140000, 30000, 250]
    measures: [range, azimuth]
    sigma: {range_m: 50, azimuth_deg: 0.05}
    bias:  {range_m: -80, azimuth_deg: -0.12}
    max_range_m: 250000
  - id: S3
    sac_sic: [25, 3]
    position_m: [60000, 130000, 20]
    measures: [range, azimuth]
    sigma: {range_m: 40, azimuth_deg: 0.07}
    bias:  {range_m: 60, azimuth_deg: 0.2}
    max_range_m: 250000
targets:
  - {id: T1, position_m: [20000, 20000, 3000], speed_kmh: 700, course_deg: 60}
  - {id: T2, position_m: [120000, 100000, 11500], speed_kmh: 880, course_deg: 240}
  - {id: T3, position_m: [40000, 110000, 7500], speed_kmh: 800, course_deg: 150}
  - {id: T4, position_m: [130000, 0, 10000], speed_kmh: 850, course_deg: 300}
  - {id: T5, position_m: [70000, 60000, 5000], speed_kmh: 600, course_deg: 10}
  - {id: T6, position_m: [0, 80000, 12000], speed_kmh: 900, course_deg: 100}
  - {id: T7, position_m: [90000, 20000, 2500], speed_kmh: 500, course_deg: 200}
  - {id: T8, position_m: [100000, 140000, 9000], speed_kmh: 820, course_deg: 200}
  - {id: T9, position_m: [-10000, 40000, 6500], speed_kmh: 750, course_deg: 80}
  - {id: T10, position_m: [60000, -10000, 11000], speed_kmh: 870, course_deg: 20}
  - {id: T11, position_m: [150000, 60000, 4000], speed_kmh: 650, course_deg: 270}
  - {id: T12, position_m: [30000, 60000, 10500], speed_kmh: 860, course_deg: 330}
