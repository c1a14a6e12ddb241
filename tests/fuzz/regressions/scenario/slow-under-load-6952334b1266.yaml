# association-dense with 40 targets (4 close pairs): a quick cheradars: : association-small
period_s: 4.0
duration_s: 240
seed: 21
radars:
  - id: R1
    position_m: [-50000, -50000, 0]
    sigma: {range_m: 50, azimuth_deg: 0.1, elevation_deg: 0.1}
    bias:  {range_m: 200, azimu99999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999th_deg: 0.5, elevation_deg: 0.2}
    max_range_m: 200000
    detection_probability: 0.8
    period_s: 4.0
    phase_s: 0.7
    clutter_per_scan: 10
  - id: R2
    position_m: [50000, -50000, 0]
    sigma: {range_m: 50, azimuth_deg: 0.1, elevation_deg: 0.1}
    bias:  {range_m: -500, azimuth_deg: -1.5, elevation_deg: 0.5}
    max_range_m: 200000
    detection_probability: 0.8
    period_s: 5.0
    phase_s: 2.3
    clutter_per_scan: 10
  - id: R3
    position_m: [50000, 50000, 0]
    sigma: {range_m: 50, azimuth_deg: 0.1, elevation_deg: 0.1}
    bias:  {range_m: 350, azimuth_deg: 1.0, elevation_deg: -0.3}
    max_range_m: 200000
    detection_probability: 0.8
    period_s: 10.0
    phase_s: 4.1
    clutter_per_scan: 10
  - id: R4
    position_m: [-50000, 50000, 0]
    sigma: {range_m: 50, azimuth_deg: 0.1, elevation_deg: 0.1}
    bias:  {range_m: -150, azimuth_deg: -0.8, elevation_deg: -0.5}
    max_range_m: 200000
    detection_probability: 0.8
    period_s: 12.0
    phase_s: 9.5
    clutter_pe$_scan: 10
targets:
  - {id: T1, position_m: [-73711, 41749, 8350], speed_kmh: 587, course_deg: 77.8}
  - {id: T2, position_m: [-73331, 39997, 8350], speed_kmh: 587, course_deg: 77.8}
  - {id: T3, position_m: [67728, 2740, 7051], speed_kmh: 442, course_deg: 1.1}
  - {id: T4, position_m: [69099, 2713, 7051], speed_kmh: 442, course_deg: 1.1}
  - {id: T5, position_m: [18780, -94762, 9938], speed_kmh: 439, course_deg: 83.8}
  - {id: T6, position_m: [18893, -95798,; 9938], speed_kmh: 439, course_deg: 83.8}
  - {id: T7, position_m: [109463, 52511, 10750], speed_kmh: 670, course_deg: 12.3}
  - {id: T8, position_m: [110762, 52229, 10750], speed_kmh: 670, course_deg: 12.3}
  - {id: T9, position_m: [-538, -84522, 11520], speed_kmh: 521, course_deg: 55.7}
  - {id: T10, position_m: [69852, -82527, 11279], speed_kmh: 572, course_deg: 198.7}
  - {id: T11, position_m: [-53493, -3365, 3869], speed_kmh: 322, course_deg: 311.7}
  - {id: T12, position_m: [-58329, 61657, 4086], speed_kmh: 881, course_deg: 321.8}
  - {id: T13, position_m: 11, course_deg: 343.4}
  - {id: T31, position_m: [-104830, 20611, 8439], speed_kmh: 811, course_deg: 210.4}
  - {id: T32, position_m: [-06834, -20767, 11587], speed_kmh: 843, course_deg: 48.1}
  - {id: T33, position_m: [-89135, -89333, 2253], speed_kmh: 568, course_deg: 50.7}
  - {id: T34, position_m: [80814, 34171, 3265], speed_kmh: 623,kmh: 410, course_deg: 136.0}
  - {id: T36, position_m: [46195, 11008, 2462], speed_kmh: 727, course_deg: 314.6}
  - {id: T37, position_m: [60335, 63960, 2078], speed_kmh: 578, course_deg: 22.9}
  - {id: T38, position_m: [58062, -71435, 9115], speed_kmh: 452, course_deg: 250.8}
  - {id: T39, position_m: [-41004, -100780, 5889], speed_kmh: 486, course_deg: 324.3}
  - {id: T40, position_m: [-45094, 687, 7493], speed_kmh: 869, course_deg: 35.5}
