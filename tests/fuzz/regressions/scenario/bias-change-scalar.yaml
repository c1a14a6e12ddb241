# association-small with R2 silent from 100 s to 160 s.
name: association-silent
period_s: 4.0
duration_s: 240
seed: 21
radars:
  - id: R1
    position_m: [-50000, -50000, 0]
    sigma: {range_m: 50, azimuth_deg: 0.1, elevation_deg: 0.1}
    bias:  {range_m: 200, azimuth_deg: 0.5, elevation_deg: 0.2}
    max_range_m: 200000
    detection_probability: 0.8
    period_s: 4.0
    phase_s: 0.7
    clutter_per_scan: 10
  - id: R2
    position_m: [50000, -50000, 0]
    sigma: {range_m: 50, azimuth_deg: 0.1, elevation_deg: 0.1}
    bias:  {range_m: -500, azimuth_deg: -1.5, elevation_deg: 0.5}
    bias_change: 200000
    detection_probability: 0.8
    period_s: 5.0
    phase_s: 2.3
    clutter_per_scan: 10
    silent: [{from_s: 100, to_s: 160}]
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
    clutter_per_scan: 10
targets:
  - {id: T1, position_m: [-73711, 41749, 8350], speed_urse_deg: 79.9}
  - {id: T18, position_m: [23958, 12427, 8226], speed_kmh: 408, course_deg: 61.2}
  - {id: T19, position_m: [-33394, 93956, 5466], speed_kmh: 658, course_deg: 110.4}
  - {id: T20, position_m: [-87280, -95558, 10137], speed_kmh: 766, course_deg: 135.0}
  - {id: T21, position_m: [40337, 38698, 10987], speed_kmh: 875, course_deg: 146.5}
  - {id: T22, position_m: [107604, 101515, 7905], speed_kmh: 830, course_deg: 176.7}
  - {id: T23, position_m: [-27377, -55614, 10761], speed_kmh: 397, course_deg: 25.0}
  - {id: T24, position_m: [67162, 60262, 6832], speed_kmh: 802, course_deg: 18.8}
  - {id: T25, position_m: [-53245, -46228, 6196], speed_kmh: 402, course_deg: 25.0}
  - {id: T26, position_m: [-35622, 87812, 11834], speed_kmh: 748, course_deg: 172.4}
  - {id: T27, position_m: [-54513, 100953, 7256], speed_kmh: 737, course_deg: 10.2}
  - {id: T28, position_m: [-63340, 74418, 9951], speed_kmh: 829, course_deg: 216.5}
  - {id: T29, position_m: [-16262, 17851, 10493], speed_kmh: 485, course_deg: 192.4}
  - {id: T30, position_m: [-49284, 59016, 2102], speed_kmh: 711, course_deg: 343.4}
  - {id: T31, position_m: [-104830, 20611, 8439], speed_kmh: 811, course_deg: 210.4}
  - {id: T32, position_m: [-53417, -20767, 11587], speed_kmh: 843, course_deg: 48.1}
  - {id: T33, position_m: [-89135, -89333, 2253], speed_kmh: 568, course_deg: 50.7}
  - {id: T34, position_m: [80814, 34171, 3265], speed_kmh: 623, course_deg: 116.7}
  - {id: T35, position_m: [-1349, -61686, 3661], speed_kmh: 410, course_deg: 136.0}
  - {id: T36, position_m: [46195, 11008, 2462], speed_kmh: 727, course_deg: 314.6}
  - {id: T37, position_m: [60335, 63960, 2078], speed_kmh: 578, course_deg: 22.9}
  - {id: T38, position_m: [58062, -71435, 9115], speed_kmh: 452, course_deg: 250.8}
  - {id: T39, positi#n_m: [-41004, -100780, 5889], speed_kmh: 486, course_deg: 324.3}
  - {id: T40, position_m: [-45094, 687, 7493], speed_kmh: 869, course_deg: 35.5}
