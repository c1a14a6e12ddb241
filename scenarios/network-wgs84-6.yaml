# Six radars on WGS-84 sites over 590 km, from Munich to Hamburg, each measuring in its own
# tangent plane (their verticals differ by up to 5.3 deg); 30 airliners on great circles at
# constant altitude. R1 is the reference.
name: network-wgs84-6
period_s: 5.0
duration_s: 600
seed: 606
radars:
  - id: R1
    sac_sic: [25, 211]
    position_wgs84: {lat_deg: 48.354, lon_deg: 11.786, height_m: 520}
    sigma: {range_m: 40, azimuth_deg: 0.06, elevation_deg: 0.08}
    bias:  {range_m: 0, azimuth_deg: 0, elevation_deg: 0}
    reference: true
    max_range_m: 300000
    detection_probability: 0.9
  - id: R2
    sac_sic: [25, 212]
    position_wgs84: {lat_deg: 48.69, lon_deg: 9.222, height_m: 420}
    sigma: {range_m: 40, azimuth_deg: 0.06, elevation_deg: 0.08}
    bias:  {range_m: 30, azimuth_deg: 0.1, elevation_deg: 0.04}
    max_range_m: 300000
    detection_probability: 0.9
  - id: R3
    sac_sic: [25, 213]
    position_wgs84: {lat_deg: 49.499, lon_deg: 11.078, height_m: 380}
    sigma: {range_m: 40, azimuth_deg: 0.06, elevation_deg: 0.08}
    bias:  {range_m: -45, azimuth_deg: -0.2, elevation_deg: 0.07}
    max_range_m: 300000
    detection_probability: 0.9
  - id: R4
    sac_sic: [25, 214]
    position_wgs84: {lat_deg: 50.033, lon_deg: 8.571, height_m: 140}
    sigma: {range_m: 40, azimuth_deg: 0.06, elevation_deg: 0.08}
    bias:  {range_m: 60, azimuth_deg: 0.15, elevation_deg: -0.05}
    max_range_m: 300000
    detection_probability: 0.9
  - id: R5
    sac_sic: [25, 215]
    position_wgs84: {lat_deg: 50.98, lon_deg: 10.958, height_m: 320}
    sigma: {range_m: 40, azimuth_deg: 0.06, elevation_deg: 0.08}
    bias:  {range_m: -20, azimuth_deg: 0.25, elevation_deg: 0.03}
    max_range_m: 300000
    detection_probability: 0.9
  - id: R6
    sac_sic: [25, 216]
    position_wgs84: {lat_deg: 53.63, lon_deg: 9.988, height_m: 20}
    sigma: {range_m: 40, azimuth_deg: 0.06, elevation_deg: 0.08}
    bias:  {range_m: 40, azimuth_deg: -0.12, elevation_deg: -0.06}
    max_range_m: 300000
    detection_probability: 0.9
targets:
  - {id: T1, position_wgs84: {lat_deg: 52.4, lon_deg: 11.78, height_m: 10000}, speed_kmh: 800, course_deg: 18}
  - {id: T2, position_wgs84: {lat_deg: 47.8, lon_deg: 11.05, height_m: 10000}, speed_kmh: 800, course_deg: 163}
  - {id: T3, position_wgs84: {lat_deg: 52.27, lon_deg: 9.25, height_m: 11600}, speed_kmh: 750, course_deg: 211}
  - {id: T4, position_wgs84: {lat_deg: 53.08, lon_deg: 10.48, height_m: 7000}, speed_kmh: 750, course_deg: 288}
  - {id: T5, position_wgs84: {lat_deg: 51.01, lon_deg: 11.7, height_m: 9000}, speed_kmh: 880, course_deg: 351}
  - {id: T6, position_wgs84: {lat_deg: 48.31, lon_deg: 9.95, height_m: 7000}, speed_kmh: 800, course_deg: 209}
  - {id: T7, position_wgs84: {lat_deg: 52.47, lon_deg: 10.05, height_m: 7000}, speed_kmh: 750, course_deg: 358}
  - {id: T8, position_wgs84: {lat_deg: 51.48, lon_deg: 9.34, height_m: 7000}, speed_kmh: 880, course_deg: 102}
  - {id: T9, position_wgs84: {lat_deg: 52.6, lon_deg: 12.2, height_m: 10000}, speed_kmh: 750, course_deg: 263}
  - {id: T10, position_wgs84: {lat_deg: 51.14, lon_deg: 12.46, height_m: 11600}, speed_kmh: 880, course_deg: 14}
  - {id: T11, position_wgs84: {lat_deg: 51.47, lon_deg: 9.13, height_m: 10000}, speed_kmh: 800, course_deg: 182}
  - {id: T12, position_wgs84: {lat_deg: 51.22, lon_deg: 8.41, height_m: 11000}, speed_kmh: 880, course_deg: 101}
  - {id: T13, position_wgs84: {lat_deg: 48.48, lon_deg: 11.05, height_m: 9000}, speed_kmh: 750, course_deg: 194}
  - {id: T14, position_wgs84: {lat_deg: 50.61, lon_deg: 8.64, height_m: 8000}, speed_kmh: 880, course_deg: 6}
  - {id: T15, position_wgs84: {lat_deg: 48.89, lon_deg: 8.78, height_m: 11000}, speed_kmh: 800, course_deg: 285}
  - {id: T16, position_wgs84: {lat_deg: 53.05, lon_deg: 10.85, height_m: 9000}, speed_kmh: 800, course_deg: 193}
  - {id: T17, position_wgs84: {lat_deg: 50.86, lon_deg: 9.33, height_m: 11000}, speed_kmh: 850, course_deg: 27}
  - {id: T18, position_wgs84: {lat_deg: 48.88, lon_deg: 10.73, height_m: 10000}, speed_kmh: 700, course_deg: 225}
  - {id: T19, position_wgs84: {lat_deg: 49.22, lon_deg: 12.5, height_m: 10400}, speed_kmh: 850, course_deg: 228}
  - {id: T20, position_wgs84: {lat_deg: 52.35, lon_deg: 9.75, height_m: 7000}, speed_kmh: 880, course_deg: 218}
  - {id: T21, position_wgs84: {lat_deg: 50.53, lon_deg: 11.25, height_m: 10000}, speed_kmh: 700, course_deg: 98}
  - {id: T22, position_wgs84: {lat_deg: 52.13, lon_deg: 9.22, height_m: 10000}, speed_kmh: 750, course_deg: 9}
  - {id: T23, position_wgs84: {lat_deg: 47.93, lon_deg: 8.57, height_m: 10400}, speed_kmh: 800, course_deg: 96}
  - {id: T24, position_wgs84: {lat_deg: 49.29, lon_deg: 10.08, height_m: 10400}, speed_kmh: 800, course_deg: 210}
  - {id: T25, position_wgs84: {lat_deg: 53.18, lon_deg: 9.94, height_m: 10000}, speed_kmh: 800, course_deg: 308}
  - {id: T26, position_wgs84: {lat_deg: 50.55, lon_deg: 10.2, height_m: 8000}, speed_kmh: 850, course_deg: 254}
  - {id: T27, position_wgs84: {lat_deg: 49.57, lon_deg: 11.7, height_m: 9000}, speed_kmh: 800, course_deg: 337}
  - {id: T28, position_wgs84: {lat_deg: 48.75, lon_deg: 12.2, height_m: 10400}, speed_kmh: 850, course_deg: 355}
  - {id: T29, position_wgs84: {lat_deg: 51.3, lon_deg: 9.47, height_m: 10000}, speed_kmh: 850, course_deg: 80}
  - {id: T30, position_wgs84: {lat_deg: 53.23, lon_deg: 9.34, height_m: 7000}, speed_kmh: 880, course_deg: 230}
