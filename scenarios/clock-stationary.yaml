# The seed's two radars (section 4.2, baseline 5 km) over targets that do not move (aerostats,
# hovering helicopters): R2's clock is 0.5 s behind and it asks for its time offset, but a
# target at rest is where it was 0.5 s earlier, so no report can show the offset. radreg
# reports it unobservable and does not apply it; the range, azimuth and elevation biases are
# estimated as usual.
name: clock-stationary
period_s: 4.0
duration_s: 600
seed: 7
radars:
  - id: R1
    position_m: [-2500, 0, 0]
    sigma: {range_m: 50, azimuth_deg: 0.3, elevation_deg: 0.3}
    bias:  {range_m: 0, azimuth_deg: 0, elevation_deg: 0}
  - id: R2
    position_m: [2500, 0, 0]
    sigma: {range_m: 50, azimuth_deg: 0.3, elevation_deg: 0.3}
    bias:  {range_m: 50, azimuth_deg: -0.3, elevation_deg: 0.3, time_offset_s: 0.5}
    estimate: [range_m, azimuth_deg, elevation_deg, time_offset_s]
targets:  # at rest
  - {id: T1, position_m: [80000, 40000, 11000], velocity_mps: [0, 0, 0]}
  - {id: T2, position_m: [10000, 30000, 500], velocity_mps: [0, 0, 0]}
  - {id: T3, position_m: [25000, -15000, 1500], velocity_mps: [0, 0, 0]}
  - {id: T4, position_m: [-30000, 120000, 11000], velocity_mps: [0, 0, 0]}
  - {id: T5, position_m: [120000, 60000, 10000], velocity_mps: [0, 0, 0]}
  - {id: T6, position_m: [-90000, -60000, 3500], velocity_mps: [0, 0, 0]}
  - {id: T7, position_m: [110000, -50000, 10000], velocity_mps: [0, 0, 0]}
  - {id: T8, position_m: [90000, 10000, 4000], velocity_mps: [0, 0, 0]}
