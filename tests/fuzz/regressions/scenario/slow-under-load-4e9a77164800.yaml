# A triangle of radars and one at its centre (periods 3, 7.5, 11 and 5 s), 300 targets (40 close pairs), clutter 20 per scan.
name: association-dense-triangle
period_s: 4.0
duration_s: 480
seed: 101
radars:
  - id: R1
    position_m: [0, 90000, 0]
    sigma: {range_m: 50, azimuth_deg: 0.1, elevation_deg: 0.1}
    bias:  {range_m: 500, azimuth_deg: -1.4, elevation_deg: 0.5}
    max_range_m: 200000
    detection_probability: 0.8
    period_s: 3.0
    phase_s: 0.4
    clutter_per_scan: 20
  - id: R2
    position_m: [-78000, -45000, 0]
    sigma: {range_m: 50, azimuth_deg: 0.1, elevation_deg: 0.1}
    bias:  {range_m: -400, azimuth_deg: 0.9, elevation_deg: -0.5}
    max_range_m: 200000
    detection_probability: 0.8
    period_s: 7.5
    phase_s: 5.2
    clutter_per_scan: 20
  - id: R3
    position_m: [78000, -45000, 0]
    sigma: {range_m: 50, azimuth_deg: 0.1, elevation_deg: 0.1}
    bias:  {range_m: 150, azimuth_deg: 1.5, elevation_deg: 0.2}
    max_range_m: 200000
    detection_probability: 0.8
    period_s: 11.0
    phase_s: 2.9
    clutter_per_scan: 20
  - id: R4
    position_m: [0, 0, 0]
    sigma: {range_m: 50, azimuth_deg: 0.1, elevation_deg: 0.1}
    bias:  {range_m: -250, azimuth_deg: -0.7, elevation_deg: -0.3}
    max_range_m: 200000
    detection_probability: 0.8
    period_s: 5.0
    phase_s: 1.6
    clutter_per_scan: 20
targets:
  - {id: T1, position_m: [19477, -73259, 11653], speed_kmh: 854, course_deg: 168.2}
  - {id: T2, position_m: [17848, -73600, 11653], speed_kmh: 854, course_deg: 168.2}
  - {id: T3, position_m: [-68514, -66793, 4885], speed_kmh: 715, course_deg: 76.5}
  - {id: T4, position_m: [-68053, -68709, 4885], speed_kmh: 715, course_deg: 76.5}
  - {id: T5, position_m: [-103115, -73611, 2889], speed_kmh: 762, course_deg: 131.9}
  - {id: T6, position_m: [-104098, -74706, 2889], speed_kmh: 762, course_deg: 131.9}
  - {id: T7, position_m: [-41753, 32982, 6039], speed_kmh: 425, course_deg: 154.9}
  - {id: T8, position_m: [-42934, 32428, 6039], speed_kmh: 425, course_deg: 154.9}
  - {id: T9, position_m: [1, -32950, 8524], speed_kmh: 585, course_deg: 179.4}
  - {id: T19, position_m: [-45289, 88798, 8911], speed_kmh: 710, course_deg: 2.1}
  - {id: T20, position_m: [-44206, 88757, 8911], speed_kmh: 710, course_deg: 2.1}
  - {id: T21, position_m: [-112322, -37016, 11461], speed_kmh: 825, course_deg: 301.9}
  - {id: T22, position_m: [-111731, -36066, 11461], speed_kmh: 825, course_deg: 301.9}
  - {id: T23, position_m: [49374, 65875, 10093], speed_kmh: 775, course_deg: 50.5}
  - {id: T24, position_m: [50123, 64965, 10093], speed_kmh: 775, course_deg: 50.5}
  - {id: T25, position_m: [70214, 57172, 10924], speed_kmh: 568, course_deg: 320.2}
  - {id: T26, position_m: [71090, 57901, 10924], speed_kmh: 568, course_deg: 320.2}
  - {id: T27, position_m: [109710, 92274, 5376], speed_kmh: 341, course_deg: 197.5}
  - {id: T28, position_m: [108098, 92781, 5376], speed_kmh: 341, course_deg: 197.5}
  - {id: T29, position_m: [-35910, -106202, 4787], speed_kmh: 795, course_deg: 32.6}
  - {id: T30, position_m: [-34279, -107246, 4787], speed_kmh: 795, course_deg: 32.6}
  - {id: T31, position_m: [-59996, -70935, 3122], speed_kmh: 889, course_deg: 324.4}
  - {id: T32, position_m: [-58923, -70167, 3122], speed_kmh: 889, course_deg: 324.4}
  - {id: T33, position_m: [-97050, 36794, 10876], speed_kmh: 307, course_deg: 227.9}
  - {id: T34, position_m: [-98295, 38172, 10876], speed_kmh: 307, course_deg: 227.9}
  - {id: T35, position_m: [-9883, 16650, 10043], speed_kmh: 443, course_deg: 98.4}
  - {id: T36, position_m: [-10125, 15007, 10043], speed_kmh: 443, course_deg: 98.4}
  - {id: T37, position_m: [12561, 8483, 5344], speed_kmh: 862, course_deg: 103.7}
  - {id: T38, position_m: [12162, 6852, 5344], speed_kmh: 862, course_deg: 103.7}
  - {id: T39, position_m: [94598, -23809, 2543], speed_kmh: 432, course_deg: 23.9}
  - {id: T40, position_m: [95648, -24273, 2543], speed_kmh: 432, course_deg: 23.9}
  - {id: T41, position_m: [-91093, -37800, 5699], speed_kmh: 568, course_deg: 239.4}
  - {id: T42, position_m: [-91946, -36357, 5699], speed_kmh: 568, course_deg: 239.4}
  - {id: T43, position_m: [44938, -32556, 8629], speed_kmh: 630, course_deg: 45.9}
  - {id: T44, position_m: [46014, -33666, 8629], speed_kmh: 630, course_deg: 45.9}
  - {id: T45, position_m: [-43596, 42217, 9348], speed_kmh: 444, course_deg: 156.6}
  - {id: T46, position_m: [-44932, 41640, 9348], speed_kmh: 444, course_deg: 156.6}
  - {id: T47, position_m: [-48746, -110279, 2496], speed_kmh: 896, course_deg: 266.4}
  - {id: T48, position_m: [-48836, -108843, 2496], speed_kmh: 896, course_deg: 266.4}
  - {id: T49, position_m: [40000, -55443, 9104], speed_kmh: 870, course_deg: 278.4}
  - {id: T50, position_m: [40212, -53994, 9104], speed_kmh: 870, course_deg: 278.4}
  - {id: T51, position_m: [116055, 101303, 2582], speed_kmh: 547, course_deg: 162.7}
  - {id: T52, position_m: [114838, 100925, 2582], speed_kmh: 547, course_deg: 162.7}
  - {id: T53, position_m: [27949, -85572, 9471], speed_kmh: 815, course_deg: 22.2}
  - {id: T54, position_m: [29516, -86211, 9471], speed_kmh: 815, course_deg: 22.2}
  - {id: T55, position_m: [-56165, 33185, 8912], speed_kmh: 886, course_deg: 287.3}
  - {id: T56, position_m: [-55767, 34463, 8912], speed_kmh: 886, course_deg: 287.3}
  - {id: T57, position_m: [55208, -84767, 9136], speed_kmh: 550, course_deg: 95.5}
  - {id: T58, position_m: [55090, -86000, 9136], speed_kmh: 550, course_deg: 95.5}
  - {id: T59, position_m: [-67974, 71128, 2961], speed_kmh: 439, course_deg: 69.2}
  - {id: T60, position_m: [-67563, 70046, 2961], speed_kmh: 439, course_deg: 69.2}
  - {id: T61, position_m: [55200, 20960, 8648], speed_kmh: 840, course_deg: 161.5}
  - {id: T62, position_m: [54215, 20632, 8648], speed_kmh: 840, course_deg: 161.5}
  - {id: T63, position_m: [-74573, 3973, 9153], speed_kmh: 851, course_deg: 184.0}
  - {id: T64, position_m: [-75797, 4059, 9153], speed_kmh: 851, course_deg: 184.0}
  - {id: T65, position_m: [22240, 104337, 5330], speed_kmh: 859, course_deg: 325.4}
  - {id: T66, position_m: [23538, 105233, 5330], speed_kmh: 859, course_deg: 325.4}
  - {id: T67, position_m: [-4556, -89064, 3105], speed_kmh: 325, course_deg: 220.1}
  - {id: T68, position_m: [-5866, -87961, 3105], speed_kmh: 325, course_deg: 220.1}
  - {id: T69, position_m: [118410, 24597, 11938], speed_kmh: 542, course_deg: 48.2}
  - {id: T70, position_m: [119116, 23807, 11938], speed_kmh: 542, course_deg: 48.2}
  - {id: T71, position_m: [-50824, 7382, 11862], speed_kmh: 478, course_deg: 84.7}
  - {id: T72, position_m: [-50664, 5666, 11862], speed_kmh: 478, course_deg: 84.7}
  - {id: T73, position_m: [-26779, 14013, 3514], speed_kmh: 812, course_deg: 331.0}
  - {id: T74, position_m: [-25245, 14865, 3514], speed_kmh: 812, course_deg: 331.0}
  - {id: T75, position_m: [104568, -40191, 2324], speed_kmh: 483, course_deg: 323.2}
  - {id: T76, position_m: [105744, -39311, 2324], speed_kmh: 483, course_deg: 323.2}
  - {id: T77, position_m: [-71907, -83717, 3642], speed_kmh: 563, course_deg: 333.3}
  - {id: T78, position_m: [-70225, -82870, 3642], speed_kmh: 563, course_deg: 333.3}
  - {id: T79, position_m: [61860, 61468, 3909], speed_kmh: 767, course_deg: 80.6}
  - {id: T80, position_m: [62108, 59963, 3909], speed_kmh: 767, course_deg: 80.6}
  - {id: T81, position_m: [-111964, 94174, 328], speed_kmh: 618, course_deg: 211.5}
  - {id: T224, position_m: [-35699, 68664, 8264], speed_kmh: 633, course_deg: 238.5}
  - {id: T225, position_m: [-65133, -42952, 10754], speed_kmh: 716, course_deg: 167.4}
  - {id: T226, position_m: [119497, 106355, 9090], speed_kmh: 372, course_deg: 140.7}
  - {id: T227, position_m: [-25525, 14167, 4969], speed_kmh: 578, course_deg: 319.0}
  - {id: T228, position_m: [-93328, -99035, 7305], speed_kmh: 310, course_deg: 130.9}
  - {id: T229, position_m: [-60263, 65033, 3843], speed_kmh: 615, course_deg: 312.9}
  - {id: T230, position_m: [41983, -25960, 3889], speed_kmh: 867, course_deg: 276.6}
  - {id: T231, position_m: [45335, -58566, 4404], speed_kmh: 823, course_deg: 299.3}
  - {id: T232, position_m: [79743, -46986, 9156], speed_kmh: 789, course_deg: 322.6}
  - {id: T233, position_m: [51129, -104295, 2532], speed_kmh: 469, course_deg: 287.4}
  - {id: T234, position_m: [-39158, -108093, 6681], speed_kmh: 397, course_deg: 148.7}
  - {id: T235, position_m: [49651, 670, 7422], speed_kmh: 607, course_deg: 346.6}
  - {id: T236, position_m: [102755, 2599, 3184], speed_kmh: 718, course_deg: 52.2}
  - {id: T237, position_m: [-117710, -97399, 6397], speed_kmh: 814, course_deg: 179.3}
  - {id: T238, position_m: [67166, 7333, 9234], speed_kmh: 612, course_deg: 263.4}
  - {id: T239, position_m: [-34609, -55522, 9958], speed_kmh: 772, course_deg: 284.9}
  - {id: T240, position_m: [42081, 70416, 7749], speed_kmh: 698, course_deg: 249.2}
  - {id: T241, position_m: [-23843, -110882, 10678], speed_kmh: 830, course_deg: 116.7}
  - {id: T242, position_m: [-16414, -93114, 11335], speed_kmh: 346, course_deg: 155.8}
  - {id: T243, position_m: [-113840, 86645, 8974], speed_kmh: 762, course_deg: 207.6}
  - {id: T244, position_m: [44872, 97338, 2885], speed_kmh: 462, course_deg: 41.2}
  - {id: T245, position_m: [-6686, -102603, 8377], speed_kmh: 664, course_deg: 259.0}
  - {id: T246, position_m: [78670, -104203, 2394], speed_kmh: 567, course_deg: 187.2}
  - {id: T247, position_m: [50767, -39482, 11368], speed_kmh: 620, course_deg: 175.9}
  - {id: T248, position_m: [42529, 98624, 9387], speed_kmh: 834, course_deg: 65.8}
  - {id: T249, position_m: [-93976, -114345, 8001], speed_kmh: 736, course_deg: 70.2}
  - {id: T250, position_m: [24745, -70017, 7918], speed_kmh: 889, course_deg: 314.5}
  - {id: T251, position_m: [-53486, -105320, 4435], speed_kmh: 621, course_deg: 122.4}
  - {id: T252, position_m: [-12903, 3724, 11119], speed_kmh: 512, course_deg: 146.7}
  - {id: T253, position_m: [-42835, 12795, 3588], speed_kmh: 609, course_deg: 185.9}
  - {id: T254, position_m: [72099, 11775, 11207], speed_kmh: 502, course_deg: 171.3}
  - {id: T255, position_m: [-35670, -119319, 9236], speed_kmh: 720, course_deg: 347.0}
  - {id: T256, position_m: [-107538, 86159, 9716], speed_kmh: 839, course_deg: 51.8}
  - {id: T257, position_m: [-57052, 56494, 8759], speed_kmh: 360, course_deg: 13.4}
  - {id: T258, position_m: [112109, 52894, 5759], speed_kmh: 582, course_deg: 59.5}
  - {id: T259, position_m: [-50526, 110613, 2927], speed_kmh: 862, course_deg: 279.3}
  - {id: T260, position_m: [-31108, 62106, 7469], speed_kmh: 683, course_deg: 205.8}
  - {id: T261, position_m: [-19306, 107553, 9648], speed_kmh: 542, course_deg: 193.5}
  - {id: T262, position_m: [-52918, -88838, 4765], speed_kmh: 813, course_deg: 82.1}
  - {id: T263, position_m: [-55633, -110841, 11801], speed_kmh: 457, course_deg: 68.2}
  - {id: T264, position_m: [51137, -97724, 10038], speed_kmh: 731, course_deg: 14.0}
  - {id: T265, position_m: [69245, -68247, 2943], speed_kmh: 751, course_deg: 335.3}
  - {id: T266, position_m: [-33145, -50476, 7023], speed_kmh: 771, course_deg: 350.1}
  - {id: T267, position_m: [42996, -28063, 6674], speed_kmh: 821, course_deg: 96.9}
  - {id: T268, position_m: [-29721, -74566, 11838], speed_kmh: 773, course_deg: 85.9}
  - {id: T269, position_m: [66539, 107264, 5045], speed_kmh: 498, course_deg: 101.3}
  - {id: T270, position_m: [84408, -11669, 10540], speed_kmh: 535, course_deg: 269.7}
  - {id: T271, position_m: [109005, -3543, 3816], speed_kmh: 829, course_deg: 346.4}
  - {id: T272, position_m: [-22633, 91554, 11946], speed_kmh: 880, course_deg: 320.4}
  - {id: T273, position_m: [-10855, -41782, 4339], speed_kmh: 453, course_deg: 99.0}
  - {id: T274, position_m: [-81353, -119715, 51699999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999999995], speed_kmh: 370, course_deg: 271.1}
  - {id: T275, position_m: [-22430, 115956, 8844], speed_kmh: 447, course_deg: 248.1}
  - {id: T276, position_m: [24033, 113267, 9114], speed_kmh: 463, course_deg: 63.4}
  - {id: T277, position_m: [-18829, -41593, 4270], speed_kmh: 777, course_deg: 108.8}
  - {id: T278, position_m: [4290, -32917, 8357], speed_kmh: 406, course_deg: 130.0}
  - {id: T279, position_m: [-53915, 19424, 7729], speed_kmh: 817, course_deg: 238.9}
  - {id:"azimuth_deg":  T280, position_m: [-119025, 60121, 10452], speed_kmh: 856, course_deg: 82.2}
  - {id: T281, position_m: [20325, -75698, 8247], speed_kmh: 737, course_deg: 311.5}
  - {id: T282, position_m: [5292, 15087, 4953], speed_kmh: 357, course_deg: 152.6}
  - {id: T283, position_m: [-76480, 44708, 4374], speed_kmh: 529, course_deg: 4.5}
  - {id: T284, position_m: [-45947, 82969, 3151], speed_kmh: 603, course_deg: 266.5}
  - {id: T285, position_m: [106291, 34662, 2472], speed_kmh: 754, course_deg: 306.5}
  - {id: T286, position_m: [82500, 69418, 9170], speed_kmh: 751, course_deg: 156.2}
  - {id: T287, position_m: [-106174, -67965, 6700], speed_kmh: 603, course_deg: 358.1}
  - {id: T288, position_m: [-32275, -15589, 9596], speed_kmh: 475, course_deg: 136.1}
  - {id: T289, position_m: [-77778, -2952, 3464], speed_kmh: 668, course_deg: 161.3}
  - {id: T290, position_m: [-74078, -56868, 7896], speed_kmh: 493, course_deg: 351.4}
  - {id: T291, position_m: [112148, -25965, 8917], speed_kmh: 449, course_deg: 62.4}
  - {id: T292, position_m: [67760, 104263, 4430], speed_kmh: 483, course_deg: 226.0}
  - {id: T293, position_m: [-83556, -70208, 6912], speed_kmh: 562, course_deg: 97.7}
  - {id: T294, position_m: [-1836, -53080, 6053], speed_kmh: 770, course_deg: 211.9}
  - {id: T295, position_m: [-14636, -10382, 11668], speed_kmh: 881, course_deg: 315.4}
  - {id: T296, position_m: [61015, -16660, 7194], speed_kmh: 377, course_deg: 342.7}
  - {id: T297, position_m: [-77841, -102493, 8250], speed_kmh: 364, course_deg: 268.0}
  - {id: T298, position_m: [-46864, 57254, 7492], speed_kmh: 380, course_deg: 185.9}
  - {id: T299, position_m: [39978, -119460, 3325], speed_kmh: 524, course_deg: 213.0}
  - {id: T300, position_m: [-22324, -22947, 8663], speed_kmh: 445, course_deg: 106.9}
