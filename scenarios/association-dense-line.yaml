# Four asynchronous radars on a 180 km line (periods 4.5, 6, 9.5 and 12 s), 300 targets (30 close pairs), clutter 15 per scan.
name: association-dense-line
period_s: 4.0
duration_s: 480
seed: 83
radars:
  - id: R1
    position_m: [-90000, 0, 0]
    sigma: {range_m: 50, azimuth_deg: 0.1, elevation_deg: 0.1}
    bias:  {range_m: -300, azimuth_deg: 1.2, elevation_deg: 0.4}
    max_range_m: 200000
    detection_probability: 0.8
    period_s: 4.5
    phase_s: 1.1
    clutter_per_scan: 15
  - id: R2
    position_m: [-30000, 10000, 0]
    sigma: {range_m: 50, azimuth_deg: 0.1, elevation_deg: 0.1}
    bias:  {range_m: 450, azimuth_deg: -0.6, elevation_deg: -0.2}
    max_range_m: 200000
    detection_probability: 0.8
    period_s: 6.0
    phase_s: 3.7
    clutter_per_scan: 15
  - id: R3
    position_m: [30000, -10000, 0]
    sigma: {range_m: 50, azimuth_deg: 0.1, elevation_deg: 0.1}
    bias:  {range_m: -100, azimuth_deg: 1.5, elevation_deg: 0.3}
    max_range_m: 200000
    detection_probability: 0.8
    period_s: 9.5
    phase_s: 0.2
    clutter_per_scan: 15
  - id: R4
    position_m: [90000, 0, 0]
    sigma: {range_m: 50, azimuth_deg: 0.1, elevation_deg: 0.1}
    bias:  {range_m: 250, azimuth_deg: -1.1, elevation_deg: -0.4}
    max_range_m: 200000
    detection_probability: 0.8
    period_s: 12.0
    phase_s: 7.3
    clutter_per_scan: 15
targets:
  - {id: T1, position_m: [-999, 92759, 2887], speed_kmh: 527, course_deg: 17.7}
  - {id: T2, position_m: [572, 92257, 2887], speed_kmh: 527, course_deg: 17.7}
  - {id: T3, position_m: [-80812, -49672, 10186], speed_kmh: 333, course_deg: 55.3}
  - {id: T4, position_m: [-80070, -50741, 10186], speed_kmh: 333, course_deg: 55.3}
  - {id: T5, position_m: [81012, -6385, 8262], speed_kmh: 841, course_deg: 82.7}
  - {id: T6, position_m: [81194, -7819, 8262], speed_kmh: 841, course_deg: 82.7}
  - {id: T7, position_m: [-86642, 73212, 2199], speed_kmh: 754, course_deg: 125.7}
  - {id: T8, position_m: [-87561, 71933, 2199], speed_kmh: 754, course_deg: 125.7}
  - {id: T9, position_m: [-81531, 112257, 5172], speed_kmh: 573, course_deg: 337.8}
  - {id: T10, position_m: [-80053, 112860, 5172], speed_kmh: 573, course_deg: 337.8}
  - {id: T11, position_m: [-46424, -70169, 11107], speed_kmh: 731, course_deg: 226.3}
  - {id: T12, position_m: [-47498, -69045, 11107], speed_kmh: 731, course_deg: 226.3}
  - {id: T13, position_m: [109655, -96846, 5691], speed_kmh: 788, course_deg: 236.5}
  - {id: T14, position_m: [108760, -95495, 5691], speed_kmh: 788, course_deg: 236.5}
  - {id: T15, position_m: [40855, -7157, 7593], speed_kmh: 558, course_deg: 341.3}
  - {id: T16, position_m: [42060, -6749, 7593], speed_kmh: 558, course_deg: 341.3}
  - {id: T17, position_m: [-63332, -48222, 3583], speed_kmh: 669, course_deg: 208.2}
  - {id: T18, position_m: [-64274, -47717, 3583], speed_kmh: 669, course_deg: 208.2}
  - {id: T19, position_m: [-64628, 99704, 4695], speed_kmh: 702, course_deg: 148.7}
  - {id: T20, position_m: [-65620, 99100, 4695], speed_kmh: 702, course_deg: 148.7}
  - {id: T21, position_m: [122579, 34674, 4490], speed_kmh: 648, course_deg: 107.0}
  - {id: T22, position_m: [122054, 32961, 4490], speed_kmh: 648, course_deg: 107.0}
  - {id: T23, position_m: [-124386, -16894, 8321], speed_kmh: 741, course_deg: 37.3}
  - {id: T24, position_m: [-123550, -17531, 8321], speed_kmh: 741, course_deg: 37.3}
  - {id: T25, position_m: [-11890, 23485, 6631], speed_kmh: 335, course_deg: 96.2}
  - {id: T26, position_m: [-12075, 21791, 6631], speed_kmh: 335, course_deg: 96.2}
  - {id: T27, position_m: [5753, 115497, 2517], speed_kmh: 670, course_deg: 211.7}
  - {id: T28, position_m: [4524, 116257, 2517], speed_kmh: 670, course_deg: 211.7}
  - {id: T29, position_m: [-113254, -31763, 5160], speed_kmh: 399, course_deg: 300.8}
  - {id: T30, position_m: [-112694, -30824, 5160], speed_kmh: 399, course_deg: 300.8}
  - {id: T31, position_m: [-120263, 104145, 11526], speed_kmh: 688, course_deg: 182.8}
  - {id: T32, position_m: [-121975, 104227, 11526], speed_kmh: 688, course_deg: 182.8}
  - {id: T33, position_m: [-116028, -63552, 6909], speed_kmh: 369, course_deg: 318.8}
  - {id: T34, position_m: [-114833, -62507, 6909], speed_kmh: 369, course_deg: 318.8}
  - {id: T35, position_m: [-68872, 27715, 10407], speed_kmh: 689, course_deg: 318.5}
  - {id: T36, position_m: [-67546, 28888, 10407], speed_kmh: 689, course_deg: 318.5}
  - {id: T37, position_m: [12929, 107458, 10816], speed_kmh: 471, course_deg: 77.2}
  - {id: T38, position_m: [13183, 106333, 10816], speed_kmh: 471, course_deg: 77.2}
  - {id: T39, position_m: [55748, 80208, 7369], speed_kmh: 893, course_deg: 121.4}
  - {id: T40, position_m: [55109, 79159, 7369], speed_kmh: 893, course_deg: 121.4}
  - {id: T41, position_m: [-38033, 48546, 6452], speed_kmh: 854, course_deg: 131.5}
  - {id: T42, position_m: [-39272, 47145, 6452], speed_kmh: 854, course_deg: 131.5}
  - {id: T43, position_m: [55784, 6756, 11801], speed_kmh: 705, course_deg: 319.6}
  - {id: T44, position_m: [57299, 8047, 11801], speed_kmh: 705, course_deg: 319.6}
  - {id: T45, position_m: [54517, -16601, 4823], speed_kmh: 864, course_deg: 129.2}
  - {id: T46, position_m: [53294, -18102, 4823], speed_kmh: 864, course_deg: 129.2}
  - {id: T47, position_m: [-54824, -72601, 11307], speed_kmh: 695, course_deg: 54.4}
  - {id: T48, position_m: [-53974, -73786, 11307], speed_kmh: 695, course_deg: 54.4}
  - {id: T49, position_m: [-68699, -18356, 8554], speed_kmh: 713, course_deg: 321.5}
  - {id: T50, position_m: [-67142, -17118, 8554], speed_kmh: 713, course_deg: 321.5}
  - {id: T51, position_m: [-47371, -46591, 11856], speed_kmh: 619, course_deg: 265.3}
  - {id: T52, position_m: [-47464, -45451, 11856], speed_kmh: 619, course_deg: 265.3}
  - {id: T53, position_m: [-79324, -56250, 6217], speed_kmh: 566, course_deg: 311.1}
  - {id: T54, position_m: [-78172, -54930, 6217], speed_kmh: 566, course_deg: 311.1}
  - {id: T55, position_m: [2018, 118379, 11887], speed_kmh: 871, course_deg: 71.6}
  - {id: T56, position_m: [2436, 117122, 11887], speed_kmh: 871, course_deg: 71.6}
  - {id: T57, position_m: [-116345, -88623, 10387], speed_kmh: 343, course_deg: 241.7}
  - {id: T58, position_m: [-116827, -87730, 10387], speed_kmh: 343, course_deg: 241.7}
  - {id: T59, position_m: [86145, -113815, 8377], speed_kmh: 818, course_deg: 138.6}
  - {id: T60, position_m: [85047, -114784, 8377], speed_kmh: 818, course_deg: 138.6}
  - {id: T61, position_m: [110098, 95623, 10868], speed_kmh: 647, course_deg: 299.7}
  - {id: T62, position_m: [99239, 7785, 8794], speed_kmh: 706, course_deg: 71.5}
  - {id: T63, position_m: [57869, -24161, 9770], speed_kmh: 602, course_deg: 304.1}
  - {id: T64, position_m: [-20850, 72114, 4578], speed_kmh: 697, course_deg: 126.0}
  - {id: T65, position_m: [-116689, -117292, 8652], speed_kmh: 438, course_deg: 105.1}
  - {id: T66, position_m: [25131, 75842, 2085], speed_kmh: 531, course_deg: 271.5}
  - {id: T67, position_m: [-74988, -105170, 11347], speed_kmh: 567, course_deg: 305.2}
  - {id: T68, position_m: [-120222, 227, 8542], speed_kmh: 363, course_deg: 278.7}
  - {id: T69, position_m: [4012, 78326, 8613], speed_kmh: 733, course_deg: 340.0}
  - {id: T70, position_m: [90205, 125818, 2985], speed_kmh: 359, course_deg: 211.3}
  - {id: T71, position_m: [-79340, -52445, 6865], speed_kmh: 812, course_deg: 28.8}
  - {id: T72, position_m: [112515, -44563, 11968], speed_kmh: 566, course_deg: 209.2}
  - {id: T73, position_m: [-59561, 21965, 6162], speed_kmh: 696, course_deg: 7.8}
  - {id: T74, position_m: [26236, 94063, 7749], speed_kmh: 706, course_deg: 167.0}
  - {id: T75, position_m: [-85845, 46468, 2846], speed_kmh: 439, course_deg: 270.8}
  - {id: T76, position_m: [-14259, 2285, 8625], speed_kmh: 709, course_deg: 145.7}
  - {id: T77, position_m: [59903, -72697, 9504], speed_kmh: 356, course_deg: 54.1}
  - {id: T78, position_m: [4062, -54975, 9128], speed_kmh: 804, course_deg: 174.1}
  - {id: T79, position_m: [-97972, -129256, 5948], speed_kmh: 829, course_deg: 215.7}
  - {id: T80, position_m: [104861, 79572, 9505], speed_kmh: 756, course_deg: 26.6}
  - {id: T81, position_m: [-2566, -29401, 4593], speed_kmh: 799, course_deg: 168.1}
  - {id: T82, position_m: [48220, 32436, 4629], speed_kmh: 602, course_deg: 140.6}
  - {id: T83, position_m: [-32521, 26403, 5270], speed_kmh: 313, course_deg: 260.3}
  - {id: T84, position_m: [56197, -105095, 7009], speed_kmh: 732, course_deg: 5.0}
  - {id: T85, position_m: [22507, -4333, 9394], speed_kmh: 636, course_deg: 223.6}
  - {id: T86, position_m: [45474, 87261, 8069], speed_kmh: 523, course_deg: 109.1}
  - {id: T87, position_m: [78486, -21825, 6779], speed_kmh: 815, course_deg: 137.6}
  - {id: T88, position_m: [-108762, 27090, 10649], speed_kmh: 793, course_deg: 102.8}
  - {id: T89, position_m: [-31146, -87657, 11630], speed_kmh: 420, course_deg: 324.0}
  - {id: T90, position_m: [-2036, 62885, 7413], speed_kmh: 586, course_deg: 216.7}
  - {id: T91, position_m: [111948, 99719, 5864], speed_kmh: 857, course_deg: 120.2}
  - {id: T92, position_m: [60182, 123163, 6375], speed_kmh: 721, course_deg: 44.8}
  - {id: T93, position_m: [-27288, -88573, 11860], speed_kmh: 872, course_deg: 179.5}
  - {id: T94, position_m: [74870, -50946, 3271], speed_kmh: 341, course_deg: 253.5}
  - {id: T95, position_m: [3103, 107339, 3116], speed_kmh: 427, course_deg: 341.1}
  - {id: T96, position_m: [49697, 23108, 4408], speed_kmh: 607, course_deg: 211.3}
  - {id: T97, position_m: [-36047, -28889, 9601], speed_kmh: 703, course_deg: 128.3}
  - {id: T98, position_m: [-31016, 636, 8398], speed_kmh: 640, course_deg: 114.0}
  - {id: T99, position_m: [-87224, -13055, 5426], speed_kmh: 557, course_deg: 335.5}
  - {id: T100, position_m: [34802, 40614, 9040], speed_kmh: 823, course_deg: 182.8}
  - {id: T101, position_m: [-13950, 15821, 2517], speed_kmh: 431, course_deg: 82.5}
  - {id: T102, position_m: [-6596, 102807, 8672], speed_kmh: 608, course_deg: 156.0}
  - {id: T103, position_m: [41555, -49270, 8743], speed_kmh: 721, course_deg: 7.5}
  - {id: T104, position_m: [77989, -128747, 10369], speed_kmh: 881, course_deg: 302.7}
  - {id: T105, position_m: [2665, 7112, 7848], speed_kmh: 662, course_deg: 355.3}
  - {id: T106, position_m: [-72510, 15874, 6581], speed_kmh: 763, course_deg: 154.3}
  - {id: T107, position_m: [120017, -64936, 5006], speed_kmh: 521, course_deg: 246.4}
  - {id: T108, position_m: [128570, 22637, 7223], speed_kmh: 844, course_deg: 348.7}
  - {id: T109, position_m: [128375, 65503, 5199], speed_kmh: 597, course_deg: 46.3}
  - {id: T110, position_m: [-15077, 65628, 5815], speed_kmh: 606, course_deg: 323.8}
  - {id: T111, position_m: [56907, 57842, 2254], speed_kmh: 895, course_deg: 229.6}
  - {id: T112, position_m: [2875, -44334, 2979], speed_kmh: 476, course_deg: 179.6}
  - {id: T113, position_m: [122254, -77771, 4965], speed_kmh: 377, course_deg: 199.7}
  - {id: T114, position_m: [98880, 68760, 9819], speed_kmh: 598, course_deg: 176.7}
  - {id: T115, position_m: [118058, 34690, 4429], speed_kmh: 760, course_deg: 244.3}
  - {id: T116, position_m: [92698, 25979, 8341], speed_kmh: 813, course_deg: 291.8}
  - {id: T117, position_m: [-105784, 751, 3129], speed_kmh: 857, course_deg: 279.2}
  - {id: T118, position_m: [39322, -8767, 8990], speed_kmh: 580, course_deg: 104.8}
  - {id: T119, position_m: [-29792, -13588, 5046], speed_kmh: 880, course_deg: 336.4}
  - {id: T120, position_m: [93570, -120223, 5235], speed_kmh: 622, course_deg: 24.6}
  - {id: T121, position_m: [-15569, -92271, 5745], speed_kmh: 347, course_deg: 273.0}
  - {id: T122, position_m: [70208, -106591, 10691], speed_kmh: 388, course_deg: 340.7}
  - {id: T123, position_m: [119135, 14693, 5589], speed_kmh: 352, course_deg: 152.2}
  - {id: T124, position_m: [-42542, 117066, 10168], speed_kmh: 411, course_deg: 197.0}
  - {id: T125, position_m: [-71276, -21393, 6397], speed_kmh: 369, course_deg: 267.8}
  - {id: T126, position_m: [-71799, 86589, 2783], speed_kmh: 493, course_deg: 61.3}
  - {id: T127, position_m: [80457, -57420, 11098], speed_kmh: 831, course_deg: 7.0}
  - {id: T128, position_m: [-106349, -76523, 7186], speed_kmh: 677, course_deg: 145.8}
  - {id: T129, position_m: [-42945, -32353, 10708], speed_kmh: 806, course_deg: 261.9}
  - {id: T130, position_m: [112403, 24176, 7454], speed_kmh: 465, course_deg: 156.0}
  - {id: T131, position_m: [76122, 32838, 2231], speed_kmh: 464, course_deg: 190.0}
  - {id: T132, position_m: [-121368, -6573, 11922], speed_kmh: 420, course_deg: 309.9}
  - {id: T133, position_m: [67633, -89661, 7464], speed_kmh: 734, course_deg: 181.0}
  - {id: T134, position_m: [-59021, -33403, 4850], speed_kmh: 392, course_deg: 277.2}
  - {id: T135, position_m: [82174, 56731, 3382], speed_kmh: 738, course_deg: 117.7}
  - {id: T136, position_m: [73316, -124744, 4634], speed_kmh: 613, course_deg: 147.3}
  - {id: T137, position_m: [22476, -119853, 9783], speed_kmh: 546, course_deg: 243.0}
  - {id: T138, position_m: [-43178, -16820, 9525], speed_kmh: 433, course_deg: 185.8}
  - {id: T139, position_m: [-61745, -30451, 8574], speed_kmh: 815, course_deg: 353.9}
  - {id: T140, position_m: [24457, -46980, 4599], speed_kmh: 792, course_deg: 49.7}
  - {id: T141, position_m: [78592, -26015, 11842], speed_kmh: 346, course_deg: 270.6}
  - {id: T142, position_m: [24150, -92989, 5076], speed_kmh: 349, course_deg: 295.4}
  - {id: T143, position_m: [107743, 105591, 11343], speed_kmh: 691, course_deg: 192.5}
  - {id: T144, position_m: [-57746, 53106, 10599], speed_kmh: 715, course_deg: 343.5}
  - {id: T145, position_m: [-20043, 105029, 6428], speed_kmh: 459, course_deg: 83.1}
  - {id: T146, position_m: [-79109, -42120, 8351], speed_kmh: 800, course_deg: 344.3}
  - {id: T147, position_m: [72737, -35223, 7405], speed_kmh: 455, course_deg: 155.9}
  - {id: T148, position_m: [78965, -44195, 5687], speed_kmh: 602, course_deg: 164.8}
  - {id: T149, position_m: [-57445, 16555, 2949], speed_kmh: 721, course_deg: 349.8}
  - {id: T150, position_m: [120148, -44976, 7505], speed_kmh: 330, course_deg: 308.3}
  - {id: T151, position_m: [63055, -31263, 6702], speed_kmh: 801, course_deg: 312.0}
  - {id: T152, position_m: [-116875, -85811, 5228], speed_kmh: 373, course_deg: 312.6}
  - {id: T153, position_m: [46906, -75927, 9367], speed_kmh: 658, course_deg: 163.8}
  - {id: T154, position_m: [-69527, -110868, 8990], speed_kmh: 328, course_deg: 198.9}
  - {id: T155, position_m: [126917, -108829, 7041], speed_kmh: 584, course_deg: 308.9}
  - {id: T156, position_m: [-27, 103491, 3446], speed_kmh: 762, course_deg: 108.9}
  - {id: T157, position_m: [-18727, 102582, 3391], speed_kmh: 492, course_deg: 261.0}
  - {id: T158, position_m: [48988, 102048, 6125], speed_kmh: 801, course_deg: 181.6}
  - {id: T159, position_m: [1307, -40810, 4797], speed_kmh: 779, course_deg: 160.8}
  - {id: T160, position_m: [-73596, -126101, 6056], speed_kmh: 427, course_deg: 219.9}
  - {id: T161, position_m: [-75301, -44582, 7512], speed_kmh: 464, course_deg: 160.0}
  - {id: T162, position_m: [-13291, -29373, 7401], speed_kmh: 626, course_deg: 263.9}
  - {id: T163, position_m: [111251, 30003, 2515], speed_kmh: 372, course_deg: 252.9}
  - {id: T164, position_m: [-36530, -21557, 10128], speed_kmh: 674, course_deg: 154.3}
  - {id: T165, position_m: [-65164, -10354, 6936], speed_kmh: 721, course_deg: 30.7}
  - {id: T166, position_m: [64494, -60747, 3451], speed_kmh: 655, course_deg: 334.1}
  - {id: T167, position_m: [117034, 57664, 3140], speed_kmh: 874, course_deg: 253.8}
  - {id: T168, position_m: [23370, 90910, 6780], speed_kmh: 371, course_deg: 161.9}
  - {id: T169, position_m: [-104118, -91880, 6698], speed_kmh: 352, course_deg: 346.6}
  - {id: T170, position_m: [-105164, 61425, 3102], speed_kmh: 455, course_deg: 143.0}
  - {id: T171, position_m: [-74436, 100735, 8147], speed_kmh: 453, course_deg: 190.8}
  - {id: T172, position_m: [-8153, 49585, 6407], speed_kmh: 491, course_deg: 38.2}
  - {id: T173, position_m: [-75781, -94726, 2353], speed_kmh: 561, course_deg: 321.9}
  - {id: T174, position_m: [-124256, 75559, 6678], speed_kmh: 703, course_deg: 222.5}
  - {id: T175, position_m: [-24428, 104624, 10235], speed_kmh: 896, course_deg: 45.0}
  - {id: T176, position_m: [-19406, 1061, 4150], speed_kmh: 611, course_deg: 252.6}
  - {id: T177, position_m: [-111099, 34374, 4868], speed_kmh: 318, course_deg: 262.6}
  - {id: T178, position_m: [-58837, 111586, 8760], speed_kmh: 853, course_deg: 171.1}
  - {id: T179, position_m: [22075, -70095, 4187], speed_kmh: 604, course_deg: 294.5}
  - {id: T180, position_m: [-21099, 3630, 4271], speed_kmh: 428, course_deg: 113.2}
  - {id: T181, position_m: [15233, -88380, 10591], speed_kmh: 371, course_deg: 28.1}
  - {id: T182, position_m: [35294, -42518, 3687], speed_kmh: 725, course_deg: 338.0}
  - {id: T183, position_m: [83506, -124324, 9798], speed_kmh: 344, course_deg: 33.4}
  - {id: T184, position_m: [28649, -124375, 11781], speed_kmh: 403, course_deg: 208.7}
  - {id: T185, position_m: [-65764, -103219, 5954], speed_kmh: 491, course_deg: 138.2}
  - {id: T186, position_m: [-126475, 89222, 10871], speed_kmh: 786, course_deg: 164.3}
  - {id: T187, position_m: [-71760, -64952, 8572], speed_kmh: 602, course_deg: 161.1}
  - {id: T188, position_m: [-72769, -108450, 7930], speed_kmh: 640, course_deg: 24.0}
  - {id: T189, position_m: [-72514, 66152, 6116], speed_kmh: 641, course_deg: 326.6}
  - {id: T190, position_m: [105263, -128882, 2396], speed_kmh: 727, course_deg: 179.6}
  - {id: T191, position_m: [109795, -122043, 10196], speed_kmh: 368, course_deg: 243.2}
  - {id: T192, position_m: [-33810, 129811, 8298], speed_kmh: 891, course_deg: 300.3}
  - {id: T193, position_m: [69145, -75452, 6551], speed_kmh: 426, course_deg: 89.7}
  - {id: T194, position_m: [76340, -42045, 6015], speed_kmh: 769, course_deg: 195.8}
  - {id: T195, position_m: [121532, -93626, 3402], speed_kmh: 609, course_deg: 19.6}
  - {id: T196, position_m: [33695, -43535, 3318], speed_kmh: 459, course_deg: 173.6}
  - {id: T197, position_m: [-46236, 60061, 7130], speed_kmh: 533, course_deg: 221.2}
  - {id: T198, position_m: [27057, 110428, 2707], speed_kmh: 461, course_deg: 46.6}
  - {id: T199, position_m: [183, -103271, 2744], speed_kmh: 439, course_deg: 274.8}
  - {id: T200, position_m: [6140, -4300, 9210], speed_kmh: 697, course_deg: 146.9}
  - {id: T201, position_m: [-127022, 36093, 2938], speed_kmh: 401, course_deg: 311.3}
  - {id: T202, position_m: [112084, 40191, 8382], speed_kmh: 307, course_deg: 148.6}
  - {id: T203, position_m: [47246, 113228, 9856], speed_kmh: 584, course_deg: 276.6}
  - {id: T204, position_m: [112808, -102529, 3854], speed_kmh: 587, course_deg: 135.3}
  - {id: T205, position_m: [-7892, 90156, 3645], speed_kmh: 514, course_deg: 271.1}
  - {id: T206, position_m: [-45855, -72230, 8069], speed_kmh: 350, course_deg: 132.1}
  - {id: T207, position_m: [112142, -11788, 5891], speed_kmh: 306, course_deg: 110.8}
  - {id: T208, position_m: [55185, -62478, 11878], speed_kmh: 712, course_deg: 151.1}
  - {id: T209, position_m: [-56727, 28632, 5333], speed_kmh: 697, course_deg: 343.7}
  - {id: T210, position_m: [-111163, 74890, 3980], speed_kmh: 572, course_deg: 274.4}
  - {id: T211, position_m: [-43476, -19931, 11418], speed_kmh: 890, course_deg: 42.6}
  - {id: T212, position_m: [-112202, 27489, 2636], speed_kmh: 702, course_deg: 295.5}
  - {id: T213, position_m: [98565, 62986, 11610], speed_kmh: 674, course_deg: 49.6}
  - {id: T214, position_m: [9625, 22052, 9763], speed_kmh: 662, course_deg: 198.6}
  - {id: T215, position_m: [58658, -92661, 8257], speed_kmh: 377, course_deg: 242.4}
  - {id: T216, position_m: [16054, -68986, 9428], speed_kmh: 577, course_deg: 245.2}
  - {id: T217, position_m: [-3459, -16468, 6614], speed_kmh: 582, course_deg: 81.0}
  - {id: T218, position_m: [-108024, 86230, 10479], speed_kmh: 598, course_deg: 138.6}
  - {id: T219, position_m: [76359, -4364, 9301], speed_kmh: 714, course_deg: 355.1}
  - {id: T220, position_m: [96984, 13131, 3713], speed_kmh: 478, course_deg: 89.6}
  - {id: T221, position_m: [117472, 99334, 10305], speed_kmh: 603, course_deg: 286.2}
  - {id: T222, position_m: [-92658, -113396, 2779], speed_kmh: 735, course_deg: 310.5}
  - {id: T223, position_m: [107161, -52030, 8424], speed_kmh: 847, course_deg: 260.2}
  - {id: T224, position_m: [36612, -146, 6459], speed_kmh: 460, course_deg: 149.7}
  - {id: T225, position_m: [81453, 91739, 9770], speed_kmh: 335, course_deg: 172.1}
  - {id: T226, position_m: [84679, -27081, 7146], speed_kmh: 816, course_deg: 140.2}
  - {id: T227, position_m: [118300, -42122, 4636], speed_kmh: 678, course_deg: 40.8}
  - {id: T228, position_m: [17532, 55485, 9515], speed_kmh: 378, course_deg: 356.1}
  - {id: T229, position_m: [-79951, -117245, 6910], speed_kmh: 467, course_deg: 281.5}
  - {id: T230, position_m: [-104903, -37490, 10856], speed_kmh: 807, course_deg: 14.3}
  - {id: T231, position_m: [-46728, 124147, 10660], speed_kmh: 742, course_deg: 244.1}
  - {id: T232, position_m: [-48388, -81909, 4375], speed_kmh: 573, course_deg: 186.8}
  - {id: T233, position_m: [-83081, -70725, 11787], speed_kmh: 708, course_deg: 307.7}
  - {id: T234, position_m: [-109284, -82787, 5086], speed_kmh: 433, course_deg: 155.4}
  - {id: T235, position_m: [10056, -18372, 7891], speed_kmh: 338, course_deg: 196.3}
  - {id: T236, position_m: [-99036, -74352, 10769], speed_kmh: 704, course_deg: 247.7}
  - {id: T237, position_m: [93829, -71829, 9620], speed_kmh: 897, course_deg: 345.7}
  - {id: T238, position_m: [103370, 68625, 11443], speed_kmh: 398, course_deg: 297.9}
  - {id: T239, position_m: [-85631, -83848, 6290], speed_kmh: 652, course_deg: 286.9}
  - {id: T240, position_m: [-96397, 105405, 7583], speed_kmh: 325, course_deg: 299.2}
  - {id: T241, position_m: [74951, -52392, 2614], speed_kmh: 755, course_deg: 58.5}
  - {id: T242, position_m: [-7791, -41798, 2233], speed_kmh: 686, course_deg: 263.4}
  - {id: T243, position_m: [51820, -56659, 9262], speed_kmh: 829, course_deg: 179.0}
  - {id: T244, position_m: [38913, 127462, 2514], speed_kmh: 680, course_deg: 267.1}
  - {id: T245, position_m: [-116457, -38187, 7437], speed_kmh: 494, course_deg: 172.7}
  - {id: T246, position_m: [86511, -15432, 5026], speed_kmh: 890, course_deg: 268.6}
  - {id: T247, position_m: [4437, -82802, 10866], speed_kmh: 642, course_deg: 324.2}
  - {id: T248, position_m: [-19212, 35402, 8558], speed_kmh: 597, course_deg: 112.1}
  - {id: T249, position_m: [-6599, -115527, 6330], speed_kmh: 483, course_deg: 335.4}
  - {id: T250, position_m: [-2012, -95370, 4945], speed_kmh: 591, course_deg: 87.9}
  - {id: T251, position_m: [64942, 19090, 9885], speed_kmh: 364, course_deg: 325.2}
  - {id: T252, position_m: [-51620, 124846, 6461], speed_kmh: 645, course_deg: 155.4}
  - {id: T253, position_m: [58333, 97903, 2744], speed_kmh: 880, course_deg: 94.5}
  - {id: T254, position_m: [88135, -52696, 10094], speed_kmh: 642, course_deg: 63.1}
  - {id: T255, position_m: [-19648, -85357, 9276], speed_kmh: 560, course_deg: 250.1}
  - {id: T256, position_m: [84896, -83031, 9336], speed_kmh: 895, course_deg: 45.6}
  - {id: T257, position_m: [-45143, 36963, 6251], speed_kmh: 868, course_deg: 227.2}
  - {id: T258, position_m: [-77716, 9453, 10980], speed_kmh: 512, course_deg: 321.0}
  - {id: T259, position_m: [114540, -117086, 2976], speed_kmh: 640, course_deg: 242.7}
  - {id: T260, position_m: [125043, 80677, 9847], speed_kmh: 587, course_deg: 33.7}
  - {id: T261, position_m: [47755, 76963, 10170], speed_kmh: 541, course_deg: 122.1}
  - {id: T262, position_m: [10939, 35215, 11686], speed_kmh: 474, course_deg: 40.4}
  - {id: T263, position_m: [-111811, -63516, 7035], speed_kmh: 710, course_deg: 239.5}
  - {id: T264, position_m: [91120, 124687, 11100], speed_kmh: 736, course_deg: 83.7}
  - {id: T265, position_m: [122444, 62783, 7176], speed_kmh: 875, course_deg: 93.1}
  - {id: T266, position_m: [-42481, -61548, 6455], speed_kmh: 764, course_deg: 30.6}
  - {id: T267, position_m: [-119624, -103407, 11736], speed_kmh: 652, course_deg: 352.0}
  - {id: T268, position_m: [-47784, 67947, 2484], speed_kmh: 412, course_deg: 246.4}
  - {id: T269, position_m: [-114831, -89717, 2442], speed_kmh: 312, course_deg: 310.3}
  - {id: T270, position_m: [-89029, 106359, 9027], speed_kmh: 462, course_deg: 123.2}
  - {id: T271, position_m: [-58707, -79235, 7324], speed_kmh: 857, course_deg: 47.1}
  - {id: T272, position_m: [81477, -51561, 2802], speed_kmh: 726, course_deg: 231.3}
  - {id: T273, position_m: [106393, 100899, 10493], speed_kmh: 514, course_deg: 135.8}
  - {id: T274, position_m: [38283, 43051, 5890], speed_kmh: 485, course_deg: 101.4}
  - {id: T275, position_m: [35726, 65469, 2332], speed_kmh: 793, course_deg: 129.9}
  - {id: T276, position_m: [-62916, 10049, 10601], speed_kmh: 518, course_deg: 321.5}
  - {id: T277, position_m: [-61135, 11735, 6733], speed_kmh: 410, course_deg: 134.9}
  - {id: T278, position_m: [128185, 64171, 6462], speed_kmh: 505, course_deg: 247.1}
  - {id: T279, position_m: [-65857, -82327, 5696], speed_kmh: 384, course_deg: 238.9}
  - {id: T280, position_m: [-29455, 111388, 4812], speed_kmh: 330, course_deg: 191.8}
  - {id: T281, position_m: [-85146, -10362, 10524], speed_kmh: 425, course_deg: 199.6}
  - {id: T282, position_m: [-49951, 98499, 2512], speed_kmh: 552, course_deg: 278.0}
  - {id: T283, position_m: [112945, -59523, 7275], speed_kmh: 330, course_deg: 145.8}
  - {id: T284, position_m: [47962, 116113, 4996], speed_kmh: 894, course_deg: 326.6}
  - {id: T285, position_m: [80009, -94926, 10837], speed_kmh: 881, course_deg: 44.5}
  - {id: T286, position_m: [70052, 94569, 9283], speed_kmh: 387, course_deg: 231.8}
  - {id: T287, position_m: [-61287, 15356, 10187], speed_kmh: 822, course_deg: 257.5}
  - {id: T288, position_m: [-114174, 57110, 10221], speed_kmh: 645, course_deg: 66.9}
  - {id: T289, position_m: [-33488, -93816, 2332], speed_kmh: 647, course_deg: 35.8}
  - {id: T290, position_m: [34517, -128004, 3034], speed_kmh: 884, course_deg: 22.3}
  - {id: T291, position_m: [-1596, -43073, 5880], speed_kmh: 735, course_deg: 242.4}
  - {id: T292, position_m: [-116434, 6479, 3229], speed_kmh: 894, course_deg: 324.7}
  - {id: T293, position_m: [-123431, -18316, 8336], speed_kmh: 866, course_deg: 296.2}
  - {id: T294, position_m: [-115988, -103828, 3194], speed_kmh: 401, course_deg: 126.9}
  - {id: T295, position_m: [22129, 74180, 9575], speed_kmh: 522, course_deg: 243.1}
  - {id: T296, position_m: [-29794, -35717, 6843], speed_kmh: 531, course_deg: 282.3}
  - {id: T297, position_m: [-9211, 29936, 3216], speed_kmh: 529, course_deg: 102.8}
  - {id: T298, position_m: [99452, 33872, 4624], speed_kmh: 630, course_deg: 343.5}
  - {id: T299, position_m: [34800, -112171, 7546], speed_kmh: 895, course_deg: 238.9}
  - {id: T300, position_m: [103560, -16106, 5632], speed_kmh: 856, course_deg: 32.2}
