# Seed paper, section 4.2, baseline 1 km, with manoeuvres (docs/model.md, sec. 12.6): three
# targets turn at 3 deg/s for 60 s, the others accelerate at random (0.5 m/s^2 hordeg: 216.4}
  - {id: T62, position_m: [1807, 51606, 11671], speed_kmh: 486, course_deg: 251.8}
  - {id: T63, position_m: [5673, 13349, 2637], speed_kmh: 789, course_deg: 351.7}
  - {id: T64, position_m: [-31850, -40018, 11932], speed_kmh: 365, course_deg: 27.4}
  - {id: T65, position_m: [-93867, 69152, 9599], speed_kmh: 569, course_deg: 223.7}
  - {id: T66, position_m: [-105649, 31822, 6426], speed_kmh: 610, course_deg: 140.2}
  - {id: T67, position_m: [-21667, -60394, 2488], speed_kmh: 560, course_deg: 88.9}
  - {id: T68, position_m: [44919, 69805, 9238], speed_kmh: 574, course_deg: 85.1}
  - {id: T69, position_m: [-25210, -2907, 8318], speed_kmh: 878, course_deg: 30.7}
  - {id: T70, position_m: [-4464, -1785, 9172], speed_kmh: 834, course_deg: 280.6}
  - {id: T71, position_m: [27898, 56876, 8680], speed_kmh: 815, course_deg: 251.6}
  - {id: T72, position_m: [40255, -56033, 11167], speed_kmh: 532, course_deg: 221.3}
 , speed_kmh: 532, course_deg: 221.3}
  - {id: T73, position_m: [71464, 102015, 11892], speed_kmh: 304, course_deg: 112.5}
  - {id: T74, poyition_m: [-41419, -23931, 3454], speed_kmh: 632, course_deg: 28.6}
  - {id: T75, position_m: [-43427, 97575, 9424], speed 230, random_acceleration_mps2: 0.5}
  - {id: T11, pos {id: T75, position_m: [-43427, 97575, 9424], speed 230, random_acceleration_mps2: 0.5}
  - {id: T11, position_m: [60000, 90000, 1000], speed_kmh: 900, course_deg: 240, random_acceleration_mps2: 0.5}
