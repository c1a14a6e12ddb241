# association-dense's radars with 20 clutter reports per scan and other traffic: 300 targets (40 close pairs).
name: association-dense-clutter
period_s: 4.0
duration_s: 480
seed: 57
radars:
  - id: R1
    position_m: [-50000, -50000, 0]
    sigma: {range_m: 50, azimuth_deg: 0.1, elevation_deg: 0.1}
    bias:  {range_m: 200, azimuth_deg: 0.5, elevation_deg: 0.2}
    max_range_m: 200000
    detection_probability: 0.8
    period_s: 4.0
    phase_s: 0.7
    clutter_per_scan: 20
  - id: R2
    position_m: [50000, -50000, 0]
    sigma: {range_m: 50, azimuth_deg: 0.1, elevation_deg: 0.1}
    bias:  {range_m: -500, azimuth_deg: -1.5, elevation_deg: 0.5}
    max_range_m: 200000
    detection_probability: 0.8
    period_s: 5.0
    phase_s: 2.3
    clutter_per_scan: 20
  - id: R3
    position_m: [50000, 50000, 0]
    sigma: {range_m: 50, azimuth_deg: 0.1, elevation_deg: 0.1}
    bias:  {range_m: 350, azimuth_deg: 1.0, elevation_deg: -0.3}
    max_range_m: 200000
    detection_probability: 0.8
    period_s: 10.0
    phase_s: 4.1
    clutter_per_scan: 20
  - id: R4
    position_m: [-50000, 50000, 0]
    sigma: {range_m: 50, azimuth_deg: 0.1, elevation_deg: 0.1}
    bias:  {range_m: -150, azimuth_deg: -0.8, elevation_deg: -0.5}
    max_range_m: 200000
    detection_probability: 0.8
    period_s: 12.0
    phase_s: 9.5
    clutter_per_scan: 20
targets:
  - {id: T1, position_m: [-100636, 19731, 2193], speed_kmh: 608, course_deg: 351.6}
  - {id: T2, position_m: [-99359, 19920, 2193], speed_kmh: 608, course_deg: 351.6}
  - {id: T3, position_m: [104328, 29927, 10840], speed_kmh: 312, course_deg: 264.8}
  - {id: T4, position_m: [104192, 31437, 10840], speed_kmh: 312, course_deg: 264.8}
  - {id: T5, position_m: [22956, -26844, 11770], speed_kmh: 693, course_deg: 261.2}
  - {id: T6, position_m: [22699, -25181, 11770], speed_kmh: 693, course_deg: 261.2}
  - {id: T7, position_m: [10200, 68952, 8163], speed_kmh: 639, course_deg: 50.2}
  - {id: T8, position_m: [11196, 67756, 8163], speed_kmh: 639, course_deg: 50.2}
  - {id: T9, position_m: [-76020, 18983, 6265], speed_kmh: 757, course_deg: 212.2}
  - {id: T10, position_m: [-77175, 19710, 6265], speed_kmh: 757, course_deg: 212.2}
  - {id: T11, position_m: [3990, -61657, 11816], speed_kmh: 813, course_deg: 142.3}
  - {id: T12, position_m: [3026, -62401, 11816], speed_kmh: 813, course_deg: 142.3}
  - {id: T13, position_m: [-11836, 30427, 6457], speed_kmh: 865, course_deg: 18.3}
  - {id: T14, position_m: [-10562, 30007, 6457], speed_kmh: 865, course_deg: 18.3}
  - {id: T15, position_m: [3664, -99972, 6663], speed_kmh: 643, course_deg: 109.4}
  - {id: T16, position_m: [3002, -101853, 6663], speed_kmh: 643, course_deg: 109.4}
  - {id: T17, position_m: [-33163, -29078, 7948], speed_kmh: 459, course_deg: 169.6}
  - {id: T18, position_m: [-34300, -29287, 7948], speed_kmh: 459, course_deg: 169.6}
  - {id: T19, position_m: [-97702, 40676, 4783], speed_kmh: 397, course_deg: 92.9}
  - {id: T20, position_m: [-97773, 39262, 4783], speed_kmh: 397, course_deg: 92.9}
  - {id: T21, position_m: [-77694, 42910, 9222], speed_kmh: 882, course_deg: 15.3}
  - {id: T22, position_m: [-76426, 42562, 9222], speed_kmh: 882, course_deg: 15.3}
  - {id: T23, position_m: [38047, 75962, 4474], speed_kmh: 820, course_deg: 15.1}
  - {id: T24, position_m: [39540, 75558, 4474], speed_kmh: 820, course_deg: 15.1}
  - {id: T25, position_m: [-104701, -75068, 9150], speed_kmh: 568, course_deg: 327.8}
  - {id: T26, position_m: [-103061, -74035, 9150], speed_kmh: 568, course_deg: 327.8}
  - {id: T27, position_m: [-11778, 7244, 5784], speed_kmh: 400, course_deg: 150.7}
  - {id: T28, position_m: [-13344, 6364, 5784], speed_kmh: 400, course_deg: 150.7}
  - {id: T29, position_m: [-19401, 66915, 3352], speed_kmh: 365, course_deg: 352.9}
  - {id: T30, position_m: [-18178, 67067, 3352], speed_kmh: 365, course_deg: 352.9}
  - {id: T31, position_m: [-78567, 84911, 9551], speed_kmh: 829, course_deg: 311.2}
  - {id: T32, position_m: [-77829, 85755, 9551], speed_kmh: 829, course_deg: 311.2}
  - {id: T33, position_m: [16385, 31477, 4650], speed_kmh: 663, course_deg: 127.4}
  - {id: T34, position_m: [15584, 30428, 4650], speed_kmh: 663, course_deg: 127.4}
  - {id: T35, position_m: [-23045, 11932, 3838], speed_kmh: 743, course_deg: 132.8}
  - {id: T36, position_m: [-23995, 10908, 3838], speed_kmh: 743, course_deg: 132.8}
  - {id: T37, position_m: [-18403, 14521, 11638], speed_kmh: 832, course_deg: 186.8}
  - {id: T38, position_m: [-19517, 14654, 11638], speed_kmh: 832, course_deg: 186.8}
  - {id: T39, position_m: [-93616, 76596, 2095], speed_kmh: 462, course_deg: 183.2}
  - {id: T40, position_m: [-94620, 76653, 2095], speed_kmh: 462, course_deg: 183.2}
  - {id: T41, position_m: [30642, 85534, 8634], speed_kmh: 721, course_deg: 262.3}
  - {id: T42, position_m: [30424, 87152, 8634], speed_kmh: 721, course_deg: 262.3}
  - {id: T43, position_m: [-107506, -102488, 9589], speed_kmh: 756, course_deg: 297.9}
  - {id: T44, position_m: [-106695, -100958, 9589], speed_kmh: 756, course_deg: 297.9}
  - {id: T45, position_m: [-57900, -105161, 7508], speed_kmh: 325, course_deg: 239.0}
  - {id: T46, position_m: [-58574, -104038, 7508], speed_kmh: 325, course_deg: 239.0}
  - {id: T47, position_m: [42051, 54843, 11432], speed_kmh: 611, course_deg: 172.3}
  - {id: T48, position_m: [40882, 54685, 11432], speed_kmh: 611, course_deg: 172.3}
  - {id: T49, position_m: [-54451, -99694, 11662], speed_kmh: 390, course_deg: 271.3}
  - {id: T50, position_m: [-54428, -98675, 11662], speed_kmh: 390, course_deg: 271.3}
  - {id: T51, position_m: [-8643, -69030, 9566], speed_kmh: 373, course_deg: 273.9}
  - {id: T52, position_m: [-8519, -67232, 9566], speed_kmh: 373, course_deg: 273.9}
  - {id: T53, position_m: [10338, 8442, 6433], speed_kmh: 718, course_deg: 160.6}
  - {id: T54, position_m: [8571, 7821, 6433], speed_kmh: 718, course_deg: 160.6}
  - {id: T55, position_m: [-70044, -84037, 7902], speed_kmh: 414, course_deg: 70.2}
  - {id: T56, position_m: [-69493, -85569, 7902], speed_kmh: 414, course_deg: 70.2}
  - {id: T57, position_m: [105208, -79636, 4648], speed_kmh: 448, course_deg: 124.2}
  - {id: T58, position_m: [104287, -80992, 4648], speed_kmh: 448, course_deg: 124.2}
  - {id: T59, position_m: [9704, -60984, 11099], speed_kmh: 407, course_deg: 114.7}
  - {id: T60, position_m: [8921, -62689, 11099], speed_kmh: 407, course_deg: 114.7}
  - {id: T61, position_m: [53671, 41485, 4293], speed_kmh: 431, course_deg: 247.1}
  - {id: T62, position_m: [53169, 42674, 4293], speed_kmh: 431, course_deg: 247.1}
  - {id: T63, position_m: [-64544, 6130, 6914], speed_kmh: 531, course_deg: 315.3}
  - {id: T64, position_m: [-63628, 7039, 6914], speed_kmh: 531, course_deg: 315.3}
  - {id: T65, position_m: [101320, -31929, 2219], speed_kmh: 530, course_deg: 91.6}
  - {id: T66, position_m: [101289, -33036, 2219], speed_kmh: 530, course_deg: 91.6}
  - {id: T67, position_m: [-37096, -22161, 4578], speed_kmh: 727, course_deg: 355.0}
  - {id: T68, position_m: [-35999, -22066, 4578], speed_kmh: 727, course_deg: 355.0}
  - {id: T69, position_m: [-78784, -36282, 10623], speed_kmh: 507, course_deg: 265.0}
  - {id: T70, position_m: [-78896, -34994, 10623], speed_kmh: 507, course_deg: 265.0}
  - {id: T71, position_m: [-62847, -95043, 3166], speed_kmh: 590, course_deg: 246.7}
  - {id: T72, position_m: [-63521, -93482, 3166], speed_kmh: 590, course_deg: 246.7}
  - {id: T73, position_m: [-81617, -59187, 9310], speed_kmh: 807, course_deg: 225.9}
  - {id: T74, position_m: [-82468, -58309, 9310], speed_kmh: 807, course_deg: 225.9}
  - {id: T75, position_m: [52482, 98225, 2391], speed_kmh: 656, course_deg: 62.7}
  - {id: T76, position_m: [53304, 96634, 2391], speed_kmh: 656, course_deg: 62.7}
  - {id: T77, position_m: [53285, 23619, 10309], speed_kmh: 645, course_deg: 348.5}
  - {id: T78, position_m: [54789, 23925, 10309], speed_kmh: 645, course_deg: 348.5}
  - {id: T79, position_m: [-93646, -33517, 4201], speed_kmh: 720, course_deg: 52.0}
  - {id: T80, position_m: [-92797, -34605, 4201], speed_kmh: 720, course_deg: 52.0}
  - {id: T81, position_m: [-108677, 104015, 8303], speed_kmh: 733, course_deg: 258.0}
  - {id: T82, position_m: [37787, -100931, 4219], speed_kmh: 460, course_deg: 266.6}
  - {id: T83, position_m: [-73829, -59523, 4633], speed_kmh: 574, course_deg: 60.3}
  - {id: T84, position_m: [-29427, 95508, 9486], speed_kmh: 355, course_deg: 287.2}
  - {id: T85, position_m: [39186, 60695, 4908], speed_kmh: 813, course_deg: 337.0}
  - {id: T86, position_m: [-28555, -23641, 5940], speed_kmh: 845, course_deg: 90.9}
  - {id: T87, position_m: [-107962, -90814, 3324], speed_kmh: 306, course_deg: 40.2}
  - {id: T88, position_m: [8075, -71858, 10911], speed_kmh: 640, course_deg: 114.4}
  - {id: T89, position_m: [2252, -41825, 8889], speed_kmh: 808, course_deg: 150.4}
  - {id: T90, position_m: [83290, 67765, 9337], speed_kmh: 840, course_deg: 236.4}
  - {id: T91, position_m: [-85447, 80641, 10299], speed_kmh: 403, course_deg: 159.4}
  - {id: T92, position_m: [1195, 82368, 3808], speed_kmh: 723, course_deg: 130.8}
  - {id: T93, position_m: [98754, -73727, 4893], speed_kmh: 800, course_deg: 35.3}
  - {id: T94, position_m: [-35075, 91833, 3525], speed_kmh: 890, course_deg: 26.9}
  - {id: T95, position_m: [13675, 1650, 11724], speed_kmh: 538, course_deg: 160.4}
  - {id: T96, position_m: [31401, -7178, 5436], speed_kmh: 752, course_deg: 59.7}
  - {id: T97, position_m: [-26418, 1507, 4505], speed_kmh: 515, course_deg: 107.5}
  - {id: T98, position_m: [89539, -109730, 3411], speed_kmh: 472, course_deg: 41.8}
  - {id: T99, position_m: [98024, 108773, 11477], speed_kmh: 340, course_deg: 317.9}
  - {id: T100, position_m: [98497, 56143, 11205], speed_kmh: 538, course_deg: 253.4}
  - {id: T101, position_m: [79647, 17387, 2473], speed_kmh: 449, course_deg: 38.4}
  - {id: T102, position_m: [22594, -42176, 8900], speed_kmh: 756, course_deg: 167.6}
  - {id: T103, position_m: [-105933, 42816, 11725], speed_kmh: 612, course_deg: 295.2}
  - {id: T104, position_m: [40807, 58620, 5101], speed_kmh: 810, course_deg: 162.9}
  - {id: T105, position_m: [-3893, -75256, 10283], speed_kmh: 603, course_deg: 230.9}
  - {id: T106, position_m: [39491, -107952, 6897], speed_kmh: 344, course_deg: 157.3}
  - {id: T107, position_m: [-6553, 19659, 4617], speed_kmh: 554, course_deg: 331.6}
  - {id: T108, position_m: [66002, 55618, 7985], speed_kmh: 546, course_deg: 84.4}
  - {id: T109, position_m: [-103184, -1369, 10324], speed_kmh: 776, course_deg: 44.8}
  - {id: T110, position_m: [-68531, -57825, 8384], speed_kmh: 819, course_deg: 83.2}
  - {id: T111, position_m: [-50483, -23466, 10804], speed_kmh: 782, course_deg: 86.3}
  - {id: T112, position_m: [48331, -41820, 11194], speed_kmh: 803, course_deg: 359.2}
  - {id: T113, position_m: [-94210, -109246, 8679], speed_kmh: 468, course_deg: 23.0}
  - {id: T114, position_m: [-45148, 51472, 8717], speed_kmh: 691, course_deg: 166.0}
  - {id: T115, position_m: [71888, 19295, 11739], speed_kmh: 570, course_deg: 33.7}
  - {id: T116, position_m: [-6574, 102916, 11156], speed_kmh: 811, course_deg: 58.1}
  - {id: T117, position_m: [-91845, -20708, 7545], speed_kmh: 487, course_deg: 188.1}
  - {id: T118, position_m: [-38253, -90513, 4395], speed_kmh: 445, course_deg: 321.8}
  - {id: T119, position_m: [1679, 69629, 7929], speed_kmh: 498, course_deg: 31.8}
  - {id: T120, position_m: [82435, -8491, 8572], speed_kmh: 433, course_deg: 240.0}
  - {id: T121, position_m: [-68931, -93909, 11420], speed_kmh: 771, course_deg: 56.0}
  - {id: T122, position_m: [-13457, 76731, 9517], speed_kmh: 312, course_deg: 114.9}
  - {id: T123, position_m: [52949, -85473, 11559], speed_kmh: 815, course_deg: 210.5}
  - {id: T124, position_m: [7488, -63708, 5362], speed_kmh: 680, course_deg: 93.7}
  - {id: T125, position_m: [11982, -68724, 2703], speed_kmh: 419, course_deg: 157.4}
  - {id: T126, position_m: [-13576, 61110, 4669], speed_kmh: 671, course_deg: 325.3}
  - {id: T127, position_m: [7111, -92008, 11120], speed_kmh: 487, course_deg: 115.3}
  - {id: T128, position_m: [68911, 46449, 5088], speed_kmh: 481, course_deg: 108.2}
  - {id: T129, position_m: [92499, -68413, 10013], speed_kmh: 839, course_deg: 301.9}
  - {id: T130, position_m: [-105047, 96695, 5392], speed_kmh: 729, course_deg: 265.4}
  - {id: T131, position_m: [95800, -18533, 4588], speed_kmh: 660, course_deg: 48.2}
  - {id: T132, position_m: [3433, -12097, 6263], speed_kmh: 821, course_deg: 31.5}
  - {id: T133, position_m: [106852, -62752, 7743], speed_kmh: 386, course_deg: 190.4}
  - {id: T134, position_m: [50462, 98738, 4266], speed_kmh: 797, course_deg: 146.1}
  - {id: T135, position_m: [-8109, 64724, 9791], speed_kmh: 716, course_deg: 285.3}
  - {id: T136, position_m: [70745, -70926, 11563], speed_kmh: 637, course_deg: 109.4}
  - {id: T137, position_m: [53054, 43261, 9821], speed_kmh: 581, course_deg: 6.5}
  - {id: T138, position_m: [-51180, -59692, 5997], speed_kmh: 412, course_deg: 92.9}
  - {id: T139, position_m: [-35792, -16898, 7694], speed_kmh: 344, course_deg: 70.2}
  - {id: T140, position_m: [38742, 10907, 2061], speed_kmh: 407, course_deg: 27.3}
  - {id: T141, position_m: [-61791, 76737, 3041], speed_kmh: 680, course_deg: 129.5}
  - {id: T142, position_m: [6294, -10726, 5937], speed_kmh: 665, course_deg: 344.1}
  - {id: T143, position_m: [-54473, -83572, 5035], speed_kmh: 602, course_deg: 103.6}
  - {id: T144, position_m: [57966, -97018, 7881], speed_kmh: 637, course_deg: 324.9}
  - {id: T145, position_m: [15369, -96338, 6842], speed_kmh: 864, course_deg: 15.9}
  - {id: T146, position_m: [-106463, -77228, 8260], speed_kmh: 377, course_deg: 304.9}
  - {id: T147, position_m: [-65361, -106124, 5098], speed_kmh: 477, course_deg: 204.2}
  - {id: T148, position_m: [36414, -36702, 5831], speed_kmh: 484, course_deg: 173.7}
  - {id: T149, position_m: [-72579, 94940, 6376], speed_kmh: 575, course_deg: 301.3}
  - {id: T150, position_m: [5879, 56003, 2875], speed_kmh: 355, course_deg: 264.4}
  - {id: T151, position_m: [-49634, 35466, 5386], speed_kmh: 536, course_deg: 114.8}
  - {id: T152, position_m: [88822, -7787, 10706], speed_kmh: 387, course_deg: 273.0}
  - {id: T153, position_m: [-100110, 61121, 8211], speed_kmh: 519, course_deg: 289.3}
  - {id: T154, position_m: [66962, 86978, 5566], speed_kmh: 468, course_deg: 285.9}
  - {id: T155, position_m: [95451, -84951, 4451], speed_kmh: 458, course_deg: 187.4}
  - {id: T156, position_m: [6169, -82375, 11080], speed_kmh: 579, course_deg: 218.7}
  - {id: T157, position_m: [-95407, -13693, 2617], speed_kmh: 771, course_deg: 165.8}
  - {id: T158, position_m: [40804, -3864, 10051], speed_kmh: 403, course_deg: 285.5}
  - {id: T159, position_m: [43462, 103290, 3294], speed_kmh: 558, course_deg: 270.8}
  - {id: T160, position_m: [70946, -33184, 2691], speed_kmh: 725, course_deg: 273.3}
  - {id: T161, position_m: [52296, -92204, 6508], speed_kmh: 783, course_deg: 48.6}
  - {id: T162, position_m: [92547, 42780, 9242], speed_kmh: 821, course_deg: 251.7}
  - {id: T163, position_m: [16283, -95018, 2383], speed_kmh: 552, course_deg: 94.0}
  - {id: T164, position_m: [-38808, -96336, 3963], speed_kmh: 525, course_deg: 137.2}
  - {id: T165, position_m: [-71187, -63209, 6980], speed_kmh: 644, course_deg: 296.6}
  - {id: T166, position_m: [-87280, 85778, 7389], speed_kmh: 572, course_deg: 163.8}
  - {id: T167, position_m: [26573, 6296, 4258], speed_kmh: 417, course_deg: 321.8}
  - {id: T168, position_m: [80123, 64665, 8039], speed_kmh: 889, course_deg: 191.3}
  - {id: T169, position_m: [43837, -31277, 10217], speed_kmh: 788, course_deg: 212.9}
  - {id: T170, position_m: [-106228, 31543, 4211], speed_kmh: 645, course_deg: 242.7}
  - {id: T171, position_m: [231, -63467, 4896], speed_kmh: 463, course_deg: 214.3}
  - {id: T172, position_m: [14085, 2414, 8422], speed_kmh: 478, course_deg: 311.9}
  - {id: T173, position_m: [28998, 36951, 6559], speed_kmh: 740, course_deg: 28.9}
  - {id: T174, position_m: [23554, 24049, 9165], speed_kmh: 340, course_deg: 344.1}
  - {id: T175, position_m: [81472, 69130, 10728], speed_kmh: 848, course_deg: 55.9}
  - {id: T176, position_m: [91997, 87290, 4909], speed_kmh: 695, course_deg: 138.3}
  - {id: T177, position_m: [25297, -33561, 9188], speed_kmh: 808, course_deg: 286.4}
  - {id: T178, position_m: [-104338, -67867, 11878], speed_kmh: 458, course_deg: 288.4}
  - {id: T179, position_m: [-16517, -12570, 8811], speed_kmh: 844, course_deg: 323.1}
  - {id: T180, position_m: [-73180, 29254, 7884], speed_kmh: 755, course_deg: 338.8}
  - {id: T181, position_m: [-58367, -70964, 10439], speed_kmh: 425, course_deg: 96.9}
  - {id: T182, position_m: [-89318, -33997, 5305], speed_kmh: 879, course_deg: 294.5}
  - {id: T183, position_m: [-24615, -89950, 6002], speed_kmh: 322, course_deg: 331.5}
  - {id: T184, position_m: [-13123, -43667, 6023], speed_kmh: 785, course_deg: 27.7}
  - {id: T185, position_m: [-74289, -48700, 3119], speed_kmh: 756, course_deg: 282.7}
  - {id: T186, position_m: [-101995, 96368, 11980], speed_kmh: 683, course_deg: 234.9}
  - {id: T187, position_m: [3615, 72161, 5890], speed_kmh: 539, course_deg: 229.0}
  - {id: T188, position_m: [78250, -92163, 3341], speed_kmh: 428, course_deg: 229.8}
  - {id: T189, position_m: [-17076, -93216, 4894], speed_kmh: 593, course_deg: 18.4}
  - {id: T190, position_m: [96765, 79038, 4784], speed_kmh: 645, course_deg: 249.5}
  - {id: T191, position_m: [88109, -53460, 6837], speed_kmh: 372, course_deg: 228.9}
  - {id: T192, position_m: [-18858, -81175, 8687], speed_kmh: 711, course_deg: 347.5}
  - {id: T193, position_m: [-5608, 20812, 3443], speed_kmh: 866, course_deg: 159.1}
  - {id: T194, position_m: [-107756, -29431, 5833], speed_kmh: 355, course_deg: 21.7}
  - {id: T195, position_m: [23227, 9049, 2586], speed_kmh: 612, course_deg: 311.6}
  - {id: T196, position_m: [-104343, 46764, 7499], speed_kmh: 376, course_deg: 209.3}
  - {id: T197, position_m: [60748, 94845, 8314], speed_kmh: 576, course_deg: 17.7}
  - {id: T198, position_m: [-43901, -74233, 8418], speed_kmh: 697, course_deg: 216.0}
  - {id: T199, position_m: [108399, 27800, 2591], speed_kmh: 542, course_deg: 79.9}
  - {id: T200, position_m: [-97787, -71283, 2180], speed_kmh: 890, course_deg: 87.8}
  - {id: T201, position_m: [-64400, 89579, 5865], speed_kmh: 375, course_deg: 296.5}
  - {id: T202, position_m: [98556, 82922, 8424], speed_kmh: 813, course_deg: 337.9}
  - {id: T203, position_m: [-104064, -98348, 9061], speed_kmh: 719, course_deg: 68.1}
  - {id: T204, position_m: [-76214, 72689, 9073], speed_kmh: 825, course_deg: 309.6}
  - {id: T205, position_m: [99456, -13369, 5039], speed_kmh: 658, course_deg: 357.9}
  - {id: T206, position_m: [74418, -76806, 2762], speed_kmh: 391, course_deg: 193.2}
  - {id: T207, position_m: [12504, 109052, 11587], speed_kmh: 639, course_deg: 326.6}
  - {id: T208, position_m: [-83409, 66341, 2105], speed_kmh: 892, course_deg: 101.8}
  - {id: T209, position_m: [-16289, 24416, 5037], speed_kmh: 866, course_deg: 46.5}
  - {id: T210, position_m: [-4374, 14043, 5328], speed_kmh: 373, course_deg: 66.7}
  - {id: T211, position_m: [106869, 53740, 4029], speed_kmh: 596, course_deg: 213.1}
  - {id: T212, position_m: [-70717, -96944, 2722], speed_kmh: 890, course_deg: 136.0}
  - {id: T213, position_m: [-44073, 43817, 10996], speed_kmh: 417, course_deg: 280.4}
  - {id: T214, position_m: [89826, -71304, 10387], speed_kmh: 524, course_deg: 347.5}
  - {id: T215, position_m: [35990, 23645, 3584], speed_kmh: 701, course_deg: 21.6}
  - {id: T216, position_m: [-8971, -19969, 6521], speed_kmh: 460, course_deg: 123.8}
  - {id: T217, position_m: [-4951, 50121, 2704], speed_kmh: 754, course_deg: 209.9}
  - {id: T218, position_m: [103364, -50288, 3831], speed_kmh: 722, course_deg: 155.0}
  - {id: T219, position_m: [38670, 48998, 7334], speed_kmh: 764, course_deg: 203.8}
  - {id: T220, position_m: [80269, 1747, 5003], speed_kmh: 458, course_deg: 335.2}
  - {id: T221, position_m: [81017, 18297, 2851], speed_kmh: 714, course_deg: 160.8}
  - {id: T222, position_m: [31979, -102133, 8744], speed_kmh: 796, course_deg: 226.3}
  - {id: T223, position_m: [8749, 36570, 7282], speed_kmh: 507, course_deg: 180.9}
  - {id: T224, position_m: [9052, -71058, 5554], speed_kmh: 575, course_deg: 347.6}
  - {id: T225, position_m: [-14, 15145, 10669], speed_kmh: 711, course_deg: 340.1}
  - {id: T226, position_m: [-22430, -87778, 11641], speed_kmh: 548, course_deg: 223.1}
  - {id: T227, position_m: [2064, -19479, 10852], speed_kmh: 355, course_deg: 193.5}
  - {id: T228, position_m: [101490, -77010, 7412], speed_kmh: 756, course_deg: 274.9}
  - {id: T229, position_m: [88292, -74803, 11504], speed_kmh: 314, course_deg: 270.6}
  - {id: T230, position_m: [64762, 101142, 5233], speed_kmh: 451, course_deg: 300.9}
  - {id: T231, position_m: [74876, 19930, 2922], speed_kmh: 891, course_deg: 238.8}
  - {id: T232, position_m: [8284, 63539, 2817], speed_kmh: 424, course_deg: 24.2}
  - {id: T233, position_m: [-105073, 52523, 10823], speed_kmh: 670, course_deg: 221.5}
  - {id: T234, position_m: [-86761, 80647, 4733], speed_kmh: 745, course_deg: 264.9}
  - {id: T235, position_m: [-53586, 6946, 8844], speed_kmh: 677, course_deg: 47.0}
  - {id: T236, position_m: [-18862, 57768, 10493], speed_kmh: 508, course_deg: 334.6}
  - {id: T237, position_m: [-26133, -4507, 6444], speed_kmh: 312, course_deg: 339.9}
  - {id: T238, position_m: [-47814, 7549, 8102], speed_kmh: 624, course_deg: 352.8}
  - {id: T239, position_m: [-47051, -52025, 5713], speed_kmh: 854, course_deg: 27.5}
  - {id: T240, position_m: [-55166, 42903, 2607], speed_kmh: 481, course_deg: 211.6}
  - {id: T241, position_m: [80419, 14124, 6950], speed_kmh: 892, course_deg: 175.3}
  - {id: T242, position_m: [-40043, 12468, 5431], speed_kmh: 594, course_deg: 5.5}
  - {id: T243, position_m: [64233, 102714, 3220], speed_kmh: 383, course_deg: 301.0}
  - {id: T244, position_m: [-3824, -4945, 8100], speed_kmh: 682, course_deg: 229.3}
  - {id: T245, position_m: [-43041, -61016, 6938], speed_kmh: 866, course_deg: 341.6}
  - {id: T246, position_m: [102666, 103358, 2688], speed_kmh: 377, course_deg: 236.8}
  - {id: T247, position_m: [64684, -98610, 7507], speed_kmh: 482, course_deg: 282.2}
  - {id: T248, position_m: [40904, 36520, 3630], speed_kmh: 341, course_deg: 260.0}
  - {id: T249, position_m: [-25904, -71280, 6835], speed_kmh: 312, course_deg: 347.5}
  - {id: T250, position_m: [33525, 88129, 4968], speed_kmh: 570, course_deg: 154.4}
  - {id: T251, position_m: [-73427, 77830, 8413], speed_kmh: 570, course_deg: 273.6}
  - {id: T252, position_m: [56574, -42124, 2830], speed_kmh: 763, course_deg: 40.9}
  - {id: T253, position_m: [-289, 69191, 9165], speed_kmh: 687, course_deg: 165.0}
  - {id: T254, position_m: [-62623, -41321, 3957], speed_kmh: 507, course_deg: 155.4}
  - {id: T255, position_m: [65511, -30072, 7525], speed_kmh: 889, course_deg: 234.6}
  - {id: T256, position_m: [-79746, 9604, 9838], speed_kmh: 847, course_deg: 178.5}
  - {id: T257, position_m: [-38083, -89443, 3333], speed_kmh: 338, course_deg: 247.6}
  - {id: T258, position_m: [-44032, 74011, 10814], speed_kmh: 441, course_deg: 313.4}
  - {id: T259, position_m: [92295, -58795, 11484], speed_kmh: 642, course_deg: 334.0}
  - {id: T260, position_m: [-26049, -94909, 9330], speed_kmh: 820, course_deg: 274.1}
  - {id: T261, position_m: [84977, -107403, 8251], speed_kmh: 339, course_deg: 4.5}
  - {id: T262, position_m: [-96907, -59003, 10125], speed_kmh: 363, course_deg: 171.6}
  - {id: T263, position_m: [-5270, -32561, 6288], speed_kmh: 573, course_deg: 87.3}
  - {id: T264, position_m: [44706, -88227, 2456], speed_kmh: 411, course_deg: 181.2}
  - {id: T265, position_m: [-73201, 25689, 7057], speed_kmh: 328, course_deg: 113.4}
  - {id: T266, position_m: [24380, 61999, 7344], speed_kmh: 829, course_deg: 29.7}
  - {id: T267, position_m: [96340, -903, 6010], speed_kmh: 629, course_deg: 12.9}
  - {id: T268, position_m: [-104357, 89376, 3072], speed_kmh: 565, course_deg: 275.6}
  - {id: T269, position_m: [43144, 100252, 2492], speed_kmh: 537, course_deg: 302.4}
  - {id: T270, position_m: [-52971, -106350, 7045], speed_kmh: 477, course_deg: 176.2}
  - {id: T271, position_m: [-41665, 73390, 4100], speed_kmh: 698, course_deg: 254.4}
  - {id: T272, position_m: [-23437, 100280, 4195], speed_kmh: 727, course_deg: 354.1}
  - {id: T273, position_m: [-108934, -11357, 9520], speed_kmh: 433, course_deg: 222.3}
  - {id: T274, position_m: [107899, -9212, 9684], speed_kmh: 490, course_deg: 24.5}
  - {id: T275, position_m: [77787, 49838, 10850], speed_kmh: 631, course_deg: 219.8}
  - {id: T276, position_m: [-100811, 67449, 9007], speed_kmh: 618, course_deg: 274.8}
  - {id: T277, position_m: [-88298, 107145, 11781], speed_kmh: 686, course_deg: 299.6}
  - {id: T278, position_m: [-15354, 82298, 8474], speed_kmh: 748, course_deg: 280.0}
  - {id: T279, position_m: [84976, -105563, 4325], speed_kmh: 870, course_deg: 277.3}
  - {id: T280, position_m: [66872, 57242, 3309], speed_kmh: 461, course_deg: 246.6}
  - {id: T281, position_m: [-69470, 101211, 10871], speed_kmh: 803, course_deg: 247.5}
  - {id: T282, position_m: [-97730, -77323, 5931], speed_kmh: 660, course_deg: 71.2}
  - {id: T283, position_m: [-49948, 108671, 3728], speed_kmh: 571, course_deg: 136.0}
  - {id: T284, position_m: [-68586, -28751, 11892], speed_kmh: 505, course_deg: 73.2}
  - {id: T285, position_m: [82215, 98825, 7432], speed_kmh: 659, course_deg: 79.9}
  - {id: T286, position_m: [-50397, 52465, 6771], speed_kmh: 394, course_deg: 350.1}
  - {id: T287, position_m: [-102583, 13981, 11594], speed_kmh: 596, course_deg: 311.5}
  - {id: T288, position_m: [50015, -90893, 2535], speed_kmh: 888, course_deg: 346.7}
  - {id: T289, position_m: [-88263, -57654, 2035], speed_kmh: 318, course_deg: 211.4}
  - {id: T290, position_m: [-19279, -108154, 11309], speed_kmh: 734, course_deg: 262.5}
  - {id: T291, position_m: [59409, -103069, 11921], speed_kmh: 883, course_deg: 109.6}
  - {id: T292, position_m: [9856, -272, 9445], speed_kmh: 383, course_deg: 71.1}
  - {id: T293, position_m: [82532, -51861, 6340], speed_kmh: 803, course_deg: 235.6}
  - {id: T294, position_m: [62660, -7991, 4099], speed_kmh: 821, course_deg: 43.6}
  - {id: T295, position_m: [-51557, 78378, 6505], speed_kmh: 397, course_deg: 134.5}
  - {id: T296, position_m: [86596, 67466, 10432], speed_kmh: 788, course_deg: 313.2}
  - {id: T297, position_m: [-56710, 101184, 3838], speed_kmh: 502, course_deg: 243.3}
  - {id: T298, position_m: [98122, 40184, 3976], speed_kmh: 417, course_deg: 38.5}
  - {id: T299, position_m: [-59097, 84180, 9519], speed_kmh: 415, course_deg: 223.5}
  - {id: T300, position_m: [-92321, -28766, 7391], speed_kmh: 525, course_deg: 111.9}
