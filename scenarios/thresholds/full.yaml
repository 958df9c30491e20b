# Derived by `stereonav run full --seeds 3 --derive-thresholds` on 2026-12-17: per job (its key without the seed)
# and metric, a bound 3 std beyond the mean over the seeds in the worse direction (rates: the worst seen).
# See sim/harness/thresholds.py.
format: 1
suite: full
k: 3.0
seeds: 3
jobs:
  box-0.5m-v2/v0/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 2.1227922061357853, mean: 2.123, std: 0.0, worst: 2.123, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 2.08361586110921, mean: 2.084, std: 0.0, worst: 2.084, n: 3}
  box-0.5m-v2/v0/stereo:
    bad0.5_pct: {max: 11.0260378278122, mean: 10.94, std: 0.02889, worst: 10.97, n: 3}
    bad1_pct: {max: 10.987579672686833, mean: 10.91, std: 0.02638, worst: 10.94, n: 3}
    bad2_pct: {max: 10.90703663728716, mean: 10.83, std: 0.02466, worst: 10.86, n: 3}
    bad2_pct[0.3-1m]: {max: 10.020978297530913, mean: 9.946, std: 0.02505, worst: 9.974, n: 3}
    bad2_pct[1-2m]: {max: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    bad2_pct[2-3m]: {max: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    bad2_pct[3-4.5m]: {max: 100.06214680720832, mean: 99.99, std: 0.02565, worst: 100.0, n: 3}
    bad3_pct: {max: 10.891575488727392, mean: 10.83, std: 0.02186, worst: 10.85, n: 3}
    d1_pct: {max: 10.891665483099134, mean: 10.82, std: 0.02223, worst: 10.85, n: 3}
    density_pct: {min: 89.25609267967793, mean: 89.39, std: 0.0437, worst: 89.35, n: 3}
    density_pct[0.3-1m]: {min: 90.12026907499542, mean: 90.22, std: 0.03386, worst: 90.19, n: 3}
    density_pct[1-2m]: {min: 8.650253243508422, mean: 10.38, std: 0.5769, worst: 9.749, n: 3}
    density_pct[2-3m]: {min: 0.9339682653304564, mean: 9.433, std: 2.833, worst: 6.46, n: 3}
    density_pct[3-4.5m]: {min: -3.2200672601532236, mean: 3.268, std: 2.163, worst: 1.481, n: 3}
    depth_abs_bias_pct: {max: 0.005519236870522004, mean: 0.003514, std: 0.0006685, worst: 0.003949, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.005523848942534616, mean: 0.00351, std: 0.0006713, worst: 0.003948,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 10467.465008409214, mean: 5180.0, std: 1762.0, worst: 7213.0, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 1832.5874613098822, mean: 685.5, std: 382.4, worst: 1096.0, n: 3}
    depth_absrel: {max: 0.17500225159023824, mean: 0.04203, std: 0.04433, worst: 0.093, n: 3}
    depth_absrel[0.3-1m]: {max: 0.1736015984315983, mean: 0.04038, std: 0.04441, worst: 0.09157, n: 3}
    depth_absrel[1-2m]: {max: 389.44461915590136, mean: 107.6, std: 93.94, worst: 214.1, n: 3}
    depth_absrel[3-4.5m]: {max: 17.56430951338136, mean: 10.19, std: 2.457, worst: 12.34, n: 3}
    depth_delta1.25_pct: {min: 89.10597610054596, mean: 89.18, std: 0.02327, worst: 89.15, n: 3}
    depth_rmse_m: {max: 36.07424806432694, mean: 6.735, std: 9.78, worst: 18.0, n: 3}
    epe_px: {max: 0.21616878630596026, mean: 0.1503, std: 0.02195, worst: 0.1747, n: 3}
    epe_px[0.3-1m]: {max: 0.20338091335871206, mean: 0.1397, std: 0.02123, worst: 0.1629, n: 3}
    epe_px[1-2m]: {max: 29.6840251190509, mean: 25.24, std: 1.481, worst: 26.63, n: 3}
    epe_px[2-3m]: {max: 14.83142451084124, mean: 13.87, std: 0.3221, worst: 14.23, n: 3}
    epe_px[3-4.5m]: {max: 8.904637744436883, mean: 7.804, std: 0.3669, worst: 8.226, n: 3}
    occ_iou: {min: 0.36794873552214036, mean: 0.4321, std: 0.02138, worst: 0.4074, n: 3}
    occ_precision: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    occ_recall: {min: 0.8518518518518513, mean: 0.8519, std: 1.36e-16, worst: 0.8519, n: 3}
  box-0.5m-v2/v1/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 2.3357987624268186, mean: 2.08, std: 0.08537, worst: 2.135, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 2.2937944951879348, mean: 2.033, std: 0.08704, worst: 2.084, n: 3}
  box-0.5m-v2/v1/stereo:
    bad0.5_pct: {max: 15.053010643100505, mean: 12.8, std: 0.7504, worst: 13.4, n: 3}
    bad1_pct: {max: 14.493339682678869, mean: 12.43, std: 0.6871, worst: 13.03, n: 3}
    bad2_pct: {max: 14.328777626498649, mean: 12.34, std: 0.6622, worst: 12.93, n: 3}
    bad2_pct[0.3-1m]: {max: 15.83263846132529, mean: 12.64, std: 1.064, worst: 13.61, n: 3}
    bad2_pct[1-2m]: {max: 39.07193619799292, mean: 12.44, std: 8.876, worst: 18.64, n: 3}
    bad2_pct[2-3m]: {max: 134.35451128307812, mean: 40.18, std: 31.39, worst: 62.84, n: 3}
    bad2_pct[3-4.5m]: {max: 31.789849638745395, mean: 16.18, std: 5.204, worst: 22.14, n: 3}
    bad3_pct: {max: 14.32116715876207, mean: 12.33, std: 0.6632, worst: 12.92, n: 3}
    d1_pct: {max: 14.320757529408827, mean: 12.33, std: 0.6631, worst: 12.92, n: 3}
    density_pct: {min: 86.53110028742498, mean: 88.27, std: 0.5784, worst: 87.79, n: 3}
    density_pct[0.3-1m]: {min: 84.74947219145821, mean: 87.77, std: 1.008, worst: 86.82, n: 3}
    density_pct[1-2m]: {min: 88.40608565019907, mean: 96.18, std: 2.591, worst: 93.92, n: 3}
    density_pct[2-3m]: {min: 55.9541259049287, mean: 86.98, std: 10.34, worst: 77.16, n: 3}
    density_pct[3-4.5m]: {min: 84.88031476669757, mean: 91.26, std: 2.128, worst: 88.82, n: 3}
    depth_abs_bias_pct: {max: 0.0020220423704699264, mean: 0.001674, std: 0.000116, worst: 0.001786, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.0022850968570315286, mean: 0.001537, std: 0.0002493, worst: 0.001805,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.6063971267087978, mean: 0.1452, std: 0.1537, worst: 0.3088, n: 3}
    depth_abs_bias_pct[2-3m]: {max: 2.3622603639814628, mean: 0.6289, std: 0.5778, worst: 1.155, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.574754874191854, mean: 0.1663, std: 0.1362, worst: 0.248, n: 3}
    depth_absrel: {max: 0.1461847404872308, mean: 0.1083, std: 0.01263, worst: 0.1228, n: 3}
    depth_absrel[0.3-1m]: {max: 0.1472612251793909, mean: 0.1122, std: 0.0117, worst: 0.1228, n: 3}
    depth_absrel[1-2m]: {max: 0.17951852753421582, mean: 0.05755, std: 0.04066, worst: 0.08883, n: 3}
    depth_absrel[2-3m]: {max: 0.7590110928320453, mean: 0.227, std: 0.1774, worst: 0.3531, n: 3}
    depth_absrel[3-4.5m]: {max: 0.2262601305598037, mean: 0.0766, std: 0.04989, worst: 0.1297, n: 3}
    depth_delta1.25_pct: {min: 85.72838238647567, mean: 87.67, std: 0.6487, worst: 87.1, n: 3}
    depth_rmse_m: {max: 11.433908773189936, mean: 6.072, std: 1.787, worst: 8.112, n: 3}
    epe_px: {max: 0.6832322012199812, mean: 0.4298, std: 0.08449, worst: 0.5073, n: 3}
    epe_px[0.3-1m]: {max: 0.5757143076882598, mean: 0.3375, std: 0.0794, worst: 0.4035, n: 3}
    epe_px[1-2m]: {max: 12.171862849741686, mean: 3.656, std: 2.839, worst: 6.32, n: 3}
    epe_px[2-3m]: {max: 24.489972319192372, mean: 7.598, std: 5.631, worst: 12.12, n: 3}
    epe_px[3-4.5m]: {max: 12.172864395179841, mean: 3.304, std: 2.956, worst: 6.654, n: 3}
    occ_iou: {min: 0.31268771408474694, mean: 0.4519, std: 0.0464, worst: 0.4074, n: 3}
    occ_precision: {min: 0.7487243290553458, mean: 0.9318, std: 0.06102, worst: 0.8824, n: 3}
    occ_recall: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
  box-0.5m-v2/v2/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 2.224707263284605, mean: 2.174, std: 0.01691, worst: 2.194, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 2.171709052235409, mean: 2.118, std: 0.01777, worst: 2.138, n: 3}
  box-0.5m-v2/v2/stereo:
    bad0.5_pct: {max: 12.094079736540873, mean: 11.17, std: 0.3075, worst: 11.39, n: 3}
    bad1_pct: {max: 11.10693840890846, mean: 10.87, std: 0.07888, worst: 10.92, n: 3}
    bad2_pct: {max: 11.021273651544112, mean: 10.81, std: 0.06897, worst: 10.87, n: 3}
    bad2_pct[0.3-1m]: {max: 14.481660389668672, mean: 10.36, std: 1.373, worst: 11.18, n: 3}
    bad2_pct[1-2m]: {max: 199.87624667901127, mean: 37.51, std: 54.12, worst: 100.0, n: 3}
    bad2_pct[2-3m]: {max: 196.85939683163036, mean: 39.43, std: 52.48, worst: 100.0, n: 3}
    bad2_pct[3-4.5m]: {max: 196.36972005095316, mean: 39.71, std: 52.22, worst: 100.0, n: 3}
    bad3_pct: {max: 11.027925892027088, mean: 10.81, std: 0.07241, worst: 10.87, n: 3}
    d1_pct: {max: 11.028735557206442, mean: 10.81, std: 0.07276, worst: 10.87, n: 3}
    density_pct: {min: 89.2678896734564, mean: 89.69, std: 0.1414, worst: 89.59, n: 3}
    density_pct[0.3-1m]: {min: 86.2887267695998, mean: 89.98, std: 1.23, worst: 89.16, n: 3}
    density_pct[1-2m]: {min: -88.33541764427234, mean: 68.38, std: 52.24, worst: 8.062, n: 3}
    density_pct[2-3m]: {min: -80.4167579924072, mean: 67.8, std: 49.41, worst: 10.76, n: 3}
    density_pct[3-4.5m]: {min: -64.37479910900556, mean: 67.49, std: 43.96, worst: 16.76, n: 3}
    depth_abs_bias_pct: {max: 0.0031956141801172608, mean: 0.0007801, std: 0.0008052, worst: 0.001649,
      n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.002793195732894619, mean: 0.0007334, std: 0.0006866, worst: 0.001402,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 7089.299160629534, mean: 1144.0, std: 1982.0, worst: 3432.0, n: 3}
    depth_abs_bias_pct[2-3m]: {max: 5537.823249925458, mean: 893.8, std: 1548.0, worst: 2681.0, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 615.4692636511776, mean: 99.45, std: 172.0, worst: 298.1, n: 3}
    depth_absrel: {max: 0.21428410023576236, mean: 0.09454, std: 0.03992, worst: 0.1356, n: 3}
    depth_absrel[0.3-1m]: {max: 0.23337973613066504, mean: 0.09568, std: 0.0459, worst: 0.1417, n: 3}
    depth_absrel[1-2m]: {max: 153.09521028232564, mean: 24.74, std: 42.79, worst: 74.14, n: 3}
    depth_absrel[2-3m]: {max: 54.80889679379385, mean: 8.884, std: 15.31, worst: 26.56, n: 3}
    depth_absrel[3-4.5m]: {max: 19.017546268399364, mean: 3.105, std: 5.304, worst: 9.23, n: 3}
    depth_delta1.25_pct: {min: 89.06706966049798, mean: 89.22, std: 0.05029, worst: 89.17, n: 3}
    depth_rmse_m: {max: 35.81325821540513, mean: 13.3, std: 7.506, worst: 17.81, n: 3}
    epe_px: {max: 0.6440750603699441, mean: 0.2754, std: 0.1229, worst: 0.3872, n: 3}
    epe_px[0.3-1m]: {max: 0.421220852136709, mean: 0.1988, std: 0.07413, worst: 0.26, n: 3}
    epe_px[1-2m]: {max: 48.497054506004375, mean: 9.805, std: 12.9, worst: 24.69, n: 3}
    epe_px[2-3m]: {max: 25.446240688252036, mean: 6.56, std: 6.296, worst: 13.72, n: 3}
    epe_px[3-4.5m]: {max: 13.312820881237338, mean: 3.543, std: 3.257, worst: 7.296, n: 3}
    occ_iou: {min: 0.3580846406737699, mean: 0.4834, std: 0.04176, worst: 0.4545, n: 3}
    occ_precision: {min: 0.7869198354491154, mean: 0.9176, std: 0.04355, worst: 0.8696, n: 3}
    occ_recall: {min: 0.7350021766555869, mean: 0.9249, std: 0.06331, worst: 0.8519, n: 3}
  box-1m-v2/v0/episode-oracle:
    collision_moving_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_static_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    distance_to_goal_m: {max: 0.22826335550526622, mean: 0.2283, std: 0.0, worst: 0.2283, n: 3}
    evasions: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_calibration_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_perception_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_planning_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    left_world_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    min_clearance_m: {min: 0.1286299943053119, mean: 0.1286, std: 0.0, worst: 0.1286, n: 3}
    path_length_m: {max: 2.5086963310027954, mean: 2.509, std: 0.0, worst: 2.509, n: 3}
    provisional_steps: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    recoveries: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    reward_total: {min: 11.411736644494725, mean: 11.41, std: 2.176e-15, worst: 11.41, n: 3}
    safety_stops: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    spl: {min: 0.8950463043466536, mean: 0.895, std: 1.36e-16, worst: 0.895, n: 3}
    stopped_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    success_rate: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    time_to_goal_s: {max: 5.3999999999998485, mean: 5.4, std: 0.0, worst: 5.4, n: 3}
    timeout_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
  box-1m-v2/v0/episode-stereo:
    bad2_pct_mean: {max: 5.9638813910363995, mean: 5.778, std: 0.06197, worst: 5.848, n: 3}
    collision_moving_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_static_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    density_pct_mean: {min: 94.58848213444077, mean: 94.77, std: 0.0619, worst: 94.7, n: 3}
    distance_to_goal_m: {max: 0.21332570355633343, mean: 0.2133, std: 0.0, worst: 0.2133, n: 3}
    epe_px_mean: {max: 0.19797095168873488, mean: 0.1901, std: 0.002634, worst: 0.1929, n: 3}
    evasions: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_calibration_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_perception_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_planning_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    left_world_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    min_clearance_m: {min: 0.11765632285405443, mean: 0.1177, std: 0.0, worst: 0.1177, n: 3}
    occ_iou_mean: {min: 0.4425423227999981, mean: 0.4473, std: 0.00159, worst: 0.4462, n: 3}
    occ_precision_final: {min: 0.982169681989903, mean: 0.9857, std: 0.001193, worst: 0.9844, n: 3}
    occ_precision_mean: {min: 0.9829934232650456, mean: 0.9916, std: 0.002883, worst: 0.9893, n: 3}
    occ_recall_final: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    occ_recall_mean: {min: 0.95908515424337, mean: 0.9659, std: 0.002286, worst: 0.9633, n: 3}
    path_length_m: {max: 2.476740787191885, mean: 2.477, std: 0.0, worst: 2.477, n: 3}
    provisional_steps: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    recoveries: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    reward_total: {min: 11.236674296443665, mean: 11.24, std: 0.0, worst: 11.24, n: 3}
    safety_stops: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    spl: {min: 0.906594420943777, mean: 0.9066, std: 1.36e-16, worst: 0.9066, n: 3}
    spl_vs_oracle: {min: 1.012902256052052, mean: 1.013, std: 0.0, worst: 1.013, n: 3}
    stopped_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    success_rate: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    time_to_goal_s: {max: 7.299999999999639, mean: 7.3, std: 0.0, worst: 7.3, n: 3}
    timeout_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
  box-1m-v2/v0/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 2.564213562373095, mean: 2.564, std: 0.0, worst: 2.564, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 2.46684896504512, mean: 2.467, std: 0.0, worst: 2.467, n: 3}
  box-1m-v2/v0/stereo:
    bad0.5_pct: {max: 7.495246936985444, mean: 7.222, std: 0.09092, worst: 7.327, n: 3}
    bad1_pct: {max: 6.923848247545079, mean: 6.591, std: 0.1109, worst: 6.719, n: 3}
    bad2_pct: {max: 6.768569185245395, mean: 6.434, std: 0.1115, worst: 6.563, n: 3}
    bad2_pct[0.3-1m]: {max: 2.8661266275156687, mean: 2.802, std: 0.02125, worst: 2.824, n: 3}
    bad2_pct[1-2m]: {max: 14.656752681041906, mean: 14.06, std: 0.1997, worst: 14.19, n: 3}
    bad2_pct[2-3m]: {max: 18.187368665426003, mean: 17.08, std: 0.3678, worst: 17.31, n: 3}
    bad2_pct[3-4.5m]: {max: 39.50163579826535, mean: 34.7, std: 1.601, worst: 36.49, n: 3}
    bad3_pct: {max: 6.740439460037832, mean: 6.406, std: 0.1115, worst: 6.535, n: 3}
    d1_pct: {max: 6.740439460037832, mean: 6.406, std: 0.1115, worst: 6.535, n: 3}
    density_pct: {min: 94.36661422948772, mean: 94.53, std: 0.05388, worst: 94.47, n: 3}
    density_pct[0.3-1m]: {min: 97.27728075945737, mean: 97.37, std: 0.03154, worst: 97.34, n: 3}
    density_pct[1-2m]: {min: 88.94453627269183, mean: 89.0, std: 0.01751, worst: 88.99, n: 3}
    density_pct[2-3m]: {min: 86.21474163567653, mean: 87.45, std: 0.4112, worst: 86.97, n: 3}
    density_pct[3-4.5m]: {min: 72.18840808276872, mean: 72.59, std: 0.1352, worst: 72.48, n: 3}
    depth_abs_bias_pct: {max: 0.011405126740989957, mean: 0.00701, std: 0.001465, worst: 0.008667, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.009493944015917482, mean: 0.005528, std: 0.001322, worst: 0.007052,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.02918288157636863, mean: 0.00955, std: 0.006544, worst: 0.01686,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.16333034202807345, mean: 0.1163, std: 0.01569, worst: 0.1314, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.36176350861496714, mean: 0.1101, std: 0.0839, worst: 0.184, n: 3}
    depth_absrel: {max: 0.14388031964886147, mean: 0.04708, std: 0.03227, worst: 0.08351, n: 3}
    depth_absrel[0.3-1m]: {max: 0.1643596709481157, mean: 0.03368, std: 0.04356, worst: 0.08363, n: 3}
    depth_absrel[1-2m]: {max: 0.15517004104572774, mean: 0.08542, std: 0.02325, worst: 0.1083, n: 3}
    depth_absrel[2-3m]: {max: 0.19011484648347102, mean: 0.08484, std: 0.03509, worst: 0.1224, n: 3}
    depth_absrel[3-4.5m]: {max: 0.9159790786691739, mean: 0.4036, std: 0.1708, worst: 0.5047, n: 3}
    depth_delta1.25_pct: {min: 93.2872593359707, mean: 93.61, std: 0.1081, worst: 93.49, n: 3}
    depth_rmse_m: {max: 38.28095123583192, mean: 11.92, std: 8.786, worst: 20.46, n: 3}
    epe_px: {max: 0.2858374351047031, mean: 0.2649, std: 0.006966, worst: 0.2692, n: 3}
    epe_px[0.3-1m]: {max: 0.12149741405591122, mean: 0.1109, std: 0.003547, worst: 0.1135, n: 3}
    epe_px[1-2m]: {max: 0.7120761735072951, mean: 0.6294, std: 0.02757, worst: 0.6519, n: 3}
    epe_px[2-3m]: {max: 1.1374093067823972, mean: 0.9748, std: 0.05421, worst: 1.033, n: 3}
    epe_px[3-4.5m]: {max: 1.763869777852857, mean: 1.279, std: 0.1616, worst: 1.459, n: 3}
    occ_iou: {min: 0.3658536585365852, mean: 0.3659, std: 6.799e-17, worst: 0.3659, n: 3}
    occ_precision: {min: 0.9230769230769226, mean: 0.9231, std: 1.36e-16, worst: 0.9231, n: 3}
    occ_recall: {min: 0.9666666666666667, mean: 0.9667, std: 0.0, worst: 0.9667, n: 3}
  box-1m-v2/v1/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 2.740222943972527, mean: 2.55, std: 0.06327, worst: 2.606, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 2.624294115941024, mean: 2.434, std: 0.06344, worst: 2.474, n: 3}
  box-1m-v2/v1/stereo:
    bad0.5_pct: {max: 8.21789706132856, mean: 7.288, std: 0.3099, worst: 7.532, n: 3}
    bad1_pct: {max: 7.686399644421628, mean: 6.734, std: 0.3176, worst: 6.959, n: 3}
    bad2_pct: {max: 7.579188821576196, mean: 6.605, std: 0.3249, worst: 6.831, n: 3}
    bad2_pct[0.3-1m]: {max: 4.525164882520183, mean: 3.336, std: 0.3963, worst: 3.793, n: 3}
    bad2_pct[1-2m]: {max: 12.419442098675717, mean: 6.92, std: 1.833, worst: 8.505, n: 3}
    bad2_pct[2-3m]: {max: 22.884091764623868, mean: 18.29, std: 1.532, worst: 19.52, n: 3}
    bad2_pct[3-4.5m]: {max: 45.334084677389086, mean: 35.08, std: 3.419, worst: 37.46, n: 3}
    bad3_pct: {max: 7.5496383680899015, mean: 6.579, std: 0.3235, worst: 6.804, n: 3}
    d1_pct: {max: 7.5496383680899015, mean: 6.579, std: 0.3235, worst: 6.804, n: 3}
    density_pct: {min: 93.59018569982891, mean: 94.47, std: 0.2938, worst: 94.24, n: 3}
    density_pct[0.3-1m]: {min: 95.77733183563325, mean: 96.9, std: 0.3745, worst: 96.47, n: 3}
    density_pct[1-2m]: {min: 90.53578910561787, mean: 94.67, std: 1.379, worst: 93.42, n: 3}
    density_pct[2-3m]: {min: 83.41790365349588, mean: 86.95, std: 1.176, worst: 86.26, n: 3}
    density_pct[3-4.5m]: {min: 65.34755350181592, mean: 73.27, std: 2.64, worst: 71.65, n: 3}
    depth_abs_bias_pct: {max: 0.00576164015351488, mean: 0.003335, std: 0.0008088, worst: 0.004262, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.005918349872710167, mean: 0.001302, std: 0.001539, worst: 0.003078,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.012820914310118935, mean: 0.00982, std: 0.001, worst: 0.01081, n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.228450089717361, mean: 0.05966, std: 0.05626, worst: 0.122, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.621749691102043, mean: 0.1592, std: 0.1542, worst: 0.3277, n: 3}
    depth_absrel: {max: 0.47280488683544336, mean: 0.1618, std: 0.1037, worst: 0.2667, n: 3}
    depth_absrel[0.3-1m]: {max: 0.58454276259045, mean: 0.1688, std: 0.1386, worst: 0.3028, n: 3}
    depth_absrel[1-2m]: {max: 0.29727124649135983, mean: 0.1007, std: 0.06551, worst: 0.1747, n: 3}
    depth_absrel[2-3m]: {max: 0.8647540567811913, mean: 0.3021, std: 0.1875, worst: 0.4399, n: 3}
    depth_absrel[3-4.5m]: {max: 2.2643904175222582, mean: 0.8632, std: 0.4671, worst: 1.326, n: 3}
    depth_delta1.25_pct: {min: 92.4612198795774, mean: 93.44, std: 0.3254, worst: 93.21, n: 3}
    depth_rmse_m: {max: 161.2835851912633, mean: 57.73, std: 34.52, worst: 82.33, n: 3}
    epe_px: {max: 0.31333354907885325, mean: 0.2926, std: 0.006895, worst: 0.2996, n: 3}
    epe_px[0.3-1m]: {max: 0.18035397504960538, mean: 0.1453, std: 0.01169, worst: 0.1584, n: 3}
    epe_px[1-2m]: {max: 0.5969518400008531, mean: 0.3235, std: 0.09116, worst: 0.3904, n: 3}
    epe_px[2-3m]: {max: 1.447077023104717, mean: 1.137, std: 0.1033, worst: 1.232, n: 3}
    epe_px[3-4.5m]: {max: 1.7437430486272674, mean: 1.421, std: 0.1074, worst: 1.536, n: 3}
    occ_iou: {min: 0.3702654530788773, mean: 0.4593, std: 0.02968, worst: 0.4286, n: 3}
    occ_precision: {min: 0.8286630375546041, mean: 0.9524, std: 0.04124, worst: 0.9286, n: 3}
    occ_recall: {min: 0.7569148540492907, mean: 0.9388, std: 0.06062, worst: 0.8788, n: 3}
  box-1m-v2/v2/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 2.6056349186104053, mean: 2.606, std: 4.441e-16, worst: 2.606, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 2.5448079216043307, mean: 2.494, std: 0.01702, worst: 2.513, n: 3}
  box-1m-v2/v2/stereo:
    bad0.5_pct: {max: 9.267674081342447, mean: 7.766, std: 0.5005, worst: 8.343, n: 3}
    bad1_pct: {max: 8.258863859810111, mean: 6.871, std: 0.4625, worst: 7.367, n: 3}
    bad2_pct: {max: 7.498012913195786, mean: 6.571, std: 0.309, worst: 6.821, n: 3}
    bad2_pct[0.3-1m]: {max: 5.093348615688997, mean: 3.804, std: 0.4297, worst: 4.146, n: 3}
    bad2_pct[1-2m]: {max: 9.926531929126373, mean: 5.524, std: 1.468, worst: 6.747, n: 3}
    bad2_pct[2-3m]: {max: 19.86184503740485, mean: 16.28, std: 1.192, worst: 17.66, n: 3}
    bad2_pct[3-4.5m]: {max: 41.76182067108288, mean: 34.95, std: 2.271, worst: 37.12, n: 3}
    bad3_pct: {max: 7.264392745196749, mean: 6.49, std: 0.2582, worst: 6.648, n: 3}
    d1_pct: {max: 7.264392745196749, mean: 6.49, std: 0.2582, worst: 6.648, n: 3}
    density_pct: {min: 93.86549771698262, mean: 94.6, std: 0.2432, worst: 94.38, n: 3}
    density_pct[0.3-1m]: {min: 95.45386881236419, mean: 96.51, std: 0.3533, worst: 96.3, n: 3}
    density_pct[1-2m]: {min: 92.59886851606643, mean: 95.89, std: 1.097, worst: 94.73, n: 3}
    density_pct[2-3m]: {min: 85.11448292548938, mean: 88.97, std: 1.285, worst: 87.49, n: 3}
    density_pct[3-4.5m]: {min: 68.56254994928409, mean: 73.48, std: 1.639, worst: 71.6, n: 3}
    depth_abs_bias_pct: {max: 0.006881274916766543, mean: 0.001861, std: 0.001673, worst: 0.003606, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.009926261462575895, mean: 0.002558, std: 0.002456, worst: 0.005354,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.009909581400251891, mean: 0.002374, std: 0.002512, worst: 0.005232,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.06083089400023086, mean: 0.03002, std: 0.01027, worst: 0.03785,
      n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.5365182436440008, mean: 0.1543, std: 0.1274, worst: 0.3014, n: 3}
    depth_absrel: {max: 0.14773503430245838, mean: 0.0641, std: 0.02788, worst: 0.09419, n: 3}
    depth_absrel[0.3-1m]: {max: 0.06424396910732133, mean: 0.03272, std: 0.01051, worst: 0.04114, n: 3}
    depth_absrel[1-2m]: {max: 0.4550272571190181, mean: 0.1081, std: 0.1156, worst: 0.2398, n: 3}
    depth_absrel[2-3m]: {max: 0.27097490072073094, mean: 0.1218, std: 0.04974, worst: 0.1718, n: 3}
    depth_absrel[3-4.5m]: {max: 0.9796375587261628, mean: 0.6676, std: 0.104, worst: 0.7809, n: 3}
    depth_delta1.25_pct: {min: 92.88058376969566, mean: 93.58, std: 0.2343, worst: 93.37, n: 3}
    depth_rmse_m: {max: 56.288252458223496, mean: 16.5, std: 13.26, worst: 31.63, n: 3}
    epe_px: {max: 0.3024040589096254, mean: 0.2802, std: 0.007409, worst: 0.2859, n: 3}
    epe_px[0.3-1m]: {max: 0.1856487880525983, mean: 0.1573, std: 0.009452, worst: 0.1676, n: 3}
    epe_px[1-2m]: {max: 0.43236242165819055, mean: 0.2527, std: 0.05989, worst: 0.3071, n: 3}
    epe_px[2-3m]: {max: 1.2196656977591307, mean: 0.9857, std: 0.07799, worst: 1.076, n: 3}
    epe_px[3-4.5m]: {max: 1.549788110224958, mean: 1.351, std: 0.06635, worst: 1.421, n: 3}
    occ_iou: {min: 0.20056706762176746, mean: 0.5072, std: 0.1022, worst: 0.3953, n: 3}
    occ_precision: {min: 0.7430010037927731, mean: 0.9171, std: 0.05802, worst: 0.8571, n: 3}
    occ_recall: {min: 0.929708969848265, mean: 0.9806, std: 0.01696, worst: 0.9688, n: 3}
  box-2m-v2/v0/episode-oracle:
    collision_moving_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_static_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    distance_to_goal_m: {max: 0.23308309657022264, mean: 0.2331, std: 0.0, worst: 0.2331, n: 3}
    evasions: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_calibration_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_perception_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_planning_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    left_world_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    min_clearance_m: {min: 0.1362371549277509, mean: 0.1362, std: 0.0, worst: 0.1362, n: 3}
    path_length_m: {max: 3.3530279537827976, mean: 3.353, std: 0.0, worst: 3.353, n: 3}
    provisional_steps: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    recoveries: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    reward_total: {min: 12.246916903429778, mean: 12.25, std: 0.0, worst: 12.25, n: 3}
    safety_stops: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    spl: {min: 0.9501247592212919, mean: 0.9501, std: 1.36e-16, worst: 0.9501, n: 3}
    stopped_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    success_rate: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    time_to_goal_s: {max: 6.999999999999672, mean: 7.0, std: 0.0, worst: 7.0, n: 3}
    timeout_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
  box-2m-v2/v0/episode-stereo:
    bad2_pct_mean: {max: 6.098115468778029, mean: 5.978, std: 0.03989, worst: 6.02, n: 3}
    collision_moving_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_static_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    density_pct_mean: {min: 94.54771969133792, mean: 94.68, std: 0.0452, worst: 94.63, n: 3}
    distance_to_goal_m: {max: 0.23197289788222417, mean: 0.232, std: 0.0, worst: 0.232, n: 3}
    epe_px_mean: {max: 0.2051239363050445, mean: 0.1988, std: 0.002118, worst: 0.2011, n: 3}
    evasions: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_calibration_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_perception_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_planning_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    left_world_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    min_clearance_m: {min: 0.11302439067043003, mean: 0.113, std: 1.7e-17, worst: 0.113, n: 3}
    occ_iou_mean: {min: 0.463204523649151, mean: 0.471, std: 0.002596, worst: 0.4681, n: 3}
    occ_precision_final: {min: 0.9900131967544965, mean: 0.995, std: 0.001657, worst: 0.9933, n: 3}
    occ_precision_mean: {min: 0.9880131096777588, mean: 0.9906, std: 0.0008553, worst: 0.9897, n: 3}
    occ_recall_final: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    occ_recall_mean: {min: 0.9813769851719086, mean: 0.9817, std: 0.0001242, worst: 0.9816, n: 3}
    path_length_m: {max: 3.32238235771057, mean: 3.322, std: 0.0, worst: 3.322, n: 3}
    provisional_steps: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    recoveries: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    reward_total: {min: 12.148027102117767, mean: 12.15, std: 2.176e-15, worst: 12.15, n: 3}
    safety_stops: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    spl: {min: 0.9588886931862509, mean: 0.9589, std: 0.0, worst: 0.9589, n: 3}
    spl_vs_oracle: {min: 1.0092239823032727, mean: 1.009, std: 0.0, worst: 1.009, n: 3}
    stopped_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    success_rate: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    time_to_goal_s: {max: 7.999999999999562, mean: 8.0, std: 0.0, worst: 8.0, n: 3}
    timeout_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
  box-2m-v2/v0/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 3.5642135623730944, mean: 3.564, std: 0.0, worst: 3.564, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 3.4048562501747557, mean: 3.405, std: 0.0, worst: 3.405, n: 3}
  box-2m-v2/v0/stereo:
    bad0.5_pct: {max: 7.7259267665643225, mean: 7.186, std: 0.18, worst: 7.386, n: 3}
    bad1_pct: {max: 7.0010487391183, mean: 6.518, std: 0.1609, worst: 6.699, n: 3}
    bad2_pct: {max: 6.829425192071733, mean: 6.347, std: 0.1606, worst: 6.528, n: 3}
    bad2_pct[0.3-1m]: {max: 7.915254824239668, mean: 7.72, std: 0.06522, worst: 7.788, n: 3}
    bad2_pct[1-2m]: {max: 3.211401640515574, mean: 3.163, std: 0.01598, worst: 3.182, n: 3}
    bad2_pct[2-3m]: {max: 4.890406548072262, mean: 4.366, std: 0.1746, worst: 4.548, n: 3}
    bad2_pct[3-4.5m]: {max: 33.28029721177906, mean: 29.71, std: 1.19, worst: 31.08, n: 3}
    bad3_pct: {max: 6.800470149537889, mean: 6.311, std: 0.163, worst: 6.496, n: 3}
    d1_pct: {max: 6.800470149537889, mean: 6.311, std: 0.163, worst: 6.496, n: 3}
    density_pct: {min: 94.2517572438541, mean: 94.59, std: 0.1121, worst: 94.46, n: 3}
    density_pct[0.3-1m]: {min: 92.47622852373402, mean: 92.76, std: 0.0943, worst: 92.65, n: 3}
    density_pct[1-2m]: {min: 97.25374320337379, mean: 97.28, std: 0.009868, worst: 97.27, n: 3}
    density_pct[2-3m]: {min: 96.4366448544536, mean: 97.1, std: 0.222, worst: 96.85, n: 3}
    density_pct[3-4.5m]: {min: 74.81178431402041, mean: 75.99, std: 0.3934, worst: 75.76, n: 3}
    depth_abs_bias_pct: {max: 0.016025883222609782, mean: 0.01291, std: 0.001039, worst: 0.01393, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.010917821509149356, mean: 0.006046, std: 0.001624, worst: 0.007085,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.023771690076577215, mean: 0.01858, std: 0.001729, worst: 0.02032,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.09624932272885736, mean: 0.07333, std: 0.00764, worst: 0.08211,
      n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.18287565439997458, mean: 0.06058, std: 0.04076, worst: 0.1071,
      n: 3}
    depth_absrel: {max: 0.167243497476364, mean: 0.05454, std: 0.03757, worst: 0.09689, n: 3}
    depth_absrel[0.3-1m]: {max: 0.4742654673994436, mean: 0.09591, std: 0.1261, worst: 0.2405, n: 3}
    depth_absrel[1-2m]: {max: 0.04478621990510576, mean: 0.02457, std: 0.006739, worst: 0.03115, n: 3}
    depth_absrel[2-3m]: {max: 0.06502327036819334, mean: 0.02847, std: 0.01219, worst: 0.04155, n: 3}
    depth_absrel[3-4.5m]: {max: 0.6486289041662803, mean: 0.2849, std: 0.1212, worst: 0.357, n: 3}
    depth_delta1.25_pct: {min: 93.18914244374312, mean: 93.68, std: 0.1628, worst: 93.49, n: 3}
    depth_rmse_m: {max: 41.32110457864069, mean: 12.86, std: 9.487, worst: 22.08, n: 3}
    epe_px: {max: 0.2318743394159396, mean: 0.2218, std: 0.003367, worst: 0.2247, n: 3}
    epe_px[0.3-1m]: {max: 0.2958060412756876, mean: 0.2664, std: 0.0098, worst: 0.2739, n: 3}
    epe_px[1-2m]: {max: 0.16729287180491353, mean: 0.1553, std: 0.003989, worst: 0.1584, n: 3}
    epe_px[2-3m]: {max: 0.29205514318283865, mean: 0.2243, std: 0.02258, worst: 0.2499, n: 3}
    epe_px[3-4.5m]: {max: 1.0239450994066976, mean: 0.6854, std: 0.1129, worst: 0.8056, n: 3}
    occ_iou: {min: 0.3168474487959241, mean: 0.3648, std: 0.01597, worst: 0.3469, n: 3}
    occ_precision: {min: 0.8945150990127223, mean: 0.9107, std: 0.005385, worst: 0.9062, n: 3}
    occ_recall: {min: 0.9666666666666667, mean: 0.9667, std: 0.0, worst: 0.9667, n: 3}
  box-2m-v2/v0/stereo@camera_yaw=0:
    bad0.5_pct: {max: 7.9059216969068675, mean: 7.179, std: 0.2422, worst: 7.444, n: 3}
    bad1_pct: {max: 7.07954767895343, mean: 6.5, std: 0.1931, worst: 6.714, n: 3}
    bad2_pct: {max: 6.926967961243265, mean: 6.323, std: 0.2013, worst: 6.543, n: 3}
    bad2_pct[0.3-1m]: {max: 8.014987373553678, mean: 7.698, std: 0.1057, worst: 7.819, n: 3}
    bad2_pct[1-2m]: {max: 3.6778590713166, mean: 3.524, std: 0.05141, worst: 3.576, n: 3}
    bad2_pct[2-3m]: {max: 3.6920297129090542, mean: 3.12, std: 0.1907, worst: 3.28, n: 3}
    bad2_pct[3-4.5m]: {max: 33.05397636712695, mean: 29.21, std: 1.28, worst: 30.6, n: 3}
    bad3_pct: {max: 6.8950067401695625, mean: 6.283, std: 0.2039, worst: 6.507, n: 3}
    d1_pct: {max: 6.8950067401695625, mean: 6.283, std: 0.2039, worst: 6.507, n: 3}
    density_pct: {min: 94.27346955403883, mean: 94.61, std: 0.1115, worst: 94.48, n: 3}
    density_pct[0.3-1m]: {min: 92.42595890413872, mean: 92.79, std: 0.1226, worst: 92.65, n: 3}
    density_pct[1-2m]: {min: 96.89553763351749, mean: 96.97, std: 0.02469, worst: 96.95, n: 3}
    density_pct[2-3m]: {min: 97.48201663781367, mean: 97.94, std: 0.1536, worst: 97.77, n: 3}
    density_pct[3-4.5m]: {min: 75.49480595580629, mean: 76.35, std: 0.2839, worst: 76.02, n: 3}
    depth_abs_bias_pct: {max: 0.03135365427223763, mean: 0.02018, std: 0.003724, worst: 0.02338, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.007866336772165815, mean: 0.006086, std: 0.0005934, worst: 0.006561,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.054343674913527006, mean: 0.03131, std: 0.007676, worst: 0.03713,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.1296900409961188, mean: 0.09238, std: 0.01244, worst: 0.1057, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.15192380022231478, mean: 0.0424, std: 0.03651, worst: 0.08255,
      n: 3}
    depth_absrel: {max: 0.09064003233875823, mean: 0.04112, std: 0.01651, worst: 0.05212, n: 3}
    depth_absrel[0.3-1m]: {max: 0.149468204650102, mean: 0.04229, std: 0.03573, worst: 0.06465, n: 3}
    depth_absrel[1-2m]: {max: 0.07080928497941175, mean: 0.03291, std: 0.01263, worst: 0.04701, n: 3}
    depth_absrel[2-3m]: {max: 0.07394230719872509, mean: 0.02535, std: 0.0162, worst: 0.0439, n: 3}
    depth_absrel[3-4.5m]: {max: 0.6709796199693681, mean: 0.2927, std: 0.1261, worst: 0.4289, n: 3}
    depth_delta1.25_pct: {min: 93.09499732920226, mean: 93.71, std: 0.2036, worst: 93.48, n: 3}
    depth_rmse_m: {max: 19.240360756010556, mean: 6.657, std: 4.195, worst: 11.48, n: 3}
    epe_px: {max: 0.26366881602575365, mean: 0.2236, std: 0.01337, worst: 0.2379, n: 3}
    epe_px[0.3-1m]: {max: 0.30682820547806094, mean: 0.2692, std: 0.01253, worst: 0.2837, n: 3}
    epe_px[1-2m]: {max: 0.1930233390093484, mean: 0.1692, std: 0.007934, worst: 0.1778, n: 3}
    epe_px[2-3m]: {max: 0.23378383371453226, mean: 0.1782, std: 0.01854, worst: 0.1994, n: 3}
    epe_px[3-4.5m]: {max: 1.1217720834066682, mean: 0.6772, std: 0.1482, worst: 0.8247, n: 3}
    occ_iou: {min: 0.3177577842361231, mean: 0.3546, std: 0.01228, worst: 0.3404, n: 3}
    occ_precision: {min: 0.8749897178577462, mean: 0.8812, std: 0.002058, worst: 0.8788, n: 3}
    occ_recall: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
  box-2m-v2/v0/stereo@camera_yaw=0.002:
    bad0.5_pct: {max: 99.76956139458224, mean: 99.52, std: 0.08275, worst: 99.62, n: 3}
    bad1_pct: {max: 92.28475235088548, mean: 91.19, std: 0.3657, worst: 91.58, n: 3}
    bad2_pct: {max: 6.945698768556902, mean: 6.486, std: 0.1533, worst: 6.66, n: 3}
    bad2_pct[0.3-1m]: {max: 7.977346313468701, mean: 7.707, std: 0.09015, worst: 7.81, n: 3}
    bad2_pct[1-2m]: {max: 3.7878643137247767, mean: 3.653, std: 0.04497, worst: 3.692, n: 3}
    bad2_pct[2-3m]: {max: 3.545079318249537, mean: 3.46, std: 0.0285, worst: 3.489, n: 3}
    bad2_pct[3-4.5m]: {max: 32.727936646526686, mean: 30.32, std: 0.8036, worst: 31.15, n: 3}
    bad3_pct: {max: 6.893716649424427, mean: 6.427, std: 0.1557, worst: 6.604, n: 3}
    d1_pct: {max: 6.893716649424427, mean: 6.427, std: 0.1557, worst: 6.604, n: 3}
    density_pct: {min: 94.25058172612711, mean: 94.55, std: 0.09972, worst: 94.43, n: 3}
    density_pct[0.3-1m]: {min: 92.59945924026694, mean: 92.8, std: 0.0683, worst: 92.73, n: 3}
    density_pct[1-2m]: {min: 96.7983159753388, mean: 96.9, std: 0.03351, worst: 96.87, n: 3}
    density_pct[2-3m]: {min: 97.30061356785966, mean: 98.05, std: 0.2502, worst: 97.76, n: 3}
    density_pct[3-4.5m]: {min: 73.66052163968057, mean: 75.57, std: 0.6354, worst: 74.92, n: 3}
    depth_abs_bias_pct: {max: 6.0103627709618195, mean: 5.993, std: 0.005719, worst: 5.998, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 2.664610923029668, mean: 2.616, std: 0.01615, worst: 2.628, n: 3}
    depth_abs_bias_pct[1-2m]: {max: 5.123132734936549, mean: 5.105, std: 0.006159, worst: 5.109, n: 3}
    depth_abs_bias_pct[2-3m]: {max: 6.328250374657483, mean: 6.295, std: 0.01103, worst: 6.304, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 10.928771182916817, mean: 10.48, std: 0.1496, worst: 10.63, n: 3}
    depth_absrel: {max: 3.07323667701204, mean: 0.6146, std: 0.8196, worst: 1.561, n: 3}
    depth_absrel[0.3-1m]: {max: 10.135915729840848, mean: 1.717, std: 2.806, worst: 4.957, n: 3}
    depth_absrel[1-2m]: {max: 0.41887202015277847, mean: 0.1458, std: 0.09103, worst: 0.2454, n: 3}
    depth_absrel[2-3m]: {max: 0.1504623428461423, mean: 0.08966, std: 0.02027, worst: 0.1129, n: 3}
    depth_absrel[3-4.5m]: {max: 0.517474358179324, mean: 0.2436, std: 0.0913, worst: 0.3461, n: 3}
    depth_delta1.25_pct: {min: 91.68344784411656, mean: 92.22, std: 0.1777, worst: 92.01, n: 3}
    depth_rmse_m: {max: 1239.8923489828558, mean: 211.1, std: 342.9, worst: 607.0, n: 3}
    epe_px: {max: 1.3968171598549965, mean: 1.356, std: 0.01369, worst: 1.365, n: 3}
    epe_px[0.3-1m]: {max: 1.4749434049647916, mean: 1.402, std: 0.02429, worst: 1.418, n: 3}
    epe_px[1-2m]: {max: 1.3568213106790665, mean: 1.31, std: 0.01564, worst: 1.327, n: 3}
    epe_px[2-3m]: {max: 1.3352679540143493, mean: 1.237, std: 0.03284, worst: 1.258, n: 3}
    epe_px[3-4.5m]: {max: 1.8299360865376317, mean: 1.609, std: 0.07368, worst: 1.692, n: 3}
    occ_iou: {min: -0.008121522695936727, mean: 0.005073, std: 0.004398, worst: 0.0, n: 3}
    occ_precision: {min: 0.021120665327993306, mean: 0.03588, std: 0.00492, worst: 0.0303, n: 3}
    occ_recall: {min: 0.13115386196992626, mean: 0.1889, std: 0.01925, worst: 0.1667, n: 3}
  box-2m-v2/v0/stereo@camera_yaw=0.005:
    bad0.5_pct: {max: 100.00499676974403, mean: 99.98, std: 0.006702, worst: 99.99, n: 3}
    bad1_pct: {max: 99.98676178030519, mean: 99.96, std: 0.007826, worst: 99.97, n: 3}
    bad2_pct: {max: 99.8915330827802, mean: 99.67, std: 0.07339, worst: 99.76, n: 3}
    bad2_pct[0.3-1m]: {max: 99.78460620438108, mean: 99.13, std: 0.2186, worst: 99.38, n: 3}
    bad2_pct[1-2m]: {max: 99.96317408756713, mean: 99.95, std: 0.003148, worst: 99.96, n: 3}
    bad2_pct[2-3m]: {max: 99.87149047836795, mean: 99.75, std: 0.04045, worst: 99.79, n: 3}
    bad2_pct[3-4.5m]: {max: 99.77575050268338, mean: 99.54, std: 0.07883, worst: 99.63, n: 3}
    bad3_pct: {max: 44.47332186670934, mean: 43.14, std: 0.4445, worst: 43.64, n: 3}
    d1_pct: {max: 44.47332186670934, mean: 43.14, std: 0.4445, worst: 43.64, n: 3}
    density_pct: {min: 94.05098655483256, mean: 94.33, std: 0.0944, worst: 94.23, n: 3}
    density_pct[0.3-1m]: {min: 92.48812867913065, mean: 92.54, std: 0.01827, worst: 92.53, n: 3}
    density_pct[1-2m]: {min: 96.6186960536044, mean: 96.75, std: 0.04216, worst: 96.72, n: 3}
    density_pct[2-3m]: {min: 97.37356721575824, mean: 97.85, std: 0.1601, worst: 97.7, n: 3}
    density_pct[3-4.5m]: {min: 71.49556914136303, mean: 73.35, std: 0.6172, worst: 72.77, n: 3}
    depth_abs_bias_pct: {max: 14.221394160479687, mean: 14.2, std: 0.006103, worst: 14.21, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 6.038567328950151, mean: 5.959, std: 0.02657, worst: 5.979, n: 3}
    depth_abs_bias_pct[1-2m]: {max: 11.53069581731866, mean: 11.43, std: 0.03432, worst: 11.47, n: 3}
    depth_abs_bias_pct[2-3m]: {max: 14.760079783980219, mean: 14.73, std: 0.008765, worst: 14.74, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 26.539190639774535, mean: 25.87, std: 0.2214, worst: 26.07, n: 3}
    depth_absrel: {max: 0.3813006878889469, mean: 0.2221, std: 0.05307, worst: 0.2831, n: 3}
    depth_absrel[0.3-1m]: {max: 0.39709738013765356, mean: 0.1179, std: 0.09305, worst: 0.2254, n: 3}
    depth_absrel[1-2m]: {max: 0.5135362312972102, mean: 0.207, std: 0.1022, worst: 0.3242, n: 3}
    depth_absrel[2-3m]: {max: 0.2395439745200344, mean: 0.1953, std: 0.01473, worst: 0.2059, n: 3}
    depth_absrel[3-4.5m]: {max: 0.4609448314024982, mean: 0.3301, std: 0.0436, worst: 0.3778, n: 3}
    depth_delta1.25_pct: {min: 63.56436538223301, mean: 63.9, std: 0.1132, worst: 63.78, n: 3}
    depth_rmse_m: {max: 59.8888576536699, mean: 12.11, std: 15.93, worst: 30.48, n: 3}
    epe_px: {max: 3.092406427047656, mean: 3.053, std: 0.01304, worst: 3.064, n: 3}
    epe_px[0.3-1m]: {max: 3.007297590804985, mean: 2.923, std: 0.02818, worst: 2.94, n: 3}
    epe_px[1-2m]: {max: 2.9734522791575224, mean: 2.944, std: 0.009892, worst: 2.952, n: 3}
    epe_px[2-3m]: {max: 3.1141053939849344, mean: 3.033, std: 0.02688, worst: 3.056, n: 3}
    epe_px[3-4.5m]: {max: 3.4743572133274885, mean: 3.393, std: 0.02723, worst: 3.424, n: 3}
    occ_iou: {min: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    occ_precision: {min: -0.0036686760791601065, mean: 0.001516, std: 0.001728, worst: 0.0, n: 3}
    occ_recall: {min: -0.06451612903225806, mean: 0.03226, std: 0.03226, worst: 0.0, n: 3}
  box-2m-v2/v0/stereo@camera_yaw=0.01:
    bad0.5_pct: {max: 100.00265720746741, mean: 100.0, std: 0.001097, worst: 100.0, n: 3}
    bad1_pct: {max: 100.00499195230314, mean: 100.0, std: 0.002244, worst: 100.0, n: 3}
    bad2_pct: {max: 100.00473154291794, mean: 99.99, std: 0.004743, worst: 100.0, n: 3}
    bad2_pct[0.3-1m]: {max: 100.00317543483612, mean: 100.0, std: 0.001588, worst: 100.0, n: 3}
    bad2_pct[1-2m]: {max: 100.00606882050292, mean: 100.0, std: 0.002505, worst: 100.0, n: 3}
    bad2_pct[2-3m]: {max: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    bad2_pct[3-4.5m]: {max: 100.0747063585431, mean: 99.81, std: 0.08838, worst: 99.91, n: 3}
    bad3_pct: {max: 100.0092538382317, mean: 99.98, std: 0.008863, worst: 99.99, n: 3}
    d1_pct: {max: 100.0092538382317, mean: 99.98, std: 0.008863, worst: 99.99, n: 3}
    density_pct: {min: 93.52057113418833, mean: 93.93, std: 0.1361, worst: 93.77, n: 3}
    density_pct[0.3-1m]: {min: 92.09126402377092, mean: 92.25, std: 0.05206, worst: 92.19, n: 3}
    density_pct[1-2m]: {min: 96.1611753156535, mean: 96.46, std: 0.09906, worst: 96.35, n: 3}
    density_pct[2-3m]: {min: 96.7396312160383, mean: 97.3, std: 0.1882, worst: 97.09, n: 3}
    density_pct[3-4.5m]: {min: 68.37932468826631, mean: 70.85, std: 0.8233, worst: 69.97, n: 3}
    depth_abs_bias_pct: {max: 24.946474429160048, mean: 24.94, std: 0.002593, worst: 24.94, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 11.318700460926394, mean: 11.17, std: 0.04923, worst: 11.21, n: 3}
    depth_abs_bias_pct[1-2m]: {max: 21.172940940210285, mean: 21.14, std: 0.009357, worst: 21.15, n: 3}
    depth_abs_bias_pct[2-3m]: {max: 25.429037135750285, mean: 25.4, std: 0.01087, worst: 25.4, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 41.84817284811289, mean: 41.28, std: 0.1892, worst: 41.39, n: 3}
    depth_absrel: {max: 0.289749669932525, mean: 0.2837, std: 0.002002, worst: 0.286, n: 3}
    depth_absrel[0.3-1m]: {max: 0.1281264335778252, mean: 0.1193, std: 0.002942, worst: 0.1226, n: 3}
    depth_absrel[1-2m]: {max: 0.22270156085710924, mean: 0.2153, std: 0.002464, worst: 0.217, n: 3}
    depth_absrel[2-3m]: {max: 0.2924156503114746, mean: 0.2782, std: 0.004735, worst: 0.2837, n: 3}
    depth_absrel[3-4.5m]: {max: 0.43509730369316174, mean: 0.4276, std: 0.002506, worst: 0.4299, n: 3}
    depth_delta1.25_pct: {min: 38.64015535348253, mean: 38.74, std: 0.03357, worst: 38.71, n: 3}
    depth_rmse_m: {max: 2.0849538587313345, mean: 1.697, std: 0.1294, worst: 1.845, n: 3}
    epe_px: {max: 5.9844553555777775, mean: 5.954, std: 0.01015, worst: 5.965, n: 3}
    epe_px[0.3-1m]: {max: 5.6864536122122455, mean: 5.608, std: 0.02599, worst: 5.638, n: 3}
    epe_px[1-2m]: {max: 5.839740397104203, mean: 5.832, std: 0.002638, worst: 5.834, n: 3}
    epe_px[2-3m]: {max: 5.874923573194564, mean: 5.831, std: 0.0147, worst: 5.84, n: 3}
    epe_px[3-4.5m]: {max: 6.614426757876943, mean: 6.488, std: 0.04213, worst: 6.517, n: 3}
    occ_iou: {min: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    occ_precision: {min: -0.0007191071094204723, mean: 0.002594, std: 0.001104, worst: 0.001932, n: 3}
    occ_recall: {min: 0.0625, mean: 0.0625, std: 0.0, worst: 0.0625, n: 3}
  box-2m-v2/v1/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 3.7402229439725265, mean: 3.55, std: 0.06327, worst: 3.606, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 3.5313478423097324, mean: 3.378, std: 0.05119, worst: 3.41, n: 3}
  box-2m-v2/v1/stereo:
    bad0.5_pct: {max: 8.267004807220768, mean: 7.364, std: 0.301, worst: 7.561, n: 3}
    bad1_pct: {max: 7.317514679802581, mean: 6.678, std: 0.2132, worst: 6.897, n: 3}
    bad2_pct: {max: 7.210581911964044, mean: 6.513, std: 0.2324, worst: 6.772, n: 3}
    bad2_pct[0.3-1m]: {max: 7.984412307335098, mean: 7.797, std: 0.06238, worst: 7.851, n: 3}
    bad2_pct[1-2m]: {max: 3.6850112104410644, mean: 3.142, std: 0.1811, worst: 3.348, n: 3}
    bad2_pct[2-3m]: {max: 7.190694510975649, mean: 4.566, std: 0.8748, worst: 5.361, n: 3}
    bad2_pct[3-4.5m]: {max: 43.98492990077648, mean: 32.44, std: 3.848, worst: 36.5, n: 3}
    bad3_pct: {max: 7.186224916268082, mean: 6.482, std: 0.2347, worst: 6.743, n: 3}
    d1_pct: {max: 7.186224916268082, mean: 6.482, std: 0.2347, worst: 6.743, n: 3}
    density_pct: {min: 93.86381571679756, mean: 94.46, std: 0.1972, worst: 94.24, n: 3}
    density_pct[0.3-1m]: {min: 92.60398513907487, mean: 92.75, std: 0.04954, worst: 92.72, n: 3}
    density_pct[1-2m]: {min: 96.8355199563024, mean: 97.34, std: 0.1685, worst: 97.15, n: 3}
    density_pct[2-3m]: {min: 95.5167368370198, mean: 96.9, std: 0.4626, worst: 96.4, n: 3}
    density_pct[3-4.5m]: {min: 64.02792039227234, mean: 73.53, std: 3.167, worst: 70.07, n: 3}
    depth_abs_bias_pct: {max: 0.026292260704830532, mean: 0.008588, std: 0.005902, worst: 0.01366, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.00952179005032238, mean: 0.00491, std: 0.001537, worst: 0.006102,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.050054261699053915, mean: 0.01516, std: 0.01163, worst: 0.02633,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.10699229388965331, mean: 0.03398, std: 0.02434, worst: 0.04854,
      n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.33482442961500036, mean: 0.1071, std: 0.07589, worst: 0.1529,
      n: 3}
    depth_absrel: {max: 0.5319925909579606, mean: 0.1842, std: 0.1159, worst: 0.2996, n: 3}
    depth_absrel[0.3-1m]: {max: 1.5708039485848666, mean: 0.44, std: 0.3769, worst: 0.8082, n: 3}
    depth_absrel[1-2m]: {max: 0.12897579502748602, mean: 0.05375, std: 0.02507, worst: 0.07806, n: 3}
    depth_absrel[2-3m]: {max: 0.2800496515186176, mean: 0.1011, std: 0.05963, worst: 0.1484, n: 3}
    depth_absrel[3-4.5m]: {max: 1.6156609861620255, mean: 0.6228, std: 0.3309, worst: 0.9442, n: 3}
    depth_delta1.25_pct: {min: 92.81457567482542, mean: 93.51, std: 0.2315, worst: 93.25, n: 3}
    depth_rmse_m: {max: 173.87828945042315, mean: 62.22, std: 37.22, worst: 88.61, n: 3}
    epe_px: {max: 0.2602479063848788, mean: 0.2383, std: 0.007316, worst: 0.2466, n: 3}
    epe_px[0.3-1m]: {max: 0.35518990048974186, mean: 0.3121, std: 0.01435, worst: 0.3287, n: 3}
    epe_px[1-2m]: {max: 0.18201699694169124, mean: 0.1645, std: 0.005836, worst: 0.1685, n: 3}
    epe_px[2-3m]: {max: 0.3250391229045843, mean: 0.2373, std: 0.02923, worst: 0.2555, n: 3}
    epe_px[3-4.5m]: {max: 1.0151609224005642, mean: 0.7237, std: 0.09717, worst: 0.8255, n: 3}
    occ_iou: {min: 0.20919791714792418, mean: 0.4481, std: 0.07963, worst: 0.4, n: 3}
    occ_precision: {min: 0.8180873927502716, mean: 0.9026, std: 0.02816, worst: 0.871, n: 3}
    occ_recall: {min: 0.8594179396965301, mean: 0.9611, std: 0.03391, worst: 0.9375, n: 3}
  box-2m-v2/v2/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 3.605634918610404, mean: 3.606, std: 0.0, worst: 3.606, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 3.4744259576919205, mean: 3.427, std: 0.01565, worst: 3.446, n: 3}
  box-2m-v2/v2/stereo:
    bad0.5_pct: {max: 8.116477759728904, mean: 7.426, std: 0.23, worst: 7.653, n: 3}
    bad1_pct: {max: 7.522337081117026, mean: 6.67, std: 0.284, worst: 6.995, n: 3}
    bad2_pct: {max: 7.3645426962072085, mean: 6.51, std: 0.2848, worst: 6.833, n: 3}
    bad2_pct[0.3-1m]: {max: 8.065885922287313, mean: 7.802, std: 0.08792, worst: 7.903, n: 3}
    bad2_pct[1-2m]: {max: 3.762839491776574, mean: 3.325, std: 0.146, worst: 3.423, n: 3}
    bad2_pct[2-3m]: {max: 7.762705219330455, mean: 3.766, std: 1.332, worst: 5.301, n: 3}
    bad2_pct[3-4.5m]: {max: 39.61265790006164, mean: 31.82, std: 2.598, worst: 34.31, n: 3}
    bad3_pct: {max: 7.339421134320037, mean: 6.477, std: 0.2875, worst: 6.804, n: 3}
    d1_pct: {max: 7.339421134320037, mean: 6.477, std: 0.2875, worst: 6.804, n: 3}
    density_pct: {min: 93.90689793699107, mean: 94.5, std: 0.1965, worst: 94.27, n: 3}
    density_pct[0.3-1m]: {min: 92.59198714421686, mean: 92.72, std: 0.04262, worst: 92.67, n: 3}
    density_pct[1-2m]: {min: 96.7767266234773, mean: 97.18, std: 0.1336, worst: 97.08, n: 3}
    density_pct[2-3m]: {min: 95.3403329509079, mean: 97.61, std: 0.7554, worst: 96.73, n: 3}
    density_pct[3-4.5m]: {min: 70.04817760497042, mean: 74.75, std: 1.568, worst: 73.0, n: 3}
    depth_abs_bias_pct: {max: 0.01502932720493513, mean: 0.004634, std: 0.003465, worst: 0.008554, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.009639030433033284, mean: 0.00653, std: 0.001036, worst: 0.007702,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.028079458731950134, mean: 0.007826, std: 0.006751, worst: 0.01441,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.10436579590106229, mean: 0.03544, std: 0.02298, worst: 0.0612, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.3772548729824404, mean: 0.103, std: 0.0914, worst: 0.2042, n: 3}
    depth_absrel: {max: 0.17634457554619087, mean: 0.07371, std: 0.03421, worst: 0.1114, n: 3}
    depth_absrel[0.3-1m]: {max: 0.16135235436164155, mean: 0.07201, std: 0.02978, worst: 0.1011, n: 3}
    depth_absrel[1-2m]: {max: 0.2821343765518941, mean: 0.08015, std: 0.06733, worst: 0.1554, n: 3}
    depth_absrel[2-3m]: {max: 0.11863332856034761, mean: 0.04429, std: 0.02478, worst: 0.06746, n: 3}
    depth_absrel[3-4.5m]: {max: 0.7254023031233381, mean: 0.4936, std: 0.07726, worst: 0.5753, n: 3}
    depth_delta1.25_pct: {min: 92.66770503100956, mean: 93.52, std: 0.2828, worst: 93.19, n: 3}
    depth_rmse_m: {max: 61.48537743954943, mean: 17.55, std: 14.65, worst: 34.34, n: 3}
    epe_px: {max: 0.29410961954139103, mean: 0.2363, std: 0.01926, worst: 0.2581, n: 3}
    epe_px[0.3-1m]: {max: 0.3906246089747743, mean: 0.2914, std: 0.03306, worst: 0.3283, n: 3}
    epe_px[1-2m]: {max: 0.19667398407440126, mean: 0.1726, std: 0.008033, worst: 0.1789, n: 3}
    epe_px[2-3m]: {max: 0.41258728270430545, mean: 0.2248, std: 0.06259, worst: 0.296, n: 3}
    epe_px[3-4.5m]: {max: 1.2180438825807156, mean: 0.7736, std: 0.1481, worst: 0.8755, n: 3}
    occ_iou: {min: 0.24334529792076326, mean: 0.498, std: 0.08487, worst: 0.4286, n: 3}
    occ_precision: {min: 0.6868634872731637, mean: 0.9008, std: 0.07132, worst: 0.8378, n: 3}
    occ_recall: {min: 0.8797029707543305, mean: 0.9708, std: 0.03036, worst: 0.9394, n: 3}
  box-4m-v2/v0/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 5.564213562373094, mean: 5.564, std: 0.0, worst: 5.564, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 5.373678722978602, mean: 5.374, std: 0.0, worst: 5.374, n: 3}
  box-4m-v2/v0/stereo:
    bad0.5_pct: {max: 7.745159430664424, mean: 7.133, std: 0.204, worst: 7.357, n: 3}
    bad1_pct: {max: 7.0751563701823725, mean: 6.475, std: 0.2001, worst: 6.698, n: 3}
    bad2_pct: {max: 6.818125759262152, mean: 6.228, std: 0.1966, worst: 6.447, n: 3}
    bad2_pct[0.3-1m]: {max: 7.988995836451739, mean: 7.752, std: 0.07897, worst: 7.838, n: 3}
    bad2_pct[1-2m]: {max: 4.727949355306505, mean: 4.659, std: 0.02307, worst: 4.685, n: 3}
    bad2_pct[2-3m]: {max: 5.19028612436421, mean: 4.752, std: 0.1459, worst: 4.913, n: 3}
    bad2_pct[3-4.5m]: {max: 22.503110295989472, mean: 19.17, std: 1.111, worst: 20.37, n: 3}
    bad3_pct: {max: 6.720846061769292, mean: 6.13, std: 0.197, worst: 6.349, n: 3}
    d1_pct: {max: 6.720846061769292, mean: 6.13, std: 0.197, worst: 6.349, n: 3}
    density_pct: {min: 94.06748701513074, mean: 94.46, std: 0.1294, worst: 94.31, n: 3}
    density_pct[0.3-1m]: {min: 92.40040686106212, mean: 92.73, std: 0.1083, worst: 92.6, n: 3}
    density_pct[1-2m]: {min: 95.95430457562956, mean: 96.0, std: 0.01493, worst: 95.98, n: 3}
    density_pct[2-3m]: {min: 95.47938906590551, mean: 96.26, std: 0.2589, worst: 95.98, n: 3}
    density_pct[3-4.5m]: {min: 81.70321859953637, mean: 83.12, std: 0.4709, worst: 82.62, n: 3}
    depth_abs_bias_pct: {max: 0.004432972614467025, mean: 0.002834, std: 0.000533, worst: 0.003368, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.010902549986586227, mean: 0.006036, std: 0.001622, worst: 0.00706,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.014456607321001907, mean: 0.008277, std: 0.00206, worst: 0.01004,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.1131277856127365, mean: 0.05708, std: 0.01868, worst: 0.07854, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.18505182005772797, mean: 0.1594, std: 0.00856, worst: 0.1652,
      n: 3}
    depth_absrel: {max: 0.1683657454803137, mean: 0.05414, std: 0.03807, worst: 0.0971, n: 3}
    depth_absrel[0.3-1m]: {max: 0.47452268183908736, mean: 0.09595, std: 0.1262, worst: 0.2407, n: 3}
    depth_absrel[1-2m]: {max: 0.06565319176071835, mean: 0.03544, std: 0.01007, worst: 0.04527, n: 3}
    depth_absrel[2-3m]: {max: 0.07439425669311918, mean: 0.03143, std: 0.01432, worst: 0.0469, n: 3}
    depth_absrel[3-4.5m]: {max: 0.31465648437585303, mean: 0.1382, std: 0.0588, worst: 0.1737, n: 3}
    depth_delta1.25_pct: {min: 93.1217807527715, mean: 93.72, std: 0.2006, worst: 93.5, n: 3}
    depth_rmse_m: {max: 41.51322938095548, mean: 12.91, std: 9.536, worst: 22.17, n: 3}
    epe_px: {max: 0.2076860397646062, mean: 0.1942, std: 0.004488, worst: 0.1994, n: 3}
    epe_px[0.3-1m]: {max: 0.29288820436953605, mean: 0.2656, std: 0.009095, worst: 0.2717, n: 3}
    epe_px[1-2m]: {max: 0.22799174205851264, mean: 0.2101, std: 0.005951, worst: 0.2148, n: 3}
    epe_px[2-3m]: {max: 0.30397838014231915, mean: 0.2247, std: 0.02642, worst: 0.254, n: 3}
    epe_px[3-4.5m]: {max: 0.5013408547726717, mean: 0.3179, std: 0.06116, worst: 0.385, n: 3}
    occ_iou: {min: 0.26419187287201035, mean: 0.3453, std: 0.02705, worst: 0.322, n: 3}
    occ_precision: {min: 0.7946368074333365, mean: 0.8962, std: 0.03387, worst: 0.8571, n: 3}
    occ_recall: {min: 0.9666666666666667, mean: 0.9667, std: 0.0, worst: 0.9667, n: 3}
  box-4m-v2/v1/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 5.740222943972527, mean: 5.55, std: 0.06327, worst: 5.606, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 5.479021524941387, mean: 5.349, std: 0.04326, worst: 5.375, n: 3}
  box-4m-v2/v1/stereo:
    bad0.5_pct: {max: 7.600396190499161, mean: 6.849, std: 0.2506, worst: 7.099, n: 3}
    bad1_pct: {max: 6.888053099687027, mean: 6.191, std: 0.2324, worst: 6.444, n: 3}
    bad2_pct: {max: 6.686291091535951, mean: 5.955, std: 0.2437, worst: 6.224, n: 3}
    bad2_pct[0.3-1m]: {max: 7.984412307335098, mean: 7.797, std: 0.06238, worst: 7.851, n: 3}
    bad2_pct[1-2m]: {max: 4.759349406463575, mean: 4.641, std: 0.03932, worst: 4.668, n: 3}
    bad2_pct[2-3m]: {max: 6.081625938353328, mean: 4.528, std: 0.5179, worst: 5.124, n: 3}
    bad2_pct[3-4.5m]: {max: 23.881151372771683, mean: 17.13, std: 2.252, worst: 19.61, n: 3}
    bad3_pct: {max: 6.550548467104033, mean: 5.85, std: 0.2336, worst: 6.106, n: 3}
    d1_pct: {max: 6.550548467104033, mean: 5.85, std: 0.2336, worst: 6.106, n: 3}
    density_pct: {min: 94.17809256158614, mean: 94.79, std: 0.2038, worst: 94.57, n: 3}
    density_pct[0.3-1m]: {min: 92.60398513907487, mean: 92.75, std: 0.04954, worst: 92.72, n: 3}
    density_pct[1-2m]: {min: 95.92343037430513, mean: 96.07, std: 0.04962, worst: 96.02, n: 3}
    density_pct[2-3m]: {min: 94.97185224152587, mean: 96.47, std: 0.4996, worst: 95.89, n: 3}
    density_pct[3-4.5m]: {min: 79.95038834548791, mean: 85.5, std: 1.849, worst: 83.41, n: 3}
    depth_abs_bias_pct: {max: 0.008532433504531436, mean: 0.002739, std: 0.001931, worst: 0.004811, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.00952179005032238, mean: 0.00491, std: 0.001537, worst: 0.006102,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.03491491012597706, mean: 0.009975, std: 0.008313, worst: 0.01632,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.12825255457434628, mean: 0.0504, std: 0.02595, worst: 0.08021, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.21987048522328356, mean: 0.1492, std: 0.02356, worst: 0.1718,
      n: 3}
    depth_absrel: {max: 0.5333624308030723, mean: 0.1845, std: 0.1163, worst: 0.3001, n: 3}
    depth_absrel[0.3-1m]: {max: 1.5708039485848666, mean: 0.44, std: 0.3769, worst: 0.8082, n: 3}
    depth_absrel[1-2m]: {max: 0.1780565926457571, mean: 0.07828, std: 0.03326, worst: 0.1073, n: 3}
    depth_absrel[2-3m]: {max: 0.36570715612123667, mean: 0.1233, std: 0.08081, worst: 0.1834, n: 3}
    depth_absrel[3-4.5m]: {max: 0.7196947724187137, mean: 0.2842, std: 0.1452, worst: 0.4178, n: 3}
    depth_delta1.25_pct: {min: 93.24560074402662, mean: 93.97, std: 0.2425, worst: 93.71, n: 3}
    depth_rmse_m: {max: 174.2110388678205, mean: 62.34, std: 37.29, worst: 88.75, n: 3}
    epe_px: {max: 0.2328973354534068, mean: 0.2135, std: 0.006466, worst: 0.2209, n: 3}
    epe_px[0.3-1m]: {max: 0.35518990048974186, mean: 0.3121, std: 0.01435, worst: 0.3287, n: 3}
    epe_px[1-2m]: {max: 0.26547038963192277, mean: 0.2242, std: 0.01376, worst: 0.2387, n: 3}
    epe_px[2-3m]: {max: 0.2503697591023832, mean: 0.2242, std: 0.008724, worst: 0.231, n: 3}
    epe_px[3-4.5m]: {max: 0.4615858918173698, mean: 0.341, std: 0.04019, worst: 0.3777, n: 3}
    occ_iou: {min: 0.24008550171763032, mean: 0.3556, std: 0.03849, worst: 0.3333, n: 3}
    occ_precision: {min: 0.6572691695553557, mean: 0.8284, std: 0.05705, worst: 0.7627, n: 3}
    occ_recall: {min: 0.8621080971768118, mean: 0.9621, std: 0.03332, worst: 0.9375, n: 3}
  box-4m-v2/v2/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 5.605634918610407, mean: 5.606, std: 6.28e-16, worst: 5.606, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 5.438716781443896, mean: 5.395, std: 0.01465, worst: 5.412, n: 3}
  box-4m-v2/v2/stereo:
    bad0.5_pct: {max: 7.618489193374727, mean: 6.857, std: 0.2539, worst: 7.137, n: 3}
    bad1_pct: {max: 6.86251543363081, mean: 6.111, std: 0.2504, worst: 6.395, n: 3}
    bad2_pct: {max: 6.62558520407574, mean: 5.864, std: 0.2539, worst: 6.155, n: 3}
    bad2_pct[0.3-1m]: {max: 8.065885922287313, mean: 7.802, std: 0.08792, worst: 7.903, n: 3}
    bad2_pct[1-2m]: {max: 4.838200547141666, mean: 4.647, std: 0.06367, worst: 4.705, n: 3}
    bad2_pct[2-3m]: {max: 5.755948403267609, mean: 4.489, std: 0.4224, worst: 4.956, n: 3}
    bad2_pct[3-4.5m]: {max: 21.567897706032753, mean: 16.12, std: 1.816, worst: 17.95, n: 3}
    bad3_pct: {max: 6.499488601865999, mean: 5.751, std: 0.2495, worst: 6.039, n: 3}
    d1_pct: {max: 6.499488601865999, mean: 5.751, std: 0.2495, worst: 6.039, n: 3}
    density_pct: {min: 94.38382631725233, mean: 94.9, std: 0.171, worst: 94.7, n: 3}
    density_pct[0.3-1m]: {min: 92.59198714421686, mean: 92.72, std: 0.04262, worst: 92.67, n: 3}
    density_pct[1-2m]: {min: 95.96503108989663, mean: 96.06, std: 0.03009, worst: 96.02, n: 3}
    density_pct[2-3m]: {min: 95.83973225449341, mean: 96.77, std: 0.3096, worst: 96.41, n: 3}
    density_pct[3-4.5m]: {min: 82.94141395270692, mean: 86.56, std: 1.206, worst: 85.23, n: 3}
    depth_abs_bias_pct: {max: 0.007120438247212818, mean: 0.002279, std: 0.001614, worst: 0.00372, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.009639030433033284, mean: 0.00653, std: 0.001036, worst: 0.007702,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.019574328713324974, mean: 0.008587, std: 0.003663, worst: 0.01145,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.08612436721597985, mean: 0.0496, std: 0.01217, worst: 0.05893, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.24066890783011935, mean: 0.09121, std: 0.04982, worst: 0.1451,
      n: 3}
    depth_absrel: {max: 0.17495484924581597, mean: 0.07325, std: 0.0339, worst: 0.1105, n: 3}
    depth_absrel[0.3-1m]: {max: 0.16135235436164155, mean: 0.07201, std: 0.02978, worst: 0.1011, n: 3}
    depth_absrel[1-2m]: {max: 0.4308236323279754, mean: 0.116, std: 0.1049, worst: 0.234, n: 3}
    depth_absrel[2-3m]: {max: 0.12950667256481618, mean: 0.05499, std: 0.02484, worst: 0.07271, n: 3}
    depth_absrel[3-4.5m]: {max: 0.32891530589605666, mean: 0.2213, std: 0.03587, worst: 0.2608, n: 3}
    depth_delta1.25_pct: {min: 93.32460156854803, mean: 94.06, std: 0.2463, worst: 93.78, n: 3}
    depth_rmse_m: {max: 61.525391968347336, mean: 17.56, std: 14.65, worst: 34.37, n: 3}
    epe_px: {max: 0.25650496371156967, mean: 0.2105, std: 0.01532, worst: 0.2282, n: 3}
    epe_px[0.3-1m]: {max: 0.3906246089747743, mean: 0.2914, std: 0.03306, worst: 0.3283, n: 3}
    epe_px[1-2m]: {max: 0.24699554384741024, mean: 0.2199, std: 0.009032, worst: 0.2253, n: 3}
    epe_px[2-3m]: {max: 0.33466451687911214, mean: 0.2575, std: 0.02573, worst: 0.2838, n: 3}
    epe_px[3-4.5m]: {max: 0.5294565427746831, mean: 0.3541, std: 0.05847, worst: 0.3884, n: 3}
    occ_iou: {min: 0.2750481630395994, mean: 0.4265, std: 0.05049, worst: 0.3714, n: 3}
    occ_precision: {min: 0.5204216091090925, mean: 0.828, std: 0.1025, worst: 0.7097, n: 3}
    occ_recall: {min: 0.9321789211177584, mean: 0.9812, std: 0.01634, worst: 0.9706, n: 3}
  calib-session-v0/v0/calibration:
    baseline_err_rel: {max: 0.0006797927232319783, mean: 0.0001918, std: 0.0001627, worst: 0.0003502,
      n: 3}
    corner_epipolar_p95_px: {max: 0.1566517314714157, mean: 0.149, std: 0.002534, worst: 0.1515, n: 3}
    distortion_err_px: {max: 0.3993483469722168, mean: 0.2264, std: 0.05766, worst: 0.2834, n: 3}
    epipolar_err_px: {max: 0.016203133490927182, mean: 0.009045, std: 0.002386, worst: 0.0118, n: 3}
    focal_err_rel: {max: 0.002349843807487725, mean: 0.001742, std: 0.0002026, worst: 0.00189, n: 3}
    principal_point_err_px: {max: 0.89396557105984, mean: 0.4707, std: 0.1411, worst: 0.577, n: 3}
    rms_stereo_px: {max: 0.08813061466264059, mean: 0.08246, std: 0.001891, worst: 0.08458, n: 3}
    views_used_pct: {min: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
  cluttered-room-v2/v0/episode-oracle:
    collision_moving_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_static_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    distance_to_goal_m: {max: 0.22090343815350977, mean: 0.2209, std: 0.0, worst: 0.2209, n: 3}
    evasions: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_calibration_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_perception_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_planning_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    left_world_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    min_clearance_m: {min: 0.1606389742711412, mean: 0.1606, std: 0.0, worst: 0.1606, n: 3}
    path_length_m: {max: 5.398460429575113, mean: 5.398, std: 0.0, worst: 5.398, n: 3}
    provisional_steps: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    recoveries: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    reward_total: {min: 13.669096561846493, mean: 13.67, std: 0.0, worst: 13.67, n: 3}
    safety_stops: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    spl: {min: 0.9010196843172665, mean: 0.901, std: 0.0, worst: 0.901, n: 3}
    stopped_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    success_rate: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    time_to_goal_s: {max: 11.099999999999222, mean: 11.1, std: 0.0, worst: 11.1, n: 3}
    timeout_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
  cluttered-room-v2/v0/episode-stereo:
    bad2_pct_mean: {max: 8.581798895032632, mean: 8.298, std: 0.09472, worst: 8.381, n: 3}
    collision_moving_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_static_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    density_pct_mean: {min: 92.48542180998275, mean: 92.68, std: 0.06606, worst: 92.64, n: 3}
    distance_to_goal_m: {max: 0.25042077237284704, mean: 0.2349, std: 0.005181, worst: 0.2384, n: 3}
    epe_px_mean: {max: 0.3163881332822668, mean: 0.3047, std: 0.003885, worst: 0.3092, n: 3}
    evasions: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_calibration_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_perception_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_planning_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    left_world_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    min_clearance_m: {min: 0.11658100591115338, mean: 0.1224, std: 0.001951, worst: 0.1213, n: 3}
    occ_iou_mean: {min: 0.48595536855832056, mean: 0.5103, std: 0.008103, worst: 0.503, n: 3}
    occ_precision_final: {min: 0.9822014190495211, mean: 0.9952, std: 0.00433, worst: 0.9916, n: 3}
    occ_precision_mean: {min: 0.9299804759078092, mean: 0.9518, std: 0.007265, worst: 0.9437, n: 3}
    occ_recall_final: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    occ_recall_mean: {min: 0.9799411264059973, mean: 0.9883, std: 0.002788, worst: 0.9852, n: 3}
    path_length_m: {max: 5.799194298790617, mean: 5.259, std: 0.1801, worst: 5.416, n: 3}
    provisional_steps: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    recoveries: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    reward_total: {min: 13.126308464238447, mean: 13.51, std: 0.1274, worst: 13.41, n: 3}
    safety_stops: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    spl: {min: 0.829481408964243, mean: 0.9256, std: 0.03205, worst: 0.8982, n: 3}
    spl_vs_oracle: {min: 0.920602982822478, mean: 1.027, std: 0.03558, worst: 0.9968, n: 3}
    stopped_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    success_rate: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    time_to_goal_s: {max: 16.424126971062485, mean: 12.57, std: 1.286, worst: 13.5, n: 3}
    timeout_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
  cluttered-room-v2/v0/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 5.405634918610406, mean: 5.406, std: 0.0, worst: 5.406, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 5.174097117868951, mean: 5.174, std: 0.0, worst: 5.174, n: 3}
  cluttered-room-v2/v0/stereo:
    bad0.5_pct: {max: 10.062262282438633, mean: 9.699, std: 0.1209, worst: 9.836, n: 3}
    bad1_pct: {max: 8.873848332718241, mean: 8.584, std: 0.09677, worst: 8.69, n: 3}
    bad2_pct: {max: 8.537502894075503, mean: 8.272, std: 0.08838, worst: 8.372, n: 3}
    bad2_pct[0.3-1m]: {max: 7.875894921139335, mean: 7.701, std: 0.0582, worst: 7.761, n: 3}
    bad2_pct[1-2m]: {max: 2.9441323164245627, mean: 2.854, std: 0.02999, worst: 2.889, n: 3}
    bad2_pct[2-3m]: {max: 5.157265219844906, mean: 4.689, std: 0.1563, worst: 4.856, n: 3}
    bad2_pct[3-4.5m]: {max: 50.42305833617408, mean: 46.41, std: 1.339, worst: 47.92, n: 3}
    bad3_pct: {max: 8.35942515114103, mean: 8.103, std: 0.08563, worst: 8.199, n: 3}
    d1_pct: {max: 8.35942515114103, mean: 8.103, std: 0.08563, worst: 8.199, n: 3}
    density_pct: {min: 92.79836340434939, mean: 93.17, std: 0.124, worst: 93.1, n: 3}
    density_pct[0.3-1m]: {min: 92.52066160602588, mean: 92.78, std: 0.0858, worst: 92.68, n: 3}
    density_pct[1-2m]: {min: 97.36887382281711, mean: 97.49, std: 0.03872, worst: 97.44, n: 3}
    density_pct[2-3m]: {min: 96.4157542187927, mean: 96.87, std: 0.1524, worst: 96.7, n: 3}
    density_pct[3-4.5m]: {min: 57.87670022550415, mean: 62.21, std: 1.446, worst: 60.86, n: 3}
    depth_abs_bias_pct: {max: 0.005567560368182703, mean: 0.002737, std: 0.0009437, worst: 0.003644, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.010915354757410074, mean: 0.006062, std: 0.001618, worst: 0.007107,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.006282169318475205, mean: 0.004058, std: 0.0007413, worst: 0.004799,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.016041665125196447, mean: 0.00612, std: 0.003307, worst: 0.00886,
      n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.24059640488294753, mean: 0.2001, std: 0.0135, worst: 0.2093, n: 3}
    depth_absrel: {max: 0.1676895213752866, mean: 0.05564, std: 0.03735, worst: 0.09846, n: 3}
    depth_absrel[0.3-1m]: {max: 0.4741180957522396, mean: 0.09588, std: 0.1261, worst: 0.2405, n: 3}
    depth_absrel[1-2m]: {max: 0.04113434012733921, mean: 0.0266, std: 0.004843, worst: 0.03155, n: 3}
    depth_absrel[2-3m]: {max: 0.06111168067561713, mean: 0.03349, std: 0.009208, worst: 0.04009, n: 3}
    depth_absrel[3-4.5m]: {max: 0.550422552765923, mean: 0.2117, std: 0.1129, worst: 0.3236, n: 3}
    depth_delta1.25_pct: {min: 91.41013169431342, mean: 91.72, std: 0.1023, worst: 91.6, n: 3}
    depth_rmse_m: {max: 38.098280426968, mean: 9.695, std: 9.468, worst: 20.62, n: 3}
    epe_px: {max: 0.29303196346602267, mean: 0.2646, std: 0.009469, worst: 0.2755, n: 3}
    epe_px[0.3-1m]: {max: 0.2962772954042098, mean: 0.2665, std: 0.00992, worst: 0.2742, n: 3}
    epe_px[1-2m]: {max: 0.11759462752784636, mean: 0.1066, std: 0.003681, worst: 0.1107, n: 3}
    epe_px[2-3m]: {max: 0.23247154553004173, mean: 0.2251, std: 0.002468, worst: 0.2273, n: 3}
    epe_px[3-4.5m]: {max: 1.596943601036057, mean: 1.168, std: 0.1431, worst: 1.302, n: 3}
    occ_iou: {min: 0.410298911817211, mean: 0.4933, std: 0.02766, worst: 0.4643, n: 3}
    occ_precision: {min: 0.7365229047159149, mean: 0.8668, std: 0.04343, worst: 0.8167, n: 3}
    occ_recall: {min: 0.9411764705882347, mean: 0.9412, std: 1.36e-16, worst: 0.9412, n: 3}
  cluttered-room-v2/v0/stereo@camera_yaw=0:
    bad0.5_pct: {max: 10.153616107913706, mean: 9.818, std: 0.1119, worst: 9.943, n: 3}
    bad1_pct: {max: 8.94036967422335, mean: 8.7, std: 0.08021, worst: 8.792, n: 3}
    bad2_pct: {max: 8.637370854211452, mean: 8.394, std: 0.08114, worst: 8.488, n: 3}
    bad2_pct[0.3-1m]: {max: 7.95726692691583, mean: 7.677, std: 0.09358, worst: 7.783, n: 3}
    bad2_pct[1-2m]: {max: 2.7203336283996613, mean: 2.616, std: 0.03489, worst: 2.655, n: 3}
    bad2_pct[2-3m]: {max: 5.428034926699082, mean: 4.969, std: 0.1531, worst: 5.099, n: 3}
    bad2_pct[3-4.5m]: {max: 48.223693144103414, mean: 46.05, std: 0.7235, worst: 46.89, n: 3}
    bad3_pct: {max: 8.469409366201136, mean: 8.222, std: 0.08246, worst: 8.317, n: 3}
    d1_pct: {max: 8.469409366201136, mean: 8.222, std: 0.08246, worst: 8.317, n: 3}
    density_pct: {min: 92.71400986264962, mean: 93.22, std: 0.1674, worst: 93.1, n: 3}
    density_pct[0.3-1m]: {min: 92.48378771886753, mean: 92.82, std: 0.1104, worst: 92.69, n: 3}
    density_pct[1-2m]: {min: 97.56200327064373, mean: 97.77, std: 0.06932, worst: 97.72, n: 3}
    density_pct[2-3m]: {min: 96.165235658076, mean: 96.8, std: 0.211, worst: 96.63, n: 3}
    density_pct[3-4.5m]: {min: 57.523217556323374, mean: 64.19, std: 2.223, worst: 61.66, n: 3}
    depth_abs_bias_pct: {max: 0.008717770926803085, mean: 0.006844, std: 0.0006246, worst: 0.007342, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.007880275211461937, mean: 0.006103, std: 0.0005923, worst: 0.006562,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.006023975074187985, mean: 0.002579, std: 0.001148, worst: 0.003672,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.1451108041328102, mean: 0.127, std: 0.006037, worst: 0.1336, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.2732099652955326, mean: 0.2026, std: 0.02353, worst: 0.221, n: 3}
    depth_absrel: {max: 0.07951430647855563, mean: 0.04411, std: 0.0118, worst: 0.05356, n: 3}
    depth_absrel[0.3-1m]: {max: 0.14942738946128883, mean: 0.04228, std: 0.03572, worst: 0.06462, n: 3}
    depth_absrel[1-2m]: {max: 0.05139195310764426, mean: 0.02579, std: 0.008534, worst: 0.03486, n: 3}
    depth_absrel[2-3m]: {max: 0.08400741171278153, mean: 0.03555, std: 0.01615, worst: 0.04736, n: 3}
    depth_absrel[3-4.5m]: {max: 0.9073240059949659, mean: 0.3083, std: 0.1997, worst: 0.4953, n: 3}
    depth_delta1.25_pct: {min: 91.29780930363223, mean: 91.6, std: 0.102, worst: 91.49, n: 3}
    depth_rmse_m: {max: 12.21085196460857, mean: 6.817, std: 1.798, worst: 8.817, n: 3}
    epe_px: {max: 0.3298168844623058, mean: 0.2843, std: 0.01516, worst: 0.3008, n: 3}
    epe_px[0.3-1m]: {max: 0.30676856161590527, mean: 0.2692, std: 0.01252, worst: 0.2836, n: 3}
    epe_px[1-2m]: {max: 0.1408411357616602, mean: 0.1096, std: 0.01041, worst: 0.1215, n: 3}
    epe_px[2-3m]: {max: 0.2780359998600603, mean: 0.2552, std: 0.007622, worst: 0.2639, n: 3}
    epe_px[3-4.5m]: {max: 1.9375215777014636, mean: 1.313, std: 0.208, worst: 1.465, n: 3}
    occ_iou: {min: 0.427360601778388, mean: 0.4784, std: 0.01701, worst: 0.4593, n: 3}
    occ_precision: {min: 0.6922335710840803, mean: 0.8637, std: 0.05714, worst: 0.7982, n: 3}
    occ_recall: {min: 0.9397590361445783, mean: 0.9398, std: 0.0, worst: 0.9398, n: 3}
  cluttered-room-v2/v0/stereo@camera_yaw=0.002:
    bad0.5_pct: {max: 99.68023381544201, mean: 99.51, std: 0.05789, worst: 99.57, n: 3}
    bad1_pct: {max: 92.10613050786732, mean: 90.84, std: 0.4204, worst: 91.19, n: 3}
    bad2_pct: {max: 8.868557400755018, mean: 8.762, std: 0.03565, worst: 8.801, n: 3}
    bad2_pct[0.3-1m]: {max: 7.935604547654876, mean: 7.689, std: 0.08212, worst: 7.783, n: 3}
    bad2_pct[1-2m]: {max: 2.8803668921530865, mean: 2.854, std: 0.008948, worst: 2.864, n: 3}
    bad2_pct[2-3m]: {max: 5.7256703427020526, mean: 5.133, std: 0.1977, worst: 5.361, n: 3}
    bad2_pct[3-4.5m]: {max: 47.00080246451378, mean: 45.84, std: 0.3882, worst: 46.26, n: 3}
    bad3_pct: {max: 8.72629100485912, mean: 8.512, std: 0.07154, worst: 8.594, n: 3}
    d1_pct: {max: 8.72629100485912, mean: 8.512, std: 0.07154, worst: 8.594, n: 3}
    density_pct: {min: 92.72974528665817, mean: 92.97, std: 0.08161, worst: 92.9, n: 3}
    density_pct[0.3-1m]: {min: 92.64229366436794, mean: 92.82, std: 0.05991, worst: 92.75, n: 3}
    density_pct[1-2m]: {min: 97.53204971971729, mean: 97.67, std: 0.04533, worst: 97.62, n: 3}
    density_pct[2-3m]: {min: 95.85907809116449, mean: 96.52, std: 0.2209, worst: 96.27, n: 3}
    density_pct[3-4.5m]: {min: 59.62929463255684, mean: 64.14, std: 1.505, worst: 62.43, n: 3}
    depth_abs_bias_pct: {max: 4.5577804200959635, mean: 4.539, std: 0.00642, worst: 4.543, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 2.664660275889412, mean: 2.616, std: 0.01621, worst: 2.628, n: 3}
    depth_abs_bias_pct[1-2m]: {max: 4.620381152897307, mean: 4.6, std: 0.006648, worst: 4.606, n: 3}
    depth_abs_bias_pct[2-3m]: {max: 7.326859475811971, mean: 7.311, std: 0.005418, worst: 7.316, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 11.955745292027741, mean: 11.83, std: 0.04152, worst: 11.88, n: 3}
    depth_absrel: {max: 2.9434589660664114, mean: 0.5534, std: 0.7967, worst: 1.473, n: 3}
    depth_absrel[0.3-1m]: {max: 10.134390846712472, mean: 1.717, std: 2.806, worst: 4.956, n: 3}
    depth_absrel[1-2m]: {max: 0.13988824040673126, mean: 0.07145, std: 0.02281, worst: 0.09616, n: 3}
    depth_absrel[2-3m]: {max: 0.07818948670849739, mean: 0.07786, std: 0.0001096, worst: 0.07796, n: 3}
    depth_absrel[3-4.5m]: {max: 0.576905944637733, mean: 0.2692, std: 0.1026, worst: 0.3781, n: 3}
    depth_delta1.25_pct: {min: 90.9574365572404, mean: 91.15, std: 0.06292, worst: 91.07, n: 3}
    depth_rmse_m: {max: 1221.0033963653195, mean: 200.2, std: 340.3, worst: 593.1, n: 3}
    epe_px: {max: 1.4271584399514756, mean: 1.395, std: 0.01078, worst: 1.406, n: 3}
    epe_px[0.3-1m]: {max: 1.4747660595831347, mean: 1.402, std: 0.02427, worst: 1.418, n: 3}
    epe_px[1-2m]: {max: 1.2938888915050084, mean: 1.279, std: 0.00486, worst: 1.283, n: 3}
    epe_px[2-3m]: {max: 1.2340389707773063, mean: 1.21, std: 0.007887, worst: 1.216, n: 3}
    epe_px[3-4.5m]: {max: 2.4685197184970824, mean: 2.104, std: 0.1216, worst: 2.226, n: 3}
    occ_iou: {min: 0.031452456836688215, mean: 0.04416, std: 0.004235, worst: 0.04072, n: 3}
    occ_precision: {min: 0.2611275355283822, mean: 0.2962, std: 0.0117, worst: 0.2857, n: 3}
    occ_recall: {min: 0.4749598634731118, mean: 0.5502, std: 0.02508, worst: 0.5301, n: 3}
  cluttered-room-v2/v0/stereo@camera_yaw=0.005:
    bad0.5_pct: {max: 100.0052931894582, mean: 99.99, std: 0.004757, worst: 99.99, n: 3}
    bad1_pct: {max: 99.9973354320521, mean: 99.98, std: 0.006764, worst: 99.98, n: 3}
    bad2_pct: {max: 99.8652875486719, mean: 99.69, std: 0.05686, worst: 99.76, n: 3}
    bad2_pct[0.3-1m]: {max: 99.77845723590468, mean: 99.13, std: 0.2154, worst: 99.38, n: 3}
    bad2_pct[1-2m]: {max: 99.9705455764262, mean: 99.94, std: 0.01009, worst: 99.95, n: 3}
    bad2_pct[2-3m]: {max: 99.9713284802338, mean: 99.94, std: 0.01139, worst: 99.95, n: 3}
    bad2_pct[3-4.5m]: {max: 100.21814606328462, mean: 99.55, std: 0.2238, worst: 99.78, n: 3}
    bad3_pct: {max: 50.0760941340259, mean: 48.56, std: 0.5051, worst: 49.14, n: 3}
    d1_pct: {max: 50.0760941340259, mean: 48.56, std: 0.5051, worst: 49.14, n: 3}
    density_pct: {min: 92.73244077876227, mean: 92.97, std: 0.07757, worst: 92.9, n: 3}
    density_pct[0.3-1m]: {min: 92.50487193039623, mean: 92.56, std: 0.01794, worst: 92.54, n: 3}
    density_pct[1-2m]: {min: 97.4181413350905, mean: 97.65, std: 0.0758, worst: 97.56, n: 3}
    density_pct[2-3m]: {min: 95.94259097083972, mean: 96.54, std: 0.1978, worst: 96.31, n: 3}
    density_pct[3-4.5m]: {min: 60.69886289812107, mean: 63.1, std: 0.799, worst: 62.48, n: 3}
    depth_abs_bias_pct: {max: 10.619466421447742, mean: 10.62, std: 0.001467, worst: 10.62, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 6.038487712273204, mean: 5.959, std: 0.02658, worst: 5.979, n: 3}
    depth_abs_bias_pct[1-2m]: {max: 10.75988494103944, mean: 10.75, std: 0.003669, worst: 10.75, n: 3}
    depth_abs_bias_pct[2-3m]: {max: 16.852660788934614, mean: 16.83, std: 0.006026, worst: 16.84, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 25.853661446630714, mean: 25.56, std: 0.09845, worst: 25.66, n: 3}
    depth_absrel: {max: 0.22620568358665138, mean: 0.1522, std: 0.02468, worst: 0.1806, n: 3}
    depth_absrel[0.3-1m]: {max: 0.39704115421027764, mean: 0.1179, std: 0.09304, worst: 0.2253, n: 3}
    depth_absrel[1-2m]: {max: 0.12782120345763737, mean: 0.1146, std: 0.004423, worst: 0.1197, n: 3}
    depth_absrel[2-3m]: {max: 0.17710058806102688, mean: 0.1766, std: 0.000161, worst: 0.1768, n: 3}
    depth_absrel[3-4.5m]: {max: 0.418536838747739, mean: 0.3148, std: 0.03457, worst: 0.3541, n: 3}
    depth_delta1.25_pct: {min: 80.07554417337708, mean: 80.24, std: 0.05331, worst: 80.18, n: 3}
    depth_rmse_m: {max: 34.65507061580227, mean: 6.873, std: 9.261, worst: 17.57, n: 3}
    epe_px: {max: 3.1395599381092625, mean: 3.104, std: 0.01195, worst: 3.117, n: 3}
    epe_px[0.3-1m]: {max: 3.009765467628443, mean: 2.923, std: 0.02898, worst: 2.94, n: 3}
    epe_px[1-2m]: {max: 3.1079354852342127, mean: 3.09, std: 0.00599, worst: 3.095, n: 3}
    epe_px[2-3m]: {max: 2.954108379869479, mean: 2.945, std: 0.002905, worst: 2.947, n: 3}
    epe_px[3-4.5m]: {max: 3.9098580127205267, mean: 3.786, std: 0.04132, worst: 3.816, n: 3}
    occ_iou: {min: 0.001562550094741929, mean: 0.00518, std: 0.001206, worst: 0.003788, n: 3}
    occ_precision: {min: 0.047178044562415165, mean: 0.06137, std: 0.00473, worst: 0.05605, n: 3}
    occ_recall: {min: 0.02963356890367666, mean: 0.1984, std: 0.05626, worst: 0.1548, n: 3}
  cluttered-room-v2/v0/stereo@camera_yaw=0.01:
    bad0.5_pct: {max: 100.01279176838688, mean: 100.0, std: 0.00528, worst: 100.0, n: 3}
    bad1_pct: {max: 100.01871966105396, mean: 100.0, std: 0.007727, worst: 100.0, n: 3}
    bad2_pct: {max: 100.01975363435565, mean: 100.0, std: 0.008245, worst: 100.0, n: 3}
    bad2_pct[0.3-1m]: {max: 100.00317543483612, mean: 100.0, std: 0.001588, worst: 100.0, n: 3}
    bad2_pct[1-2m]: {max: 100.04195086458117, mean: 99.99, std: 0.01732, worst: 100.0, n: 3}
    bad2_pct[2-3m]: {max: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    bad2_pct[3-4.5m]: {max: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    bad3_pct: {max: 100.02285933874697, mean: 99.99, std: 0.01166, worst: 100.0, n: 3}
    d1_pct: {max: 100.02285933874697, mean: 99.99, std: 0.01166, worst: 100.0, n: 3}
    density_pct: {min: 92.37951162501734, mean: 92.66, std: 0.09188, worst: 92.58, n: 3}
    density_pct[0.3-1m]: {min: 92.10361119343092, mean: 92.26, std: 0.05297, worst: 92.2, n: 3}
    density_pct[1-2m]: {min: 96.96955459429697, mean: 97.14, std: 0.05831, worst: 97.08, n: 3}
    density_pct[2-3m]: {min: 95.71701605582348, mean: 96.39, std: 0.2246, worst: 96.24, n: 3}
    density_pct[3-4.5m]: {min: 58.179512502137264, mean: 63.57, std: 1.797, worst: 62.27, n: 3}
    depth_abs_bias_pct: {max: 19.390667187498032, mean: 19.34, std: 0.0162, worst: 19.35, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 11.31923063827601, mean: 11.17, std: 0.0495, worst: 11.21, n: 3}
    depth_abs_bias_pct[1-2m]: {max: 19.614023577043877, mean: 19.54, std: 0.02516, worst: 19.57, n: 3}
    depth_abs_bias_pct[2-3m]: {max: 28.81058990298198, mean: 28.8, std: 0.003455, worst: 28.8, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 40.83352983240517, mean: 40.63, std: 0.0683, worst: 40.69, n: 3}
    depth_absrel: {max: 0.2288905798572872, mean: 0.2256, std: 0.001091, worst: 0.2269, n: 3}
    depth_absrel[0.3-1m]: {max: 0.1279738401799593, mean: 0.1194, std: 0.002872, worst: 0.1226, n: 3}
    depth_absrel[1-2m]: {max: 0.20023395842884448, mean: 0.1998, std: 0.0001425, worst: 0.2, n: 3}
    depth_absrel[2-3m]: {max: 0.293765676405357, mean: 0.2934, std: 0.0001342, worst: 0.2935, n: 3}
    depth_absrel[3-4.5m]: {max: 0.4360114362311547, mean: 0.4333, std: 0.0009085, worst: 0.4341, n: 3}
    depth_delta1.25_pct: {min: 51.01295656985927, mean: 51.87, std: 0.2842, worst: 51.54, n: 3}
    depth_rmse_m: {max: 1.0672207368230053, mean: 1.018, std: 0.01654, worst: 1.037, n: 3}
    epe_px: {max: 6.071744955752319, mean: 6.033, std: 0.01297, worst: 6.048, n: 3}
    epe_px[0.3-1m]: {max: 5.686053812290463, mean: 5.609, std: 0.02581, worst: 5.638, n: 3}
    epe_px[1-2m]: {max: 6.1917713858765255, mean: 6.18, std: 0.00392, worst: 6.183, n: 3}
    epe_px[2-3m]: {max: 5.736958006913188, mean: 5.72, std: 0.005795, worst: 5.726, n: 3}
    epe_px[3-4.5m]: {max: 6.847529228202222, mean: 6.695, std: 0.05075, worst: 6.742, n: 3}
    occ_iou: {min: 0.0014182323571638924, mean: 0.007378, std: 0.001987, worst: 0.005085, n: 3}
    occ_precision: {min: 0.05665511449375527, mean: 0.06049, std: 0.001278, worst: 0.05906, n: 3}
    occ_recall: {min: 0.18823529411764706, mean: 0.1882, std: 0.0, worst: 0.1882, n: 3}
  cluttered-room-v2/v1/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 5.281370849898478, mean: 5.281, std: 6.28e-16, worst: 5.281, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 5.107484662254864, mean: 5.057, std: 0.01683, worst: 5.07, n: 3}
  cluttered-room-v2/v1/stereo:
    bad0.5_pct: {max: 10.511423717242202, mean: 9.879, std: 0.2109, worst: 10.09, n: 3}
    bad1_pct: {max: 8.748251672716357, mean: 8.558, std: 0.06348, worst: 8.628, n: 3}
    bad2_pct: {max: 8.360193505598556, mean: 8.193, std: 0.05568, worst: 8.243, n: 3}
    bad2_pct[0.3-1m]: {max: 7.765738108193853, mean: 7.727, std: 0.01291, worst: 7.742, n: 3}
    bad2_pct[1-2m]: {max: 9.722611568992622, mean: 8.982, std: 0.2468, worst: 9.236, n: 3}
    bad2_pct[2-3m]: {max: 1.9409865261952026, mean: 1.428, std: 0.1709, worst: 1.615, n: 3}
    bad2_pct[3-4.5m]: {max: 24.623834684715327, mean: 17.68, std: 2.314, worst: 20.06, n: 3}
    bad3_pct: {max: 8.352934762957936, mean: 8.045, std: 0.1026, worst: 8.129, n: 3}
    d1_pct: {max: 8.352934762957936, mean: 8.045, std: 0.1026, worst: 8.129, n: 3}
    density_pct: {min: 92.87243562722607, mean: 93.14, std: 0.09075, worst: 93.04, n: 3}
    density_pct[0.3-1m]: {min: 92.66278038820187, mean: 92.79, std: 0.04325, worst: 92.75, n: 3}
    density_pct[1-2m]: {min: 91.21210833636073, mean: 91.79, std: 0.1941, worst: 91.59, n: 3}
    density_pct[2-3m]: {min: 98.8759359978064, mean: 99.32, std: 0.1467, worst: 99.15, n: 3}
    density_pct[3-4.5m]: {min: 80.48020078907571, mean: 88.36, std: 2.626, worst: 85.42, n: 3}
    depth_abs_bias_pct: {max: 0.007412365781121159, mean: 0.001569, std: 0.001948, worst: 0.003809, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.009053817289936992, mean: 0.005247, std: 0.001269, worst: 0.006512,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.0036850149465932017, mean: 0.001587, std: 0.0006993, worst: 0.002069,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.204521228748099, mean: 0.04686, std: 0.05255, worst: 0.1067, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.3359698258935374, mean: 0.1945, std: 0.04716, worst: 0.225, n: 3}
    depth_absrel: {max: 0.3799520719156389, mean: 0.1015, std: 0.09281, worst: 0.2087, n: 3}
    depth_absrel[0.3-1m]: {max: 0.12315949441446802, mean: 0.062, std: 0.02039, worst: 0.08544, n: 3}
    depth_absrel[1-2m]: {max: 0.8893984060559565, mean: 0.1959, std: 0.2312, worst: 0.4628, n: 3}
    depth_absrel[2-3m]: {max: 0.011914980894859028, mean: 0.008751, std: 0.001055, worst: 0.009955, n: 3}
    depth_absrel[3-4.5m]: {max: 0.05827560121324917, mean: 0.04462, std: 0.004553, worst: 0.04833, n: 3}
    depth_delta1.25_pct: {min: 91.78835605035385, mean: 91.88, std: 0.02937, worst: 91.85, n: 3}
    depth_rmse_m: {max: 143.60344132205773, mean: 27.92, std: 38.56, worst: 72.43, n: 3}
    epe_px: {max: 0.2778663041932944, mean: 0.2688, std: 0.003007, worst: 0.2708, n: 3}
    epe_px[0.3-1m]: {max: 0.3385597471530526, mean: 0.2933, std: 0.01508, worst: 0.3107, n: 3}
    epe_px[1-2m]: {max: 0.282076835865435, mean: 0.2298, std: 0.01741, worst: 0.2485, n: 3}
    epe_px[2-3m]: {max: 0.1919463827972378, mean: 0.1328, std: 0.01971, worst: 0.1544, n: 3}
    epe_px[3-4.5m]: {max: 0.6138162269574484, mean: 0.5123, std: 0.03385, worst: 0.5514, n: 3}
    occ_iou: {min: 0.36380593081686896, mean: 0.4792, std: 0.03846, worst: 0.4514, n: 3}
    occ_precision: {min: 0.7035938824274707, mean: 0.8342, std: 0.04353, worst: 0.8058, n: 3}
    occ_recall: {min: 0.9350516603371689, mean: 0.9789, std: 0.01462, worst: 0.962, n: 3}
  cluttered-room-v2/v2/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 5.538023886700076, mean: 5.323, std: 0.07174, worst: 5.406, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 5.523909169000638, mean: 5.137, std: 0.1291, worst: 5.286, n: 3}
  cluttered-room-v2/v2/stereo:
    bad0.5_pct: {max: 10.414007019172285, mean: 9.951, std: 0.1542, worst: 10.12, n: 3}
    bad1_pct: {max: 8.894502907404643, mean: 8.678, std: 0.0721, worst: 8.761, n: 3}
    bad2_pct: {max: 8.489880402310936, mean: 8.3, std: 0.06344, worst: 8.362, n: 3}
    bad2_pct[0.3-1m]: {max: 7.936605189327785, mean: 7.767, std: 0.05664, worst: 7.824, n: 3}
    bad2_pct[1-2m]: {max: 11.172989907805174, mean: 7.409, std: 1.255, worst: 8.228, n: 3}
    bad2_pct[2-3m]: {max: 5.465153410309779, mean: 2.964, std: 0.8337, worst: 3.844, n: 3}
    bad2_pct[3-4.5m]: {max: 76.36448258583268, mean: 26.66, std: 16.57, worst: 45.59, n: 3}
    bad3_pct: {max: 8.263174570759945, mean: 8.1, std: 0.05424, worst: 8.134, n: 3}
    d1_pct: {max: 8.263174570759945, mean: 8.1, std: 0.05424, worst: 8.134, n: 3}
    density_pct: {min: 92.58209465397091, mean: 93.05, std: 0.1561, worst: 92.9, n: 3}
    density_pct[0.3-1m]: {min: 92.62019231105349, mean: 92.75, std: 0.04324, worst: 92.7, n: 3}
    density_pct[1-2m]: {min: 90.07313584352208, mean: 93.15, std: 1.026, worst: 92.4, n: 3}
    density_pct[2-3m]: {min: 95.55928245866436, mean: 98.07, std: 0.836, worst: 97.19, n: 3}
    density_pct[3-4.5m]: {min: 33.11811657348414, mean: 78.77, std: 15.22, worst: 61.27, n: 3}
    depth_abs_bias_pct: {max: 0.007420030613822637, mean: 0.001617, std: 0.001934, worst: 0.003789, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.010475349506462981, mean: 0.006453, std: 0.001341, worst: 0.007917,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.0036503727554599427, mean: 0.00124, std: 0.0008034, worst: 0.001869,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.1786443631402162, mean: 0.04423, std: 0.0448, worst: 0.09552, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.16375628544073792, mean: 0.1287, std: 0.0117, worst: 0.1393, n: 3}
    depth_absrel: {max: 0.09996141350050135, mean: 0.06398, std: 0.01199, worst: 0.07412, n: 3}
    depth_absrel[0.3-1m]: {max: 0.1789169252956458, mean: 0.143, std: 0.01196, worst: 0.1526, n: 3}
    depth_absrel[1-2m]: {max: 0.10453785861717088, mean: 0.03175, std: 0.02426, worst: 0.05155, n: 3}
    depth_absrel[2-3m]: {max: 0.03205352893205056, mean: 0.01352, std: 0.006177, worst: 0.02065, n: 3}
    depth_absrel[3-4.5m]: {max: 0.29333091716138165, mean: 0.08307, std: 0.07009, worst: 0.1639, n: 3}
    depth_delta1.25_pct: {min: 91.50419201439699, mean: 91.72, std: 0.07183, worst: 91.65, n: 3}
    depth_rmse_m: {max: 17.006432670251304, mean: 10.5, std: 2.168, worst: 12.02, n: 3}
    epe_px: {max: 0.3402119805768785, mean: 0.2689, std: 0.02376, worst: 0.2868, n: 3}
    epe_px[0.3-1m]: {max: 0.35735999912648164, mean: 0.29, std: 0.02247, worst: 0.3048, n: 3}
    epe_px[1-2m]: {max: 0.3467769913996235, mean: 0.1642, std: 0.06085, worst: 0.218, n: 3}
    epe_px[2-3m]: {max: 0.18583244239566135, mean: 0.1677, std: 0.006039, worst: 0.1739, n: 3}
    epe_px[3-4.5m]: {max: 1.308521338368213, mean: 0.7064, std: 0.2007, worst: 0.9329, n: 3}
    occ_iou: {min: 0.45159775912893607, mean: 0.4879, std: 0.01209, worst: 0.4741, n: 3}
    occ_precision: {min: 0.7590088989371575, mean: 0.8503, std: 0.03042, worst: 0.8258, n: 3}
    occ_recall: {min: 0.8505056687897778, mean: 0.9581, std: 0.03586, worst: 0.9186, n: 3}
  corridor-gap-v2/v0/episode-oracle:
    collision_moving_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_static_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    distance_to_goal_m: {max: 0.20243010849283072, mean: 0.2024, std: 0.0, worst: 0.2024, n: 3}
    evasions: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_calibration_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_perception_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_planning_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    left_world_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    min_clearance_m: {min: 0.08249716627945614, mean: 0.0825, std: 0.0, worst: 0.0825, n: 3}
    path_length_m: {max: 5.299646319507764, mean: 5.3, std: 0.0, worst: 5.3, n: 3}
    provisional_steps: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    recoveries: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    reward_total: {min: 14.207569891507177, mean: 14.21, std: 0.0, worst: 14.21, n: 3}
    safety_stops: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    spl: {min: 0.990632144766903, mean: 0.9906, std: 0.0, worst: 0.9906, n: 3}
    stopped_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    success_rate: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    time_to_goal_s: {max: 10.899999999999244, mean: 10.9, std: 0.0, worst: 10.9, n: 3}
    timeout_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
  corridor-gap-v2/v0/episode-stereo:
    bad2_pct_mean: {max: 8.810716839451654, mean: 7.935, std: 0.292, worst: 8.116, n: 3}
    collision_moving_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_static_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    density_pct_mean: {min: 91.88846562640342, mean: 92.7, std: 0.2717, worst: 92.53, n: 3}
    distance_to_goal_m: {max: 0.24008849461113127, mean: 0.2105, std: 0.009865, worst: 0.2219, n: 3}
    epe_px_mean: {max: 0.3796700705491675, mean: 0.322, std: 0.01922, worst: 0.3353, n: 3}
    evasions: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_calibration_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_perception_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_planning_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    left_world_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    min_clearance_m: {min: 0.04572962448816847, mean: 0.07877, std: 0.01101, worst: 0.06699, n: 3}
    occ_iou_mean: {min: 0.3449561250644337, mean: 0.4071, std: 0.0207, worst: 0.3832, n: 3}
    occ_precision_final: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    occ_precision_mean: {min: 0.9751754190048542, mean: 0.9794, std: 0.001407, worst: 0.9783, n: 3}
    occ_recall_final: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    occ_recall_mean: {min: 0.9884535721132967, mean: 0.9918, std: 0.001116, worst: 0.991, n: 3}
    path_length_m: {max: 5.938713644375716, mean: 5.576, std: 0.1209, worst: 5.646, n: 3}
    provisional_steps: {max: 6.196152422706632, mean: 1.0, std: 1.732, worst: 3.0, n: 3}
    recoveries: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    reward_total: {min: 13.939004131542577, mean: 14.01, std: 0.0235, worst: 13.99, n: 3}
    safety_stops: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    spl: {min: 0.8797892096425247, mean: 0.9419, std: 0.02069, worst: 0.9298, n: 3}
    spl_vs_oracle: {min: 0.8881088851094574, mean: 0.9508, std: 0.02088, worst: 0.9386, n: 3}
    stopped_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    success_rate: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    time_to_goal_s: {max: 13.319615242269641, mean: 12.8, std: 0.1732, worst: 12.9, n: 3}
    timeout_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
  corridor-gap-v2/v0/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 5.45, mean: 5.45, std: 0.0, worst: 5.45, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 5.45, mean: 5.45, std: 0.0, worst: 5.45, n: 3}
  corridor-gap-v2/v0/stereo:
    bad0.5_pct: {max: 8.015718010776157, mean: 7.766, std: 0.08322, worst: 7.861, n: 3}
    bad1_pct: {max: 6.581036877161049, mean: 6.469, std: 0.03751, worst: 6.494, n: 3}
    bad2_pct: {max: 6.4520422090575185, mean: 6.362, std: 0.03014, worst: 6.383, n: 3}
    bad2_pct[0.3-1m]: {max: 7.9112657655078, mean: 7.799, std: 0.03749, worst: 7.842, n: 3}
    bad2_pct[1-2m]: {max: 9.726576852646742, mean: 9.639, std: 0.02911, worst: 9.659, n: 3}
    bad2_pct[2-3m]: {max: 0.38493007253865036, mean: 0.2663, std: 0.03953, worst: 0.3115, n: 3}
    bad2_pct[3-4.5m]: {max: 46.456188105673576, mean: 37.33, std: 3.043, worst: 40.44, n: 3}
    bad3_pct: {max: 6.4351804434581785, mean: 6.343, std: 0.0307, worst: 6.368, n: 3}
    d1_pct: {max: 6.4351804434581785, mean: 6.343, std: 0.0307, worst: 6.368, n: 3}
    density_pct: {min: 94.06931296099583, mean: 94.35, std: 0.09285, worst: 94.25, n: 3}
    density_pct[0.3-1m]: {min: 92.65901145577645, mean: 92.72, std: 0.0219, worst: 92.71, n: 3}
    density_pct[1-2m]: {min: 91.01035769186711, mean: 91.51, std: 0.1675, worst: 91.32, n: 3}
    density_pct[2-3m]: {min: 99.75374389893243, mean: 99.8, std: 0.0162, worst: 99.79, n: 3}
    density_pct[3-4.5m]: {min: 54.8761403554559, mean: 66.99, std: 4.039, worst: 62.4, n: 3}
    depth_abs_bias_pct: {max: 0.01987828720158394, mean: 0.01457, std: 0.001768, worst: 0.0166, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.008211816120709215, mean: 0.006271, std: 0.0006469, worst: 0.006747,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.02033120745102801, mean: 0.006022, std: 0.00477, worst: 0.009931,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.07736317559512204, mean: 0.06451, std: 0.004284, worst: 0.06942,
      n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 1.6002646427554508, mean: 0.8382, std: 0.254, worst: 1.117, n: 3}
    depth_absrel: {max: 0.21825978512737237, mean: 0.1275, std: 0.03025, worst: 0.158, n: 3}
    depth_absrel[0.3-1m]: {max: 0.2111882367456216, mean: 0.08201, std: 0.04306, worst: 0.1227, n: 3}
    depth_absrel[1-2m]: {max: 0.49821808360409486, mean: 0.2848, std: 0.07114, worst: 0.3654, n: 3}
    depth_absrel[2-3m]: {max: 0.008734394256368613, mean: 0.00767, std: 0.0003548, worst: 0.008025, n: 3}
    depth_absrel[3-4.5m]: {max: 0.06328540372452819, mean: 0.041, std: 0.007428, worst: 0.04847, n: 3}
    depth_delta1.25_pct: {min: 93.5671541105598, mean: 93.65, std: 0.02786, worst: 93.63, n: 3}
    depth_rmse_m: {max: 52.46784421580222, mean: 21.45, std: 10.34, worst: 32.61, n: 3}
    epe_px: {max: 0.3261362003151357, mean: 0.2619, std: 0.02141, worst: 0.2806, n: 3}
    epe_px[0.3-1m]: {max: 0.29651209234642956, mean: 0.2825, std: 0.004679, worst: 0.2877, n: 3}
    epe_px[1-2m]: {max: 0.49286683459268654, mean: 0.3542, std: 0.04621, worst: 0.3926, n: 3}
    epe_px[2-3m]: {max: 0.2431532958311571, mean: 0.1441, std: 0.03301, worst: 0.1813, n: 3}
    epe_px[3-4.5m]: {max: 0.6846142744889978, mean: 0.434, std: 0.08353, worst: 0.5191, n: 3}
    occ_iou: {min: 0.3965102230372261, mean: 0.4056, std: 0.003028, worst: 0.4038, n: 3}
    occ_precision: {min: 0.9215689018924419, mean: 0.9435, std: 0.007309, worst: 0.9351, n: 3}
    occ_recall: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
  corridor-gap-v2/v1/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 5.45, mean: 5.45, std: 0.0, worst: 5.45, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 5.45, mean: 5.45, std: 0.0, worst: 5.45, n: 3}
  corridor-gap-v2/v1/stereo:
    bad0.5_pct: {max: 8.22856610691123, mean: 7.714, std: 0.1714, worst: 7.815, n: 3}
    bad1_pct: {max: 6.5933130496665635, mean: 6.527, std: 0.02205, worst: 6.553, n: 3}
    bad2_pct: {max: 6.500416918067051, mean: 6.422, std: 0.02629, worst: 6.452, n: 3}
    bad2_pct[0.3-1m]: {max: 8.13622747936206, mean: 7.813, std: 0.1076, worst: 7.938, n: 3}
    bad2_pct[1-2m]: {max: 9.84878751544939, mean: 9.705, std: 0.04792, worst: 9.754, n: 3}
    bad2_pct[2-3m]: {max: 0.506631197243655, mean: 0.2348, std: 0.09061, worst: 0.2891, n: 3}
    bad2_pct[3-4.5m]: {max: 63.702396490158876, mean: 36.26, std: 9.149, worst: 44.74, n: 3}
    bad3_pct: {max: 6.476627991027967, mean: 6.405, std: 0.02371, worst: 6.433, n: 3}
    d1_pct: {max: 6.476627991027967, mean: 6.405, std: 0.02371, worst: 6.433, n: 3}
    density_pct: {min: 94.12392451235506, mean: 94.3, std: 0.05945, worst: 94.26, n: 3}
    density_pct[0.3-1m]: {min: 92.31582578175312, mean: 92.67, std: 0.1185, worst: 92.53, n: 3}
    density_pct[1-2m]: {min: 91.12341792981003, mean: 91.51, std: 0.1273, worst: 91.41, n: 3}
    density_pct[2-3m]: {min: 99.55627417073312, mean: 99.79, std: 0.07844, worst: 99.72, n: 3}
    density_pct[3-4.5m]: {min: 39.16537552372942, mean: 67.3, std: 9.378, worst: 59.22, n: 3}
    depth_abs_bias_pct: {max: 0.01448066929490343, mean: 0.01006, std: 0.001472, worst: 0.01097, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.008442895425936936, mean: 0.006109, std: 0.0007781, worst: 0.006925,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.009368892476041788, mean: 0.003129, std: 0.00208, worst: 0.005305,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.10825024931721798, mean: 0.04975, std: 0.0195, worst: 0.06874, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 1.1352329810916308, mean: 0.6583, std: 0.159, worst: 0.8275, n: 3}
    depth_absrel: {max: 0.2927330524047233, mean: 0.1538, std: 0.04632, worst: 0.1902, n: 3}
    depth_absrel[0.3-1m]: {max: 0.18620747383778258, mean: 0.09808, std: 0.02938, worst: 0.1285, n: 3}
    depth_absrel[1-2m]: {max: 0.7105663976783383, mean: 0.346, std: 0.1215, worst: 0.4255, n: 3}
    depth_absrel[2-3m]: {max: 0.007579409171196479, mean: 0.007205, std: 0.0001249, worst: 0.007344, n: 3}
    depth_absrel[3-4.5m]: {max: 0.051639198027221445, mean: 0.03585, std: 0.005262, worst: 0.04145, n: 3}
    depth_delta1.25_pct: {min: 93.51700054077206, mean: 93.59, std: 0.02386, worst: 93.56, n: 3}
    depth_rmse_m: {max: 44.54702618265676, mean: 21.75, std: 7.598, worst: 29.01, n: 3}
    epe_px: {max: 0.27781010731408384, mean: 0.254, std: 0.00794, worst: 0.2591, n: 3}
    epe_px[0.3-1m]: {max: 0.2895368019732336, mean: 0.273, std: 0.005496, worst: 0.2786, n: 3}
    epe_px[1-2m]: {max: 0.4739391414793763, mean: 0.3786, std: 0.03177, worst: 0.4142, n: 3}
    epe_px[2-3m]: {max: 0.1874351409455159, mean: 0.1036, std: 0.02795, worst: 0.1359, n: 3}
    epe_px[3-4.5m]: {max: 0.5623656782629252, mean: 0.3835, std: 0.05961, worst: 0.4463, n: 3}
    occ_iou: {min: 0.3981836851800938, mean: 0.4042, std: 0.002016, worst: 0.4025, n: 3}
    occ_precision: {min: 0.8856253426265043, mean: 0.9213, std: 0.01188, worst: 0.9119, n: 3}
    occ_recall: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
  corridor-gap-v2/v2/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 5.45, mean: 5.45, std: 0.0, worst: 5.45, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 5.45, mean: 5.45, std: 0.0, worst: 5.45, n: 3}
  corridor-gap-v2/v2/stereo:
    bad0.5_pct: {max: 7.859535989411106, mean: 7.735, std: 0.04144, worst: 7.761, n: 3}
    bad1_pct: {max: 6.692531180929971, mean: 6.46, std: 0.07761, worst: 6.511, n: 3}
    bad2_pct: {max: 6.601215292674849, mean: 6.361, std: 0.08011, worst: 6.414, n: 3}
    bad2_pct[0.3-1m]: {max: 7.941364149986996, mean: 7.829, std: 0.03745, worst: 7.869, n: 3}
    bad2_pct[1-2m]: {max: 9.780257462438648, mean: 9.633, std: 0.04893, worst: 9.669, n: 3}
    bad2_pct[2-3m]: {max: 0.17308820844030268, mean: 0.1319, std: 0.01374, worst: 0.1463, n: 3}
    bad2_pct[3-4.5m]: {max: 48.38336627645358, mean: 35.0, std: 4.46, worst: 39.61, n: 3}
    bad3_pct: {max: 6.584708109209917, mean: 6.346, std: 0.07952, worst: 6.401, n: 3}
    d1_pct: {max: 6.584708109209917, mean: 6.346, std: 0.07952, worst: 6.401, n: 3}
    density_pct: {min: 94.08627566991933, mean: 94.33, std: 0.08287, worst: 94.27, n: 3}
    density_pct[0.3-1m]: {min: 92.52452041501053, mean: 92.67, std: 0.04732, worst: 92.62, n: 3}
    density_pct[1-2m]: {min: 91.28518920459915, mean: 91.52, std: 0.07916, worst: 91.44, n: 3}
    density_pct[2-3m]: {min: 99.81169924349831, mean: 99.88, std: 0.0236, worst: 99.86, n: 3}
    density_pct[3-4.5m]: {min: 57.65476767909703, mean: 68.77, std: 3.704, worst: 64.5, n: 3}
    depth_abs_bias_pct: {max: 0.019974029403988316, mean: 0.01087, std: 0.003034, worst: 0.01375, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.012505454240948358, mean: 0.005628, std: 0.002293, worst: 0.008199,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.009787414373582059, mean: 0.002225, std: 0.002521, worst: 0.005052,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.08032854760009807, mean: 0.05387, std: 0.008821, worst: 0.06141,
      n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.9669671989391175, mean: 0.6154, std: 0.1172, worst: 0.7487, n: 3}
    depth_absrel: {max: 0.180757597785066, mean: 0.1083, std: 0.02415, worst: 0.1361, n: 3}
    depth_absrel[0.3-1m]: {max: 0.30539007795771067, mean: 0.06821, std: 0.07906, worst: 0.1591, n: 3}
    depth_absrel[1-2m]: {max: 0.29504196093065815, mean: 0.241, std: 0.01803, worst: 0.2587, n: 3}
    depth_absrel[2-3m]: {max: 0.007903227014659484, mean: 0.007234, std: 0.000223, worst: 0.007489, n: 3}
    depth_absrel[3-4.5m]: {max: 0.06250585061549623, mean: 0.03517, std: 0.009112, worst: 0.04336, n: 3}
    depth_delta1.25_pct: {min: 93.40736999935761, mean: 93.65, std: 0.07978, worst: 93.59, n: 3}
    depth_rmse_m: {max: 24.621526399949047, mean: 11.66, std: 4.32, worst: 16.56, n: 3}
    epe_px: {max: 0.26346063374584494, mean: 0.2468, std: 0.005556, worst: 0.2531, n: 3}
    epe_px[0.3-1m]: {max: 0.3003873595151162, mean: 0.2837, std: 0.00555, worst: 0.2894, n: 3}
    epe_px[1-2m]: {max: 0.4611523148969137, mean: 0.3617, std: 0.03314, worst: 0.3892, n: 3}
    epe_px[2-3m]: {max: 0.15746557152906177, mean: 0.09874, std: 0.01957, worst: 0.1213, n: 3}
    epe_px[3-4.5m]: {max: 0.6733921123011498, mean: 0.373, std: 0.1001, worst: 0.4589, n: 3}
    occ_iou: {min: 0.3817653802159121, mean: 0.4074, std: 0.00856, worst: 0.4013, n: 3}
    occ_precision: {min: 0.8860512292021883, mean: 0.9322, std: 0.01538, worst: 0.9156, n: 3}
    occ_recall: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
  empty-room-v2/v0/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 3.9500000000000024, mean: 3.95, std: 5.439e-16, worst: 3.95, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 3.9500000000000024, mean: 3.95, std: 5.439e-16, worst: 3.95, n: 3}
  empty-room-v2/v0/stereo:
    bad0.5_pct: {max: 7.594294930004405, mean: 6.809, std: 0.2618, worst: 7.097, n: 3}
    bad1_pct: {max: 7.127357793463774, mean: 6.408, std: 0.2398, worst: 6.676, n: 3}
    bad2_pct: {max: 6.990195060450517, mean: 6.277, std: 0.2378, worst: 6.544, n: 3}
    bad2_pct[0.3-1m]: {max: 7.988995836451739, mean: 7.752, std: 0.07897, worst: 7.838, n: 3}
    bad2_pct[1-2m]: {max: 4.727949355306505, mean: 4.659, std: 0.02307, worst: 4.685, n: 3}
    bad2_pct[2-3m]: {max: 5.19028612436421, mean: 4.752, std: 0.1459, worst: 4.913, n: 3}
    bad2_pct[3-4.5m]: {max: 36.022737684712226, mean: 30.19, std: 1.943, worst: 32.34, n: 3}
    bad3_pct: {max: 6.972432791587476, mean: 6.254, std: 0.2394, worst: 6.523, n: 3}
    d1_pct: {max: 6.972432791587476, mean: 6.254, std: 0.2394, worst: 6.523, n: 3}
    density_pct: {min: 93.77342372794779, mean: 94.29, std: 0.1712, worst: 94.09, n: 3}
    density_pct[0.3-1m]: {min: 92.40040686106212, mean: 92.73, std: 0.1083, worst: 92.6, n: 3}
    density_pct[1-2m]: {min: 95.95430457562956, mean: 96.0, std: 0.01493, worst: 95.98, n: 3}
    density_pct[2-3m]: {min: 95.47938906590551, mean: 96.26, std: 0.2589, worst: 95.98, n: 3}
    density_pct[3-4.5m]: {min: 70.24692176232095, mean: 73.22, std: 0.9909, worst: 72.12, n: 3}
    depth_abs_bias_pct: {max: 0.0076767777817301625, mean: 0.003025, std: 0.00155, worst: 0.004815, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.010902549986586227, mean: 0.006036, std: 0.001622, worst: 0.00706,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.014622803650683261, mean: 0.008254, std: 0.002123, worst: 0.01006,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.10732632897051364, mean: 0.06046, std: 0.01562, worst: 0.07834,
      n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.10663983859893582, mean: 0.05249, std: 0.01805, worst: 0.07186,
      n: 3}
    depth_absrel: {max: 0.16764425596346227, mean: 0.05327, std: 0.03812, worst: 0.09628, n: 3}
    depth_absrel[0.3-1m]: {max: 0.47452268183908736, mean: 0.09595, std: 0.1262, worst: 0.2407, n: 3}
    depth_absrel[1-2m]: {max: 0.06565284647036596, mean: 0.03544, std: 0.01007, worst: 0.04527, n: 3}
    depth_absrel[2-3m]: {max: 0.07439959428951272, mean: 0.03143, std: 0.01432, worst: 0.0469, n: 3}
    depth_absrel[3-4.5m]: {max: 0.5403416178647489, mean: 0.2304, std: 0.1033, worst: 0.2952, n: 3}
    depth_delta1.25_pct: {min: 93.01392209438451, mean: 93.73, std: 0.2392, worst: 93.46, n: 3}
    depth_rmse_m: {max: 41.5618811032771, mean: 12.92, std: 9.548, worst: 22.2, n: 3}
    epe_px: {max: 0.19917854274868185, mean: 0.1863, std: 0.004302, worst: 0.1912, n: 3}
    epe_px[0.3-1m]: {max: 0.29288820436953605, mean: 0.2656, std: 0.009095, worst: 0.2717, n: 3}
    epe_px[1-2m]: {max: 0.2279807092753638, mean: 0.2101, std: 0.00595, worst: 0.2148, n: 3}
    epe_px[2-3m]: {max: 0.30406106544538225, mean: 0.2247, std: 0.02644, worst: 0.2541, n: 3}
    epe_px[3-4.5m]: {max: 0.7903301704319088, mean: 0.4665, std: 0.108, worst: 0.585, n: 3}
    occ_iou: {min: 0.21428571428571427, mean: 0.2143, std: 0.0, worst: 0.2143, n: 3}
    occ_precision: {min: 0.8181818181818182, mean: 0.8182, std: 0.0, worst: 0.8182, n: 3}
    occ_recall: {min: 0.8333333333333334, mean: 0.8333, std: 0.0, worst: 0.8333, n: 3}
  empty-room-v2/v1/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 3.9500000000000024, mean: 3.95, std: 5.439e-16, worst: 3.95, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 3.9500000000000024, mean: 3.95, std: 5.439e-16, worst: 3.95, n: 3}
  empty-room-v2/v1/stereo:
    bad0.5_pct: {max: 7.230434412797138, mean: 6.576, std: 0.2181, worst: 6.793, n: 3}
    bad1_pct: {max: 6.671292521108024, mean: 6.105, std: 0.1888, worst: 6.258, n: 3}
    bad2_pct: {max: 6.588142397115893, mean: 6.0, std: 0.1959, worst: 6.161, n: 3}
    bad2_pct[0.3-1m]: {max: 7.8284841078568, mean: 7.707, std: 0.04048, worst: 7.753, n: 3}
    bad2_pct[1-2m]: {max: 4.764159006278225, mean: 4.64, std: 0.04123, worst: 4.688, n: 3}
    bad2_pct[2-3m]: {max: 5.841707118324238, mean: 4.659, std: 0.3941, worst: 5.099, n: 3}
    bad2_pct[3-4.5m]: {max: 25.748353565501766, mean: 15.28, std: 3.49, worst: 18.62, n: 3}
    bad3_pct: {max: 6.586728829151656, mean: 5.99, std: 0.1989, worst: 6.151, n: 3}
    d1_pct: {max: 6.586728829151656, mean: 5.99, std: 0.1989, worst: 6.151, n: 3}
    density_pct: {min: 94.06017784042362, mean: 94.65, std: 0.1951, worst: 94.45, n: 3}
    density_pct[0.3-1m]: {min: 92.72825247889685, mean: 92.78, std: 0.01874, worst: 92.77, n: 3}
    density_pct[1-2m]: {min: 95.87418113651424, mean: 96.07, std: 0.06641, worst: 96.03, n: 3}
    density_pct[2-3m]: {min: 95.02473219801813, mean: 96.73, std: 0.5698, worst: 96.08, n: 3}
    density_pct[3-4.5m]: {min: 77.69869770607632, mean: 86.87, std: 3.056, worst: 83.89, n: 3}
    depth_abs_bias_pct: {max: 0.009934741972330947, mean: 0.005296, std: 0.001546, worst: 0.007053, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.009390216565173887, mean: 0.007691, std: 0.0005663, worst: 0.008345,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.016638782056408466, mean: 0.01064, std: 0.002001, worst: 0.01232,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.08001483829651841, mean: 0.02558, std: 0.01814, worst: 0.04277,
      n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.07918462903464765, mean: 0.03255, std: 0.01554, worst: 0.04337,
      n: 3}
    depth_absrel: {max: 0.18283049061707388, mean: 0.07043, std: 0.03747, worst: 0.09979, n: 3}
    depth_absrel[0.3-1m]: {max: 0.2664479504675925, mean: 0.08033, std: 0.06204, worst: 0.1512, n: 3}
    depth_absrel[1-2m]: {max: 0.3896890908753522, mean: 0.08395, std: 0.1019, worst: 0.2016, n: 3}
    depth_absrel[2-3m]: {max: 0.22407975061650845, mean: 0.05325, std: 0.05694, worst: 0.1187, n: 3}
    depth_absrel[3-4.5m]: {max: 0.7466340504708521, mean: 0.2203, std: 0.1754, worst: 0.4199, n: 3}
    depth_delta1.25_pct: {min: 93.41998780012271, mean: 94.01, std: 0.1955, worst: 93.85, n: 3}
    depth_rmse_m: {max: 182.05296257917948, mean: 34.65, std: 49.13, worst: 91.29, n: 3}
    epe_px: {max: 0.2338347057635661, mean: 0.1996, std: 0.0114, worst: 0.2126, n: 3}
    epe_px[0.3-1m]: {max: 0.3839555114542835, mean: 0.2818, std: 0.03404, worst: 0.3211, n: 3}
    epe_px[1-2m]: {max: 0.2590623321724968, mean: 0.2204, std: 0.0129, worst: 0.2326, n: 3}
    epe_px[2-3m]: {max: 0.3809714133996941, mean: 0.2804, std: 0.03351, worst: 0.3022, n: 3}
    epe_px[3-4.5m]: {max: 0.44176664012345945, mean: 0.3049, std: 0.04564, worst: 0.3404, n: 3}
    occ_iou: {min: 0.44091438338169525, mean: 0.4777, std: 0.01225, worst: 0.4706, n: 3}
    occ_precision: {min: 0.9374126017908422, mean: 0.9899, std: 0.0175, worst: 0.9697, n: 3}
    occ_recall: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
  empty-room-v2/v2/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 3.9500000000000024, mean: 3.95, std: 5.439e-16, worst: 3.95, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 3.9500000000000024, mean: 3.95, std: 5.439e-16, worst: 3.95, n: 3}
  empty-room-v2/v2/stereo:
    bad0.5_pct: {max: 7.414321070716724, mean: 6.823, std: 0.197, worst: 7.048, n: 3}
    bad1_pct: {max: 6.645435747773364, mean: 6.178, std: 0.1557, worst: 6.348, n: 3}
    bad2_pct: {max: 6.4682808779831715, mean: 6.058, std: 0.1366, worst: 6.212, n: 3}
    bad2_pct[0.3-1m]: {max: 7.94176924319149, mean: 7.795, std: 0.04898, worst: 7.845, n: 3}
    bad2_pct[1-2m]: {max: 4.803732613455812, mean: 4.637, std: 0.05555, worst: 4.686, n: 3}
    bad2_pct[2-3m]: {max: 5.564392501474343, mean: 4.56, std: 0.3349, worst: 4.946, n: 3}
    bad2_pct[3-4.5m]: {max: 31.529287817435986, mean: 19.9, std: 3.878, worst: 24.29, n: 3}
    bad3_pct: {max: 6.440958900677575, mean: 6.04, std: 0.1337, worst: 6.19, n: 3}
    d1_pct: {max: 6.440958900677575, mean: 6.04, std: 0.1337, worst: 6.19, n: 3}
    density_pct: {min: 93.89273261497142, mean: 94.57, std: 0.2271, worst: 94.34, n: 3}
    density_pct[0.3-1m]: {min: 92.5774019818358, mean: 92.74, std: 0.05576, worst: 92.7, n: 3}
    density_pct[1-2m]: {min: 96.00177526294138, mean: 96.02, std: 0.007323, worst: 96.02, n: 3}
    density_pct[2-3m]: {min: 95.60617879752536, mean: 96.47, std: 0.2882, worst: 96.18, n: 3}
    density_pct[3-4.5m]: {min: 71.10480340493235, mean: 83.09, std: 3.995, worst: 78.48, n: 3}
    depth_abs_bias_pct: {max: 0.007628131899618689, mean: 0.005177, std: 0.0008169, worst: 0.005824, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.0077100864153288266, mean: 0.007157, std: 0.0001844, worst: 0.007369,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.009727889420859365, mean: 0.008578, std: 0.0003832, worst: 0.009008,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.06752761650025618, mean: 0.03288, std: 0.01155, worst: 0.04043,
      n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.20722946100246714, mean: 0.08728, std: 0.03998, worst: 0.1299,
      n: 3}
    depth_absrel: {max: 0.4545238807065485, mean: 0.1391, std: 0.1051, worst: 0.2601, n: 3}
    depth_absrel[0.3-1m]: {max: 0.28593861236319207, mean: 0.08757, std: 0.06612, worst: 0.1626, n: 3}
    depth_absrel[1-2m]: {max: 0.39604337862866457, mean: 0.1302, std: 0.08862, worst: 0.2175, n: 3}
    depth_absrel[2-3m]: {max: 0.10552878583590516, mean: 0.03911, std: 0.02214, worst: 0.06383, n: 3}
    depth_absrel[3-4.5m]: {max: 4.623232065001933, mean: 0.9374, std: 1.229, worst: 2.344, n: 3}
    depth_delta1.25_pct: {min: 93.5582991717922, mean: 93.95, std: 0.1319, worst: 93.81, n: 3}
    depth_rmse_m: {max: 821.6412219117179, mean: 149.9, std: 223.9, worst: 408.3, n: 3}
    epe_px: {max: 0.24267847149739102, mean: 0.2041, std: 0.01285, worst: 0.2165, n: 3}
    epe_px[0.3-1m]: {max: 0.3908004902622204, mean: 0.3059, std: 0.0283, worst: 0.3302, n: 3}
    epe_px[1-2m]: {max: 0.24164230024695318, mean: 0.2123, std: 0.009775, worst: 0.2193, n: 3}
    epe_px[2-3m]: {max: 0.29818444467745764, mean: 0.2316, std: 0.02218, worst: 0.2473, n: 3}
    epe_px[3-4.5m]: {max: 0.5685154811381697, mean: 0.3925, std: 0.05868, worst: 0.4566, n: 3}
    occ_iou: {min: 0.11373228152294335, mean: 0.4067, std: 0.09765, worst: 0.2941, n: 3}
    occ_precision: {min: 0.5998548305788904, mean: 0.9232, std: 0.1078, worst: 0.8, n: 3}
    occ_recall: {min: 0.4325411873559025, mean: 0.8852, std: 0.1509, worst: 0.7143, n: 3}
  low-light-v2/v0/episode-oracle:
    collision_moving_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_static_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    distance_to_goal_m: {max: 0.23308309657022264, mean: 0.2331, std: 0.0, worst: 0.2331, n: 3}
    evasions: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_calibration_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_perception_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_planning_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    left_world_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    min_clearance_m: {min: 0.1362371549277509, mean: 0.1362, std: 0.0, worst: 0.1362, n: 3}
    path_length_m: {max: 3.3530279537827976, mean: 3.353, std: 0.0, worst: 3.353, n: 3}
    provisional_steps: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    recoveries: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    reward_total: {min: 12.246916903429778, mean: 12.25, std: 0.0, worst: 12.25, n: 3}
    safety_stops: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    spl: {min: 0.9501247592212919, mean: 0.9501, std: 1.36e-16, worst: 0.9501, n: 3}
    stopped_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    success_rate: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    time_to_goal_s: {max: 6.999999999999672, mean: 7.0, std: 0.0, worst: 7.0, n: 3}
    timeout_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
  low-light-v2/v0/episode-stereo:
    bad2_pct_mean: {max: 18.143325991369462, mean: 16.2, std: 0.647, worst: 16.92, n: 3}
    collision_moving_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_static_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    density_pct_mean: {min: 89.11063187137106, mean: 90.54, std: 0.4768, worst: 90.01, n: 3}
    distance_to_goal_m: {max: 0.2797766799275715, mean: 0.2304, std: 0.01645, worst: 0.2478, n: 3}
    epe_px_mean: {max: 1.0496757875812486, mean: 0.9399, std: 0.03658, worst: 0.9821, n: 3}
    evasions: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_calibration_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_perception_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_planning_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    left_world_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    min_clearance_m: {min: 0.021071311917766483, mean: 0.1609, std: 0.04662, worst: 0.1193, n: 3}
    occ_iou_mean: {min: 0.403314908547166, mean: 0.4222, std: 0.006288, worst: 0.4178, n: 3}
    occ_precision_final: {min: 0.7051526752297382, mean: 0.8377, std: 0.04419, worst: 0.8072, n: 3}
    occ_precision_mean: {min: 0.8147730209307934, mean: 0.8533, std: 0.01284, worst: 0.8386, n: 3}
    occ_recall_final: {min: 0.9545300643180974, mean: 0.9914, std: 0.01231, worst: 0.9773, n: 3}
    occ_recall_mean: {min: 0.9334265343543813, mean: 0.9656, std: 0.01071, worst: 0.9532, n: 3}
    path_length_m: {max: 3.508988550818884, mean: 3.475, std: 0.01145, worst: 3.483, n: 3}
    provisional_steps: {max: 2.065384140902211, mean: 0.3333, std: 0.5774, worst: 1.0, n: 3}
    recoveries: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    reward_total: {min: 11.711513777420262, mean: 11.99, std: 0.0938, worst: 11.89, n: 3}
    safety_stops: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    spl: {min: 0.9077979577291808, mean: 0.9169, std: 0.003026, worst: 0.9147, n: 3}
    spl_vs_oracle: {min: 0.9554513224907408, mean: 0.965, std: 0.003185, worst: 0.9627, n: 3}
    stopped_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    success_rate: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    time_to_goal_s: {max: 12.645627530333849, mean: 9.567, std: 1.026, worst: 10.7, n: 3}
    timeout_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
  low-light-v2/v0/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 3.5642135623730944, mean: 3.564, std: 0.0, worst: 3.564, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 3.4048562501747557, mean: 3.405, std: 0.0, worst: 3.405, n: 3}
  low-light-v2/v0/stereo:
    bad0.5_pct: {max: 42.171533820560455, mean: 41.6, std: 0.1905, worst: 41.81, n: 3}
    bad1_pct: {max: 32.54193531578214, mean: 31.9, std: 0.2153, worst: 32.12, n: 3}
    bad2_pct: {max: 19.738841625581028, mean: 19.15, std: 0.1949, worst: 19.35, n: 3}
    bad2_pct[0.3-1m]: {max: 26.173306859243002, mean: 21.22, std: 1.65, worst: 22.99, n: 3}
    bad2_pct[1-2m]: {max: 15.239523251853138, mean: 13.17, std: 0.6905, worst: 13.96, n: 3}
    bad2_pct[2-3m]: {max: 51.42211911908569, mean: 44.99, std: 2.145, worst: 46.85, n: 3}
    bad2_pct[3-4.5m]: {max: 78.11117898277672, mean: 74.44, std: 1.223, worst: 75.82, n: 3}
    bad3_pct: {max: 15.828596104835999, mean: 15.43, std: 0.1345, worst: 15.57, n: 3}
    d1_pct: {max: 15.828596104835999, mean: 15.43, std: 0.1345, worst: 15.57, n: 3}
    density_pct: {min: 88.35034123834149, mean: 88.77, std: 0.1386, worst: 88.66, n: 3}
    density_pct[0.3-1m]: {min: 86.40117115007702, mean: 88.12, std: 0.5743, worst: 87.46, n: 3}
    density_pct[1-2m]: {min: 91.72418223927795, mean: 92.91, std: 0.3965, worst: 92.47, n: 3}
    density_pct[2-3m]: {min: 68.57255615340905, mean: 71.05, std: 0.8255, worst: 70.51, n: 3}
    density_pct[3-4.5m]: {min: 50.898061754103644, mean: 53.23, std: 0.7764, worst: 52.37, n: 3}
    depth_abs_bias_pct: {max: 0.3230081065898605, mean: 0.2479, std: 0.02503, worst: 0.2694, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.7490605032506339, mean: 0.5905, std: 0.05286, worst: 0.6335, n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.2821711951706251, mean: 0.1335, std: 0.04955, worst: 0.1902, n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.07161917853412719, mean: 0.0384, std: 0.01107, worst: 0.04925, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 21.548695790564423, mean: 14.33, std: 2.405, worst: 16.61, n: 3}
    depth_absrel: {max: 0.8703999076307926, mean: 0.4426, std: 0.1426, worst: 0.5426, n: 3}
    depth_absrel[0.3-1m]: {max: 2.128349978289592, mean: 0.6764, std: 0.484, worst: 1.222, n: 3}
    depth_absrel[1-2m]: {max: 1.5290638192073014, mean: 0.588, std: 0.3137, worst: 0.9489, n: 3}
    depth_absrel[2-3m]: {max: 0.5040221674594926, mean: 0.3041, std: 0.06665, worst: 0.3556, n: 3}
    depth_absrel[3-4.5m]: {max: 1.1570749270571292, mean: 0.6589, std: 0.1661, worst: 0.8486, n: 3}
    depth_delta1.25_pct: {min: 84.14552981503428, mean: 84.78, std: 0.2102, worst: 84.53, n: 3}
    depth_rmse_m: {max: 98.17928712346765, mean: 31.23, std: 22.32, worst: 54.4, n: 3}
    epe_px: {max: 1.1254220196027631, mean: 1.065, std: 0.02003, worst: 1.079, n: 3}
    epe_px[0.3-1m]: {max: 1.896250492366124, mean: 1.542, std: 0.118, worst: 1.622, n: 3}
    epe_px[1-2m]: {max: 0.9574399440874414, mean: 0.8748, std: 0.02755, worst: 0.8907, n: 3}
    epe_px[2-3m]: {max: 1.7835344894986584, mean: 1.521, std: 0.08736, worst: 1.621, n: 3}
    epe_px[3-4.5m]: {max: 4.0610080392946495, mean: 3.639, std: 0.1406, worst: 3.788, n: 3}
    occ_iou: {min: 0.18067866596236296, mean: 0.3133, std: 0.04422, worst: 0.2656, n: 3}
    occ_precision: {min: 0.47448316312083494, mean: 0.7231, std: 0.08288, worst: 0.6275, n: 3}
    occ_recall: {min: 0.795641057273186, mean: 0.9111, std: 0.03849, worst: 0.8667, n: 3}
  low-light-v2/v1/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 3.7402229439725265, mean: 3.55, std: 0.06327, worst: 3.606, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 3.5313478423097324, mean: 3.378, std: 0.05119, worst: 3.41, n: 3}
  low-light-v2/v1/stereo:
    bad0.5_pct: {max: 46.914288041647254, mean: 42.76, std: 1.384, worst: 43.59, n: 3}
    bad1_pct: {max: 36.35736868946906, mean: 32.92, std: 1.144, worst: 33.7, n: 3}
    bad2_pct: {max: 22.65979241730905, mean: 19.93, std: 0.9114, worst: 20.63, n: 3}
    bad2_pct[0.3-1m]: {max: 29.566072051756777, mean: 22.47, std: 2.366, worst: 24.05, n: 3}
    bad2_pct[1-2m]: {max: 17.384164758114903, mean: 14.1, std: 1.093, worst: 15.36, n: 3}
    bad2_pct[2-3m]: {max: 85.1078214146365, mean: 49.09, std: 12.01, worst: 58.61, n: 3}
    bad2_pct[3-4.5m]: {max: 85.38149604673275, mean: 75.15, std: 3.412, worst: 78.3, n: 3}
    bad3_pct: {max: 17.534155787453823, mean: 15.87, std: 0.5557, worst: 16.23, n: 3}
    d1_pct: {max: 17.534155787453823, mean: 15.87, std: 0.5557, worst: 16.23, n: 3}
    density_pct: {min: 88.28823880817313, mean: 88.61, std: 0.1078, worst: 88.54, n: 3}
    density_pct[0.3-1m]: {min: 84.97585022993547, mean: 87.7, std: 0.909, worst: 86.99, n: 3}
    density_pct[1-2m]: {min: 89.10792809289266, mean: 92.53, std: 1.142, worst: 91.21, n: 3}
    density_pct[2-3m]: {min: 42.00795102945274, mean: 67.54, std: 8.51, worst: 61.69, n: 3}
    density_pct[3-4.5m]: {min: 53.15870237362694, mean: 56.73, std: 1.192, worst: 55.58, n: 3}
    depth_abs_bias_pct: {max: 0.5496157885801272, mean: 0.3063, std: 0.0811, worst: 0.3941, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 1.0214159085049208, mean: 0.6741, std: 0.1158, worst: 0.7764, n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.47395072093594304, mean: 0.184, std: 0.09665, worst: 0.2949, n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.6570949669905396, mean: 0.1989, std: 0.1527, worst: 0.3726, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 35.60436776511463, mean: 18.4, std: 5.736, worst: 22.65, n: 3}
    depth_absrel: {max: 2.2268392792935687, mean: 0.8178, std: 0.4697, worst: 1.332, n: 3}
    depth_absrel[0.3-1m]: {max: 5.50197547069184, mean: 1.856, std: 1.215, worst: 3.158, n: 3}
    depth_absrel[1-2m]: {max: 1.3710482282815344, mean: 0.6176, std: 0.2512, worst: 0.9043, n: 3}
    depth_absrel[2-3m]: {max: 1.950790003525538, mean: 0.559, std: 0.4639, worst: 1.094, n: 3}
    depth_absrel[3-4.5m]: {max: 1.162411446497224, mean: 0.6224, std: 0.18, worst: 0.7869, n: 3}
    depth_delta1.25_pct: {min: 82.4984296513556, mean: 84.31, std: 0.6024, worst: 83.89, n: 3}
    depth_rmse_m: {max: 144.93218672441947, mean: 69.01, std: 25.31, worst: 84.54, n: 3}
    epe_px: {max: 1.3676297717018358, mean: 1.146, std: 0.07388, worst: 1.209, n: 3}
    epe_px[0.3-1m]: {max: 2.2647867040444924, mean: 1.713, std: 0.1839, worst: 1.854, n: 3}
    epe_px[1-2m]: {max: 0.9804402290633575, mean: 0.9152, std: 0.02176, worst: 0.9368, n: 3}
    epe_px[2-3m]: {max: 3.6958007349497066, mean: 1.937, std: 0.5863, worst: 2.413, n: 3}
    epe_px[3-4.5m]: {max: 5.085456876623819, mean: 3.542, std: 0.5145, worst: 4.09, n: 3}
    occ_iou: {min: 0.21050574705705077, mean: 0.3466, std: 0.04537, worst: 0.3, n: 3}
    occ_precision: {min: 0.5285732111200732, mean: 0.6748, std: 0.04875, worst: 0.6415, n: 3}
    occ_recall: {min: 0.8044715503156155, mean: 0.9015, std: 0.03233, worst: 0.875, n: 3}
  low-light-v2/v2/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 3.605634918610404, mean: 3.606, std: 0.0, worst: 3.606, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 3.4744259576919205, mean: 3.427, std: 0.01565, worst: 3.446, n: 3}
  low-light-v2/v2/stereo:
    bad0.5_pct: {max: 46.957337558086245, mean: 42.56, std: 1.466, worst: 44.08, n: 3}
    bad1_pct: {max: 36.89266562462785, mean: 32.46, std: 1.477, worst: 34.05, n: 3}
    bad2_pct: {max: 23.620367347798524, mean: 19.73, std: 1.298, worst: 21.13, n: 3}
    bad2_pct[0.3-1m]: {max: 26.834733897497188, mean: 22.05, std: 1.594, worst: 23.28, n: 3}
    bad2_pct[1-2m]: {max: 15.003813106761488, mean: 14.32, std: 0.2279, worst: 14.56, n: 3}
    bad2_pct[2-3m]: {max: 76.63851709236238, mean: 39.71, std: 12.31, worst: 53.91, n: 3}
    bad2_pct[3-4.5m]: {max: 85.6309466557361, mean: 74.92, std: 3.572, worst: 79.01, n: 3}
    bad3_pct: {max: 19.579039908573822, mean: 15.89, std: 1.229, worst: 17.29, n: 3}
    d1_pct: {max: 19.579039908573822, mean: 15.89, std: 1.229, worst: 17.29, n: 3}
    density_pct: {min: 85.99947008407958, mean: 88.73, std: 0.9102, worst: 87.7, n: 3}
    density_pct[0.3-1m]: {min: 85.52357284682266, mean: 87.96, std: 0.8113, worst: 87.26, n: 3}
    density_pct[1-2m]: {min: 91.55720318480361, mean: 92.18, std: 0.2089, worst: 92.04, n: 3}
    density_pct[2-3m]: {min: 45.8396738598622, mean: 74.81, std: 9.657, worst: 63.67, n: 3}
    density_pct[3-4.5m]: {min: 49.07853112670261, mean: 55.71, std: 2.209, worst: 53.21, n: 3}
    depth_abs_bias_pct: {max: 0.3959927413163604, mean: 0.2843, std: 0.03722, worst: 0.3109, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.866234454332719, mean: 0.6048, std: 0.08716, worst: 0.679, n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.3389868799929976, mean: 0.2231, std: 0.03863, worst: 0.2616, n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.12656541987450157, mean: 0.07924, std: 0.01578, worst: 0.09248,
      n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 29.821374302860143, mean: 14.6, std: 5.075, worst: 18.26, n: 3}
    depth_absrel: {max: 2.213405156150339, mean: 0.9524, std: 0.4203, worst: 1.408, n: 3}
    depth_absrel[0.3-1m]: {max: 7.6536447815997235, mean: 2.407, std: 1.749, worst: 4.37, n: 3}
    depth_absrel[1-2m]: {max: 1.3201593200678792, mean: 0.5021, std: 0.2727, worst: 0.7549, n: 3}
    depth_absrel[2-3m]: {max: 3.5033624773356036, mean: 0.7493, std: 0.918, worst: 1.809, n: 3}
    depth_absrel[3-4.5m]: {max: 1.3183359823464311, mean: 0.6437, std: 0.2249, worst: 0.8817, n: 3}
    depth_delta1.25_pct: {min: 81.23311515769437, mean: 84.4, std: 1.057, worst: 83.21, n: 3}
    depth_rmse_m: {max: 883.1847570829692, mean: 193.5, std: 229.9, worst: 456.7, n: 3}
    epe_px: {max: 1.353618622101054, mean: 1.111, std: 0.08088, worst: 1.204, n: 3}
    epe_px[0.3-1m]: {max: 1.9345723771553103, mean: 1.624, std: 0.1035, worst: 1.743, n: 3}
    epe_px[1-2m]: {max: 0.9784404241552944, mean: 0.926, std: 0.01749, worst: 0.944, n: 3}
    epe_px[2-3m]: {max: 3.0634801206242166, mean: 1.475, std: 0.5295, worst: 2.085, n: 3}
    epe_px[3-4.5m]: {max: 4.908374404111541, mean: 3.502, std: 0.4687, worst: 4.043, n: 3}
    occ_iou: {min: 0.07598617993255874, mean: 0.4169, std: 0.1136, worst: 0.3077, n: 3}
    occ_precision: {min: 0.4537180333483089, mean: 0.7962, std: 0.1141, worst: 0.6923, n: 3}
    occ_recall: {min: 0.7970257275078161, mean: 0.8801, std: 0.0277, worst: 0.8485, n: 3}
  textureless-wall-v2/v0/episode-oracle:
    collision_moving_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_static_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    distance_to_goal_m: {max: 0.22704827648022077, mean: 0.227, std: 0.0, worst: 0.227, n: 3}
    evasions: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_calibration_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_perception_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_planning_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    left_world_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    min_clearance_m: {min: 0.12287714733319403, mean: 0.1229, std: 0.0, worst: 0.1229, n: 3}
    path_length_m: {max: 3.8068928977273373, mean: 3.807, std: 0.0, worst: 3.807, n: 3}
    provisional_steps: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    recoveries: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    reward_total: {min: 12.48295172351978, mean: 12.48, std: 0.0, worst: 12.48, n: 3}
    safety_stops: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    spl: {min: 0.9552019607709675, mean: 0.9552, std: 1.36e-16, worst: 0.9552, n: 3}
    stopped_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    success_rate: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    time_to_goal_s: {max: 7.899999999999573, mean: 7.9, std: 0.0, worst: 7.9, n: 3}
    timeout_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
  textureless-wall-v2/v0/episode-stereo:
    bad2_pct_mean: {max: 19.615694113603247, mean: 15.5, std: 1.371, worst: 16.87, n: 3}
    collision_moving_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_static_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    density_pct_mean: {min: 80.92390840599998, mean: 84.93, std: 1.334, worst: 83.6, n: 3}
    distance_to_goal_m: {max: 0.22464950467442515, mean: 0.2174, std: 0.002413, worst: 0.22, n: 3}
    epe_px_mean: {max: 0.22447388951435152, mean: 0.18, std: 0.01482, worst: 0.197, n: 3}
    evasions: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_calibration_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_perception_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_planning_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    left_world_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    min_clearance_m: {min: 0.25359561514496404, mean: 0.2852, std: 0.01054, worst: 0.2766, n: 3}
    occ_iou_mean: {min: 0.4591824015940638, mean: 0.4693, std: 0.00338, worst: 0.4662, n: 3}
    occ_precision_final: {min: 0.9901994554126546, mean: 0.9924, std: 0.0007288, worst: 0.9915, n: 3}
    occ_precision_mean: {min: 0.9798213935651754, mean: 0.9867, std: 0.002288, worst: 0.9851, n: 3}
    occ_recall_final: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    occ_recall_mean: {min: 0.9369746719213525, mean: 0.9588, std: 0.007269, worst: 0.9533, n: 3}
    path_length_m: {max: 4.326151944652865, mean: 4.068, std: 0.08601, worst: 4.167, n: 3}
    provisional_steps: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    recoveries: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    reward_total: {min: 11.983498431346707, mean: 12.21, std: 0.07636, worst: 12.12, n: 3}
    safety_stops: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    spl: {min: 0.8380997964688272, mean: 0.8941, std: 0.01868, worst: 0.8726, n: 3}
    spl_vs_oracle: {min: 0.8774058585394605, mean: 0.9361, std: 0.01955, worst: 0.9135, n: 3}
    stopped_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    success_rate: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    time_to_goal_s: {max: 13.043074902771002, mean: 10.7, std: 0.781, worst: 11.6, n: 3}
    timeout_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
  textureless-wall-v2/v0/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 4.112741699796952, mean: 4.113, std: 0.0, worst: 4.113, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 3.8337120820892276, mean: 3.834, std: 5.439e-16, worst: 3.834, n: 3}
  textureless-wall-v2/v0/stereo:
    bad0.5_pct: {max: 56.51613881432594, mean: 56.27, std: 0.08205, worst: 56.36, n: 3}
    bad1_pct: {max: 56.01822332159181, mean: 55.84, std: 0.05786, worst: 55.91, n: 3}
    bad2_pct: {max: 55.86629524169085, mean: 55.69, std: 0.05785, worst: 55.75, n: 3}
    bad2_pct[0.3-1m]: {max: 7.876610678544711, mean: 7.701, std: 0.0584, worst: 7.761, n: 3}
    bad2_pct[1-2m]: {max: 80.478028982187, mean: 80.45, std: 0.009792, worst: 80.46, n: 3}
    bad2_pct[2-3m]: {max: 22.008648242021174, mean: 20.24, std: 0.5879, worst: 20.8, n: 3}
    bad2_pct[3-4.5m]: {max: 42.691031976501925, mean: 38.59, std: 1.368, worst: 39.71, n: 3}
    bad3_pct: {max: 55.827301804622024, mean: 55.65, std: 0.05814, worst: 55.71, n: 3}
    d1_pct: {max: 55.827301804622024, mean: 55.65, std: 0.05814, worst: 55.71, n: 3}
    density_pct: {min: 44.99209664391169, mean: 45.07, std: 0.02746, worst: 45.05, n: 3}
    density_pct[0.3-1m]: {min: 92.5174975736064, mean: 92.78, std: 0.08669, worst: 92.68, n: 3}
    density_pct[1-2m]: {min: 19.744920881109472, mean: 19.78, std: 0.01139, worst: 19.77, n: 3}
    density_pct[2-3m]: {min: 87.4884495848498, mean: 87.64, std: 0.04902, worst: 87.58, n: 3}
    density_pct[3-4.5m]: {min: 68.65005736502633, mean: 70.69, std: 0.6814, worst: 70.09, n: 3}
    depth_abs_bias_pct: {max: 0.007695306127714815, mean: 0.002828, std: 0.001622, worst: 0.004222, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.010917530128858224, mean: 0.006061, std: 0.001619, worst: 0.007106,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.027142276717964042, mean: 0.01242, std: 0.004909, worst: 0.01766,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.21383126939358932, mean: 0.1281, std: 0.02856, worst: 0.1605, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.43374061202165126, mean: 0.1347, std: 0.09969, worst: 0.2075,
      n: 3}
    depth_absrel: {max: 0.2685455539858303, mean: 0.08522, std: 0.06111, worst: 0.1541, n: 3}
    depth_absrel[0.3-1m]: {max: 0.4741238114677903, mean: 0.09588, std: 0.1261, worst: 0.2405, n: 3}
    depth_absrel[1-2m]: {max: 0.08012044502425172, mean: 0.04426, std: 0.01195, worst: 0.05557, n: 3}
    depth_absrel[2-3m]: {max: 0.27774722423853593, mean: 0.1216, std: 0.05204, worst: 0.1767, n: 3}
    depth_absrel[3-4.5m]: {max: 1.1767003058035563, mean: 0.5137, std: 0.221, worst: 0.6446, n: 3}
    depth_delta1.25_pct: {min: 44.15966743602466, mean: 44.34, std: 0.0586, worst: 44.27, n: 3}
    depth_rmse_m: {max: 52.59258259497342, mean: 16.38, std: 12.07, worst: 28.11, n: 3}
    epe_px: {max: 0.3863399956377991, mean: 0.3538, std: 0.01083, worst: 0.3661, n: 3}
    epe_px[0.3-1m]: {max: 0.2963269708451582, mean: 0.2665, std: 0.009941, worst: 0.2742, n: 3}
    epe_px[1-2m]: {max: 0.2919007588886858, mean: 0.2778, std: 0.004701, worst: 0.2827, n: 3}
    epe_px[2-3m]: {max: 1.355030266887566, mean: 1.044, std: 0.1038, worst: 1.147, n: 3}
    epe_px[3-4.5m]: {max: 1.8527800526353109, mean: 1.304, std: 0.1828, worst: 1.485, n: 3}
    occ_iou: {min: 0.330122777400926, mean: 0.3708, std: 0.01355, worst: 0.3553, n: 3}
    occ_precision: {min: 0.7227808876701922, mean: 0.9066, std: 0.06127, worst: 0.8367, n: 3}
    occ_recall: {min: 0.9814814814814815, mean: 0.9815, std: 0.0, worst: 0.9815, n: 3}
  textureless-wall-v2/v1/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 4.302382392861048, mean: 4.044, std: 0.08623, worst: 4.113, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 4.016808067601546, mean: 3.765, std: 0.08399, worst: 3.834, n: 3}
  textureless-wall-v2/v1/stereo:
    bad0.5_pct: {max: 57.40435569565973, mean: 56.21, std: 0.3967, worst: 56.56, n: 3}
    bad1_pct: {max: 56.549553726454945, mean: 55.77, std: 0.2585, worst: 55.96, n: 3}
    bad2_pct: {max: 56.344151313568474, mean: 55.66, std: 0.2281, worst: 55.83, n: 3}
    bad2_pct[0.3-1m]: {max: 7.765996453116592, mean: 7.727, std: 0.01304, worst: 7.742, n: 3}
    bad2_pct[1-2m]: {max: 81.24946896354037, mean: 80.56, std: 0.2292, worst: 80.83, n: 3}
    bad2_pct[2-3m]: {max: 40.18787881542637, mean: 18.32, std: 7.29, worst: 24.37, n: 3}
    bad2_pct[3-4.5m]: {max: 48.38578160731834, mean: 39.17, std: 3.072, worst: 42.67, n: 3}
    bad3_pct: {max: 56.30648188066691, mean: 55.64, std: 0.2224, worst: 55.8, n: 3}
    d1_pct: {max: 56.30648188066691, mean: 55.64, std: 0.2224, worst: 55.8, n: 3}
    density_pct: {min: 44.59405916744031, mean: 45.13, std: 0.1775, worst: 44.98, n: 3}
    density_pct[0.3-1m]: {min: 92.66258921024111, mean: 92.79, std: 0.04323, worst: 92.75, n: 3}
    density_pct[1-2m]: {min: 19.65461429960193, mean: 19.83, std: 0.05734, worst: 19.78, n: 3}
    density_pct[2-3m]: {min: 73.53958762374637, mean: 88.31, std: 4.924, worst: 83.9, n: 3}
    density_pct[3-4.5m]: {min: 44.057111852758155, mean: 67.96, std: 7.967, worst: 58.8, n: 3}
    depth_abs_bias_pct: {max: 0.0039975587687270265, mean: 0.002089, std: 0.0006361, worst: 0.002737,
      n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.009050576954449108, mean: 0.005248, std: 0.001268, worst: 0.006512,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.03578319902024517, mean: 0.01101, std: 0.008258, worst: 0.01848,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.3582592769618742, mean: 0.09215, std: 0.0887, worst: 0.1773, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.2749565393948312, mean: 0.1281, std: 0.04896, worst: 0.1791, n: 3}
    depth_absrel: {max: 0.08492445088183549, mean: 0.06295, std: 0.007325, worst: 0.0708, n: 3}
    depth_absrel[0.3-1m]: {max: 0.11856676258083124, mean: 0.06126, std: 0.0191, worst: 0.08321, n: 3}
    depth_absrel[1-2m]: {max: 0.04850584581993409, mean: 0.03951, std: 0.003, worst: 0.04295, n: 3}
    depth_absrel[2-3m]: {max: 0.9441113998452338, mean: 0.2147, std: 0.2431, worst: 0.4848, n: 3}
    depth_absrel[3-4.5m]: {max: 1.3704295419222896, mean: 0.3115, std: 0.353, worst: 0.7052, n: 3}
    depth_delta1.25_pct: {min: 43.56941430111305, mean: 44.39, std: 0.2746, worst: 44.2, n: 3}
    depth_rmse_m: {max: 42.782981199020725, mean: 12.93, std: 9.953, worst: 23.08, n: 3}
    epe_px: {max: 0.4796798011072074, mean: 0.3664, std: 0.03776, worst: 0.394, n: 3}
    epe_px[0.3-1m]: {max: 0.33882060951200554, mean: 0.2932, std: 0.01521, worst: 0.3107, n: 3}
    epe_px[1-2m]: {max: 0.6141902268349225, mean: 0.3372, std: 0.09235, worst: 0.4437, n: 3}
    epe_px[2-3m]: {max: 1.822783767734975, mean: 0.9152, std: 0.3025, worst: 1.142, n: 3}
    epe_px[3-4.5m]: {max: 2.65109915524762, mean: 1.033, std: 0.5394, worst: 1.372, n: 3}
    occ_iou: {min: 0.3802567658226961, mean: 0.4115, std: 0.01042, worst: 0.4, n: 3}
    occ_precision: {min: 0.874905050707731, mean: 0.9323, std: 0.01913, worst: 0.9143, n: 3}
    occ_recall: {min: 0.8587202738381239, mean: 0.9702, std: 0.03717, worst: 0.9286, n: 3}
  textureless-wall-v2/v2/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 4.170678474572611, mean: 4.099, std: 0.02391, worst: 4.113, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 3.895541273155353, mean: 3.819, std: 0.02552, worst: 3.834, n: 3}
  textureless-wall-v2/v2/stereo:
    bad0.5_pct: {max: 56.936621996944446, mean: 56.48, std: 0.1525, worst: 56.61, n: 3}
    bad1_pct: {max: 55.90785931106818, mean: 55.88, std: 0.009354, worst: 55.89, n: 3}
    bad2_pct: {max: 55.78995640396539, mean: 55.73, std: 0.019, worst: 55.75, n: 3}
    bad2_pct[0.3-1m]: {max: 7.934150359647118, mean: 7.764, std: 0.05663, worst: 7.821, n: 3}
    bad2_pct[1-2m]: {max: 80.61055761067304, mean: 80.45, std: 0.05282, worst: 80.51, n: 3}
    bad2_pct[2-3m]: {max: 23.32778557022446, mean: 20.49, std: 0.9456, worst: 21.36, n: 3}
    bad2_pct[3-4.5m]: {max: 43.05524644456363, mean: 37.63, std: 1.808, worst: 38.94, n: 3}
    bad3_pct: {max: 55.798664206264654, mean: 55.7, std: 0.03346, worst: 55.73, n: 3}
    d1_pct: {max: 55.798664206264654, mean: 55.7, std: 0.03346, worst: 55.73, n: 3}
    density_pct: {min: 45.03186746146926, mean: 45.11, std: 0.02471, worst: 45.09, n: 3}
    density_pct[0.3-1m]: {min: 92.63770398193721, mean: 92.76, std: 0.0392, worst: 92.71, n: 3}
    density_pct[1-2m]: {min: 19.68777549796252, mean: 19.79, std: 0.03505, worst: 19.75, n: 3}
    density_pct[2-3m]: {min: 85.98531116493835, mean: 87.93, std: 0.6469, worst: 87.47, n: 3}
    density_pct[3-4.5m]: {min: 68.69518464002924, mean: 72.28, std: 1.193, worst: 71.18, n: 3}
    depth_abs_bias_pct: {max: 0.010652854030647746, mean: 0.002547, std: 0.002702, worst: 0.005632, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.010475753922873251, mean: 0.006455, std: 0.00134, worst: 0.007916,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.04757605312175061, mean: 0.01545, std: 0.01071, worst: 0.02619,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.17782774605513013, mean: 0.08598, std: 0.03062, worst: 0.1145, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.5590895176654324, mean: 0.1248, std: 0.1448, worst: 0.2918, n: 3}
    depth_absrel: {max: 0.16619187539695832, mean: 0.124, std: 0.01405, worst: 0.1377, n: 3}
    depth_absrel[0.3-1m]: {max: 0.16583752570251697, mean: 0.1388, std: 0.009022, worst: 0.1471, n: 3}
    depth_absrel[1-2m]: {max: 0.20739811345815462, mean: 0.0811, std: 0.0421, worst: 0.1178, n: 3}
    depth_absrel[2-3m]: {max: 0.8259506348225059, mean: 0.3046, std: 0.1738, worst: 0.4334, n: 3}
    depth_absrel[3-4.5m]: {max: 1.0547708829538176, mean: 0.5483, std: 0.1688, worst: 0.7099, n: 3}
    depth_delta1.25_pct: {min: 44.26187650357584, mean: 44.29, std: 0.01061, worst: 44.28, n: 3}
    depth_rmse_m: {max: 52.628502075160185, mean: 21.22, std: 10.47, worst: 33.31, n: 3}
    epe_px: {max: 0.4121738288173612, mean: 0.3866, std: 0.00854, worst: 0.3959, n: 3}
    epe_px[0.3-1m]: {max: 0.36037145936890136, mean: 0.291, std: 0.02313, worst: 0.3075, n: 3}
    epe_px[1-2m]: {max: 0.37535017378258867, mean: 0.3004, std: 0.02498, worst: 0.3179, n: 3}
    epe_px[2-3m]: {max: 1.3732390906760579, mean: 1.118, std: 0.08517, worst: 1.214, n: 3}
    epe_px[3-4.5m]: {max: 1.6026811108344792, mean: 1.355, std: 0.08263, worst: 1.422, n: 3}
    occ_iou: {min: 0.292253909823064, mean: 0.3874, std: 0.03173, worst: 0.3514, n: 3}
    occ_precision: {min: 0.7533056300254114, mean: 0.8948, std: 0.04716, worst: 0.8409, n: 3}
    occ_recall: {min: 0.957165759388651, mean: 0.9881, std: 0.01031, worst: 0.9821, n: 3}
