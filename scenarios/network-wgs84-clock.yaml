# network-wgs84 with range gains and clock offsets: R2's ranges are 2e-4 too long (20 m per
# 100 km) and its clock 0.5 s behind (a report stamped t was measured at t - 0.5 s); R3's clock
# is 0.5 s ahead; R4 has a range gain of -1.5e-4. Each estimates what it has with its other
# components (estimate: [..., range_gain, time_offset_s]). A time offset is seen only through
# the targets' motion (250 m/s moves a target 125 m in 0.5 s), so only the dynamic estimator
# (--estimator dynamic) takes it; R1's clock is the network's time reference (a common offset of
# every clock would move only the targets).
name: network-wgs84-clock
period_s: 5.0
duration_s: 600
seed: 86
radars:
  - id: R1
    sac_sic: [25, 201]
    position_wgs84: {lat_deg: 48.354, lon_deg: 11.786, height_m: 520}
    sigma: {range_m: 40, azimuth_deg: 0.06, elevation_deg: 0.08}
    bias:  {range_m: 0, azimuth_deg: 0, elevation_deg: 0}
    reference: true
    max_range_m: 300000
    detection_probability: 0.9
  - id: R2
    sac_sic: [25, 202]
    position_wgs84: {lat_deg: 50.033, lon_deg: 8.571, height_m: 140}
    sigma: {range_m: 40, azimuth_deg: 0.06, elevation_deg: 0.08}
    bias:  {range_m: 60, azimuth_deg: 0.15, elevation_deg: -0.05, range_gain: 2.0e-4, time_offset_s: 0.5}
    estimate: [range_m, azimuth_deg, elevation_deg, range_gain, time_offset_s]
    max_range_m: 300000
    detection_probability: 0.9
  - id: R3
    sac_sic: [25, 203]
    position_wgs84: {lat_deg: 49.499, lon_deg: 11.078, height_m: 380}
    sigma: {range_m: 40, azimuth_deg: 0.06, elevation_deg: 0.08}
    bias:  {range_m: -45, azimuth_deg: -0.2, elevation_deg: 0.07, time_offset_s: -0.5}
    estimate: [range_m, azimuth_deg, elevation_deg, time_offset_s]
    max_range_m: 300000
    detection_probability: 0.9
  - id: R4
    sac_sic: [25, 204]
    position_wgs84: {lat_deg: 48.690, lon_deg: 9.222, height_m: 420}
    sigma: {range_m: 40, azimuth_deg: 0.06, elevation_deg: 0.08}
    bias:  {range_m: 30, azimuth_deg: 0.1, elevation_deg: 0.04, range_gain: -1.5e-4}
    estimate: [range_m, azimuth_deg, elevation_deg, range_gain]
    max_range_m: 300000
    detection_probability: 0.9
targets:
  - {id: T1, position_wgs84: {lat_deg: 49.8, lon_deg: 7.9, height_m: 11000}, speed_kmh: 850, course_deg: 110}
  - {id: T2, position_wgs84: {lat_deg: 48.0, lon_deg: 8.2, height_m: 10400}, speed_kmh: 820, course_deg: 60}
  - {id: T3, position_wgs84: {lat_deg: 50.4, lon_deg: 10.5, height_m: 11600}, speed_kmh: 880, course_deg: 170}
  - {id: T4, position_wgs84: {lat_deg: 47.8, lon_deg: 11.5, height_m: 9800}, speed_kmh: 800, course_deg: 330}
  - {id: T5, position_wgs84: {lat_deg: 49.0, lon_deg: 12.8, height_m: 10900}, speed_kmh: 860, course_deg: 270}
  - {id: T6, position_wgs84: {lat_deg: 48.9, lon_deg: 9.8, height_m: 8000}, speed_kmh: 700, course_deg: 45}
  - {id: T7, position_wgs84: {lat_deg: 49.6, lon_deg: 9.0, height_m: 7200}, speed_kmh: 650, course_deg: 135}
  - {id: T8, position_wgs84: {lat_deg: 48.4, lon_deg: 10.4, height_m: 6000}, speed_kmh: 600, course_deg: 10}
  - {id: T9, position_wgs84: {lat_deg: 50.2, lon_deg: 12.0, height_m: 11200}, speed_kmh: 870, course_deg: 235}
  - {id: T10, position_wgs84: {lat_deg: 47.9, lon_deg: 9.6, height_m: 10000}, speed_kmh: 840, course_deg: 20}
  - {id: T11, position_wgs84: {lat_deg: 49.2, lon_deg: 8.4, height_m: 9000}, speed_kmh: 780, course_deg: 85}
  - {id: T12, position_wgs84: {lat_deg: 48.6, lon_deg: 12.3, height_m: 5000}, speed_kmh: 550, course_deg: 300}
  - {id: T13, position_wgs84: {lat_deg: 49.9, lon_deg: 11.4, height_m: 10200}, speed_kmh: 830, course_deg: 200}
  - {id: T14, position_wgs84: {lat_deg: 48.2, lon_deg: 11.0, height_m: 4000}, speed_kmh: 500, course_deg: 80}
  # An ADS-B equipped aircraft whose own position reports (10 m) are an absolute reference.
  - {id: T15, position_wgs84: {lat_deg: 49.3, lon_deg: 9.5, height_m: 10600}, speed_kmh: 830, course_deg: 75, reference: {sigma_m: 10}}
