# The seed's scenario (section 4.2, baseline 5 km) with both radars reporting the target's height
# instead of its elevation (docs/model.md sec. 17): range and azimuth biases are estimated; a
# height bias is not (estimate: lists it when references make it observable).
name: paper-4.2-L5km-height
period_s: 4.0
duration_s: 600
seed: 7
radars:
  - id: R1
    position_m: [-2500, 0, 0]
    measures: [range, azimuth, height]
    sigma: {range_m: 50, azimuth_deg: 0.3, height_m: 150}
    bias:  {range_m: 0, azimuth_deg: 0}
  - id: R2
    position_m: [2500, 0, 0]
    measures: [range, azimuth, height]
    sigma: {range_m: 50, azimuth_deg: 0.3, height_m: 150}
    bias:  {range_m: 50, azimuth_deg: -0.3}
targets:  # level flight; course from North, clockwise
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
