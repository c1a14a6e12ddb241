# Four asynchronous radars, 300 targets (30 close pairs), Pd 0.8, clutter 10 per scan.
name: association-dense
period_s: 4.0
duration_s: 480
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
    clutter_per_scan: 10
targets:
  - {id: T1, position_m: [-73711, 41749, 8350], speed_kmh: 587, course_deg: 77.8}
  - {id: T2, position_m: [-73331, 39997, 8350], speed_kmh: 587, course_deg: 77.8}
  - {id: T3, position_m: [67728, 2740, 7051], speed_kmh: 442, course_deg: 1.1}
  - {id: T4, position_m: [69099, 2713, 7051], speed_kmh: 442, course_deg: 1.1}
  - {id: T5, position_m: [18780, -94762, 9938], speed_kmh: 439, course_deg: 83.8}
  - {id: T6, position_m: [18893, -95798, 9938], speed_kmh: 439, course_deg: 83.8}
  - {id: T7, position_m: [109463, 52511, 10750], speed_kmh: 670, course_deg: 12.3}
  - {id: T8, position_m: [110762, 52229, 10750], speed_kmh: 670, course_deg: 12.3}
  - {id: T9, position_m: [-538, -84522, 11520], speed_kmh: 521, course_deg: 55.7}
  - {id: T10, position_m: [485, -86024, 11520], speed_kmh: 521, course_deg: 55.7}
  - {id: T11, position_m: [-82527, 94148, 6531], speed_kmh: 631, course_deg: 123.5}
  - {id: T12, position_m: [-83345, 92909, 6531], speed_kmh: 631, course_deg: 123.5}
  - {id: T13, position_m: [-68880, -101829, 10659], speed_kmh: 441, course_deg: 280.9}
  - {id: T14, position_m: [-68652, -100643, 10659], speed_kmh: 441, course_deg: 280.9}
  - {id: T15, position_m: [103129, 86672, 9548], speed_kmh: 758, course_deg: 209.1}
  - {id: T16, position_m: [101617, 87513, 9548], speed_kmh: 758, course_deg: 209.1}
  - {id: T17, position_m: [-83055, -5208, 10270], speed_kmh: 421, course_deg: 332.3}
  - {id: T18, position_m: [-81383, -4332, 10270], speed_kmh: 421, course_deg: 332.3}
  - {id: T19, position_m: [-19888, -29651, 6513], speed_kmh: 531, course_deg: 358.1}
  - {id: T20, position_m: [-18502, -29607, 6513], speed_kmh: 531, course_deg: 358.1}
  - {id: T21, position_m: [-104096, -89482, 9181], speed_kmh: 896, course_deg: 178.6}
  - {id: T22, position_m: [-105587, -89520, 9181], speed_kmh: 896, course_deg: 178.6}
  - {id: T23, position_m: [11095, 54599, 4220], speed_kmh: 665, course_deg: 200.3}
  - {id: T24, position_m: [9573, 55163, 4220], speed_kmh: 665, course_deg: 200.3}
  - {id: T25, position_m: [-70251, -72580, 5482], speed_kmh: 856, course_deg: 124.8}
  - {id: T26, position_m: [-71162, -73892, 5482], speed_kmh: 856, course_deg: 124.8}
  - {id: T27, position_m: [-42545, -87280, 2656], speed_kmh: 788, course_deg: 279.7}
  - {id: T28, position_m: [-42313, -85925, 2656], speed_kmh: 788, course_deg: 279.7}
  - {id: T29, position_m: [40337, 38698, 10987], speed_kmh: 875, course_deg: 146.5}
  - {id: T30, position_m: [38678, 37601, 10987], speed_kmh: 875, course_deg: 146.5}
  - {id: T31, position_m: [101515, 19914, 10832], speed_kmh: 595, course_deg: 135.2}
  - {id: T32, position_m: [100630, 19035, 10832], speed_kmh: 595, course_deg: 135.2}
  - {id: T33, position_m: [82752, -74296, 2693], speed_kmh: 783, course_deg: 278.6}
  - {id: T34, position_m: [82974, -72829, 2693], speed_kmh: 783, course_deg: 278.6}
  - {id: T35, position_m: [74140, -98522, 4580], speed_kmh: 474, course_deg: 151.0}
  - {id: T36, position_m: [73116, -99089, 4580], speed_kmh: 474, course_deg: 151.0}
  - {id: T37, position_m: [-94721, -35622, 10991], speed_kmh: 890, course_deg: 268.5}
  - {id: T38, position_m: [-94759, -34143, 10991], speed_kmh: 890, course_deg: 268.5}
  - {id: T39, position_m: [-54513, 100953, 7256], speed_kmh: 737, course_deg: 10.2}
  - {id: T40, position_m: [-53320, 100739, 7256], speed_kmh: 737, course_deg: 10.2}
  - {id: T41, position_m: [74418, 64948, 10815], speed_kmh: 661, course_deg: 153.4}
  - {id: T42, position_m: [73004, 64240, 10815], speed_kmh: 661, course_deg: 153.4}
  - {id: T43, position_m: [76855, -42245, 7343], speed_kmh: 466, course_deg: 276.6}
  - {id: T44, position_m: [76971, -41241, 7343], speed_kmh: 466, course_deg: 276.6}
  - {id: T45, position_m: [40766, 99874, 2235], speed_kmh: 656, course_deg: 231.8}
  - {id: T46, position_m: [39620, 101329, 2235], speed_kmh: 656, course_deg: 231.8}
  - {id: T47, position_m: [18555, -53417, 6056], speed_kmh: 875, course_deg: 326.0}
  - {id: T48, position_m: [19495, -52783, 6056], speed_kmh: 875, course_deg: 326.0}
  - {id: T49, position_m: [-89135, -89333, 2253], speed_kmh: 568, course_deg: 50.7}
  - {id: T50, position_m: [-87953, -90778, 2253], speed_kmh: 568, course_deg: 50.7}
  - {id: T51, position_m: [34171, -82164, 7387], speed_kmh: 495, course_deg: 177.8}
  - {id: T52, position_m: [32952, -82211, 7387], speed_kmh: 495, course_deg: 177.8}
  - {id: T53, position_m: [-73462, -69533, 5778], speed_kmh: 726, course_deg: 198.0}
  - {id: T54, position_m: [-74457, -69209, 5778], speed_kmh: 726, course_deg: 198.0}
  - {id: T55, position_m: [46393, 82251, 9742], speed_kmh: 774, course_deg: 2.8}
  - {id: T56, position_m: [47855, 82179, 9742], speed_kmh: 774, course_deg: 2.8}
  - {id: T57, position_m: [-96032, 58062, 3753], speed_kmh: 727, course_deg: 91.0}
  - {id: T58, position_m: [-96063, 56366, 3753], speed_kmh: 727, course_deg: 91.0}
  - {id: T59, position_m: [-41004, -100780, 5889], speed_kmh: 486, course_deg: 324.3}
  - {id: T60, position_m: [-39953, -100023, 5889], speed_kmh: 486, course_deg: 324.3}
  - {id: T61, position_m: [687, 10853, 11482], speed_kmh: 359, course_deg: 216.4}
  - {id: T62, position_m: [1807, 51606, 11671], speed_kmh: 486, course_deg: 251.8}
  - {id: T63, position_m: [5673, 13349, 2637], speed_kmh: 789, course_deg: 351.7}
  - {id: T64, position_m: [-31850, -40018, 11932], speed_kmh: 365, course_deg: 27.4}
  - {id: T65, position_m: [-93867, 69152, 9599], speed_kmh: 569, course_deg: 223.7}
  - {id: T66, position_m: [-105649, 31822, 6426], speed_kmh: 610, course_deg: 140.2}
  - {id: T67, position_m: [-21667, -60393, 2488], speed_kmh: 560, course_deg: 88.9}
  - {id: T68, position_m: [44919, 69805, 9238], speed_kmh: 574, course_deg: 85.1}
  - {id: T69, position_m: [-25210, -2907, 8318], speed_kmh: 878, course_deg: 30.7}
  - {id: T70, position_m: [-4464, -1785, 9172], speed_kmh: 834, course_deg: 280.6}
  - {id: T71, position_m: [27898, 56876, 8680], speed_kmh: 815, course_deg: 251.6}
  - {id: T72, position_m: [40255, -56033, 11167], speed_kmh: 532, course_deg: 221.3}
  - {id: T73, position_m: [71464, 102015, 11892], speed_kmh: 304, course_deg: 112.5}
  - {id: T74, position_m: [-41419, -23931, 3454], speed_kmh: 632, course_deg: 28.6}
  - {id: T75, position_m: [-43427, 97575, 9424], speed_kmh: 577, course_deg: 39.0}
  - {id: T76, position_m: [100320, 44869, 4058], speed_kmh: 501, course_deg: 231.0}
  - {id: T77, position_m: [39959, -52609, 11512], speed_kmh: 493, course_deg: 91.5}
  - {id: T78, position_m: [75982, -76250, 8812], speed_kmh: 420, course_deg: 215.3}
  - {id: T79, position_m: [-48970, -26621, 11407], speed_kmh: 580, course_deg: 157.3}
  - {id: T80, position_m: [25760, -48262, 3743], speed_kmh: 531, course_deg: 98.1}
  - {id: T81, position_m: [-68540, 101373, 2344], speed_kmh: 786, course_deg: 336.5}
  - {id: T82, position_m: [45012, -105823, 7012], speed_kmh: 324, course_deg: 218.8}
  - {id: T83, position_m: [44090, -57150, 2076], speed_kmh: 627, course_deg: 34.0}
  - {id: T84, position_m: [-42028, -10097, 10945], speed_kmh: 522, course_deg: 48.6}
  - {id: T85, position_m: [64177, 70916, 7294], speed_kmh: 329, course_deg: 67.5}
  - {id: T86, position_m: [-21346, 11418, 4251], speed_kmh: 781, course_deg: 303.7}
  - {id: T87, position_m: [93536, 84382, 2176], speed_kmh: 649, course_deg: 29.0}
  - {id: T88, position_m: [87929, 54324, 9593], speed_kmh: 413, course_deg: 21.5}
  - {id: T89, position_m: [69345, 23434, 8203], speed_kmh: 583, course_deg: 288.0}
  - {id: T90, position_m: [-35641, -50660, 5531], speed_kmh: 479, course_deg: 225.8}
  - {id: T91, position_m: [85832, -94377, 2676], speed_kmh: 607, course_deg: 244.1}
  - {id: T92, position_m: [-68248, -50631, 2588], speed_kmh: 322, course_deg: 178.2}
  - {id: T93, position_m: [39767, 33698, 3582], speed_kmh: 362, course_deg: 335.1}
  - {id: T94, position_m: [8483, -20148, 8909], speed_kmh: 737, course_deg: 188.8}
  - {id: T95, position_m: [-92771, 72001, 4137], speed_kmh: 324, course_deg: 126.8}
  - {id: T96, position_m: [7161, 28210, 3741], speed_kmh: 726, course_deg: 177.8}
  - {id: T97, position_m: [-74358, 77210, 10067], speed_kmh: 844, course_deg: 244.6}
  - {id: T98, position_m: [-62191, 61089, 11028], speed_kmh: 620, course_deg: 327.0}
  - {id: T99, position_m: [103439, -24168, 11418], speed_kmh: 862, course_deg: 285.8}
  - {id: T100, position_m: [-107526, -32578, 8136], speed_kmh: 664, course_deg: 272.0}
  - {id: T101, position_m: [32309, -74476, 11308], speed_kmh: 622, course_deg: 317.4}
  - {id: T102, position_m: [-64497, 109573, 7549], speed_kmh: 765, course_deg: 266.4}
  - {id: T103, position_m: [84213, -30281, 2828], speed_kmh: 543, course_deg: 64.2}
  - {id: T104, position_m: [8766, 69294, 5622], speed_kmh: 379, course_deg: 9.7}
  - {id: T105, position_m: [-16951, 17695, 2263], speed_kmh: 699, course_deg: 75.9}
  - {id: T106, position_m: [-86451, 94094, 7230], speed_kmh: 837, course_deg: 185.0}
  - {id: T107, position_m: [-82974, -57190, 6243], speed_kmh: 685, course_deg: 277.5}
  - {id: T108, position_m: [55304, 33171, 4530], speed_kmh: 558, course_deg: 136.1}
  - {id: T109, position_m: [-2293, -51593, 7378], speed_kmh: 575, course_deg: 12.8}
  - {id: T110, position_m: [71037, 19017, 10028], speed_kmh: 742, course_deg: 263.1}
  - {id: T111, position_m: [108561, -27088, 5936], speed_kmh: 302, course_deg: 239.2}
  - {id: T112, position_m: [17926, 16816, 11976], speed_kmh: 418, course_deg: 81.8}
  - {id: T113, position_m: [51511, 68723, 6828], speed_kmh: 333, course_deg: 133.4}
  - {id: T114, position_m: [71800, -36, 6615], speed_kmh: 534, course_deg: 226.3}
  - {id: T115, position_m: [21668, 42468, 10653], speed_kmh: 751, course_deg: 135.0}
  - {id: T116, position_m: [-54914, 62016, 9929], speed_kmh: 857, course_deg: 71.6}
  - {id: T117, position_m: [76492, 85932, 2772], speed_kmh: 485, course_deg: 228.1}
  - {id: T118, position_m: [-77845, 72855, 4648], speed_kmh: 709, course_deg: 106.5}
  - {id: T119, position_m: [-61995, -64468, 6976], speed_kmh: 728, course_deg: 78.4}
  - {id: T120, position_m: [41010, -36277, 8493], speed_kmh: 521, course_deg: 69.6}
  - {id: T121, position_m: [-78973, -97295, 8963], speed_kmh: 548, course_deg: 44.4}
  - {id: T122, position_m: [83723, 34055, 2212], speed_kmh: 735, course_deg: 214.1}
  - {id: T123, position_m: [-12374, 138, 11622], speed_kmh: 524, course_deg: 229.0}
  - {id: T124, position_m: [29860, -29540, 5464], speed_kmh: 753, course_deg: 228.9}
  - {id: T125, position_m: [-9478, 3031, 4235], speed_kmh: 774, course_deg: 7.2}
  - {id: T126, position_m: [31501, -9911, 4214], speed_kmh: 652, course_deg: 209.9}
  - {id: T127, position_m: [-90908, -2176, 3651], speed_kmh: 779, course_deg: 117.7}
  - {id: T128, position_m: [-37763, -62613, 2481], speed_kmh: 412, course_deg: 54.6}
  - {id: T129, position_m: [27319, 76416, 4210], speed_kmh: 367, course_deg: 192.4}
  - {id: T130, position_m: [-84567, -20849, 9609], speed_kmh: 422, course_deg: 251.9}
  - {id: T131, position_m: [8515, -91303, 4425], speed_kmh: 660, course_deg: 34.7}
  - {id: T132, position_m: [-65192, 16881, 10181], speed_kmh: 612, course_deg: 238.9}
  - {id: T133, position_m: [-108005, -43427, 5181], speed_kmh: 848, course_deg: 128.7}
  - {id: T134, position_m: [62657, -102450, 6984], speed_kmh: 835, course_deg: 277.7}
  - {id: T135, position_m: [17527, -69929, 11262], speed_kmh: 348, course_deg: 347.3}
  - {id: T136, position_m: [60769, 48335, 7306], speed_kmh: 398, course_deg: 122.7}
  - {id: T137, position_m: [36069, 34316, 5893], speed_kmh: 781, course_deg: 19.2}
  - {id: T138, position_m: [-46803, -90103, 5248], speed_kmh: 776, course_deg: 271.2}
  - {id: T139, position_m: [-77138, -42154, 3121], speed_kmh: 697, course_deg: 159.3}
  - {id: T140, position_m: [-59052, -27682, 10652], speed_kmh: 555, course_deg: 248.7}
  - {id: T141, position_m: [28096, -5805, 7564], speed_kmh: 518, course_deg: 71.4}
  - {id: T142, position_m: [-1227, -43009, 5301], speed_kmh: 412, course_deg: 328.8}
  - {id: T143, position_m: [-16387, -65945, 2317], speed_kmh: 429, course_deg: 312.7}
  - {id: T144, position_m: [-35888, 36752, 4305], speed_kmh: 690, course_deg: 162.1}
  - {id: T145, position_m: [52006, 6258, 5754], speed_kmh: 468, course_deg: 213.9}
  - {id: T146, position_m: [73012, 42149, 6801], speed_kmh: 497, course_deg: 320.9}
  - {id: T147, position_m: [76170, -77924, 8792], speed_kmh: 763, course_deg: 243.3}
  - {id: T148, position_m: [102155, 83380, 4461], speed_kmh: 898, course_deg: 118.0}
  - {id: T149, position_m: [-26441, 104806, 3673], speed_kmh: 537, course_deg: 225.3}
  - {id: T150, position_m: [-49963, -51256, 9942], speed_kmh: 668, course_deg: 267.8}
  - {id: T151, position_m: [63782, 81868, 10936], speed_kmh: 794, course_deg: 352.2}
  - {id: T152, position_m: [-152, 44349, 7139], speed_kmh: 882, course_deg: 235.8}
  - {id: T153, position_m: [-15273, 36088, 4949], speed_kmh: 378, course_deg: 139.1}
  - {id: T154, position_m: [-79886, -109117, 2925], speed_kmh: 573, course_deg: 274.8}
  - {id: T155, position_m: [-99325, 30073, 3113], speed_kmh: 606, course_deg: 106.5}
  - {id: T156, position_m: [-11890, 46624, 6134], speed_kmh: 535, course_deg: 262.3}
  - {id: T157, position_m: [-84511, -33234, 9018], speed_kmh: 801, course_deg: 352.6}
  - {id: T158, position_m: [-53427, 27544, 5126], speed_kmh: 721, course_deg: 304.6}
  - {id: T159, position_m: [-80282, -34099, 11362], speed_kmh: 511, course_deg: 227.6}
  - {id: T160, position_m: [70071, -48688, 9834], speed_kmh: 302, course_deg: 122.6}
  - {id: T161, position_m: [-73283, -33912, 4131], speed_kmh: 315, course_deg: 289.1}
  - {id: T162, position_m: [-71831, 16103, 7542], speed_kmh: 810, course_deg: 304.9}
  - {id: T163, position_m: [26762, -72838, 9608], speed_kmh: 359, course_deg: 334.3}
  - {id: T164, position_m: [-42158, -54391, 4166], speed_kmh: 538, course_deg: 285.0}
  - {id: T165, position_m: [78076, 54133, 9293], speed_kmh: 446, course_deg: 115.6}
  - {id: T166, position_m: [-43071, -14665, 10745], speed_kmh: 898, course_deg: 30.2}
  - {id: T167, position_m: [102207, 92040, 6609], speed_kmh: 716, course_deg: 282.4}
  - {id: T168, position_m: [-68890, 25485, 11817], speed_kmh: 828, course_deg: 328.2}
  - {id: T169, position_m: [-91358, 47225, 6865], speed_kmh: 846, course_deg: 60.1}
  - {id: T170, position_m: [10734, -83468, 10044], speed_kmh: 734, course_deg: 11.2}
  - {id: T171, position_m: [-41890, -78853, 8355], speed_kmh: 678, course_deg: 22.6}
  - {id: T172, position_m: [99195, 102358, 6407], speed_kmh: 644, course_deg: 130.8}
  - {id: T173, position_m: [23358, -22349, 6407], speed_kmh: 750, course_deg: 67.1}
  - {id: T174, position_m: [-44378, 58006, 4250], speed_kmh: 341, course_deg: 328.2}
  - {id: T175, position_m: [-74908, -19568, 5135], speed_kmh: 457, course_deg: 126.9}
  - {id: T176, position_m: [8215, -84468, 7332], speed_kmh: 331, course_deg: 28.4}
  - {id: T177, position_m: [-65525, -57137, 5415], speed_kmh: 475, course_deg: 301.3}
  - {id: T178, position_m: [34761, -5901, 9714], speed_kmh: 712, course_deg: 113.5}
  - {id: T179, position_m: [25495, 53998, 7343], speed_kmh: 752, course_deg: 227.8}
  - {id: T180, position_m: [94137, -51894, 8716], speed_kmh: 886, course_deg: 190.1}
  - {id: T181, position_m: [89152, -89166, 9235], speed_kmh: 459, course_deg: 270.1}
  - {id: T182, position_m: [-16835, 7706, 4485], speed_kmh: 454, course_deg: 311.6}
  - {id: T183, position_m: [31531, 28323, 3157], speed_kmh: 476, course_deg: 348.5}
  - {id: T184, position_m: [-65288, 8320, 8966], speed_kmh: 606, course_deg: 199.5}
  - {id: T185, position_m: [103439, 61909, 4370], speed_kmh: 558, course_deg: 151.1}
  - {id: T186, position_m: [40426, 38495, 4610], speed_kmh: 715, course_deg: 155.2}
  - {id: T187, position_m: [-106641, -45793, 5769], speed_kmh: 418, course_deg: 241.5}
  - {id: T188, position_m: [108322, 94934, 8296], speed_kmh: 814, course_deg: 177.0}
  - {id: T189, position_m: [19055, 86621, 2597], speed_kmh: 517, course_deg: 134.7}
  - {id: T190, position_m: [-34972, -15878, 2572], speed_kmh: 707, course_deg: 344.4}
  - {id: T191, position_m: [-58481, -69137, 5347], speed_kmh: 778, course_deg: 81.5}
  - {id: T192, position_m: [59602, -72005, 7950], speed_kmh: 733, course_deg: 242.6}
  - {id: T193, position_m: [-91422, 100461, 10480], speed_kmh: 589, course_deg: 309.4}
  - {id: T194, position_m: [22216, -72913, 5969], speed_kmh: 792, course_deg: 166.9}
  - {id: T195, position_m: [-100783, -73528, 3862], speed_kmh: 652, course_deg: 231.8}
  - {id: T196, position_m: [-11470, -21175, 11628], speed_kmh: 506, course_deg: 241.9}
  - {id: T197, position_m: [-64995, 3095, 3796], speed_kmh: 368, course_deg: 121.2}
  - {id: T198, position_m: [-84697, -26139, 8529], speed_kmh: 629, course_deg: 286.4}
  - {id: T199, position_m: [-4997, -91500, 9274], speed_kmh: 541, course_deg: 270.5}
  - {id: T200, position_m: [104586, 5328, 4504], speed_kmh: 515, course_deg: 179.5}
  - {id: T201, position_m: [-39787, -87688, 5984], speed_kmh: 694, course_deg: 293.8}
  - {id: T202, position_m: [57561, 84491, 10013], speed_kmh: 547, course_deg: 232.0}
  - {id: T203, position_m: [-98091, 64688, 9080], speed_kmh: 459, course_deg: 170.0}
  - {id: T204, position_m: [-50217, 64925, 6267], speed_kmh: 769, course_deg: 332.6}
  - {id: T205, position_m: [61084, -26373, 5424], speed_kmh: 867, course_deg: 325.6}
  - {id: T206, position_m: [-68269, -30311, 9881], speed_kmh: 754, course_deg: 101.9}
  - {id: T207, position_m: [-11818, 101565, 2902], speed_kmh: 464, course_deg: 239.1}
  - {id: T208, position_m: [89645, 98311, 6694], speed_kmh: 774, course_deg: 350.0}
  - {id: T209, position_m: [-37517, -59955, 4596], speed_kmh: 769, course_deg: 50.2}
  - {id: T210, position_m: [10269, 94553, 4010], speed_kmh: 677, course_deg: 190.8}
  - {id: T211, position_m: [102588, 2962, 6909], speed_kmh: 842, course_deg: 270.8}
  - {id: T212, position_m: [-78060, 66835, 5992], speed_kmh: 881, course_deg: 346.7}
  - {id: T213, position_m: [-1492, -18462, 4270], speed_kmh: 466, course_deg: 74.2}
  - {id: T214, position_m: [-72998, 50639, 2514], speed_kmh: 659, course_deg: 215.2}
  - {id: T215, position_m: [51826, 14834, 11273], speed_kmh: 469, course_deg: 33.5}
  - {id: T216, position_m: [18160, -50746, 11881], speed_kmh: 853, course_deg: 247.5}
  - {id: T217, position_m: [73404, -56230, 6850], speed_kmh: 530, course_deg: 124.3}
  - {id: T218, position_m: [-27759, -4895, 8540], speed_kmh: 315, course_deg: 194.2}
  - {id: T219, position_m: [-81859, 103120, 7518], speed_kmh: 654, course_deg: 113.4}
  - {id: T220, position_m: [45263, 46205, 11101], speed_kmh: 648, course_deg: 97.1}
  - {id: T221, position_m: [28283, -98927, 9440], speed_kmh: 484, course_deg: 259.0}
  - {id: T222, position_m: [-80975, 21452, 3691], speed_kmh: 322, course_deg: 95.0}
  - {id: T223, position_m: [76652, -24498, 7228], speed_kmh: 774, course_deg: 352.2}
  - {id: T224, position_m: [-52991, 42694, 9818], speed_kmh: 776, course_deg: 124.8}
  - {id: T225, position_m: [-5638, 62465, 4508], speed_kmh: 591, course_deg: 228.1}
  - {id: T226, position_m: [77275, -56367, 8653], speed_kmh: 430, course_deg: 56.5}
  - {id: T227, position_m: [-5052, 32516, 8401], speed_kmh: 869, course_deg: 59.2}
  - {id: T228, position_m: [6673, -4395, 4589], speed_kmh: 851, course_deg: 51.8}
  - {id: T229, position_m: [-52675, -101116, 8436], speed_kmh: 695, course_deg: 80.5}
  - {id: T230, position_m: [92800, 29664, 4016], speed_kmh: 865, course_deg: 307.2}
  - {id: T231, position_m: [-40958, 80285, 3303], speed_kmh: 509, course_deg: 150.8}
  - {id: T232, position_m: [100109, -44276, 5858], speed_kmh: 424, course_deg: 295.0}
  - {id: T233, position_m: [-69627, 76495, 5409], speed_kmh: 630, course_deg: 315.6}
  - {id: T234, position_m: [-51333, 6300, 8360], speed_kmh: 647, course_deg: 146.7}
  - {id: T235, position_m: [32108, -40790, 3550], speed_kmh: 305, course_deg: 218.1}
  - {id: T236, position_m: [16322, 65913, 3568], speed_kmh: 704, course_deg: 163.2}
  - {id: T237, position_m: [5505, 72923, 7190], speed_kmh: 561, course_deg: 232.4}
  - {id: T238, position_m: [-77476, 82010, 7174], speed_kmh: 325, course_deg: 173.3}
  - {id: T239, position_m: [98011, 105336, 6263], speed_kmh: 459, course_deg: 337.1}
  - {id: T240, position_m: [-47435, -106055, 4471], speed_kmh: 582, course_deg: 242.5}
  - {id: T241, position_m: [-95280, -36448, 9277], speed_kmh: 507, course_deg: 63.2}
  - {id: T242, position_m: [46452, -13958, 8950], speed_kmh: 591, course_deg: 292.5}
  - {id: T243, position_m: [2656, 104502, 10131], speed_kmh: 733, course_deg: 176.5}
  - {id: T244, position_m: [24109, -27135, 2763], speed_kmh: 831, course_deg: 290.7}
  - {id: T245, position_m: [58732, 79018, 7509], speed_kmh: 897, course_deg: 170.4}
  - {id: T246, position_m: [105748, -92243, 5784], speed_kmh: 643, course_deg: 294.6}
  - {id: T247, position_m: [4569, 63852, 5738], speed_kmh: 706, course_deg: 286.8}
  - {id: T248, position_m: [22048, -105418, 8570], speed_kmh: 300, course_deg: 109.0}
  - {id: T249, position_m: [-84767, 57960, 3683], speed_kmh: 732, course_deg: 26.0}
  - {id: T250, position_m: [-64469, 42915, 11245], speed_kmh: 343, course_deg: 221.2}
  - {id: T251, position_m: [-22570, 26821, 2773], speed_kmh: 310, course_deg: 28.3}
  - {id: T252, position_m: [86037, -2086, 8125], speed_kmh: 380, course_deg: 246.9}
  - {id: T253, position_m: [88238, -66460, 9806], speed_kmh: 809, course_deg: 357.2}
  - {id: T254, position_m: [14475, 31898, 5449], speed_kmh: 769, course_deg: 111.8}
  - {id: T255, position_m: [27188, 27868, 11893], speed_kmh: 772, course_deg: 34.5}
  - {id: T256, position_m: [-71051, -31417, 5963], speed_kmh: 730, course_deg: 93.5}
  - {id: T257, position_m: [12973, -10538, 5052], speed_kmh: 685, course_deg: 156.3}
  - {id: T258, position_m: [105512, -81563, 10988], speed_kmh: 682, course_deg: 165.2}
  - {id: T259, position_m: [-92867, 32319, 10033], speed_kmh: 510, course_deg: 256.5}
  - {id: T260, position_m: [6970, -90144, 10594], speed_kmh: 487, course_deg: 172.9}
  - {id: T261, position_m: [57526, 82722, 10539], speed_kmh: 521, course_deg: 305.0}
  - {id: T262, position_m: [-76384, 11370, 6324], speed_kmh: 820, course_deg: 260.0}
  - {id: T263, position_m: [34990, 68380, 5477], speed_kmh: 566, course_deg: 37.0}
  - {id: T264, position_m: [-32842, -66117, 9314], speed_kmh: 378, course_deg: 329.4}
  - {id: T265, position_m: [22046, -11841, 3193], speed_kmh: 568, course_deg: 203.0}
  - {id: T266, position_m: [-78300, 104845, 5609], speed_kmh: 561, course_deg: 102.6}
  - {id: T267, position_m: [-27920, -49176, 10541], speed_kmh: 343, course_deg: 131.3}
  - {id: T268, position_m: [21466, -4510, 5244], speed_kmh: 590, course_deg: 22.5}
  - {id: T269, position_m: [-42396, -14263, 9667], speed_kmh: 558, course_deg: 149.5}
  - {id: T270, position_m: [33896, -49135, 7502], speed_kmh: 417, course_deg: 222.2}
  - {id: T271, position_m: [8597, 33886, 10748], speed_kmh: 777, course_deg: 355.9}
  - {id: T272, position_m: [-58679, 99867, 6448], speed_kmh: 520, course_deg: 163.8}
  - {id: T273, position_m: [92675, 99962, 10050], speed_kmh: 481, course_deg: 42.8}
  - {id: T274, position_m: [-65189, 37885, 9022], speed_kmh: 339, course_deg: 1.3}
  - {id: T275, position_m: [108919, -35671, 2417], speed_kmh: 579, course_deg: 35.2}
  - {id: T276, position_m: [69295, 6469, 8123], speed_kmh: 856, course_deg: 44.9}
  - {id: T277, position_m: [-62667, 63109, 8072], speed_kmh: 563, course_deg: 128.2}
  - {id: T278, position_m: [26278, 97831, 11486], speed_kmh: 850, course_deg: 352.2}
  - {id: T279, position_m: [-81027, -103803, 10292], speed_kmh: 448, course_deg: 187.9}
  - {id: T280, position_m: [-6969, 104217, 6426], speed_kmh: 381, course_deg: 73.5}
  - {id: T281, position_m: [88817, 69491, 3398], speed_kmh: 878, course_deg: 133.8}
  - {id: T282, position_m: [50011, 14222, 10580], speed_kmh: 594, course_deg: 10.7}
  - {id: T283, position_m: [12678, 77287, 6108], speed_kmh: 796, course_deg: 160.8}
  - {id: T284, position_m: [-31010, -30997, 4285], speed_kmh: 600, course_deg: 345.4}
  - {id: T285, position_m: [19967, 58890, 3793], speed_kmh: 522, course_deg: 208.9}
  - {id: T286, position_m: [-25571, -108081, 10681], speed_kmh: 377, course_deg: 237.2}
  - {id: T287, position_m: [105738, -46313, 4697], speed_kmh: 499, course_deg: 195.1}
  - {id: T288, position_m: [105583, -78175, 4450], speed_kmh: 838, course_deg: 99.7}
  - {id: T289, position_m: [36755, 48759, 2005], speed_kmh: 316, course_deg: 273.3}
  - {id: T290, position_m: [92060, 42834, 6671], speed_kmh: 361, course_deg: 189.7}
  - {id: T291, position_m: [-85838, -38647, 2352], speed_kmh: 609, course_deg: 168.2}
  - {id: T292, position_m: [-47415, -61306, 2662], speed_kmh: 317, course_deg: 45.7}
  - {id: T293, position_m: [106151, -102704, 9164], speed_kmh: 574, course_deg: 211.5}
  - {id: T294, position_m: [-42948, 105790, 10077], speed_kmh: 543, course_deg: 155.3}
  - {id: T295, position_m: [91953, -75607, 10740], speed_kmh: 671, course_deg: 204.1}
  - {id: T296, position_m: [7257, 19993, 2908], speed_kmh: 449, course_deg: 127.3}
  - {id: T297, position_m: [-61302, -91158, 9127], speed_kmh: 553, course_deg: 266.8}
  - {id: T298, position_m: [-23768, 97163, 4442], speed_kmh: 607, course_deg: 152.2}
  - {id: T299, position_m: [64042, -81212, 7459], speed_kmh: 572, course_deg: 224.8}
  - {id: T300, position_m: [-58797, 9406, 11851], speed_kmh: 362, course_deg: 349.8}
