# Derived by `stereonav run full --seeds 3 --derive-thresholds` on 2026-12-16: per job (its key without the seed)
# and metric, a bound 3 std beyond the mean over the seeds in the worse direction (rates: the worst seen).
# See sim/harness/thresholds.py.
format: 1
suite: full
k: 3.0
seeds: 3
jobs:
  box-0.5m-v0/v0/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 2.1227922061357853, mean: 2.123, std: 0.0, worst: 2.123, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 2.08361586110921, mean: 2.084, std: 0.0, worst: 2.084, n: 3}
  box-0.5m-v0/v0/stereo:
    bad0.5_pct: {max: 19.640393622052347, mean: 19.64, std: 0.0001702, worst: 19.64, n: 3}
    bad1_pct: {max: 19.639528876274433, mean: 19.64, std: 0.0, worst: 19.64, n: 3}
    bad2_pct: {max: 19.639528876274433, mean: 19.64, std: 0.0, worst: 19.64, n: 3}
    bad2_pct[0.3-1m]: {max: 18.839861793954103, mean: 18.84, std: 0.0, worst: 18.84, n: 3}
    bad2_pct[1-2m]: {max: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    bad2_pct[2-3m]: {max: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    bad2_pct[3-4.5m]: {max: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    bad3_pct: {max: 19.639528876274433, mean: 19.64, std: 0.0, worst: 19.64, n: 3}
    d1_pct: {max: 19.639528876274433, mean: 19.64, std: 0.0, worst: 19.64, n: 3}
    density_pct: {min: 80.36047112372556, mean: 80.36, std: 0.0, worst: 80.36, n: 3}
    density_pct[0.3-1m]: {min: 81.1601382060459, mean: 81.16, std: 0.0, worst: 81.16, n: 3}
    density_pct[1-2m]: {min: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    density_pct[2-3m]: {min: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    density_pct[3-4.5m]: {min: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    depth_abs_bias_pct: {max: 0.001077613623071553, mean: 0.0004305, std: 0.0002157, worst: 0.0006777,
      n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.001077613623071553, mean: 0.0004305, std: 0.0002157, worst: 0.0006777,
      n: 3}
    depth_absrel: {max: 0.00040957068565357016, mean: 0.0003843, std: 8.415e-06, worst: 0.0003935, n: 3}
    depth_absrel[0.3-1m]: {max: 0.00040957068565357016, mean: 0.0003843, std: 8.415e-06, worst: 0.0003935,
      n: 3}
    depth_delta1.25_pct: {min: 80.36047112372556, mean: 80.36, std: 0.0, worst: 80.36, n: 3}
    depth_rmse_m: {max: 0.0002678429663898706, mean: 0.0002515, std: 5.459e-06, worst: 0.0002575, n: 3}
    epe_px: {max: 0.02818561483626778, mean: 0.02645, std: 0.00058, worst: 0.02708, n: 3}
    epe_px[0.3-1m]: {max: 0.02818561483626778, mean: 0.02645, std: 0.00058, worst: 0.02708, n: 3}
    occ_iou: {min: 0.3703703703703702, mean: 0.3704, std: 6.799e-17, worst: 0.3704, n: 3}
    occ_precision: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    occ_recall: {min: 0.8518518518518513, mean: 0.8519, std: 1.36e-16, worst: 0.8519, n: 3}
  box-0.5m-v0/v1/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 2.3357987624268186, mean: 2.08, std: 0.08537, worst: 2.135, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 2.2937944951879348, mean: 2.033, std: 0.08704, worst: 2.084, n: 3}
  box-0.5m-v0/v1/stereo:
    bad0.5_pct: {max: 28.110195719101682, mean: 22.5, std: 1.87, worst: 24.47, n: 3}
    bad1_pct: {max: 25.961871570424275, mean: 21.47, std: 1.496, worst: 23.19, n: 3}
    bad2_pct: {max: 23.334519555566246, mean: 20.85, std: 0.8279, worst: 21.81, n: 3}
    bad2_pct[0.3-1m]: {max: 28.67498679852088, mean: 21.89, std: 2.261, worst: 24.5, n: 3}
    bad2_pct[1-2m]: {max: 7.920111606680654, mean: 1.8, std: 2.04, worst: 4.02, n: 3}
    bad2_pct[2-3m]: {max: 118.09159656060378, mean: 33.19, std: 28.3, worst: 55.06, n: 3}
    bad2_pct[3-4.5m]: {max: 31.07945862637753, mean: 8.354, std: 7.575, worst: 16.46, n: 3}
    bad3_pct: {max: 22.634051067035294, mean: 20.66, std: 0.6586, worst: 21.42, n: 3}
    confidence_auc: {min: 0.6978242265803171, mean: 0.8985, std: 0.0669, worst: 0.8219, n: 3}
    d1_pct: {max: 22.634051067035294, mean: 20.66, std: 0.6586, worst: 21.42, n: 3}
    density_pct: {min: 77.30426699047344, mean: 79.42, std: 0.7063, worst: 78.61, n: 3}
    density_pct[0.3-1m]: {min: 71.82991883292223, mean: 78.24, std: 2.137, worst: 75.77, n: 3}
    density_pct[1-2m]: {min: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    density_pct[2-3m]: {min: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    density_pct[3-4.5m]: {min: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    depth_abs_bias_pct: {max: 0.006296253924694611, mean: 0.001699, std: 0.001532, worst: 0.003209, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.006350724732184323, mean: 0.00172, std: 0.001544, worst: 0.00323,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.32458231388032943, mean: 0.1094, std: 0.07174, worst: 0.1542, n: 3}
    depth_abs_bias_pct[2-3m]: {max: 34.545062135488045, mean: 9.613, std: 8.311, worst: 18.86, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.8154215484884432, mean: 0.2005, std: 0.205, worst: 0.4366, n: 3}
    depth_absrel: {max: 0.007779956878378555, mean: 0.002963, std: 0.001606, worst: 0.004816, n: 3}
    depth_absrel[0.3-1m]: {max: 0.0016773537104920763, mean: 0.0008446, std: 0.0002776, worst: 0.001129,
      n: 3}
    depth_absrel[1-2m]: {max: 0.06757057322572264, mean: 0.02258, std: 0.015, worst: 0.03648, n: 3}
    depth_absrel[2-3m]: {max: 0.5246294998491665, mean: 0.1816, std: 0.1143, worst: 0.2769, n: 3}
    depth_absrel[3-4.5m]: {max: 0.21809246953525274, mean: 0.08064, std: 0.04582, worst: 0.1335, n: 3}
    depth_delta1.25_pct: {min: 77.0354975951679, mean: 79.27, std: 0.7443, worst: 78.41, n: 3}
    depth_rmse_m: {max: 0.14956715359144618, mean: 0.08459, std: 0.02166, worst: 0.1, n: 3}
    epe_px: {max: 0.13242337067932033, mean: 0.08338, std: 0.01635, worst: 0.09371, n: 3}
    epe_px[0.3-1m]: {max: 0.0913852207364848, mean: 0.05256, std: 0.01294, worst: 0.06476, n: 3}
    epe_px[1-2m]: {max: 4.254667889156164, mean: 0.8994, std: 1.118, worst: 2.184, n: 3}
    epe_px[2-3m]: {max: 7.464850066324864, mean: 2.399, std: 1.689, worst: 4.029, n: 3}
    epe_px[3-4.5m]: {max: 13.415230868574316, mean: 2.543, std: 3.624, worst: 6.728, n: 3}
    occ_iou: {min: 0.07194119403977295, mean: 0.3304, std: 0.08615, worst: 0.234, n: 3}
    occ_precision: {min: -0.05904531125565704, mean: 0.6752, std: 0.2448, worst: 0.4595, n: 3}
    occ_recall: {min: 0.8804099224748787, mean: 0.9441, std: 0.02124, worst: 0.92, n: 3}
  box-0.5m-v0/v2/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 2.224707263284605, mean: 2.174, std: 0.01691, worst: 2.194, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 2.171709052235409, mean: 2.118, std: 0.01777, worst: 2.138, n: 3}
  box-0.5m-v0/v2/stereo:
    bad0.5_pct: {max: 38.38798534241197, mean: 23.93, std: 4.821, worst: 28.82, n: 3}
    bad1_pct: {max: 31.993972296631433, mean: 22.24, std: 3.252, worst: 25.66, n: 3}
    bad2_pct: {max: 23.016642342731416, mean: 20.23, std: 0.9278, worst: 20.96, n: 3}
    bad2_pct[0.3-1m]: {max: 28.10541055928143, mean: 20.37, std: 2.577, worst: 22.1, n: 3}
    bad2_pct[1-2m]: {max: 206.53841409022107, mean: 33.33, std: 57.74, worst: 100.0, n: 3}
    bad2_pct[2-3m]: {max: 205.14037863597196, mean: 34.24, std: 56.97, worst: 100.0, n: 3}
    bad2_pct[3-4.5m]: {max: 205.20265164480253, mean: 34.2, std: 57.0, worst: 100.0, n: 3}
    bad3_pct: {max: 22.48185873305247, mean: 20.1, std: 0.7932, worst: 20.6, n: 3}
    d1_pct: {max: 22.48185873305247, mean: 20.1, std: 0.7932, worst: 20.6, n: 3}
    density_pct: {min: 77.52187693156809, mean: 79.9, std: 0.7923, worst: 79.4, n: 3}
    density_pct[0.3-1m]: {min: 72.30239107484122, mean: 79.73, std: 2.476, worst: 78.19, n: 3}
    density_pct[1-2m]: {min: -106.53841409022108, mean: 66.67, std: 57.74, worst: 0.0, n: 3}
    density_pct[2-3m]: {min: -106.53841409022108, mean: 66.67, std: 57.74, worst: 0.0, n: 3}
    density_pct[3-4.5m]: {min: -106.53841409022108, mean: 66.67, std: 57.74, worst: 0.0, n: 3}
    depth_abs_bias_pct: {max: 0.021175770430473955, mean: 0.005635, std: 0.00518, worst: 0.01095, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.021341892992850157, mean: 0.005718, std: 0.005208, worst: 0.01101,
      n: 3}
    depth_absrel: {max: 0.007082159030715381, mean: 0.002041, std: 0.00168, worst: 0.003739, n: 3}
    depth_absrel[0.3-1m]: {max: 0.0036847682982071098, mean: 0.001138, std: 0.000849, worst: 0.002055,
      n: 3}
    depth_delta1.25_pct: {min: 77.39420360145212, mean: 79.86, std: 0.8235, worst: 79.32, n: 3}
    depth_rmse_m: {max: 0.11930648747764908, mean: 0.03174, std: 0.02919, worst: 0.05789, n: 3}
    epe_px: {max: 0.29731886617003644, mean: 0.089, std: 0.06944, worst: 0.1635, n: 3}
    epe_px[0.3-1m]: {max: 0.2821318977268724, mean: 0.08429, std: 0.06595, worst: 0.1559, n: 3}
    occ_iou: {min: 0.2300769752142279, mean: 0.3062, std: 0.02538, worst: 0.283, n: 3}
    occ_precision: {min: -0.16498472770243844, mean: 0.6814, std: 0.2821, worst: 0.4634, n: 3}
    occ_recall: {min: 0.6781354950542331, mean: 0.8365, std: 0.0528, worst: 0.7778, n: 3}
  box-1m-v0/v0/episode-oracle:
    collision_moving_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_static_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    distance_to_goal_m: {max: 0.20376287483431274, mean: 0.2038, std: 0.0, worst: 0.2038, n: 3}
    failure_calibration_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_perception_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_planning_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    left_world_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    min_clearance_m: {min: 0.12369820731731519, mean: 0.1237, std: 1.7e-17, worst: 0.1237, n: 3}
    path_length_m: {max: 2.612761438696621, mean: 2.613, std: 0.0, worst: 2.613, n: 3}
    recoveries: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    reward_total: {min: 11.426237125165683, mean: 11.43, std: 2.176e-15, worst: 11.43, n: 3}
    safety_stops: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    spl: {min: 0.9650064437073461, mean: 0.965, std: 0.0, worst: 0.965, n: 3}
    stopped_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    success_rate: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    time_to_goal_s: {max: 5.4999999999998375, mean: 5.5, std: 0.0, worst: 5.5, n: 3}
    timeout_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
  box-1m-v0/v0/episode-stereo:
    bad2_pct_mean: {max: 20.13074538616965, mean: 20.0, std: 0.04432, worst: 20.04, n: 3}
    collision_moving_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_static_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    density_pct_mean: {min: 79.91892033257881, mean: 80.05, std: 0.04444, worst: 80.01, n: 3}
    distance_to_goal_m: {max: 0.27755948472378034, mean: 0.2339, std: 0.01456, worst: 0.2434, n: 3}
    epe_px_mean: {max: 0.06909883353805457, mean: 0.06389, std: 0.001736, worst: 0.06537, n: 3}
    failure_calibration_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_perception_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_planning_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    left_world_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    min_clearance_m: {min: 0.02266910588309501, mean: 0.06983, std: 0.01572, worst: 0.05168, n: 3}
    occ_iou_mean: {min: 0.41011145871027427, mean: 0.4243, std: 0.004723, worst: 0.419, n: 3}
    occ_precision_final: {min: 0.9588968489883852, mean: 0.9684, std: 0.003153, worst: 0.9651, n: 3}
    occ_precision_mean: {min: 0.9605645084078851, mean: 0.9663, std: 0.00191, worst: 0.9645, n: 3}
    occ_recall_final: {min: 0.8455058922865877, mean: 0.8756, std: 0.01004, worst: 0.868, n: 3}
    occ_recall_mean: {min: 0.8536893794849106, mean: 0.8746, std: 0.006956, worst: 0.8665, n: 3}
    path_length_m: {max: 2.7021517237290227, mean: 2.659, std: 0.01435, worst: 2.676, n: 3}
    recoveries: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    reward_total: {min: 10.87745377684974, mean: 10.93, std: 0.01845, worst: 10.92, n: 3}
    safety_stops: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    spl: {min: 0.9329040719432063, mean: 0.9482, std: 0.005101, worst: 0.9423, n: 3}
    spl_vs_oracle: {min: 0.9667335156428496, mean: 0.9826, std: 0.005286, worst: 0.9765, n: 3}
    stopped_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    success_rate: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    time_to_goal_s: {max: 10.306538414089532, mean: 10.13, std: 0.05774, worst: 10.2, n: 3}
    timeout_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
  box-1m-v0/v0/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 2.564213562373095, mean: 2.564, std: 0.0, worst: 2.564, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 2.46684896504512, mean: 2.467, std: 0.0, worst: 2.467, n: 3}
  box-1m-v0/v0/stereo:
    bad0.5_pct: {max: 25.71103304873642, mean: 24.76, std: 0.3177, worst: 25.02, n: 3}
    bad1_pct: {max: 23.289147429982247, mean: 22.25, std: 0.3468, worst: 22.58, n: 3}
    bad2_pct: {max: 19.396529961586385, mean: 18.68, std: 0.2386, worst: 18.91, n: 3}
    bad2_pct[0.3-1m]: {max: 9.075650357763504, mean: 8.487, std: 0.1963, worst: 8.643, n: 3}
    bad2_pct[1-2m]: {max: 42.46157686982167, mean: 42.46, std: 0.001373, worst: 42.46, n: 3}
    bad2_pct[2-3m]: {max: 48.177705685544815, mean: 44.24, std: 1.314, worst: 45.71, n: 3}
    bad2_pct[3-4.5m]: {max: 60.65146559119214, mean: 55.78, std: 1.624, worst: 57.64, n: 3}
    bad3_pct: {max: 18.00291822265147, mean: 17.66, std: 0.1144, worst: 17.73, n: 3}
    confidence_auc: {min: 0.6664090895105175, mean: 0.7302, std: 0.02127, worst: 0.7071, n: 3}
    d1_pct: {max: 18.00291822265147, mean: 17.66, std: 0.1144, worst: 17.73, n: 3}
    density_pct: {min: 82.55269753278031, mean: 82.55, std: 0.0, worst: 82.55, n: 3}
    density_pct[0.3-1m]: {min: 92.72243673202541, mean: 92.72, std: 0.0, worst: 92.72, n: 3}
    density_pct[1-2m]: {min: 57.543334046650976, mean: 57.54, std: 0.0, worst: 57.54, n: 3}
    density_pct[2-3m]: {min: 57.552417629439454, mean: 57.55, std: 0.0, worst: 57.55, n: 3}
    density_pct[3-4.5m]: {min: 46.70888800073785, mean: 46.71, std: 0.0, worst: 46.71, n: 3}
    depth_abs_bias_pct: {max: 0.014841433753293495, mean: 0.01055, std: 0.001431, worst: 0.01218, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.011037148767274059, mean: 0.008076, std: 0.000987, worst: 0.009207,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.04412261827706648, mean: 0.02069, std: 0.007812, worst: 0.02747,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 3.932224478800065, mean: 1.734, std: 0.7326, worst: 2.166, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 2.727530345307022, mean: 0.6987, std: 0.6763, worst: 1.433, n: 3}
    depth_absrel: {max: 0.010360332270894923, mean: 0.008569, std: 0.000597, worst: 0.00901, n: 3}
    depth_absrel[0.3-1m]: {max: 0.003532537061896768, mean: 0.003114, std: 0.0001396, worst: 0.003218,
      n: 3}
    depth_absrel[1-2m]: {max: 0.006271778856697741, mean: 0.005547, std: 0.0002415, worst: 0.005823, n: 3}
    depth_absrel[2-3m]: {max: 0.08393003006033244, mean: 0.05719, std: 0.008912, worst: 0.06687, n: 3}
    depth_absrel[3-4.5m]: {max: 0.10304274169386185, mean: 0.06572, std: 0.01244, worst: 0.07676, n: 3}
    depth_delta1.25_pct: {min: 81.96531358039914, mean: 82.17, std: 0.06769, worst: 82.11, n: 3}
    depth_rmse_m: {max: 0.22830308951989964, mean: 0.1422, std: 0.0287, worst: 0.173, n: 3}
    epe_px: {max: 0.22009915041454214, mean: 0.1786, std: 0.01385, worst: 0.1871, n: 3}
    epe_px[0.3-1m]: {max: 0.16929262811065438, mean: 0.1472, std: 0.007361, worst: 0.1524, n: 3}
    epe_px[1-2m]: {max: 0.13085523267001647, mean: 0.1191, std: 0.003913, worst: 0.1233, n: 3}
    epe_px[2-3m]: {max: 1.0440149812695254, mean: 0.7086, std: 0.1118, worst: 0.8339, n: 3}
    epe_px[3-4.5m]: {max: 1.1796902669020621, mean: 0.6305, std: 0.1831, worst: 0.8365, n: 3}
    occ_iou: {min: 0.00940228280199773, mean: 0.2555, std: 0.08203, worst: 0.1613, n: 3}
    occ_precision: {min: -0.14991662431328068, mean: 0.5391, std: 0.2297, worst: 0.2821, n: 3}
    occ_recall: {min: 0.8666666666666667, mean: 0.8667, std: 0.0, worst: 0.8667, n: 3}
  box-1m-v0/v1/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 2.740222943972527, mean: 2.55, std: 0.06327, worst: 2.606, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 2.624294115941024, mean: 2.434, std: 0.06344, worst: 2.474, n: 3}
  box-1m-v0/v1/stereo:
    bad0.5_pct: {max: 35.179996514955306, mean: 26.51, std: 2.891, worst: 28.88, n: 3}
    bad1_pct: {max: 31.58962129319702, mean: 23.89, std: 2.567, worst: 25.99, n: 3}
    bad2_pct: {max: 25.4473645581767, mean: 20.22, std: 1.743, worst: 21.63, n: 3}
    bad2_pct[0.3-1m]: {max: 28.51772022993039, mean: 13.57, std: 4.981, worst: 18.99, n: 3}
    bad2_pct[1-2m]: {max: 39.759448789759034, mean: 21.27, std: 6.162, worst: 26.79, n: 3}
    bad2_pct[2-3m]: {max: 76.568095714473, mean: 38.31, std: 12.75, worst: 48.31, n: 3}
    bad2_pct[3-4.5m]: {max: 71.20499173679453, mean: 50.91, std: 6.764, worst: 56.12, n: 3}
    bad3_pct: {max: 23.009835648251332, mean: 19.09, std: 1.305, worst: 20.25, n: 3}
    confidence_auc: {min: 0.49396725095814, mean: 0.7531, std: 0.08638, worst: 0.6752, n: 3}
    d1_pct: {max: 23.009835648251332, mean: 19.09, std: 1.305, worst: 20.25, n: 3}
    density_pct: {min: 77.43826390142264, mean: 81.67, std: 1.412, worst: 80.04, n: 3}
    density_pct[0.3-1m]: {min: 74.18398825472947, mean: 88.27, std: 4.696, worst: 82.91, n: 3}
    density_pct[1-2m]: {min: 59.74640972631302, mean: 78.98, std: 6.413, worst: 73.21, n: 3}
    density_pct[2-3m]: {min: 32.58227388108613, mean: 64.67, std: 10.69, worst: 57.98, n: 3}
    density_pct[3-4.5m]: {min: 33.04663009983024, mean: 50.76, std: 5.903, worst: 46.97, n: 3}
    depth_abs_bias_pct: {max: 0.006928143803956408, mean: 0.004201, std: 0.000909, worst: 0.004981, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.0080599029854179, mean: 0.00192, std: 0.002047, worst: 0.004231,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.013210164876402338, mean: 0.01133, std: 0.0006274, worst: 0.01205,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 4.702892185429643, mean: 1.542, std: 1.054, worst: 2.647, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 1.2498319066011123, mean: 0.4512, std: 0.2662, worst: 0.6232, n: 3}
    depth_absrel: {max: 0.032053928690255945, mean: 0.01226, std: 0.006597, worst: 0.01969, n: 3}
    depth_absrel[0.3-1m]: {max: 0.007201237332398928, mean: 0.003976, std: 0.001075, worst: 0.004912,
      n: 3}
    depth_absrel[1-2m]: {max: 0.006119413679163068, mean: 0.003755, std: 0.000788, worst: 0.004351, n: 3}
    depth_absrel[2-3m]: {max: 0.1351858339308443, mean: 0.06052, std: 0.02489, worst: 0.08795, n: 3}
    depth_absrel[3-4.5m]: {max: 0.13268208910632362, mean: 0.06105, std: 0.02388, worst: 0.08697, n: 3}
    depth_delta1.25_pct: {min: 76.92680651785898, mean: 80.86, std: 1.31, worst: 79.56, n: 3}
    depth_rmse_m: {max: 0.9416420678582613, mean: 0.2871, std: 0.2182, worst: 0.5377, n: 3}
    epe_px: {max: 0.9205389287264598, mean: 0.3068, std: 0.2046, worst: 0.542, n: 3}
    epe_px[0.3-1m]: {max: 0.3549019447168372, mean: 0.1919, std: 0.05435, worst: 0.2398, n: 3}
    epe_px[1-2m]: {max: 0.12164664984684365, mean: 0.08999, std: 0.01055, worst: 0.09882, n: 3}
    epe_px[2-3m]: {max: 2.503264595767038, mean: 0.9346, std: 0.5229, worst: 1.538, n: 3}
    epe_px[3-4.5m]: {max: 2.436154817872596, mean: 0.8079, std: 0.5427, worst: 1.434, n: 3}
    occ_iou: {min: 0.1423132594970709, mean: 0.2414, std: 0.03302, worst: 0.2059, n: 3}
    occ_precision: {min: 0.3211563390351665, mean: 0.4482, std: 0.04234, worst: 0.4, n: 3}
    occ_recall: {min: 0.7437510884762204, mean: 0.8554, std: 0.03723, worst: 0.8125, n: 3}
  box-1m-v0/v2/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 2.6056349186104053, mean: 2.606, std: 4.441e-16, worst: 2.606, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 2.5448079216043307, mean: 2.494, std: 0.01702, worst: 2.513, n: 3}
  box-1m-v0/v2/stereo:
    bad0.5_pct: {max: 31.042357377523604, mean: 25.94, std: 1.701, worst: 27.67, n: 3}
    bad1_pct: {max: 27.42723471012078, mean: 23.25, std: 1.392, worst: 24.76, n: 3}
    bad2_pct: {max: 21.220330744106512, mean: 19.5, std: 0.5739, worst: 20.16, n: 3}
    bad2_pct[0.3-1m]: {max: 14.99861717666081, mean: 11.72, std: 1.092, worst: 12.91, n: 3}
    bad2_pct[1-2m]: {max: 23.234319964860482, mean: 18.11, std: 1.709, worst: 19.88, n: 3}
    bad2_pct[2-3m]: {max: 47.85487123958505, mean: 41.46, std: 2.13, worst: 43.28, n: 3}
    bad2_pct[3-4.5m]: {max: 56.209945009808635, mean: 52.58, std: 1.212, worst: 53.55, n: 3}
    bad3_pct: {max: 19.078823407558595, mean: 18.21, std: 0.2882, worst: 18.47, n: 3}
    confidence_auc: {min: 0.5520561539990545, mean: 0.788, std: 0.07864, worst: 0.7123, n: 3}
    d1_pct: {max: 19.078823407558595, mean: 18.21, std: 0.2882, worst: 18.47, n: 3}
    density_pct: {min: 81.92707784554476, mean: 82.39, std: 0.1531, worst: 82.23, n: 3}
    density_pct[0.3-1m]: {min: 87.710503572663, mean: 90.49, std: 0.9281, worst: 89.89, n: 3}
    density_pct[1-2m]: {min: 74.1307382075011, mean: 83.54, std: 3.136, worst: 80.12, n: 3}
    density_pct[2-3m]: {min: 54.85583560258206, mean: 59.31, std: 1.483, worst: 57.93, n: 3}
    density_pct[3-4.5m]: {min: 45.096146606354274, mean: 47.82, std: 0.9083, worst: 46.98, n: 3}
    depth_abs_bias_pct: {max: 0.0160657855483648, mean: 0.003496, std: 0.00419, worst: 0.008177, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.027369567783558573, mean: 0.006504, std: 0.006955, worst: 0.01447,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.006582112246912856, mean: 0.003728, std: 0.0009515, worst: 0.004809,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 12.939982651520275, mean: 2.929, std: 3.337, worst: 6.686, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 1.0441754887283607, mean: 0.2985, std: 0.2485, worst: 0.5494, n: 3}
    depth_absrel: {max: 0.013334566997632483, mean: 0.008837, std: 0.001499, worst: 0.01033, n: 3}
    depth_absrel[0.3-1m]: {max: 0.007335554012672698, mean: 0.004693, std: 0.0008809, worst: 0.005708,
      n: 3}
    depth_absrel[1-2m]: {max: 0.009993086708653384, mean: 0.004767, std: 0.001742, worst: 0.006167, n: 3}
    depth_absrel[2-3m]: {max: 0.11750106278138575, mean: 0.04925, std: 0.02275, worst: 0.06668, n: 3}
    depth_absrel[3-4.5m]: {max: 0.09043969409808625, mean: 0.04757, std: 0.01429, worst: 0.05943, n: 3}
    depth_delta1.25_pct: {min: 81.73020130086, mean: 82.12, std: 0.1293, worst: 82.02, n: 3}
    depth_rmse_m: {max: 0.18151117424532945, mean: 0.1121, std: 0.02314, worst: 0.1336, n: 3}
    epe_px: {max: 0.31782763918206136, mean: 0.206, std: 0.03727, worst: 0.2468, n: 3}
    epe_px[0.3-1m]: {max: 0.3293553434873286, mean: 0.2129, std: 0.03881, worst: 0.255, n: 3}
    epe_px[1-2m]: {max: 0.32030405191955397, mean: 0.136, std: 0.06145, worst: 0.1826, n: 3}
    epe_px[2-3m]: {max: 1.3880491612517298, mean: 0.6012, std: 0.2623, worst: 0.8082, n: 3}
    epe_px[3-4.5m]: {max: 0.8349307429669905, mean: 0.4298, std: 0.1351, worst: 0.5267, n: 3}
    occ_iou: {min: 0.24255170136938312, mean: 0.2814, std: 0.01294, worst: 0.2738, n: 3}
    occ_precision: {min: 0.1958055960985597, mean: 0.4977, std: 0.1006, worst: 0.4058, n: 3}
    occ_recall: {min: 0.8540022015931171, mean: 0.8694, std: 0.005142, worst: 0.8649, n: 3}
  box-2m-v0/v0/episode-oracle:
    collision_moving_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_static_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    distance_to_goal_m: {max: 0.23792541530530073, mean: 0.2379, std: 0.0, worst: 0.2379, n: 3}
    failure_calibration_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_perception_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_planning_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    left_world_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    min_clearance_m: {min: 0.1109910497388449, mean: 0.111, std: 1.7e-17, worst: 0.111, n: 3}
    path_length_m: {max: 3.46927607382748, mean: 3.469, std: 0.0, worst: 3.469, n: 3}
    recoveries: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    reward_total: {min: 12.2120745846947, mean: 12.21, std: 0.0, worst: 12.21, n: 3}
    safety_stops: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    spl: {min: 0.9961498229886531, mean: 0.9961, std: 0.0, worst: 0.9961, n: 3}
    stopped_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    success_rate: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    time_to_goal_s: {max: 7.299999999999639, mean: 7.3, std: 0.0, worst: 7.3, n: 3}
    timeout_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
  box-2m-v0/v0/episode-stereo:
    bad2_pct_mean: {max: 20.762047742655763, mean: 20.69, std: 0.02283, worst: 20.72, n: 3}
    collision_moving_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_static_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    density_pct_mean: {min: 79.30223739345833, mean: 79.37, std: 0.024, worst: 79.35, n: 3}
    distance_to_goal_m: {max: 0.2418283671059908, mean: 0.2404, std: 0.0004917, worst: 0.2409, n: 3}
    epe_px_mean: {max: 0.06733935012360848, mean: 0.06402, std: 0.001105, worst: 0.06509, n: 3}
    failure_calibration_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_perception_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_planning_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    left_world_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    min_clearance_m: {min: 0.12164635830643668, mean: 0.1757, std: 0.01802, worst: 0.1549, n: 3}
    occ_iou_mean: {min: 0.4346221123896812, mean: 0.442, std: 0.00245, worst: 0.4392, n: 3}
    occ_precision_final: {min: 0.9697244118654013, mean: 0.9825, std: 0.004271, worst: 0.9785, n: 3}
    occ_precision_mean: {min: 0.9516341125235663, mean: 0.9734, std: 0.007244, worst: 0.9651, n: 3}
    occ_recall_final: {min: 0.8401038272780627, mean: 0.8496, std: 0.003166, worst: 0.8473, n: 3}
    occ_recall_mean: {min: 0.8742364610824646, mean: 0.8761, std: 0.0006111, worst: 0.8754, n: 3}
    path_length_m: {max: 3.5111550035216736, mean: 3.468, std: 0.01435, worst: 3.476, n: 3}
    recoveries: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    reward_total: {min: 11.797517791484989, mean: 11.82, std: 0.006265, worst: 11.81, n: 3}
    safety_stops: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    spl: {min: 0.9858788375870773, mean: 0.9961, std: 0.003399, worst: 0.9941, n: 3}
    spl_vs_oracle: {min: 0.9896893166423895, mean: 0.9999, std: 0.003412, worst: 0.998, n: 3}
    stopped_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    success_rate: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    time_to_goal_s: {max: 11.40653841408941, mean: 11.23, std: 0.05774, worst: 11.3, n: 3}
    timeout_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
  box-2m-v0/v0/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 3.5642135623730944, mean: 3.564, std: 0.0, worst: 3.564, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 3.4048562501747557, mean: 3.405, std: 0.0, worst: 3.405, n: 3}
  box-2m-v0/v0/stereo:
    bad0.5_pct: {max: 30.62050038004271, mean: 30.39, std: 0.07615, worst: 30.47, n: 3}
    bad1_pct: {max: 27.359442724527995, mean: 26.91, std: 0.1498, worst: 27.07, n: 3}
    bad2_pct: {max: 22.257025279446758, mean: 21.93, std: 0.1082, worst: 22.03, n: 3}
    bad2_pct[0.3-1m]: {max: 24.94145368052387, mean: 23.32, std: 0.5395, worst: 23.75, n: 3}
    bad2_pct[1-2m]: {max: 13.584027204570612, mean: 13.58, std: 0.0, worst: 13.58, n: 3}
    bad2_pct[2-3m]: {max: 17.274162247500676, mean: 17.05, std: 0.07375, worst: 17.13, n: 3}
    bad2_pct[3-4.5m]: {max: 41.76074790425949, mean: 40.82, std: 0.3123, worst: 41.18, n: 3}
    bad3_pct: {max: 20.687461516922845, mean: 20.48, std: 0.06761, worst: 20.55, n: 3}
    confidence_auc: {min: 0.45387856635907314, mean: 0.4852, std: 0.01044, worst: 0.4732, n: 3}
    d1_pct: {max: 20.687461516922845, mean: 20.48, std: 0.06761, worst: 20.55, n: 3}
    density_pct: {min: 79.70017802582942, mean: 79.7, std: 0.0, worst: 79.7, n: 3}
    density_pct[0.3-1m]: {min: 80.0, mean: 80.0, std: 0.0, worst: 80.0, n: 3}
    density_pct[1-2m]: {min: 86.41597279542931, mean: 86.42, std: 1.74e-14, worst: 86.42, n: 3}
    density_pct[2-3m]: {min: 83.35081609533, mean: 83.35, std: 0.0, worst: 83.35, n: 3}
    density_pct[3-4.5m]: {min: 59.4876948605885, mean: 59.49, std: 0.0, worst: 59.49, n: 3}
    depth_abs_bias_pct: {max: 0.037687173622238765, mean: 0.03041, std: 0.002425, worst: 0.0329, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.04029882024374785, mean: 0.03268, std: 0.002541, worst: 0.03446,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.028128658338990004, mean: 0.02614, std: 0.0006627, worst: 0.02687,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.26893165139329067, mean: 0.1978, std: 0.0237, worst: 0.2243, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.9315680345006104, mean: 0.4802, std: 0.1505, worst: 0.6219, n: 3}
    depth_absrel: {max: 0.014765027704266106, mean: 0.01429, std: 0.0001588, worst: 0.01444, n: 3}
    depth_absrel[0.3-1m]: {max: 0.009387348492496207, mean: 0.008014, std: 0.0004576, worst: 0.008364,
      n: 3}
    depth_absrel[1-2m]: {max: 0.0034751006669420112, mean: 0.003197, std: 9.285e-05, worst: 0.003304,
      n: 3}
    depth_absrel[2-3m]: {max: 0.03210113342508819, mean: 0.02662, std: 0.001827, worst: 0.02867, n: 3}
    depth_absrel[3-4.5m]: {max: 0.05287689679150885, mean: 0.04868, std: 0.001398, worst: 0.05028, n: 3}
    depth_delta1.25_pct: {min: 78.79541533131962, mean: 78.93, std: 0.04636, worst: 78.88, n: 3}
    depth_rmse_m: {max: 0.1897782939387914, mean: 0.1784, std: 0.003787, worst: 0.1828, n: 3}
    epe_px: {max: 0.25021950579376145, mean: 0.2371, std: 0.004359, worst: 0.2414, n: 3}
    epe_px[0.3-1m]: {max: 0.47587364963732576, mean: 0.4043, std: 0.02387, worst: 0.4214, n: 3}
    epe_px[1-2m]: {max: 0.06965529303286037, mean: 0.06474, std: 0.001638, worst: 0.0666, n: 3}
    epe_px[2-3m]: {max: 0.3967628217288423, mean: 0.3268, std: 0.02332, worst: 0.3518, n: 3}
    epe_px[3-4.5m]: {max: 0.49045902288221627, mean: 0.4452, std: 0.01507, worst: 0.4619, n: 3}
    occ_iou: {min: 0.019480385965588265, mean: 0.2163, std: 0.0656, worst: 0.1553, n: 3}
    occ_precision: {min: -0.04601271659478928, mean: 0.4466, std: 0.1642, worst: 0.2921, n: 3}
    occ_recall: {min: 0.8666666666666667, mean: 0.8667, std: 0.0, worst: 0.8667, n: 3}
  box-2m-v0/v0/stereo@camera_yaw=0:
    bad0.5_pct: {max: 30.873631164642042, mean: 30.38, std: 0.1649, worst: 30.52, n: 3}
    bad1_pct: {max: 27.621394085491705, mean: 26.92, std: 0.2324, worst: 27.17, n: 3}
    bad2_pct: {max: 22.217636589490528, mean: 21.94, std: 0.09339, worst: 22.04, n: 3}
    bad2_pct[0.3-1m]: {max: 24.613629746577036, mean: 23.29, std: 0.4399, worst: 23.7, n: 3}
    bad2_pct[1-2m]: {max: 15.226488887367458, mean: 15.23, std: 0.0, worst: 15.23, n: 3}
    bad2_pct[2-3m]: {max: 12.61043922384989, mean: 12.41, std: 0.06821, worst: 12.48, n: 3}
    bad2_pct[3-4.5m]: {max: 41.759480801534195, mean: 40.84, std: 0.3081, worst: 41.17, n: 3}
    bad3_pct: {max: 20.693956486866863, mean: 20.49, std: 0.06748, worst: 20.56, n: 3}
    confidence_auc: {min: 0.44420944264515655, mean: 0.4763, std: 0.01069, worst: 0.4648, n: 3}
    d1_pct: {max: 20.693956486866863, mean: 20.49, std: 0.06748, worst: 20.56, n: 3}
    density_pct: {min: 79.68616999009252, mean: 79.69, std: 0.0, worst: 79.69, n: 3}
    density_pct[0.3-1m]: {min: 80.0, mean: 80.0, std: 0.0, worst: 80.0, n: 3}
    density_pct[1-2m]: {min: 84.77351111263255, mean: 84.77, std: 0.0, worst: 84.77, n: 3}
    density_pct[2-3m]: {min: 87.92210399518162, mean: 87.92, std: 1.74e-14, worst: 87.92, n: 3}
    density_pct[3-4.5m]: {min: 59.53981144403995, mean: 59.54, std: 0.0, worst: 59.54, n: 3}
    depth_abs_bias_pct: {max: 0.06759120078389702, mean: 0.04758, std: 0.006671, worst: 0.05507, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.03743354802053345, mean: 0.03372, std: 0.001239, worst: 0.03497,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.05868335431598866, mean: 0.04523, std: 0.004486, worst: 0.04868,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.19006011856061283, mean: 0.1588, std: 0.01042, worst: 0.1675, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.9725900224847848, mean: 0.6007, std: 0.1239, worst: 0.7129, n: 3}
    depth_absrel: {max: 0.014854004152288013, mean: 0.01447, std: 0.0001285, worst: 0.01455, n: 3}
    depth_absrel[0.3-1m]: {max: 0.009522568960369952, mean: 0.007976, std: 0.0005155, worst: 0.008393,
      n: 3}
    depth_absrel[1-2m]: {max: 0.0037259405490226594, mean: 0.003518, std: 6.926e-05, worst: 0.003598,
      n: 3}
    depth_absrel[2-3m]: {max: 0.023637527195339278, mean: 0.01949, std: 0.001381, worst: 0.02108, n: 3}
    depth_absrel[3-4.5m]: {max: 0.055382288425892844, mean: 0.04769, std: 0.002565, worst: 0.05058, n: 3}
    depth_delta1.25_pct: {min: 78.79698698941212, mean: 78.92, std: 0.03943, worst: 78.87, n: 3}
    depth_rmse_m: {max: 0.1889616047558722, mean: 0.1792, std: 0.003264, worst: 0.1828, n: 3}
    epe_px: {max: 0.25540201108302246, mean: 0.2385, std: 0.00565, worst: 0.244, n: 3}
    epe_px[0.3-1m]: {max: 0.4829051743196674, mean: 0.4018, std: 0.02705, worst: 0.4229, n: 3}
    epe_px[1-2m]: {max: 0.07557535397384794, mean: 0.07154, std: 0.001346, worst: 0.07306, n: 3}
    epe_px[2-3m]: {max: 0.2947870768807532, mean: 0.2445, std: 0.01677, worst: 0.2635, n: 3}
    epe_px[3-4.5m]: {max: 0.5130914132530587, mean: 0.4363, std: 0.0256, worst: 0.4643, n: 3}
    occ_iou: {min: 0.12703217832264005, mean: 0.1762, std: 0.01639, worst: 0.16, n: 3}
    occ_precision: {min: 0.20968188707366636, mean: 0.3129, std: 0.03439, worst: 0.2791, n: 3}
    occ_recall: {min: 0.8666666666666667, mean: 0.8667, std: 0.0, worst: 0.8667, n: 3}
  box-2m-v0/v0/stereo@camera_yaw=0.002:
    bad0.5_pct: {max: 96.40449080822289, mean: 96.07, std: 0.1123, worst: 96.14, n: 3}
    bad1_pct: {max: 90.47521346484687, mean: 89.3, std: 0.3921, worst: 89.72, n: 3}
    bad2_pct: {max: 23.91492287276825, mean: 23.3, std: 0.2059, worst: 23.47, n: 3}
    bad2_pct[0.3-1m]: {max: 28.087496162402676, mean: 25.43, std: 0.8861, worst: 25.95, n: 3}
    bad2_pct[1-2m]: {max: 15.213736347299013, mean: 15.18, std: 0.0128, worst: 15.18, n: 3}
    bad2_pct[2-3m]: {max: 11.890126387113789, mean: 11.88, std: 0.002029, worst: 11.89, n: 3}
    bad2_pct[3-4.5m]: {max: 50.974064656944215, mean: 45.76, std: 1.738, worst: 47.16, n: 3}
    bad3_pct: {max: 21.037014184645003, mean: 20.88, std: 0.05068, worst: 20.94, n: 3}
    confidence_auc: {min: 0.5890273217340452, mean: 0.6129, std: 0.007963, worst: 0.605, n: 3}
    d1_pct: {max: 21.037014184645003, mean: 20.88, std: 0.05068, worst: 20.94, n: 3}
    density_pct: {min: 79.82115485269927, mean: 79.82, std: 0.0, worst: 79.82, n: 3}
    density_pct[0.3-1m]: {min: 80.12519561815337, mean: 80.13, std: 0.0, worst: 80.13, n: 3}
    density_pct[1-2m]: {min: 84.87434559459854, mean: 84.87, std: 0.0, worst: 84.87, n: 3}
    density_pct[2-3m]: {min: 88.14841863956343, mean: 88.15, std: 0.0, worst: 88.15, n: 3}
    density_pct[3-4.5m]: {min: 61.61696924089926, mean: 61.62, std: 0.0, worst: 61.62, n: 3}
    depth_abs_bias_pct: {max: 5.5966337290957595, mean: 5.545, std: 0.01717, worst: 5.562, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 2.705017644805147, mean: 2.683, std: 0.007496, worst: 2.689, n: 3}
    depth_abs_bias_pct[1-2m]: {max: 5.0543100039828275, mean: 5.025, std: 0.009828, worst: 5.036, n: 3}
    depth_abs_bias_pct[2-3m]: {max: 6.19794443315834, mean: 6.169, std: 0.009571, worst: 6.18, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 13.03366719805879, mean: 11.93, std: 0.3687, worst: 12.21, n: 3}
    depth_absrel: {max: 0.07990253078744015, mean: 0.07982, std: 2.627e-05, worst: 0.07985, n: 3}
    depth_absrel[0.3-1m]: {max: 0.027540413348718294, mean: 0.02635, std: 0.0003975, worst: 0.02669, n: 3}
    depth_absrel[1-2m]: {max: 0.05101796210845091, mean: 0.05075, std: 8.912e-05, worst: 0.05085, n: 3}
    depth_absrel[2-3m]: {max: 0.061252348478007965, mean: 0.05839, std: 0.0009531, worst: 0.05922, n: 3}
    depth_absrel[3-4.5m]: {max: 0.14144594205396258, mean: 0.1252, std: 0.005424, worst: 0.1302, n: 3}
    depth_delta1.25_pct: {min: 77.07579111008368, mean: 77.2, std: 0.04104, worst: 77.16, n: 3}
    depth_rmse_m: {max: 0.5513738351500449, mean: 0.5449, std: 0.002164, worst: 0.5469, n: 3}
    epe_px: {max: 1.2117126902190103, mean: 1.195, std: 0.005434, worst: 1.201, n: 3}
    epe_px[0.3-1m]: {max: 1.2492605763978397, mean: 1.187, std: 0.02083, worst: 1.206, n: 3}
    epe_px[1-2m]: {max: 1.1636169390114544, mean: 1.155, std: 0.002933, worst: 1.158, n: 3}
    epe_px[2-3m]: {max: 1.0260746855086142, mean: 0.9796, std: 0.01548, worst: 0.9942, n: 3}
    epe_px[3-4.5m]: {max: 1.4527036501988593, mean: 1.255, std: 0.0658, worst: 1.313, n: 3}
    occ_iou: {min: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    occ_precision: {min: 0.007107541831253986, mean: 0.01091, std: 0.001267, worst: 0.009662, n: 3}
    occ_recall: {min: 0.13333333333333333, mean: 0.1333, std: 0.0, worst: 0.1333, n: 3}
  box-2m-v0/v0/stereo@camera_yaw=0.005:
    bad0.5_pct: {max: 99.97646779435097, mean: 99.66, std: 0.1044, worst: 99.78, n: 3}
    bad1_pct: {max: 99.5003620278215, mean: 99.1, std: 0.1326, worst: 99.24, n: 3}
    bad2_pct: {max: 96.43467036339099, mean: 96.13, std: 0.1031, worst: 96.24, n: 3}
    bad2_pct[0.3-1m]: {max: 92.0836732220638, mean: 90.31, std: 0.5914, worst: 90.99, n: 3}
    bad2_pct[1-2m]: {max: 99.73223525707152, mean: 99.6, std: 0.04557, worst: 99.63, n: 3}
    bad2_pct[2-3m]: {max: 96.11122231412855, mean: 93.65, std: 0.8218, worst: 94.15, n: 3}
    bad2_pct[3-4.5m]: {max: 100.14836922271695, mean: 98.2, std: 0.6508, worst: 98.94, n: 3}
    bad3_pct: {max: 48.361262204131236, mean: 47.5, std: 0.2887, worst: 47.69, n: 3}
    confidence_auc: {min: 0.2718615536575974, mean: 0.3266, std: 0.01824, worst: 0.3149, n: 3}
    d1_pct: {max: 48.361262204131236, mean: 47.5, std: 0.2887, worst: 47.69, n: 3}
    density_pct: {min: 80.22757162987318, mean: 80.23, std: 0.0, worst: 80.23, n: 3}
    density_pct[0.3-1m]: {min: 80.50314465408805, mean: 80.5, std: 0.0, worst: 80.5, n: 3}
    density_pct[1-2m]: {min: 85.27778747773858, mean: 85.28, std: 0.0, worst: 85.28, n: 3}
    density_pct[2-3m]: {min: 88.2563926894634, mean: 88.26, std: 0.0, worst: 88.26, n: 3}
    density_pct[3-4.5m]: {min: 63.761133012118556, mean: 63.76, std: 0.0, worst: 63.76, n: 3}
    depth_abs_bias_pct: {max: 13.910845832006608, mean: 13.73, std: 0.06128, worst: 13.77, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 6.288235107834574, mean: 6.138, std: 0.05017, worst: 6.176, n: 3}
    depth_abs_bias_pct[1-2m]: {max: 11.460704063242238, mean: 11.4, std: 0.0213, worst: 11.42, n: 3}
    depth_abs_bias_pct[2-3m]: {max: 14.609363107473287, mean: 14.57, std: 0.01161, worst: 14.59, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 28.30454700597515, mean: 27.25, std: 0.3519, worst: 27.6, n: 3}
    depth_absrel: {max: 0.1670642196504202, mean: 0.167, std: 7.778e-06, worst: 0.167, n: 3}
    depth_absrel[0.3-1m]: {max: 0.05906847176734902, mean: 0.05857, std: 0.0001658, worst: 0.05876, n: 3}
    depth_absrel[1-2m]: {max: 0.11766122516514757, mean: 0.1172, std: 0.0001696, worst: 0.1173, n: 3}
    depth_absrel[2-3m]: {max: 0.15359346330542623, mean: 0.1502, std: 0.001127, worst: 0.151, n: 3}
    depth_absrel[3-4.5m]: {max: 0.2852856082436369, mean: 0.2743, std: 0.003648, worst: 0.2783, n: 3}
    depth_delta1.25_pct: {min: 57.38781124725328, mean: 57.52, std: 0.04502, worst: 57.47, n: 3}
    depth_rmse_m: {max: 1.0387225846451456, mean: 1.034, std: 0.00157, worst: 1.035, n: 3}
    epe_px: {max: 2.9204357890335517, mean: 2.912, std: 0.002752, worst: 2.915, n: 3}
    epe_px[0.3-1m]: {max: 2.7585198166730565, mean: 2.73, std: 0.009504, worst: 2.74, n: 3}
    epe_px[1-2m]: {max: 2.863119964905614, mean: 2.847, std: 0.005351, worst: 2.853, n: 3}
    epe_px[2-3m]: {max: 2.8131610910410285, mean: 2.749, std: 0.02135, worst: 2.766, n: 3}
    epe_px[3-4.5m]: {max: 3.517941019021889, mean: 3.332, std: 0.06193, worst: 3.398, n: 3}
    occ_iou: {min: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    occ_precision: {min: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    occ_recall: {min: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
  box-2m-v0/v0/stereo@camera_yaw=0.01:
    bad0.5_pct: {max: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    bad1_pct: {max: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    bad2_pct: {max: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    bad2_pct[0.3-1m]: {max: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    bad2_pct[1-2m]: {max: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    bad2_pct[2-3m]: {max: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    bad2_pct[3-4.5m]: {max: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    bad3_pct: {max: 100.0804221153698, mean: 99.91, std: 0.05784, worst: 99.97, n: 3}
    d1_pct: {max: 100.0804221153698, mean: 99.91, std: 0.05784, worst: 99.97, n: 3}
    density_pct: {min: 80.6349424970732, mean: 80.63, std: 0.0, worst: 80.63, n: 3}
    density_pct[0.3-1m]: {min: 80.88467614533965, mean: 80.88, std: 0.0, worst: 80.88, n: 3}
    density_pct[1-2m]: {min: 85.50998802478342, mean: 85.51, std: 1.74e-14, worst: 85.51, n: 3}
    density_pct[2-3m]: {min: 88.60663623523625, mean: 88.61, std: 1.74e-14, worst: 88.61, n: 3}
    density_pct[3-4.5m]: {min: 66.864091409403, mean: 66.86, std: 0.0, worst: 66.86, n: 3}
    depth_abs_bias_pct: {max: 24.74655397229696, mean: 24.56, std: 0.06315, worst: 24.63, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 11.64650876543856, mean: 11.47, std: 0.05841, worst: 11.51, n: 3}
    depth_abs_bias_pct[1-2m]: {max: 21.1842909439327, mean: 21.13, std: 0.01762, worst: 21.15, n: 3}
    depth_abs_bias_pct[2-3m]: {max: 25.300477009724656, mean: 25.28, std: 0.007717, worst: 25.29, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 44.30429682817667, mean: 42.83, std: 0.4917, worst: 43.13, n: 3}
    depth_absrel: {max: 0.27107677461705976, mean: 0.2707, std: 0.0001281, worst: 0.2708, n: 3}
    depth_absrel[0.3-1m]: {max: 0.11269023954714615, mean: 0.1118, std: 0.000282, worst: 0.1122, n: 3}
    depth_absrel[1-2m]: {max: 0.21049462685289955, mean: 0.2101, std: 0.0001455, worst: 0.2102, n: 3}
    depth_absrel[2-3m]: {max: 0.26614808269391577, mean: 0.2637, std: 0.0008031, worst: 0.2645, n: 3}
    depth_absrel[3-4.5m]: {max: 0.43573778771166505, mean: 0.4261, std: 0.003227, worst: 0.429, n: 3}
    depth_delta1.25_pct: {min: 33.89857621522547, mean: 34.18, std: 0.0932, worst: 34.08, n: 3}
    depth_rmse_m: {max: 1.5289769051936768, mean: 1.527, std: 0.0008111, worst: 1.527, n: 3}
    epe_px: {max: 5.842296041183161, mean: 5.822, std: 0.006674, worst: 5.829, n: 3}
    epe_px[0.3-1m]: {max: 5.590660137980249, mean: 5.538, std: 0.01753, worst: 5.558, n: 3}
    epe_px[1-2m]: {max: 5.74843367294838, mean: 5.729, std: 0.006315, worst: 5.734, n: 3}
    epe_px[2-3m]: {max: 5.615963022859735, mean: 5.551, std: 0.02155, worst: 5.574, n: 3}
    epe_px[3-4.5m]: {max: 6.776153572914417, mean: 6.517, std: 0.0864, worst: 6.593, n: 3}
    occ_iou: {min: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    occ_precision: {min: 0.00440148554778007, mean: 0.01314, std: 0.002913, worst: 0.009926, n: 3}
    occ_recall: {min: 0.0625, mean: 0.1562, std: 0.03125, worst: 0.125, n: 3}
  box-2m-v0/v1/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 3.7402229439725265, mean: 3.55, std: 0.06327, worst: 3.606, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 3.5313478423097324, mean: 3.378, std: 0.05119, worst: 3.41, n: 3}
  box-2m-v0/v1/stereo:
    bad0.5_pct: {max: 37.808686270571876, mean: 30.96, std: 2.283, worst: 32.4, n: 3}
    bad1_pct: {max: 32.670796628594076, mean: 27.23, std: 1.812, worst: 28.36, n: 3}
    bad2_pct: {max: 24.55936033646683, mean: 22.19, std: 0.7892, worst: 22.71, n: 3}
    bad2_pct[0.3-1m]: {max: 30.07888998719539, mean: 24.21, std: 1.958, worst: 25.8, n: 3}
    bad2_pct[1-2m]: {max: 16.24530622596071, mean: 13.54, std: 0.9004, worst: 14.57, n: 3}
    bad2_pct[2-3m]: {max: 29.724855189673264, mean: 17.86, std: 3.955, worst: 21.16, n: 3}
    bad2_pct[3-4.5m]: {max: 42.51828019143685, mean: 40.97, std: 0.5172, worst: 41.53, n: 3}
    bad3_pct: {max: 21.31945732041092, mean: 20.62, std: 0.232, worst: 20.8, n: 3}
    confidence_auc: {min: 0.39318609591371523, mean: 0.4905, std: 0.03244, worst: 0.4544, n: 3}
    d1_pct: {max: 21.31945732041092, mean: 20.62, std: 0.232, worst: 20.8, n: 3}
    density_pct: {min: 79.69287870917324, mean: 79.7, std: 0.002024, worst: 79.7, n: 3}
    density_pct[0.3-1m]: {min: 80.0, mean: 80.0, std: 0.0, worst: 80.0, n: 3}
    density_pct[1-2m]: {min: 83.76004435962096, mean: 86.46, std: 0.8992, worst: 85.43, n: 3}
    density_pct[2-3m]: {min: 70.53750649138725, mean: 82.47, std: 3.978, worst: 79.37, n: 3}
    density_pct[3-4.5m]: {min: 59.022684371016624, mean: 59.41, std: 0.128, worst: 59.26, n: 3}
    depth_abs_bias_pct: {max: 0.06363156727863502, mean: 0.01861, std: 0.01501, worst: 0.03258, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.0402710541720972, mean: 0.03012, std: 0.003384, worst: 0.03389,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.0708962585638687, mean: 0.01971, std: 0.01706, worst: 0.035, n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.5071742803064336, mean: 0.1503, std: 0.119, worst: 0.2702, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 1.5231152943039297, mean: 0.5242, std: 0.333, worst: 0.801, n: 3}
    depth_absrel: {max: 0.02095494223850719, mean: 0.01454, std: 0.002138, worst: 0.01606, n: 3}
    depth_absrel[0.3-1m]: {max: 0.01511525313575369, mean: 0.008757, std: 0.00212, worst: 0.01022, n: 3}
    depth_absrel[1-2m]: {max: 0.006786338302686235, mean: 0.003933, std: 0.0009511, worst: 0.004912, n: 3}
    depth_absrel[2-3m]: {max: 0.05093239498240079, mean: 0.0256, std: 0.008444, worst: 0.03521, n: 3}
    depth_absrel[3-4.5m]: {max: 0.07785286815273593, mean: 0.0474, std: 0.01015, worst: 0.05802, n: 3}
    depth_delta1.25_pct: {min: 78.4152962080809, mean: 78.94, std: 0.1739, worst: 78.77, n: 3}
    depth_rmse_m: {max: 0.22401389099320768, mean: 0.1804, std: 0.01455, worst: 0.1959, n: 3}
    epe_px: {max: 0.4021029920426122, mean: 0.2516, std: 0.05016, worst: 0.2838, n: 3}
    epe_px[0.3-1m]: {max: 0.7561873702972572, mean: 0.441, std: 0.1051, worst: 0.515, n: 3}
    epe_px[1-2m]: {max: 0.1347102601523594, mean: 0.07852, std: 0.01873, worst: 0.09776, n: 3}
    epe_px[2-3m]: {max: 0.6156737239269832, mean: 0.3243, std: 0.09713, worst: 0.4325, n: 3}
    epe_px[3-4.5m]: {max: 0.731035804902159, mean: 0.4339, std: 0.09903, worst: 0.5368, n: 3}
    occ_iou: {min: 0.13439663518804323, mean: 0.2182, std: 0.02793, worst: 0.1977, n: 3}
    occ_precision: {min: 0.275455649382956, mean: 0.3728, std: 0.03246, worst: 0.3521, n: 3}
    occ_recall: {min: 0.798245859628634, mean: 0.8626, std: 0.02146, worst: 0.8378, n: 3}
  box-2m-v0/v2/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 3.605634918610404, mean: 3.606, std: 0.0, worst: 3.606, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 3.4744259576919205, mean: 3.427, std: 0.01565, worst: 3.446, n: 3}
  box-2m-v0/v2/stereo:
    bad0.5_pct: {max: 37.09356862809828, mean: 30.38, std: 2.237, worst: 31.87, n: 3}
    bad1_pct: {max: 32.078830593186154, mean: 26.56, std: 1.841, worst: 27.98, n: 3}
    bad2_pct: {max: 24.687237737845617, mean: 21.88, std: 0.9345, worst: 22.7, n: 3}
    bad2_pct[0.3-1m]: {max: 29.851413400442297, mean: 23.48, std: 2.123, worst: 25.53, n: 3}
    bad2_pct[1-2m]: {max: 16.6514304228083, mean: 14.32, std: 0.7784, worst: 14.82, n: 3}
    bad2_pct[2-3m]: {max: 23.65087630871936, mean: 14.13, std: 3.175, worst: 17.79, n: 3}
    bad2_pct[3-4.5m]: {max: 42.57260491866783, mean: 41.23, std: 0.4467, worst: 41.74, n: 3}
    bad3_pct: {max: 21.427395353726112, mean: 20.58, std: 0.2839, worst: 20.87, n: 3}
    confidence_auc: {min: 0.3519938345400348, mean: 0.4784, std: 0.04214, worst: 0.4349, n: 3}
    d1_pct: {max: 21.427395353726112, mean: 20.58, std: 0.2839, worst: 20.87, n: 3}
    density_pct: {min: 79.69215355527632, mean: 79.7, std: 0.001656, worst: 79.7, n: 3}
    density_pct[0.3-1m]: {min: 80.0, mean: 80.0, std: 0.0, worst: 80.0, n: 3}
    density_pct[1-2m]: {min: 83.34856957719171, mean: 85.68, std: 0.7784, worst: 85.18, n: 3}
    density_pct[2-3m]: {min: 76.84075511937819, mean: 86.06, std: 3.073, worst: 82.52, n: 3}
    density_pct[3-4.5m]: {min: 58.01770477306924, mean: 59.1, std: 0.3602, worst: 58.81, n: 3}
    depth_abs_bias_pct: {max: 0.045906707432853806, mean: 0.008252, std: 0.01255, worst: 0.02275, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.06988291953176815, mean: 0.03491, std: 0.01166, worst: 0.04348,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.023798638347298007, mean: 0.007754, std: 0.005348, worst: 0.01274,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.4272939278123575, mean: 0.08436, std: 0.1143, worst: 0.216, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 1.7321145285186148, mean: 0.4957, std: 0.4121, worst: 0.7656, n: 3}
    depth_absrel: {max: 0.021276712319493737, mean: 0.01399, std: 0.002429, worst: 0.01558, n: 3}
    depth_absrel[0.3-1m]: {max: 0.014899307185258627, mean: 0.007921, std: 0.002326, worst: 0.01006, n: 3}
    depth_absrel[1-2m]: {max: 0.005057495257058706, mean: 0.003816, std: 0.0004138, worst: 0.004284, n: 3}
    depth_absrel[2-3m]: {max: 0.04558238271007754, mean: 0.02167, std: 0.007972, worst: 0.02878, n: 3}
    depth_absrel[3-4.5m]: {max: 0.06524210686339874, mean: 0.04265, std: 0.007529, worst: 0.04734, n: 3}
    depth_delta1.25_pct: {min: 78.25313592228264, mean: 79.0, std: 0.2505, worst: 78.84, n: 3}
    depth_rmse_m: {max: 0.25383534386577095, mean: 0.1719, std: 0.0273, worst: 0.1922, n: 3}
    epe_px: {max: 0.39550625863879785, mean: 0.2362, std: 0.0531, worst: 0.2771, n: 3}
    epe_px[0.3-1m]: {max: 0.7489106517786056, mean: 0.3987, std: 0.1167, worst: 0.5069, n: 3}
    epe_px[1-2m]: {max: 0.10184188808060998, mean: 0.07656, std: 0.008426, worst: 0.08586, n: 3}
    epe_px[2-3m]: {max: 0.5505722042777648, mean: 0.284, std: 0.08887, worst: 0.3594, n: 3}
    epe_px[3-4.5m]: {max: 0.616571656497374, mean: 0.3867, std: 0.07661, worst: 0.4328, n: 3}
    occ_iou: {min: 0.1325943257197814, mean: 0.2599, std: 0.04245, worst: 0.2135, n: 3}
    occ_precision: {min: 0.23635148515720228, mean: 0.4315, std: 0.06505, worst: 0.36, n: 3}
    occ_recall: {min: 0.8226444941428006, mean: 0.8628, std: 0.01338, worst: 0.8485, n: 3}
  box-4m-v0/v0/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 5.564213562373094, mean: 5.564, std: 0.0, worst: 5.564, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 5.373678722978602, mean: 5.374, std: 0.0, worst: 5.374, n: 3}
  box-4m-v0/v0/stereo:
    bad0.5_pct: {max: 32.50576509774366, mean: 32.46, std: 0.01456, worst: 32.47, n: 3}
    bad1_pct: {max: 28.504384615195143, mean: 28.24, std: 0.08916, worst: 28.34, n: 3}
    bad2_pct: {max: 22.730050968746774, mean: 22.28, std: 0.1508, worst: 22.4, n: 3}
    bad2_pct[0.3-1m]: {max: 24.94145368052387, mean: 23.32, std: 0.5395, worst: 23.75, n: 3}
    bad2_pct[1-2m]: {max: 20.002313378294023, mean: 20.0, std: 0.0006467, worst: 20.0, n: 3}
    bad2_pct[2-3m]: {max: 20.93891089435212, mean: 20.59, std: 0.1149, worst: 20.67, n: 3}
    bad2_pct[3-4.5m]: {max: 22.495216238846275, mean: 22.02, std: 0.16, worst: 22.19, n: 3}
    bad3_pct: {max: 20.903094123022708, mean: 20.64, std: 0.08781, worst: 20.73, n: 3}
    confidence_auc: {min: 0.4005796501652457, mean: 0.4469, std: 0.01544, worst: 0.4292, n: 3}
    d1_pct: {max: 20.903094123022708, mean: 20.64, std: 0.08781, worst: 20.73, n: 3}
    density_pct: {min: 79.56094452466837, mean: 79.56, std: 0.0, worst: 79.56, n: 3}
    density_pct[0.3-1m]: {min: 80.0, mean: 80.0, std: 0.0, worst: 80.0, n: 3}
    density_pct[1-2m]: {min: 80.0, mean: 80.0, std: 0.0, worst: 80.0, n: 3}
    density_pct[2-3m]: {min: 80.0, mean: 80.0, std: 0.0, worst: 80.0, n: 3}
    density_pct[3-4.5m]: {min: 78.16629088939553, mean: 78.17, std: 0.0, worst: 78.17, n: 3}
    depth_abs_bias_pct: {max: 0.01654493643821343, mean: 0.01187, std: 0.001558, worst: 0.0135, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.04029882024374785, mean: 0.03268, std: 0.002541, worst: 0.03446,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.002052777087636683, mean: 0.001069, std: 0.000328, worst: 0.001414,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 2.936751321415512, mean: 1.314, std: 0.5411, worst: 1.935, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.5087640847375003, mean: 0.3589, std: 0.04995, worst: 0.4009, n: 3}
    depth_absrel: {max: 0.018612366096219378, mean: 0.01799, std: 0.0002079, worst: 0.0182, n: 3}
    depth_absrel[0.3-1m]: {max: 0.009387348492496207, mean: 0.008014, std: 0.0004576, worst: 0.008364,
      n: 3}
    depth_absrel[1-2m]: {max: 0.004642999127925212, mean: 0.00397, std: 0.0002242, worst: 0.004211, n: 3}
    depth_absrel[2-3m]: {max: 0.05698915193777985, mean: 0.04589, std: 0.003701, worst: 0.05014, n: 3}
    depth_absrel[3-4.5m]: {max: 0.03225000066831622, mean: 0.03189, std: 0.00012, worst: 0.032, n: 3}
    depth_delta1.25_pct: {min: 78.49390997357746, mean: 78.53, std: 0.01199, worst: 78.52, n: 3}
    depth_rmse_m: {max: 0.2111324767403825, mean: 0.2086, std: 0.0008389, worst: 0.2094, n: 3}
    epe_px: {max: 0.27958590823959617, mean: 0.2691, std: 0.003502, worst: 0.2727, n: 3}
    epe_px[0.3-1m]: {max: 0.47587364963732576, mean: 0.4043, std: 0.02387, worst: 0.4214, n: 3}
    epe_px[1-2m]: {max: 0.09509527301682803, mean: 0.0839, std: 0.003732, worst: 0.08804, n: 3}
    epe_px[2-3m]: {max: 0.6996183697856136, mean: 0.5585, std: 0.04703, worst: 0.612, n: 3}
    epe_px[3-4.5m]: {max: 0.29601339266935556, mean: 0.291, std: 0.001679, worst: 0.2929, n: 3}
    occ_iou: {min: 0.07075334641930295, mean: 0.1686, std: 0.03261, worst: 0.137, n: 3}
    occ_precision: {min: 0.17679832024562603, mean: 0.4812, std: 0.1015, worst: 0.3897, n: 3}
    occ_recall: {min: 0.8666666666666667, mean: 0.8667, std: 0.0, worst: 0.8667, n: 3}
  box-4m-v0/v1/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 5.740222943972527, mean: 5.55, std: 0.06327, worst: 5.606, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 5.479021524941387, mean: 5.349, std: 0.04326, worst: 5.375, n: 3}
  box-4m-v0/v1/stereo:
    bad0.5_pct: {max: 40.73657287274128, mean: 32.91, std: 2.608, worst: 34.56, n: 3}
    bad1_pct: {max: 34.671059775207056, mean: 28.49, std: 2.059, worst: 29.85, n: 3}
    bad2_pct: {max: 25.00549713447302, mean: 22.5, std: 0.8342, worst: 22.99, n: 3}
    bad2_pct[0.3-1m]: {max: 30.07888998719539, mean: 24.21, std: 1.958, worst: 25.8, n: 3}
    bad2_pct[1-2m]: {max: 20.012250508437717, mean: 20.0, std: 0.002963, worst: 20.01, n: 3}
    bad2_pct[2-3m]: {max: 22.02579305828099, mean: 20.58, std: 0.4822, worst: 21.01, n: 3}
    bad2_pct[3-4.5m]: {max: 23.04006260221281, mean: 21.83, std: 0.4049, worst: 22.22, n: 3}
    bad3_pct: {max: 21.54772252126421, mean: 20.77, std: 0.2577, worst: 20.94, n: 3}
    confidence_auc: {min: 0.333940230657828, mean: 0.4496, std: 0.03854, worst: 0.4068, n: 3}
    d1_pct: {max: 21.54772252126421, mean: 20.77, std: 0.2577, worst: 20.94, n: 3}
    density_pct: {min: 79.56094452466837, mean: 79.56, std: 0.0, worst: 79.56, n: 3}
    density_pct[0.3-1m]: {min: 80.0, mean: 80.0, std: 0.0, worst: 80.0, n: 3}
    density_pct[1-2m]: {min: 80.0, mean: 80.0, std: 0.0, worst: 80.0, n: 3}
    density_pct[2-3m]: {min: 80.0, mean: 80.0, std: 0.0, worst: 80.0, n: 3}
    density_pct[3-4.5m]: {min: 77.45510059546103, mean: 78.33, std: 0.2913, worst: 78.15, n: 3}
    depth_abs_bias_pct: {max: 0.03623943656790237, mean: 0.01262, std: 0.007875, worst: 0.0197, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.0402710541720972, mean: 0.03012, std: 0.003384, worst: 0.03389,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.029603102329631318, mean: 0.01146, std: 0.006049, worst: 0.01761,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 4.120862181055866, mean: 1.187, std: 0.9778, worst: 2.269, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.6022297723501748, mean: 0.3634, std: 0.07962, worst: 0.4401, n: 3}
    depth_absrel: {max: 0.026461641844200356, mean: 0.01814, std: 0.002774, worst: 0.02027, n: 3}
    depth_absrel[0.3-1m]: {max: 0.01511525313575369, mean: 0.008757, std: 0.00212, worst: 0.01022, n: 3}
    depth_absrel[1-2m]: {max: 0.009503411844290273, mean: 0.005097, std: 0.001469, worst: 0.006451, n: 3}
    depth_absrel[2-3m]: {max: 0.07861097689304584, mean: 0.04141, std: 0.0124, worst: 0.05282, n: 3}
    depth_absrel[3-4.5m]: {max: 0.04925347464396729, mean: 0.03168, std: 0.005859, worst: 0.03685, n: 3}
    depth_delta1.25_pct: {min: 77.96048568007973, mean: 78.56, std: 0.1982, worst: 78.34, n: 3}
    depth_rmse_m: {max: 0.2639667913092177, mean: 0.207, std: 0.01899, worst: 0.2257, n: 3}
    epe_px: {max: 0.45216427965708533, mean: 0.281, std: 0.05705, worst: 0.3157, n: 3}
    epe_px[0.3-1m]: {max: 0.7561873702972572, mean: 0.441, std: 0.1051, worst: 0.515, n: 3}
    epe_px[1-2m]: {max: 0.18881077221375403, mean: 0.105, std: 0.02792, worst: 0.1304, n: 3}
    epe_px[2-3m]: {max: 0.9565275485356701, mean: 0.5076, std: 0.1496, worst: 0.6418, n: 3}
    epe_px[3-4.5m]: {max: 0.4624182216936487, mean: 0.2884, std: 0.05802, worst: 0.3403, n: 3}
    occ_iou: {min: 0.07608592513237217, mean: 0.1748, std: 0.03289, worst: 0.1467, n: 3}
    occ_precision: {min: 0.25278137023624025, mean: 0.3943, std: 0.04719, worst: 0.3607, n: 3}
    occ_recall: {min: 0.8477107275427885, mean: 0.8837, std: 0.01201, worst: 0.875, n: 3}
  box-4m-v0/v2/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 5.605634918610407, mean: 5.606, std: 6.28e-16, worst: 5.606, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 5.438716781443896, mean: 5.395, std: 0.01465, worst: 5.412, n: 3}
  box-4m-v0/v2/stereo:
    bad0.5_pct: {max: 39.44404879871664, mean: 31.79, std: 2.552, worst: 33.74, n: 3}
    bad1_pct: {max: 33.66229696753736, mean: 27.59, std: 2.023, worst: 29.2, n: 3}
    bad2_pct: {max: 24.981873943034547, mean: 22.17, std: 0.9375, worst: 22.98, n: 3}
    bad2_pct[0.3-1m]: {max: 29.851413400442297, mean: 23.48, std: 2.123, worst: 25.53, n: 3}
    bad2_pct[1-2m]: {max: 20.011130436753128, mean: 20.0, std: 0.002963, worst: 20.01, n: 3}
    bad2_pct[2-3m]: {max: 21.480962736143656, mean: 20.42, std: 0.3548, worst: 20.73, n: 3}
    bad2_pct[3-4.5m]: {max: 22.948140726248276, mean: 21.53, std: 0.4735, worst: 22.07, n: 3}
    bad3_pct: {max: 21.53802746397794, mean: 20.7, std: 0.2778, worst: 21.0, n: 3}
    confidence_auc: {min: 0.3494466648230911, mean: 0.4473, std: 0.03261, worst: 0.4134, n: 3}
    d1_pct: {max: 21.53802746397794, mean: 20.7, std: 0.2778, worst: 21.0, n: 3}
    density_pct: {min: 79.56094452466837, mean: 79.56, std: 0.0, worst: 79.56, n: 3}
    density_pct[0.3-1m]: {min: 80.0, mean: 80.0, std: 0.0, worst: 80.0, n: 3}
    density_pct[1-2m]: {min: 80.0, mean: 80.0, std: 0.0, worst: 80.0, n: 3}
    density_pct[2-3m]: {min: 80.0, mean: 80.0, std: 0.0, worst: 80.0, n: 3}
    density_pct[3-4.5m]: {min: 77.43774233860772, mean: 78.64, std: 0.4024, worst: 78.19, n: 3}
    depth_abs_bias_pct: {max: 0.034873214850472, mean: 0.01314, std: 0.007245, worst: 0.02061, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.06988291953176815, mean: 0.03491, std: 0.01166, worst: 0.04348,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.013282424805340452, mean: 0.002531, std: 0.003584, worst: 0.006646,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 2.882165069391574, mean: 0.9953, std: 0.629, worst: 1.609, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.7166315579628122, mean: 0.305, std: 0.1372, worst: 0.3942, n: 3}
    depth_absrel: {max: 0.02499309455034683, mean: 0.01709, std: 0.002635, worst: 0.01886, n: 3}
    depth_absrel[0.3-1m]: {max: 0.014899307185258627, mean: 0.007921, std: 0.002326, worst: 0.01006, n: 3}
    depth_absrel[1-2m]: {max: 0.006625507114480806, mean: 0.004152, std: 0.0008244, worst: 0.004948, n: 3}
    depth_absrel[2-3m]: {max: 0.0757949555200721, mean: 0.03877, std: 0.01234, worst: 0.04838, n: 3}
    depth_absrel[3-4.5m]: {max: 0.03875591482516495, mean: 0.02933, std: 0.003143, worst: 0.03126, n: 3}
    depth_delta1.25_pct: {min: 77.94481650840203, mean: 78.64, std: 0.2317, worst: 78.48, n: 3}
    depth_rmse_m: {max: 0.25897735361956925, mean: 0.199, std: 0.02001, worst: 0.2127, n: 3}
    epe_px: {max: 0.4300691360519203, mean: 0.2582, std: 0.05729, worst: 0.3043, n: 3}
    epe_px[0.3-1m]: {max: 0.7489106517786056, mean: 0.3987, std: 0.1167, worst: 0.5069, n: 3}
    epe_px[1-2m]: {max: 0.1369180607208702, mean: 0.08781, std: 0.01637, worst: 0.1032, n: 3}
    epe_px[2-3m]: {max: 0.9294673956034629, mean: 0.4824, std: 0.149, worst: 0.6, n: 3}
    epe_px[3-4.5m]: {max: 0.35985604055652204, mean: 0.2622, std: 0.03256, worst: 0.2829, n: 3}
    occ_iou: {min: 0.1437778467253662, mean: 0.238, std: 0.03141, worst: 0.2072, n: 3}
    occ_precision: {min: 0.3116662093210656, mean: 0.4655, std: 0.05126, worst: 0.41, n: 3}
    occ_recall: {min: 0.864915368426539, mean: 0.8914, std: 0.008833, worst: 0.8824, n: 3}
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
  cluttered-room-v0/v0/episode-oracle:
    collision_moving_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_static_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    distance_to_goal_m: {max: 0.2459314208019866, mean: 0.2459, std: 0.0, worst: 0.2459, n: 3}
    failure_calibration_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_perception_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_planning_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    left_world_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    min_clearance_m: {min: 0.11749386356312173, mean: 0.1175, std: 1.7e-17, worst: 0.1175, n: 3}
    path_length_m: {max: 5.397501589986603, mean: 5.398, std: 1.088e-15, worst: 5.398, n: 3}
    recoveries: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    reward_total: {min: 13.644068579198008, mean: 13.64, std: 2.176e-15, worst: 13.64, n: 3}
    safety_stops: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    spl: {min: 0.9669886176042278, mean: 0.967, std: 1.36e-16, worst: 0.967, n: 3}
    stopped_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    success_rate: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    time_to_goal_s: {max: 11.099999999999222, mean: 11.1, std: 0.0, worst: 11.1, n: 3}
    timeout_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
  cluttered-room-v0/v0/episode-stereo:
    bad2_pct_mean: {max: 22.59129677997706, mean: 19.73, std: 0.9541, worst: 20.82, n: 3}
    collision_moving_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_static_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    density_pct_mean: {min: 78.06752428974814, mean: 80.46, std: 0.7968, worst: 79.56, n: 3}
    distance_to_goal_m: {max: 0.276366781031771, mean: 0.2359, std: 0.01349, worst: 0.2495, n: 3}
    epe_px_mean: {max: 0.1636979203946267, mean: 0.07757, std: 0.02871, worst: 0.1106, n: 3}
    failure_calibration_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_perception_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_planning_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    left_world_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    min_clearance_m: {min: 0.03706082617005586, mean: 0.1169, std: 0.02661, worst: 0.08618, n: 3}
    occ_iou_mean: {min: 0.38876081116218625, mean: 0.4499, std: 0.02038, worst: 0.4349, n: 3}
    occ_precision_final: {min: 0.9560385148252835, mean: 0.989, std: 0.01098, worst: 0.9764, n: 3}
    occ_precision_mean: {min: 0.8591295175381343, mean: 0.9571, std: 0.03265, worst: 0.9194, n: 3}
    occ_recall_final: {min: 0.7525415439772704, mean: 0.9601, std: 0.06917, worst: 0.8802, n: 3}
    occ_recall_mean: {min: 0.7313479658662971, mean: 0.8736, std: 0.04742, worst: 0.8273, n: 3}
    path_length_m: {max: 7.646445237909992, mean: 6.435, std: 0.404, worst: 6.704, n: 3}
    recoveries: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    reward_total: {min: 12.377071937978606, mean: 12.87, std: 0.1646, worst: 12.73, n: 3}
    safety_stops: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    spl: {min: 0.6546123311120778, mean: 0.8134, std: 0.05291, worst: 0.7785, n: 3}
    spl_vs_oracle: {min: 0.6769597068618232, mean: 0.8411, std: 0.05472, worst: 0.8051, n: 3}
    stopped_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    success_rate: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    time_to_goal_s: {max: 24.269061962116417, mean: 18.93, std: 1.779, worst: 20.5, n: 3}
    timeout_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
  cluttered-room-v0/v0/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 5.405634918610406, mean: 5.406, std: 0.0, worst: 5.406, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 5.174097117868951, mean: 5.174, std: 0.0, worst: 5.174, n: 3}
  cluttered-room-v0/v0/stereo:
    bad0.5_pct: {max: 30.055595166340204, mean: 29.03, std: 0.3416, worst: 29.32, n: 3}
    bad1_pct: {max: 26.776210507900217, mean: 25.69, std: 0.3629, worst: 26.03, n: 3}
    bad2_pct: {max: 22.308840765230755, mean: 21.68, std: 0.2095, worst: 21.89, n: 3}
    bad2_pct[0.3-1m]: {max: 24.94145368052387, mean: 23.32, std: 0.5395, worst: 23.75, n: 3}
    bad2_pct[1-2m]: {max: 26.087176521613415, mean: 26.09, std: 0.0, worst: 26.09, n: 3}
    bad2_pct[2-3m]: {max: 3.4885752217946764, mean: 3.014, std: 0.158, worst: 3.186, n: 3}
    bad2_pct[3-4.5m]: {max: 37.283988370958745, mean: 34.0, std: 1.096, worst: 35.21, n: 3}
    bad3_pct: {max: 20.76287164801509, mean: 20.56, std: 0.06773, worst: 20.61, n: 3}
    confidence_auc: {min: 0.6659678551269417, mean: 0.6731, std: 0.00238, worst: 0.6707, n: 3}
    d1_pct: {max: 20.76287164801509, mean: 20.56, std: 0.06773, worst: 20.61, n: 3}
    density_pct: {min: 80.01219021533502, mean: 80.01, std: 0.0, worst: 80.01, n: 3}
    density_pct[0.3-1m]: {min: 80.0, mean: 80.0, std: 0.0, worst: 80.0, n: 3}
    density_pct[1-2m]: {min: 73.91282347838658, mean: 73.91, std: 0.0, worst: 73.91, n: 3}
    density_pct[2-3m]: {min: 97.20413857242498, mean: 97.2, std: 1.74e-14, worst: 97.2, n: 3}
    density_pct[3-4.5m]: {min: 74.83993619299434, mean: 74.84, std: 0.0, worst: 74.84, n: 3}
    depth_abs_bias_pct: {max: 0.0042432266908911855, mean: 0.003462, std: 0.0002604, worst: 0.003658,
      n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.04029882024374785, mean: 0.03268, std: 0.002541, worst: 0.03446,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.00807256452105868, mean: 0.005095, std: 0.0009926, worst: 0.006119,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.050839549311836096, mean: 0.03807, std: 0.004258, worst: 0.04245,
      n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 1.173735330723842, mean: 0.665, std: 0.1696, worst: 0.8604, n: 3}
    depth_absrel: {max: 0.014847419298660427, mean: 0.01338, std: 0.0004889, worst: 0.01394, n: 3}
    depth_absrel[0.3-1m]: {max: 0.009387348492496207, mean: 0.008014, std: 0.0004576, worst: 0.008364,
      n: 3}
    depth_absrel[1-2m]: {max: 0.002948806470988232, mean: 0.002809, std: 4.645e-05, worst: 0.002857, n: 3}
    depth_absrel[2-3m]: {max: 0.015133145561083035, mean: 0.01237, std: 0.0009208, worst: 0.01342, n: 3}
    depth_absrel[3-4.5m]: {max: 0.10595916973426059, mean: 0.08549, std: 0.006822, worst: 0.09161, n: 3}
    depth_delta1.25_pct: {min: 78.96142860208828, mean: 79.17, std: 0.06993, worst: 79.09, n: 3}
    depth_rmse_m: {max: 0.20964990575578776, mean: 0.1922, std: 0.005801, worst: 0.197, n: 3}
    epe_px: {max: 0.2826590171716548, mean: 0.2539, std: 0.0096, worst: 0.2649, n: 3}
    epe_px[0.3-1m]: {max: 0.47587364963732576, mean: 0.4043, std: 0.02387, worst: 0.4214, n: 3}
    epe_px[1-2m]: {max: 0.06612795789592743, mean: 0.06317, std: 0.0009854, worst: 0.06431, n: 3}
    epe_px[2-3m]: {max: 0.19220685867287401, mean: 0.1597, std: 0.01082, worst: 0.1721, n: 3}
    epe_px[3-4.5m]: {max: 1.788495465851886, mean: 1.302, std: 0.1623, worst: 1.4, n: 3}
    occ_iou: {min: 0.19955796344594262, mean: 0.316, std: 0.03881, worst: 0.2723, n: 3}
    occ_precision: {min: 0.3457132656282281, mean: 0.6242, std: 0.09283, worst: 0.5174, n: 3}
    occ_recall: {min: 0.7670890006062228, mean: 0.8078, std: 0.01358, worst: 0.8, n: 3}
  cluttered-room-v0/v0/stereo@camera_yaw=0:
    bad0.5_pct: {max: 30.34183785988284, mean: 28.92, std: 0.4752, worst: 29.32, n: 3}
    bad1_pct: {max: 27.066860553957554, mean: 25.64, std: 0.4747, worst: 26.08, n: 3}
    bad2_pct: {max: 22.217213426814077, mean: 21.64, std: 0.1915, worst: 21.85, n: 3}
    bad2_pct[0.3-1m]: {max: 24.613629746577036, mean: 23.29, std: 0.4399, worst: 23.7, n: 3}
    bad2_pct[1-2m]: {max: 25.61754404765966, mean: 25.62, std: 4.351e-15, worst: 25.62, n: 3}
    bad2_pct[2-3m]: {max: 3.8285714243335436, mean: 3.33, std: 0.1662, worst: 3.502, n: 3}
    bad2_pct[3-4.5m]: {max: 37.28559829301188, mean: 34.23, std: 1.02, worst: 35.39, n: 3}
    bad3_pct: {max: 20.74861659849148, mean: 20.52, std: 0.07593, worst: 20.58, n: 3}
    confidence_auc: {min: 0.6278133305175835, mean: 0.6597, std: 0.01063, worst: 0.6505, n: 3}
    d1_pct: {max: 20.74861659849148, mean: 20.52, std: 0.07593, worst: 20.58, n: 3}
    density_pct: {min: 80.03228466500285, mean: 80.03, std: 0.0, worst: 80.03, n: 3}
    density_pct[0.3-1m]: {min: 80.0, mean: 80.0, std: 0.0, worst: 80.0, n: 3}
    density_pct[1-2m]: {min: 74.38245595234037, mean: 74.38, std: 0.0, worst: 74.38, n: 3}
    density_pct[2-3m]: {min: 96.8550530624915, mean: 96.86, std: 0.0, worst: 96.86, n: 3}
    density_pct[3-4.5m]: {min: 74.44434759871001, mean: 74.44, std: 0.0, worst: 74.44, n: 3}
    depth_abs_bias_pct: {max: 0.005383970953955319, mean: 0.002845, std: 0.0008462, worst: 0.003456, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.03743354802053345, mean: 0.03372, std: 0.001239, worst: 0.03497,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.008194040447420652, mean: 0.005397, std: 0.0009324, worst: 0.006448,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.17365193164526863, mean: 0.151, std: 0.007565, worst: 0.1597, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 1.556740121397313, mean: 0.7717, std: 0.2617, worst: 1.069, n: 3}
    depth_absrel: {max: 0.0148679915556, mean: 0.01327, std: 0.0005322, worst: 0.01388, n: 3}
    depth_absrel[0.3-1m]: {max: 0.009522568960369952, mean: 0.007976, std: 0.0005155, worst: 0.008393,
      n: 3}
    depth_absrel[1-2m]: {max: 0.002842702374929919, mean: 0.002741, std: 3.385e-05, worst: 0.002779, n: 3}
    depth_absrel[2-3m]: {max: 0.01517739570232527, mean: 0.01227, std: 0.00097, worst: 0.01339, n: 3}
    depth_absrel[3-4.5m]: {max: 0.10282758371052363, mean: 0.08358, std: 0.006416, worst: 0.09016, n: 3}
    depth_delta1.25_pct: {min: 78.99916169508295, mean: 79.19, std: 0.06498, worst: 79.12, n: 3}
    depth_rmse_m: {max: 0.20390210746951454, mean: 0.1914, std: 0.004178, worst: 0.1958, n: 3}
    epe_px: {max: 0.2805777602306389, mean: 0.2497, std: 0.0103, worst: 0.2615, n: 3}
    epe_px[0.3-1m]: {max: 0.4829051743196674, mean: 0.4018, std: 0.02705, worst: 0.4229, n: 3}
    epe_px[1-2m]: {max: 0.06407749900789997, mean: 0.06138, std: 0.000899, worst: 0.06225, n: 3}
    epe_px[2-3m]: {max: 0.1918613220317833, mean: 0.1585, std: 0.01112, worst: 0.1713, n: 3}
    epe_px[3-4.5m]: {max: 1.6369815073727298, mean: 1.243, std: 0.1315, worst: 1.333, n: 3}
    occ_iou: {min: 0.21097975668729663, mean: 0.2924, std: 0.02714, worst: 0.2667, n: 3}
    occ_precision: {min: 0.41059508825477864, mean: 0.5745, std: 0.05465, worst: 0.5122, n: 3}
    occ_recall: {min: 0.7446246696059441, mean: 0.8072, std: 0.02087, worst: 0.7952, n: 3}
  cluttered-room-v0/v0/stereo@camera_yaw=0.002:
    bad0.5_pct: {max: 97.38257630711945, mean: 97.3, std: 0.02791, worst: 97.33, n: 3}
    bad1_pct: {max: 91.5106895725451, mean: 90.09, std: 0.4751, worst: 90.63, n: 3}
    bad2_pct: {max: 23.83222497326825, mean: 22.9, std: 0.3096, worst: 23.12, n: 3}
    bad2_pct[0.3-1m]: {max: 28.087496162402676, mean: 25.43, std: 0.8861, worst: 25.95, n: 3}
    bad2_pct[1-2m]: {max: 25.736720039841174, mean: 25.7, std: 0.01298, worst: 25.71, n: 3}
    bad2_pct[2-3m]: {max: 3.459695492043494, mean: 3.194, std: 0.08851, worst: 3.275, n: 3}
    bad2_pct[3-4.5m]: {max: 46.62283870320213, mean: 39.21, std: 2.47, worst: 42.05, n: 3}
    bad3_pct: {max: 20.889311202446073, mean: 20.68, std: 0.06971, worst: 20.76, n: 3}
    confidence_auc: {min: 0.7368963958391052, mean: 0.747, std: 0.003383, worst: 0.7431, n: 3}
    d1_pct: {max: 20.889311202446073, mean: 20.68, std: 0.06971, worst: 20.76, n: 3}
    density_pct: {min: 80.16037787664085, mean: 80.16, std: 0.0, worst: 80.16, n: 3}
    density_pct[0.3-1m]: {min: 80.12519561815337, mean: 80.13, std: 0.0, worst: 80.13, n: 3}
    density_pct[1-2m]: {min: 74.43285400926152, mean: 74.43, std: 0.0, worst: 74.43, n: 3}
    density_pct[2-3m]: {min: 96.99180647678502, mean: 96.99, std: 0.0, worst: 96.99, n: 3}
    density_pct[3-4.5m]: {min: 76.66651882733845, mean: 76.67, std: 0.0, worst: 76.67, n: 3}
    depth_abs_bias_pct: {max: 4.70669226279006, mean: 4.684, std: 0.007581, worst: 4.693, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 2.705017644805147, mean: 2.683, std: 0.007496, worst: 2.689, n: 3}
    depth_abs_bias_pct[1-2m]: {max: 4.625821767192822, mean: 4.599, std: 0.009093, worst: 4.606, n: 3}
    depth_abs_bias_pct[2-3m]: {max: 7.325127213343969, mean: 7.314, std: 0.003866, worst: 7.318, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 14.64224235786781, mean: 12.89, std: 0.5833, worst: 13.56, n: 3}
    depth_absrel: {max: 0.06787472316664368, mean: 0.06686, std: 0.0003366, worst: 0.06725, n: 3}
    depth_absrel[0.3-1m]: {max: 0.027540413348718294, mean: 0.02635, std: 0.0003975, worst: 0.02669, n: 3}
    depth_absrel[1-2m]: {max: 0.048487823246633865, mean: 0.04827, std: 7.284e-05, worst: 0.04834, n: 3}
    depth_absrel[2-3m]: {max: 0.07157896830162189, mean: 0.07052, std: 0.0003528, worst: 0.07092, n: 3}
    depth_absrel[3-4.5m]: {max: 0.19731516274229016, mean: 0.1745, std: 0.007591, worst: 0.1824, n: 3}
    depth_delta1.25_pct: {min: 77.85498224178511, mean: 78.09, std: 0.07806, worst: 78.01, n: 3}
    depth_rmse_m: {max: 0.41148652903477945, mean: 0.409, std: 0.0008338, worst: 0.4097, n: 3}
    epe_px: {max: 1.2785401705676613, mean: 1.251, std: 0.009336, worst: 1.261, n: 3}
    epe_px[0.3-1m]: {max: 1.2492605763978397, mean: 1.187, std: 0.02083, worst: 1.206, n: 3}
    epe_px[1-2m]: {max: 1.2139966357047975, mean: 1.208, std: 0.001977, worst: 1.21, n: 3}
    epe_px[2-3m]: {max: 1.0579183520620061, mean: 1.042, std: 0.005421, worst: 1.048, n: 3}
    epe_px[3-4.5m]: {max: 2.717022755222811, mean: 2.249, std: 0.1561, worst: 2.371, n: 3}
    occ_iou: {min: -0.004065180234351536, mean: 0.01304, std: 0.005703, worst: 0.009317, n: 3}
    occ_precision: {min: 0.09747804224167805, mean: 0.1539, std: 0.01881, worst: 0.1322, n: 3}
    occ_recall: {min: 0.37490159314934846, mean: 0.4659, std: 0.03032, worst: 0.4337, n: 3}
  cluttered-room-v0/v0/stereo@camera_yaw=0.005:
    bad0.5_pct: {max: 99.981719922124, mean: 99.68, std: 0.09908, worst: 99.8, n: 3}
    bad1_pct: {max: 99.58066475075633, mean: 99.17, std: 0.1368, worst: 99.31, n: 3}
    bad2_pct: {max: 97.44392983627759, mean: 96.86, std: 0.1932, worst: 97.08, n: 3}
    bad2_pct[0.3-1m]: {max: 92.0836732220638, mean: 90.31, std: 0.5914, worst: 90.99, n: 3}
    bad2_pct[1-2m]: {max: 99.86571061628908, mean: 99.82, std: 0.01579, worst: 99.84, n: 3}
    bad2_pct[2-3m]: {max: 98.30894946547764, mean: 97.59, std: 0.2386, worst: 97.75, n: 3}
    bad2_pct[3-4.5m]: {max: 100.30086171014293, mean: 99.61, std: 0.2306, worst: 99.8, n: 3}
    bad3_pct: {max: 53.88446028822101, mean: 52.92, std: 0.3211, worst: 53.28, n: 3}
    confidence_auc: {min: 0.26778269329073967, mean: 0.3171, std: 0.01644, worst: 0.3067, n: 3}
    d1_pct: {max: 53.88446028822101, mean: 52.92, std: 0.3211, worst: 53.28, n: 3}
    density_pct: {min: 80.54400925372015, mean: 80.54, std: 0.0, worst: 80.54, n: 3}
    density_pct[0.3-1m]: {min: 80.50314465408805, mean: 80.5, std: 0.0, worst: 80.5, n: 3}
    density_pct[1-2m]: {min: 74.51973729556218, mean: 74.52, std: 0.0, worst: 74.52, n: 3}
    density_pct[2-3m]: {min: 97.2134779060277, mean: 97.21, std: 1.74e-14, worst: 97.21, n: 3}
    density_pct[3-4.5m]: {min: 79.17563544767575, mean: 79.18, std: 0.0, worst: 79.18, n: 3}
    depth_abs_bias_pct: {max: 10.672493222425922, mean: 10.66, std: 0.005215, worst: 10.66, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 6.288235107834574, mean: 6.138, std: 0.05017, worst: 6.176, n: 3}
    depth_abs_bias_pct[1-2m]: {max: 10.575464626923305, mean: 10.56, std: 0.005227, worst: 10.57, n: 3}
    depth_abs_bias_pct[2-3m]: {max: 16.815473080456623, mean: 16.78, std: 0.01094, worst: 16.79, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 27.91252943521013, mean: 26.83, std: 0.362, worst: 27.23, n: 3}
    depth_absrel: {max: 0.1430246844845475, mean: 0.1414, std: 0.0005499, worst: 0.142, n: 3}
    depth_absrel[0.3-1m]: {max: 0.05906847176734902, mean: 0.05857, std: 0.0001658, worst: 0.05876, n: 3}
    depth_absrel[1-2m]: {max: 0.11213138964853679, mean: 0.1118, std: 0.0001025, worst: 0.1119, n: 3}
    depth_absrel[2-3m]: {max: 0.17030650843992545, mean: 0.1695, std: 0.0002767, worst: 0.1698, n: 3}
    depth_absrel[3-4.5m]: {max: 0.32232163910698763, mean: 0.3064, std: 0.005305, worst: 0.3115, n: 3}
    depth_delta1.25_pct: {min: 66.8685337403031, mean: 66.94, std: 0.02462, worst: 66.92, n: 3}
    depth_rmse_m: {max: 0.7684095361173238, mean: 0.7456, std: 0.007618, worst: 0.7543, n: 3}
    epe_px: {max: 3.0322575801811666, mean: 2.984, std: 0.01622, worst: 3.001, n: 3}
    epe_px[0.3-1m]: {max: 2.7585198166730565, mean: 2.73, std: 0.009504, worst: 2.74, n: 3}
    epe_px[1-2m]: {max: 3.002885684111585, mean: 2.992, std: 0.003519, worst: 2.996, n: 3}
    epe_px[2-3m]: {max: 2.8139487036341744, mean: 2.798, std: 0.005284, worst: 2.804, n: 3}
    epe_px[3-4.5m]: {max: 4.648071251243306, mean: 4.182, std: 0.1553, worst: 4.297, n: 3}
    occ_iou: {min: -0.0027208645799105136, mean: 0.00931, std: 0.00401, worst: 0.006838, n: 3}
    occ_precision: {min: 0.06461176077554084, mean: 0.07894, std: 0.004777, worst: 0.07525, n: 3}
    occ_recall: {min: 0.13295454694549586, mean: 0.2421, std: 0.03637, worst: 0.2024, n: 3}
  cluttered-room-v0/v0/stereo@camera_yaw=0.01:
    bad0.5_pct: {max: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    bad1_pct: {max: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    bad2_pct: {max: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    bad2_pct[0.3-1m]: {max: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    bad2_pct[1-2m]: {max: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    bad2_pct[2-3m]: {max: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    bad2_pct[3-4.5m]: {max: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    bad3_pct: {max: 100.07554169854069, mean: 99.91, std: 0.05433, worst: 99.97, n: 3}
    d1_pct: {max: 100.07554169854069, mean: 99.91, std: 0.05433, worst: 99.97, n: 3}
    density_pct: {min: 80.93014956001919, mean: 80.93, std: 0.0, worst: 80.93, n: 3}
    density_pct[0.3-1m]: {min: 80.88467614533965, mean: 80.88, std: 0.0, worst: 80.88, n: 3}
    density_pct[1-2m]: {min: 74.72724143865084, mean: 74.73, std: 0.0, worst: 74.73, n: 3}
    density_pct[2-3m]: {min: 97.51174354841879, mean: 97.51, std: 0.0, worst: 97.51, n: 3}
    density_pct[3-4.5m]: {min: 82.92635564833245, mean: 82.93, std: 0.0, worst: 82.93, n: 3}
    depth_abs_bias_pct: {max: 19.680225169749665, mean: 19.58, std: 0.035, worst: 19.6, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 11.64650876543856, mean: 11.47, std: 0.05841, worst: 11.51, n: 3}
    depth_abs_bias_pct[1-2m]: {max: 19.3328074136099, mean: 19.26, std: 0.02547, worst: 19.28, n: 3}
    depth_abs_bias_pct[2-3m]: {max: 28.737521614249864, mean: 28.72, std: 0.007444, worst: 28.72, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 42.677489755111445, mean: 41.78, std: 0.2981, worst: 42.12, n: 3}
    depth_absrel: {max: 0.2373510456783286, mean: 0.2358, std: 0.0005096, worst: 0.2364, n: 3}
    depth_absrel[0.3-1m]: {max: 0.11269023954714615, mean: 0.1118, std: 0.000282, worst: 0.1122, n: 3}
    depth_absrel[1-2m]: {max: 0.20191968309931663, mean: 0.2014, std: 0.0001727, worst: 0.2015, n: 3}
    depth_absrel[2-3m]: {max: 0.29032495230767946, mean: 0.2898, std: 0.0001622, worst: 0.29, n: 3}
    depth_absrel[3-4.5m]: {max: 0.4589593917512798, mean: 0.4475, std: 0.003807, worst: 0.4508, n: 3}
    depth_delta1.25_pct: {min: 40.91861308128834, mean: 41.12, std: 0.06784, worst: 41.07, n: 3}
    depth_rmse_m: {max: 1.1104300086303134, mean: 1.094, std: 0.005404, worst: 1.1, n: 3}
    epe_px: {max: 5.981515474781454, mean: 5.916, std: 0.02193, worst: 5.94, n: 3}
    epe_px[0.3-1m]: {max: 5.590660137980249, mean: 5.538, std: 0.01753, worst: 5.558, n: 3}
    epe_px[1-2m]: {max: 6.024187752653066, mean: 6.004, std: 0.00683, worst: 6.009, n: 3}
    epe_px[2-3m]: {max: 5.60284863216663, mean: 5.589, std: 0.004612, worst: 5.594, n: 3}
    epe_px[3-4.5m]: {max: 7.767466979211122, mean: 7.285, std: 0.1609, worst: 7.396, n: 3}
    occ_iou: {min: 0.007408355358950326, mean: 0.01057, std: 0.001055, worst: 0.009852, n: 3}
    occ_precision: {min: 0.06212222838081797, mean: 0.07752, std: 0.005132, worst: 0.0717, n: 3}
    occ_recall: {min: 0.2117647058823529, mean: 0.2471, std: 0.01176, worst: 0.2353, n: 3}
  cluttered-room-v0/v1/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 5.281370849898478, mean: 5.281, std: 6.28e-16, worst: 5.281, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 5.107484662254864, mean: 5.057, std: 0.01683, worst: 5.07, n: 3}
  cluttered-room-v0/v1/stereo:
    bad0.5_pct: {max: 29.74923690564413, mean: 29.29, std: 0.1537, worst: 29.45, n: 3}
    bad1_pct: {max: 26.340961379078486, mean: 25.67, std: 0.2226, worst: 25.91, n: 3}
    bad2_pct: {max: 22.674586867076634, mean: 21.8, std: 0.2901, worst: 22.14, n: 3}
    bad2_pct[0.3-1m]: {max: 25.283665528161393, mean: 23.26, std: 0.674, worst: 24.04, n: 3}
    bad2_pct[1-2m]: {max: 36.61988018620053, mean: 34.36, std: 0.7541, worst: 35.07, n: 3}
    bad2_pct[2-3m]: {max: 7.494652993526722, mean: 1.374, std: 2.04, worst: 3.72, n: 3}
    bad2_pct[3-4.5m]: {max: 17.964154363158194, mean: 10.03, std: 2.644, worst: 13.08, n: 3}
    bad3_pct: {max: 21.071267180898857, mean: 20.6, std: 0.1584, worst: 20.78, n: 3}
    confidence_auc: {min: 0.5605838868616252, mean: 0.6418, std: 0.02706, worst: 0.6114, n: 3}
    d1_pct: {max: 21.071267180898857, mean: 20.6, std: 0.1584, worst: 20.78, n: 3}
    density_pct: {min: 79.40327447861621, mean: 79.92, std: 0.1726, worst: 79.73, n: 3}
    density_pct[0.3-1m]: {min: 80.0, mean: 80.0, std: 0.0, worst: 80.0, n: 3}
    density_pct[1-2m]: {min: 63.380119813799475, mean: 65.64, std: 0.7541, worst: 64.93, n: 3}
    density_pct[2-3m]: {min: 92.37330759933357, mean: 98.77, std: 2.132, worst: 96.31, n: 3}
    density_pct[3-4.5m]: {min: 98.26301668485023, mean: 99.38, std: 0.3731, worst: 98.96, n: 3}
    depth_abs_bias_pct: {max: 0.01769107336626592, mean: 0.01059, std: 0.002367, worst: 0.01279, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.03827125845143516, mean: 0.03001, std: 0.002755, worst: 0.03192,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.012164751457975593, mean: 0.00451, std: 0.002551, worst: 0.007403,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.1500048586619594, mean: 0.0436, std: 0.03547, worst: 0.08256, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.9238671171048072, mean: 0.5333, std: 0.1302, worst: 0.6552, n: 3}
    depth_absrel: {max: 0.015322382534265641, mean: 0.01376, std: 0.0005214, worst: 0.01432, n: 3}
    depth_absrel[0.3-1m]: {max: 0.009424369304652236, mean: 0.007809, std: 0.0005383, worst: 0.008408,
      n: 3}
    depth_absrel[1-2m]: {max: 0.003970862751400486, mean: 0.003531, std: 0.0001466, worst: 0.003696, n: 3}
    depth_absrel[2-3m]: {max: 0.014572515615574336, mean: 0.01162, std: 0.0009827, worst: 0.01248, n: 3}
    depth_absrel[3-4.5m]: {max: 0.0920137793155563, mean: 0.06194, std: 0.01003, worst: 0.07226, n: 3}
    depth_delta1.25_pct: {min: 78.89499588894374, mean: 79.1, std: 0.06828, worst: 79.03, n: 3}
    depth_rmse_m: {max: 0.22820579246259168, mean: 0.1907, std: 0.01252, worst: 0.2012, n: 3}
    epe_px: {max: 0.261292684597481, mean: 0.2435, std: 0.005942, worst: 0.2498, n: 3}
    epe_px[0.3-1m]: {max: 0.4767449234262618, mean: 0.3943, std: 0.02748, worst: 0.4252, n: 3}
    epe_px[1-2m]: {max: 0.08335122851015159, mean: 0.07486, std: 0.002829, worst: 0.0773, n: 3}
    epe_px[2-3m]: {max: 0.19240649735734405, mean: 0.1515, std: 0.01362, worst: 0.1604, n: 3}
    epe_px[3-4.5m]: {max: 1.3623393267281445, mean: 0.7769, std: 0.1951, worst: 0.9758, n: 3}
    occ_iou: {min: 0.2057009968130594, mean: 0.2718, std: 0.02202, worst: 0.2489, n: 3}
    occ_precision: {min: 0.31282990664464244, mean: 0.5113, std: 0.06616, worst: 0.465, n: 3}
    occ_recall: {min: 0.6269587814154508, mean: 0.8147, std: 0.06258, worst: 0.7468, n: 3}
  cluttered-room-v0/v2/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 5.538023886700076, mean: 5.323, std: 0.07174, worst: 5.406, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 5.523909169000638, mean: 5.137, std: 0.1291, worst: 5.286, n: 3}
  cluttered-room-v0/v2/stereo:
    bad0.5_pct: {max: 30.903402157519405, mean: 28.76, std: 0.7147, worst: 29.57, n: 3}
    bad1_pct: {max: 27.45459174506699, mean: 25.11, std: 0.7813, worst: 26.01, n: 3}
    bad2_pct: {max: 23.44186558807316, mean: 21.48, std: 0.6544, worst: 22.23, n: 3}
    bad2_pct[0.3-1m]: {max: 26.27865433447496, mean: 23.15, std: 1.043, worst: 24.29, n: 3}
    bad2_pct[1-2m]: {max: 33.80364319367938, mean: 31.12, std: 0.8941, worst: 31.96, n: 3}
    bad2_pct[2-3m]: {max: 2.6655741477017916, mean: 0.7936, std: 0.624, worst: 1.256, n: 3}
    bad2_pct[3-4.5m]: {max: 77.91529398137901, mean: 13.39, std: 21.51, worst: 38.22, n: 3}
    bad3_pct: {max: 21.95310942538957, mean: 20.38, std: 0.5244, worst: 20.94, n: 3}
    confidence_auc: {min: 0.5522474690720998, mean: 0.6628, std: 0.03686, worst: 0.6232, n: 3}
    d1_pct: {max: 21.95310942538957, mean: 20.38, std: 0.5244, worst: 20.94, n: 3}
    density_pct: {min: 79.40623616977395, mean: 80.1, std: 0.2326, worst: 79.84, n: 3}
    density_pct[0.3-1m]: {min: 80.0, mean: 80.0, std: 0.0, worst: 80.0, n: 3}
    density_pct[1-2m]: {min: 66.19616766998676, mean: 68.88, std: 0.8942, worst: 68.04, n: 3}
    density_pct[2-3m]: {min: 97.89280875955009, mean: 99.66, std: 0.589, worst: 98.98, n: 3}
    density_pct[3-4.5m]: {min: 49.595464744999134, mean: 91.6, std: 14.0, worst: 75.43, n: 3}
    depth_abs_bias_pct: {max: 0.025493033130979045, mean: 0.008747, std: 0.005582, worst: 0.01395, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.05450201679002921, mean: 0.03354, std: 0.006988, worst: 0.0396,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.020523639286967696, mean: 0.005223, std: 0.0051, worst: 0.01055,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.1110872140333442, mean: 0.03756, std: 0.02451, worst: 0.05742, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 2.939334198201974, mean: 0.6261, std: 0.7711, worst: 1.515, n: 3}
    depth_absrel: {max: 0.01565878376346508, mean: 0.01292, std: 0.0009139, worst: 0.01351, n: 3}
    depth_absrel[0.3-1m]: {max: 0.010467720926469623, mean: 0.007571, std: 0.0009657, worst: 0.008591,
      n: 3}
    depth_absrel[1-2m]: {max: 0.0035900828450444082, mean: 0.003217, std: 0.0001244, worst: 0.003321,
      n: 3}
    depth_absrel[2-3m]: {max: 0.01792246442682849, mean: 0.01199, std: 0.001977, worst: 0.01419, n: 3}
    depth_absrel[3-4.5m]: {max: 0.1587511440718661, mean: 0.05021, std: 0.03618, worst: 0.09196, n: 3}
    depth_delta1.25_pct: {min: 78.23714500362422, mean: 79.36, std: 0.3742, worst: 78.97, n: 3}
    depth_rmse_m: {max: 0.3709854577532119, mean: 0.2034, std: 0.05586, worst: 0.2633, n: 3}
    epe_px: {max: 0.28637777884395, mean: 0.2275, std: 0.01963, worst: 0.2488, n: 3}
    epe_px[0.3-1m]: {max: 0.5306859138443629, mean: 0.3816, std: 0.04971, worst: 0.4346, n: 3}
    epe_px[1-2m]: {max: 0.08534782326272153, mean: 0.07209, std: 0.00442, worst: 0.07532, n: 3}
    epe_px[2-3m]: {max: 0.21886574234476286, mean: 0.1545, std: 0.02147, worst: 0.1781, n: 3}
    epe_px[3-4.5m]: {max: 1.913166391925794, mean: 0.5349, std: 0.4594, worst: 1.065, n: 3}
    occ_iou: {min: 0.2802576045502442, mean: 0.3438, std: 0.02117, worst: 0.3298, n: 3}
    occ_precision: {min: 0.5209502594874184, mean: 0.6297, std: 0.03627, worst: 0.6024, n: 3}
    occ_recall: {min: 0.7705224348367631, mean: 0.8599, std: 0.02979, worst: 0.8256, n: 3}
  corridor-gap-v0/v0/episode-oracle:
    collision_moving_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_static_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    distance_to_goal_m: {max: 0.20243010849283072, mean: 0.2024, std: 0.0, worst: 0.2024, n: 3}
    failure_calibration_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_perception_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_planning_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    left_world_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    min_clearance_m: {min: -0.0032569794276270936, mean: -0.003257, std: 0.0, worst: -0.003257, n: 3}
    path_length_m: {max: 5.299646319507764, mean: 5.3, std: 0.0, worst: 5.3, n: 3}
    recoveries: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    reward_total: {min: 14.207569891507177, mean: 14.21, std: 0.0, worst: 14.21, n: 3}
    safety_stops: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    spl: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    stopped_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    success_rate: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    time_to_goal_s: {max: 10.899999999999244, mean: 10.9, std: 0.0, worst: 10.9, n: 3}
    timeout_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
  corridor-gap-v0/v0/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 5.45, mean: 5.45, std: 0.0, worst: 5.45, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 5.45, mean: 5.45, std: 0.0, worst: 5.45, n: 3}
  corridor-gap-v0/v0/stereo:
    bad0.5_pct: {max: 32.56422500255919, mean: 30.98, std: 0.5287, worst: 31.41, n: 3}
    bad1_pct: {max: 27.249794490437335, mean: 26.55, std: 0.2339, worst: 26.77, n: 3}
    bad2_pct: {max: 23.492255857483205, mean: 23.24, std: 0.08373, worst: 23.33, n: 3}
    bad2_pct[0.3-1m]: {max: 23.961435235521254, mean: 23.02, std: 0.3141, worst: 23.34, n: 3}
    bad2_pct[1-2m]: {max: 39.78342637872399, mean: 39.78, std: 0.0, worst: 39.78, n: 3}
    bad2_pct[2-3m]: {max: 6.78133385692781, mean: 6.781, std: 0.0, worst: 6.781, n: 3}
    bad2_pct[3-4.5m]: {max: 27.94144531946394, mean: 22.96, std: 1.661, worst: 24.52, n: 3}
    bad3_pct: {max: 22.548008290636243, mean: 22.48, std: 0.02394, worst: 22.5, n: 3}
    confidence_auc: {min: 0.5599727672199506, mean: 0.6604, std: 0.03347, worst: 0.6219, n: 3}
    d1_pct: {max: 22.548008290636243, mean: 22.48, std: 0.02394, worst: 22.5, n: 3}
    density_pct: {min: 77.85771757415104, mean: 77.86, std: 0.0, worst: 77.86, n: 3}
    density_pct[0.3-1m]: {min: 80.0, mean: 80.0, std: 0.0, worst: 80.0, n: 3}
    density_pct[1-2m]: {min: 60.21657362127601, mean: 60.22, std: 0.0, worst: 60.22, n: 3}
    density_pct[2-3m]: {min: 93.21866614307218, mean: 93.22, std: 0.0, worst: 93.22, n: 3}
    density_pct[3-4.5m]: {min: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    depth_abs_bias_pct: {max: 0.03473251893268569, mean: 0.02088, std: 0.004616, worst: 0.02413, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.045792221108685804, mean: 0.0293, std: 0.005499, worst: 0.03405,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.005280458864038018, mean: 0.001844, std: 0.001145, worst: 0.003103,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.10107168805612232, mean: 0.0689, std: 0.01072, worst: 0.07952, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 13.297638842794779, mean: 7.195, std: 2.034, worst: 9.182, n: 3}
    depth_absrel: {max: 0.011916493316449957, mean: 0.01096, std: 0.0003186, worst: 0.01124, n: 3}
    depth_absrel[0.3-1m]: {max: 0.008637559205687702, mean: 0.007729, std: 0.0003028, worst: 0.007918,
      n: 3}
    depth_absrel[1-2m]: {max: 0.005225606509089318, mean: 0.004538, std: 0.0002291, worst: 0.004792, n: 3}
    depth_absrel[2-3m]: {max: 0.013280926036119443, mean: 0.01111, std: 0.0007235, worst: 0.0119, n: 3}
    depth_absrel[3-4.5m]: {max: 0.11769058899843778, mean: 0.105, std: 0.004229, worst: 0.1077, n: 3}
    depth_delta1.25_pct: {min: 77.40706688004514, mean: 77.45, std: 0.01468, worst: 77.44, n: 3}
    depth_rmse_m: {max: 0.1742555443057931, mean: 0.1688, std: 0.001807, worst: 0.1708, n: 3}
    epe_px: {max: 0.23090176531829731, mean: 0.2083, std: 0.007549, worst: 0.2133, n: 3}
    epe_px[0.3-1m]: {max: 0.4341479440517301, mean: 0.3897, std: 0.01481, worst: 0.3991, n: 3}
    epe_px[1-2m]: {max: 0.11009972522969899, mean: 0.09521, std: 0.004964, worst: 0.1008, n: 3}
    epe_px[2-3m]: {max: 0.171938542786001, mean: 0.1419, std: 0.01003, worst: 0.1528, n: 3}
    epe_px[3-4.5m]: {max: 1.2583176682444286, mean: 1.129, std: 0.04296, worst: 1.166, n: 3}
    occ_iou: {min: 0.2305065449171292, mean: 0.2775, std: 0.01568, worst: 0.2595, n: 3}
    occ_precision: {min: 0.5563068422990864, mean: 0.7228, std: 0.05549, worst: 0.6607, n: 3}
    occ_recall: {min: 0.7538461538461538, mean: 0.7538, std: 0.0, worst: 0.7538, n: 3}
  corridor-gap-v0/v1/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 5.45, mean: 5.45, std: 0.0, worst: 5.45, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 5.45, mean: 5.45, std: 0.0, worst: 5.45, n: 3}
  corridor-gap-v0/v1/stereo:
    bad0.5_pct: {max: 32.46905612918773, mean: 31.3, std: 0.389, worst: 31.75, n: 3}
    bad1_pct: {max: 27.655015780407236, mean: 26.84, std: 0.2701, worst: 27.15, n: 3}
    bad2_pct: {max: 23.823284772483365, mean: 23.48, std: 0.1153, worst: 23.58, n: 3}
    bad2_pct[0.3-1m]: {max: 24.579003167805844, mean: 23.25, std: 0.4436, worst: 23.62, n: 3}
    bad2_pct[1-2m]: {max: 39.78342637872399, mean: 39.78, std: 0.0, worst: 39.78, n: 3}
    bad2_pct[2-3m]: {max: 7.002170683263383, mean: 6.847, std: 0.05161, worst: 6.897, n: 3}
    bad2_pct[3-4.5m]: {max: 65.43763684657537, mean: 30.93, std: 11.5, worst: 41.96, n: 3}
    bad3_pct: {max: 22.81596329360867, mean: 22.63, std: 0.06091, worst: 22.7, n: 3}
    confidence_auc: {min: 0.6709737435718106, mean: 0.7363, std: 0.02178, worst: 0.7166, n: 3}
    d1_pct: {max: 22.81596329360867, mean: 22.63, std: 0.06091, worst: 22.7, n: 3}
    density_pct: {min: 77.74161659020386, mean: 77.82, std: 0.02712, worst: 77.8, n: 3}
    density_pct[0.3-1m]: {min: 80.0, mean: 80.0, std: 0.0, worst: 80.0, n: 3}
    density_pct[1-2m]: {min: 60.21657362127601, mean: 60.22, std: 0.0, worst: 60.22, n: 3}
    density_pct[2-3m]: {min: 92.99782931673661, mean: 93.15, std: 0.05161, worst: 93.1, n: 3}
    density_pct[3-4.5m]: {min: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    depth_abs_bias_pct: {max: 0.02592404130687912, mean: 0.01549, std: 0.003479, worst: 0.01949, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.047385941216758966, mean: 0.02987, std: 0.005838, worst: 0.03571,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.0068160405157683375, mean: 0.001762, std: 0.001685, worst: 0.003464,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.11386882302348178, mean: 0.05689, std: 0.01899, worst: 0.0783, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 21.913209716952274, mean: 13.1, std: 2.939, worst: 16.12, n: 3}
    depth_absrel: {max: 0.01258614146977238, mean: 0.01163, std: 0.0003191, worst: 0.01191, n: 3}
    depth_absrel[0.3-1m]: {max: 0.009105923148803825, mean: 0.007974, std: 0.0003773, worst: 0.00838,
      n: 3}
    depth_absrel[1-2m]: {max: 0.0051016947004384, mean: 0.004578, std: 0.0001744, worst: 0.004733, n: 3}
    depth_absrel[2-3m]: {max: 0.013309149983947078, mean: 0.01109, std: 0.0007404, worst: 0.01192, n: 3}
    depth_absrel[3-4.5m]: {max: 0.21755778349875168, mean: 0.1353, std: 0.0274, worst: 0.1592, n: 3}
    depth_delta1.25_pct: {min: 77.11481030963384, mean: 77.3, std: 0.06178, worst: 77.24, n: 3}
    depth_rmse_m: {max: 0.21871264627912193, mean: 0.189, std: 0.009903, worst: 0.2003, n: 3}
    epe_px: {max: 0.24235399715030043, mean: 0.2186, std: 0.007924, worst: 0.2263, n: 3}
    epe_px[0.3-1m]: {max: 0.461020745296078, mean: 0.4021, std: 0.01964, worst: 0.4234, n: 3}
    epe_px[1-2m]: {max: 0.10715415817373825, mean: 0.09694, std: 0.003406, worst: 0.09999, n: 3}
    epe_px[2-3m]: {max: 0.17169415390675027, mean: 0.1419, std: 0.009941, worst: 0.1529, n: 3}
    epe_px[3-4.5m]: {max: 2.4685512719583986, mean: 1.449, std: 0.3398, worst: 1.743, n: 3}
    occ_iou: {min: 0.1607634398401987, mean: 0.2407, std: 0.02665, worst: 0.2172, n: 3}
    occ_precision: {min: 0.371319499126079, mean: 0.5995, std: 0.07606, worst: 0.5347, n: 3}
    occ_recall: {min: 0.7352786042905952, mean: 0.7526, std: 0.005762, worst: 0.7463, n: 3}
  corridor-gap-v0/v2/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 5.45, mean: 5.45, std: 0.0, worst: 5.45, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 5.45, mean: 5.45, std: 0.0, worst: 5.45, n: 3}
  corridor-gap-v0/v2/stereo:
    bad0.5_pct: {max: 31.57870618398613, mean: 31.04, std: 0.1811, worst: 31.17, n: 3}
    bad1_pct: {max: 27.1038503331741, mean: 26.78, std: 0.1065, worst: 26.91, n: 3}
    bad2_pct: {max: 23.695170663937766, mean: 23.43, std: 0.0871, worst: 23.5, n: 3}
    bad2_pct[0.3-1m]: {max: 24.531583611286962, mean: 23.19, std: 0.4474, worst: 23.64, n: 3}
    bad2_pct[1-2m]: {max: 39.78578308817411, mean: 39.78, std: 0.0006275, worst: 39.78, n: 3}
    bad2_pct[2-3m]: {max: 7.104544803578883, mean: 6.88, std: 0.07492, worst: 6.929, n: 3}
    bad2_pct[3-4.5m]: {max: 42.883962892702584, mean: 23.09, std: 6.6, worst: 30.07, n: 3}
    bad3_pct: {max: 22.714930642978008, mean: 22.58, std: 0.04382, worst: 22.62, n: 3}
    confidence_auc: {min: 0.5729769997482191, mean: 0.6913, std: 0.03945, worst: 0.6548, n: 3}
    d1_pct: {max: 22.714930642978008, mean: 22.58, std: 0.04382, worst: 22.62, n: 3}
    density_pct: {min: 77.69166813801053, mean: 77.81, std: 0.03846, worst: 77.78, n: 3}
    density_pct[0.3-1m]: {min: 80.0, mean: 80.0, std: 0.0, worst: 80.0, n: 3}
    density_pct[1-2m]: {min: 60.21657362127601, mean: 60.22, std: 0.0, worst: 60.22, n: 3}
    density_pct[2-3m]: {min: 92.89922356477481, mean: 93.12, std: 0.07402, worst: 93.07, n: 3}
    density_pct[3-4.5m]: {min: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    depth_abs_bias_pct: {max: 0.016042842708748596, mean: 0.01135, std: 0.001564, worst: 0.013, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.046362338376752396, mean: 0.02531, std: 0.007018, worst: 0.0334,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.029201928211221376, mean: 0.01307, std: 0.005379, worst: 0.01776,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.10844822159383602, mean: 0.06054, std: 0.01597, worst: 0.07436,
      n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 14.200990274584214, mean: 11.21, std: 0.9956, worst: 12.33, n: 3}
    depth_absrel: {max: 0.012197668647869779, mean: 0.01141, std: 0.000262, worst: 0.01162, n: 3}
    depth_absrel[0.3-1m]: {max: 0.009389223827764429, mean: 0.007715, std: 0.000558, worst: 0.008182,
      n: 3}
    depth_absrel[1-2m]: {max: 0.005330456810401576, mean: 0.004562, std: 0.0002561, worst: 0.004853, n: 3}
    depth_absrel[2-3m]: {max: 0.013317345292056918, mean: 0.01112, std: 0.0007339, worst: 0.0118, n: 3}
    depth_absrel[3-4.5m]: {max: 0.15327280152445596, mean: 0.1214, std: 0.01062, worst: 0.1299, n: 3}
    depth_delta1.25_pct: {min: 77.19431966394158, mean: 77.32, std: 0.04137, worst: 77.28, n: 3}
    depth_rmse_m: {max: 0.20297549435230566, mean: 0.1822, std: 0.006939, worst: 0.1894, n: 3}
    epe_px: {max: 0.22528708922007468, mean: 0.2127, std: 0.004196, worst: 0.2167, n: 3}
    epe_px[0.3-1m]: {max: 0.4758825606809163, mean: 0.39, std: 0.02864, worst: 0.4136, n: 3}
    epe_px[1-2m]: {max: 0.11039142763362786, mean: 0.09543, std: 0.004987, worst: 0.1012, n: 3}
    epe_px[2-3m]: {max: 0.17077171619611944, mean: 0.1419, std: 0.009623, worst: 0.151, n: 3}
    epe_px[3-4.5m]: {max: 1.634921038239294, mean: 1.279, std: 0.1187, worst: 1.384, n: 3}
    occ_iou: {min: 0.16473682495606023, mean: 0.2426, std: 0.02596, worst: 0.2237, n: 3}
    occ_precision: {min: 0.3968824955152511, mean: 0.5994, std: 0.06752, worst: 0.5446, n: 3}
    occ_recall: {min: 0.7498726931807843, mean: 0.7563, std: 0.002153, worst: 0.7538, n: 3}
  empty-room-v0/v0/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 3.9500000000000024, mean: 3.95, std: 5.439e-16, worst: 3.95, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 3.9500000000000024, mean: 3.95, std: 5.439e-16, worst: 3.95, n: 3}
  empty-room-v0/v0/stereo:
    bad0.5_pct: {max: 32.73692027080048, mean: 32.57, std: 0.05482, worst: 32.6, n: 3}
    bad1_pct: {max: 28.862427805468748, mean: 28.59, std: 0.09109, worst: 28.68, n: 3}
    bad2_pct: {max: 22.777199615205117, mean: 22.4, std: 0.1268, worst: 22.5, n: 3}
    bad2_pct[0.3-1m]: {max: 24.94145368052387, mean: 23.32, std: 0.5395, worst: 23.75, n: 3}
    bad2_pct[1-2m]: {max: 20.002313378294023, mean: 20.0, std: 0.0006467, worst: 20.0, n: 3}
    bad2_pct[2-3m]: {max: 21.474285130516954, mean: 20.81, std: 0.2224, worst: 21.01, n: 3}
    bad2_pct[3-4.5m]: {max: 33.814021757828726, mean: 33.05, std: 0.2536, worst: 33.34, n: 3}
    bad3_pct: {max: 20.878464194113043, mean: 20.63, std: 0.08313, worst: 20.71, n: 3}
    confidence_auc: {min: 0.38750255673094697, mean: 0.4298, std: 0.01409, worst: 0.4136, n: 3}
    d1_pct: {max: 20.878464194113043, mean: 20.63, std: 0.08313, worst: 20.71, n: 3}
    density_pct: {min: 79.56094452466837, mean: 79.56, std: 0.0, worst: 79.56, n: 3}
    density_pct[0.3-1m]: {min: 80.0, mean: 80.0, std: 0.0, worst: 80.0, n: 3}
    density_pct[1-2m]: {min: 80.0, mean: 80.0, std: 0.0, worst: 80.0, n: 3}
    density_pct[2-3m]: {min: 80.0, mean: 80.0, std: 0.0, worst: 80.0, n: 3}
    density_pct[3-4.5m]: {min: 67.1934439881144, mean: 67.19, std: 0.0, worst: 67.19, n: 3}
    depth_abs_bias_pct: {max: 0.038138914847571675, mean: 0.02961, std: 0.002842, worst: 0.0321, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.04029882024374785, mean: 0.03268, std: 0.002541, worst: 0.03446,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.002216513890062642, mean: 0.001108, std: 0.0003696, worst: 0.001453,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 7.654001150852663, mean: 2.329, std: 1.775, worst: 4.377, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.891898919373268, mean: 0.4984, std: 0.1312, worst: 0.6318, n: 3}
    depth_absrel: {max: 0.018801433090821617, mean: 0.0184, std: 0.0001351, worst: 0.01853, n: 3}
    depth_absrel[0.3-1m]: {max: 0.009387348492496207, mean: 0.008014, std: 0.0004576, worst: 0.008364,
      n: 3}
    depth_absrel[1-2m]: {max: 0.004689178505068009, mean: 0.003991, std: 0.0002329, worst: 0.004243, n: 3}
    depth_absrel[2-3m]: {max: 0.06215444450501477, mean: 0.05051, std: 0.003882, worst: 0.05499, n: 3}
    depth_absrel[3-4.5m]: {max: 0.05697531766570668, mean: 0.04877, std: 0.002736, worst: 0.05043, n: 3}
    depth_delta1.25_pct: {min: 78.31053712477879, mean: 78.39, std: 0.02801, worst: 78.36, n: 3}
    depth_rmse_m: {max: 0.22032787910269538, mean: 0.2136, std: 0.002255, worst: 0.2152, n: 3}
    epe_px: {max: 0.2850300071625132, mean: 0.2733, std: 0.003904, worst: 0.2769, n: 3}
    epe_px[0.3-1m]: {max: 0.47587364963732576, mean: 0.4043, std: 0.02387, worst: 0.4214, n: 3}
    epe_px[1-2m]: {max: 0.09588570998673382, mean: 0.08423, std: 0.003886, worst: 0.08856, n: 3}
    epe_px[2-3m]: {max: 0.7574809128629302, mean: 0.6091, std: 0.04947, worst: 0.6656, n: 3}
    epe_px[3-4.5m]: {max: 0.5177334805493181, mean: 0.445, std: 0.02425, worst: 0.46, n: 3}
    occ_iou: {min: -0.04269917414314205, mean: 0.04893, std: 0.03054, worst: 0.025, n: 3}
    occ_precision: {min: -0.18189633173480182, mean: 0.168, std: 0.1166, worst: 0.07895, n: 3}
    occ_recall: {min: 0.3333333333333333, mean: 0.3333, std: 0.0, worst: 0.3333, n: 3}
  empty-room-v0/v1/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 3.9500000000000024, mean: 3.95, std: 5.439e-16, worst: 3.95, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 3.9500000000000024, mean: 3.95, std: 5.439e-16, worst: 3.95, n: 3}
  empty-room-v0/v1/stereo:
    bad0.5_pct: {max: 36.975716136437, mean: 32.81, std: 1.389, worst: 33.88, n: 3}
    bad1_pct: {max: 32.57474787687899, mean: 28.8, std: 1.258, worst: 29.98, n: 3}
    bad2_pct: {max: 25.776047855763213, mean: 23.27, std: 0.8349, worst: 24.18, n: 3}
    bad2_pct[0.3-1m]: {max: 23.231149414735874, mean: 22.81, std: 0.1392, worst: 22.97, n: 3}
    bad2_pct[1-2m]: {max: 20.00347006744103, mean: 20.0, std: 0.00097, worst: 20.0, n: 3}
    bad2_pct[2-3m]: {max: 22.47623762874856, mean: 20.51, std: 0.6556, worst: 21.26, n: 3}
    bad2_pct[3-4.5m]: {max: 72.11733807259, mean: 65.16, std: 2.32, worst: 67.81, n: 3}
    bad3_pct: {max: 23.988205274316734, mean: 21.91, std: 0.6912, worst: 22.71, n: 3}
    confidence_auc: {min: 0.3764994095576186, mean: 0.4164, std: 0.0133, worst: 0.4031, n: 3}
    d1_pct: {max: 23.988205274316734, mean: 21.91, std: 0.6912, worst: 22.71, n: 3}
    density_pct: {min: 76.06439200365067, mean: 78.17, std: 0.7017, worst: 77.36, n: 3}
    density_pct[0.3-1m]: {min: 80.0, mean: 80.0, std: 0.0, worst: 80.0, n: 3}
    density_pct[1-2m]: {min: 80.0, mean: 80.0, std: 0.0, worst: 80.0, n: 3}
    density_pct[2-3m]: {min: 79.38600612061158, mean: 79.9, std: 0.1716, worst: 79.7, n: 3}
    density_pct[3-4.5m]: {min: 27.88266192740999, mean: 34.84, std: 2.32, worst: 32.19, n: 3}
    depth_abs_bias_pct: {max: 0.02815855044206536, mean: 0.0187, std: 0.003152, worst: 0.02233, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.04544818799519131, mean: 0.03199, std: 0.004486, worst: 0.03459,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.010192014014300593, mean: 0.00385, std: 0.002114, worst: 0.005642,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 1.933413166134426, mean: 0.774, std: 0.3865, worst: 1.073, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.5189167787737139, mean: 0.1765, std: 0.1142, worst: 0.3048, n: 3}
    depth_absrel: {max: 0.021683437857109092, mean: 0.01644, std: 0.001748, worst: 0.01802, n: 3}
    depth_absrel[0.3-1m]: {max: 0.00830338768117377, mean: 0.007574, std: 0.0002431, worst: 0.007829,
      n: 3}
    depth_absrel[1-2m]: {max: 0.005871266240871921, mean: 0.003811, std: 0.0006867, worst: 0.004601, n: 3}
    depth_absrel[2-3m]: {max: 0.06932845977037964, mean: 0.0385, std: 0.01027, worst: 0.04684, n: 3}
    depth_absrel[3-4.5m]: {max: 0.06024762123863949, mean: 0.03932, std: 0.006975, worst: 0.04734, n: 3}
    depth_delta1.25_pct: {min: 75.07119785838687, mean: 77.27, std: 0.7325, worst: 76.46, n: 3}
    depth_rmse_m: {max: 0.26063061264006043, mean: 0.2, std: 0.02021, worst: 0.2168, n: 3}
    epe_px: {max: 0.307566306862687, mean: 0.2451, std: 0.02082, worst: 0.2617, n: 3}
    epe_px[0.3-1m]: {max: 0.41542277181567305, mean: 0.3823, std: 0.01104, worst: 0.3936, n: 3}
    epe_px[1-2m]: {max: 0.11629011878281867, mean: 0.08038, std: 0.01197, worst: 0.0942, n: 3}
    epe_px[2-3m]: {max: 0.8109158414894773, mean: 0.4604, std: 0.1168, worst: 0.5483, n: 3}
    epe_px[3-4.5m]: {max: 0.549648627800156, mean: 0.3554, std: 0.06476, worst: 0.4297, n: 3}
    occ_iou: {min: -0.07313555420839446, mean: 0.01743, std: 0.03019, worst: 0.0, n: 3}
    occ_precision: {min: -0.18290920816926343, mean: 0.04359, std: 0.0755, worst: 0.0, n: 3}
    occ_recall: {min: -0.4511991852372722, mean: 0.1075, std: 0.1862, worst: 0.0, n: 3}
  empty-room-v0/v2/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 3.9500000000000024, mean: 3.95, std: 5.439e-16, worst: 3.95, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 3.9500000000000024, mean: 3.95, std: 5.439e-16, worst: 3.95, n: 3}
  empty-room-v0/v2/stereo:
    bad0.5_pct: {max: 40.38752717835449, mean: 33.65, std: 2.246, worst: 35.85, n: 3}
    bad1_pct: {max: 34.976696420773514, mean: 29.37, std: 1.87, worst: 31.25, n: 3}
    bad2_pct: {max: 26.80707814085141, mean: 23.3, std: 1.17, worst: 24.37, n: 3}
    bad2_pct[0.3-1m]: {max: 27.34127745305257, mean: 24.27, std: 1.025, worst: 25.4, n: 3}
    bad2_pct[1-2m]: {max: 20.103037388979324, mean: 20.02, std: 0.02713, worst: 20.05, n: 3}
    bad2_pct[2-3m]: {max: 23.550633439795103, mean: 20.82, std: 0.9106, worst: 21.85, n: 3}
    bad2_pct[3-4.5m]: {max: 121.5176143181813, mean: 49.97, std: 23.85, worst: 64.52, n: 3}
    bad3_pct: {max: 23.752550400052034, mean: 21.42, std: 0.7789, worst: 22.01, n: 3}
    confidence_auc: {min: 0.3604026356605893, mean: 0.4545, std: 0.03137, worst: 0.4318, n: 3}
    d1_pct: {max: 23.752550400052034, mean: 21.42, std: 0.7789, worst: 22.01, n: 3}
    density_pct: {min: 77.03493151866267, mean: 78.94, std: 0.6365, worst: 78.53, n: 3}
    density_pct[0.3-1m]: {min: 80.0, mean: 80.0, std: 0.0, worst: 80.0, n: 3}
    density_pct[1-2m]: {min: 80.0, mean: 80.0, std: 0.0, worst: 80.0, n: 3}
    density_pct[2-3m]: {min: 80.0, mean: 80.0, std: 0.0, worst: 80.0, n: 3}
    density_pct[3-4.5m]: {min: -21.47389369107843, mean: 50.04, std: 23.84, worst: 35.5, n: 3}
    depth_abs_bias_pct: {max: 0.03639405530938698, mean: 0.02433, std: 0.004023, worst: 0.02896, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.05556684831646616, mean: 0.03908, std: 0.005497, worst: 0.04477,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.033169144844900716, mean: 0.01095, std: 0.007408, worst: 0.01935,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 12.544913634820208, mean: 2.716, std: 3.276, worst: 6.497, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 2.2444887520766144, mean: 0.5921, std: 0.5508, worst: 1.216, n: 3}
    depth_absrel: {max: 0.02686749518152225, mean: 0.01869, std: 0.002727, worst: 0.0215, n: 3}
    depth_absrel[0.3-1m]: {max: 0.011778931713792675, mean: 0.008783, std: 0.0009986, worst: 0.00993,
      n: 3}
    depth_absrel[1-2m]: {max: 0.008732413860778726, mean: 0.004945, std: 0.001262, worst: 0.006118, n: 3}
    depth_absrel[2-3m]: {max: 0.08817869339811724, mean: 0.04633, std: 0.01395, worst: 0.06227, n: 3}
    depth_absrel[3-4.5m]: {max: 0.06803532383562774, mean: 0.04405, std: 0.007994, worst: 0.05166, n: 3}
    depth_delta1.25_pct: {min: 74.97045693923936, mean: 77.78, std: 0.9357, worst: 77.18, n: 3}
    depth_rmse_m: {max: 0.30746697556470776, mean: 0.2183, std: 0.02971, worst: 0.2453, n: 3}
    epe_px: {max: 0.40899813552607917, mean: 0.2866, std: 0.04081, worst: 0.3315, n: 3}
    epe_px[0.3-1m]: {max: 0.5926661529719381, mean: 0.4426, std: 0.05002, worst: 0.4998, n: 3}
    epe_px[1-2m]: {max: 0.16888713216382545, mean: 0.1016, std: 0.02245, worst: 0.122, n: 3}
    epe_px[2-3m]: {max: 1.100948723195387, mean: 0.5742, std: 0.1756, worst: 0.7745, n: 3}
    epe_px[3-4.5m]: {max: 0.6425041009004759, mean: 0.4019, std: 0.0802, worst: 0.4789, n: 3}
    occ_iou: {min: -0.06924343931859127, mean: 0.0165, std: 0.02858, worst: 0.0, n: 3}
    occ_precision: {min: -0.1695415120285508, mean: 0.0404, std: 0.06998, worst: 0.0, n: 3}
    occ_recall: {min: -0.9990839101682456, mean: 0.2381, std: 0.4124, worst: 0.0, n: 3}
  low-light-v0/v0/episode-oracle:
    collision_moving_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_static_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    distance_to_goal_m: {max: 0.23792541530530073, mean: 0.2379, std: 0.0, worst: 0.2379, n: 3}
    failure_calibration_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_perception_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_planning_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    left_world_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    min_clearance_m: {min: 0.1109910497388449, mean: 0.111, std: 1.7e-17, worst: 0.111, n: 3}
    path_length_m: {max: 3.46927607382748, mean: 3.469, std: 0.0, worst: 3.469, n: 3}
    recoveries: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    reward_total: {min: 12.2120745846947, mean: 12.21, std: 0.0, worst: 12.21, n: 3}
    safety_stops: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    spl: {min: 0.9961498229886531, mean: 0.9961, std: 0.0, worst: 0.9961, n: 3}
    stopped_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    success_rate: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    time_to_goal_s: {max: 7.299999999999639, mean: 7.3, std: 0.0, worst: 7.3, n: 3}
    timeout_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
  low-light-v0/v0/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 3.5642135623730944, mean: 3.564, std: 0.0, worst: 3.564, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 3.4048562501747557, mean: 3.405, std: 0.0, worst: 3.405, n: 3}
  low-light-v0/v0/stereo:
    bad0.5_pct: {max: 54.490039631988665, mean: 53.59, std: 0.3012, worst: 53.9, n: 3}
    bad1_pct: {max: 39.814916484871475, mean: 38.8, std: 0.3387, worst: 39.12, n: 3}
    bad2_pct: {max: 28.44740403265643, mean: 27.77, std: 0.2265, worst: 28.01, n: 3}
    bad2_pct[0.3-1m]: {max: 29.92970439605168, mean: 26.4, std: 1.175, worst: 27.65, n: 3}
    bad2_pct[1-2m]: {max: 18.635699555328973, mean: 17.83, std: 0.2669, worst: 18.02, n: 3}
    bad2_pct[2-3m]: {max: 49.10923497558894, mean: 42.93, std: 2.061, worst: 44.71, n: 3}
    bad2_pct[3-4.5m]: {max: 77.94064712822936, mean: 74.73, std: 1.07, worst: 75.49, n: 3}
    bad3_pct: {max: 24.491845604281487, mean: 24.01, std: 0.1592, worst: 24.19, n: 3}
    confidence_auc: {min: 0.8544206989437048, mean: 0.8729, std: 0.006163, worst: 0.8679, n: 3}
    d1_pct: {max: 24.491845604281487, mean: 24.01, std: 0.1592, worst: 24.19, n: 3}
    density_pct: {min: 79.70017802582942, mean: 79.7, std: 0.0, worst: 79.7, n: 3}
    density_pct[0.3-1m]: {min: 80.0, mean: 80.0, std: 0.0, worst: 80.0, n: 3}
    density_pct[1-2m]: {min: 86.41597279542931, mean: 86.42, std: 1.74e-14, worst: 86.42, n: 3}
    density_pct[2-3m]: {min: 83.35081609533, mean: 83.35, std: 0.0, worst: 83.35, n: 3}
    density_pct[3-4.5m]: {min: 59.4876948605885, mean: 59.49, std: 0.0, worst: 59.49, n: 3}
    depth_abs_bias_pct: {max: 0.523284817901845, mean: 0.4299, std: 0.03114, worst: 0.4567, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.9230841052675136, mean: 0.7455, std: 0.05919, worst: 0.8029, n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.4061185509631189, mean: 0.272, std: 0.04472, worst: 0.3036, n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.33065365714767475, mean: 0.1763, std: 0.05145, worst: 0.2195, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 36.607042505442806, mean: 20.96, std: 5.216, worst: 26.97, n: 3}
    depth_absrel: {max: 0.06159172631374308, mean: 0.05908, std: 0.000836, worst: 0.05987, n: 3}
    depth_absrel[0.3-1m]: {max: 0.020978773635428785, mean: 0.01827, std: 0.0009028, worst: 0.01919, n: 3}
    depth_absrel[1-2m]: {max: 0.028208730666807413, mean: 0.0275, std: 0.0002357, worst: 0.02769, n: 3}
    depth_absrel[2-3m]: {max: 0.18536861063655935, mean: 0.161, std: 0.008124, worst: 0.1683, n: 3}
    depth_absrel[3-4.5m]: {max: 0.46031461154365616, mean: 0.3832, std: 0.02571, worst: 0.4023, n: 3}
    depth_delta1.25_pct: {min: 75.25413995595729, mean: 75.68, std: 0.1434, worst: 75.58, n: 3}
    depth_rmse_m: {max: 0.6327161753295856, mean: 0.5541, std: 0.02619, worst: 0.5805, n: 3}
    epe_px: {max: 0.8410997984902091, mean: 0.7988, std: 0.0141, worst: 0.8146, n: 3}
    epe_px[0.3-1m]: {max: 0.9518415663434111, mean: 0.8144, std: 0.0458, worst: 0.8629, n: 3}
    epe_px[1-2m]: {max: 0.6110750663587035, mean: 0.5848, std: 0.008747, worst: 0.594, n: 3}
    epe_px[2-3m]: {max: 1.7943381532498468, mean: 1.648, std: 0.04887, worst: 1.676, n: 3}
    epe_px[3-4.5m]: {max: 3.235827056449, mean: 2.764, std: 0.1573, worst: 2.938, n: 3}
    occ_iou: {min: 0.14103065148619867, mean: 0.1898, std: 0.01624, worst: 0.1769, n: 3}
    occ_precision: {min: 0.2483606831925935, mean: 0.3739, std: 0.04186, worst: 0.3427, n: 3}
    occ_recall: {min: 0.8666666666666667, mean: 0.8667, std: 0.0, worst: 0.8667, n: 3}
  low-light-v0/v1/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 3.7402229439725265, mean: 3.55, std: 0.06327, worst: 3.606, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 3.5313478423097324, mean: 3.378, std: 0.05119, worst: 3.41, n: 3}
  low-light-v0/v1/stereo:
    bad0.5_pct: {max: 57.253371268361164, mean: 54.38, std: 0.9574, worst: 55.18, n: 3}
    bad1_pct: {max: 40.59961649510083, mean: 39.39, std: 0.4022, worst: 39.68, n: 3}
    bad2_pct: {max: 28.0047151743672, mean: 27.99, std: 0.00505, worst: 27.99, n: 3}
    bad2_pct[0.3-1m]: {max: 28.737264000617948, mean: 27.09, std: 0.5494, worst: 27.5, n: 3}
    bad2_pct[1-2m]: {max: 22.72239566885284, mean: 18.31, std: 1.47, worst: 19.96, n: 3}
    bad2_pct[2-3m]: {max: 77.48425768716113, mean: 44.62, std: 10.96, worst: 52.04, n: 3}
    bad2_pct[3-4.5m]: {max: 75.2858930515496, mean: 73.78, std: 0.5017, worst: 74.09, n: 3}
    bad3_pct: {max: 24.278186132186022, mean: 24.06, std: 0.07415, worst: 24.13, n: 3}
    confidence_auc: {min: 0.8415050773016046, mean: 0.8649, std: 0.007799, worst: 0.8597, n: 3}
    d1_pct: {max: 24.278186132186022, mean: 24.06, std: 0.07415, worst: 24.13, n: 3}
    density_pct: {min: 79.69287870917324, mean: 79.7, std: 0.002024, worst: 79.7, n: 3}
    density_pct[0.3-1m]: {min: 80.0, mean: 80.0, std: 0.0, worst: 80.0, n: 3}
    density_pct[1-2m]: {min: 83.76004435962096, mean: 86.46, std: 0.8992, worst: 85.43, n: 3}
    density_pct[2-3m]: {min: 70.53750649138725, mean: 82.47, std: 3.978, worst: 79.37, n: 3}
    density_pct[3-4.5m]: {min: 59.022684371016624, mean: 59.41, std: 0.128, worst: 59.26, n: 3}
    depth_abs_bias_pct: {max: 0.6741465397980686, mean: 0.4749, std: 0.06641, worst: 0.545, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 1.1299118090029956, mean: 0.8221, std: 0.1026, worst: 0.9008, n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.5170666818835591, mean: 0.3151, std: 0.06732, worst: 0.3852, n: 3}
    depth_abs_bias_pct[2-3m]: {max: 1.7501081248277668, mean: 0.5113, std: 0.4129, worst: 0.7769, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 29.17321041442838, mean: 17.87, std: 3.768, worst: 20.08, n: 3}
    depth_absrel: {max: 0.06098029934498328, mean: 0.05767, std: 0.001102, worst: 0.05883, n: 3}
    depth_absrel[0.3-1m]: {max: 0.021839821838061824, mean: 0.01893, std: 0.0009701, worst: 0.01951, n: 3}
    depth_absrel[1-2m]: {max: 0.03383197873442487, mean: 0.02829, std: 0.001846, worst: 0.03039, n: 3}
    depth_absrel[2-3m]: {max: 0.2739681124439387, mean: 0.163, std: 0.03699, worst: 0.191, n: 3}
    depth_absrel[3-4.5m]: {max: 0.4189532479042276, mean: 0.3542, std: 0.02159, worst: 0.3728, n: 3}
    depth_delta1.25_pct: {min: 75.36882959227344, mean: 75.81, std: 0.1456, worst: 75.65, n: 3}
    depth_rmse_m: {max: 0.5725382802173613, mean: 0.5126, std: 0.01997, worst: 0.5269, n: 3}
    epe_px: {max: 1.0376358734547928, mean: 0.8552, std: 0.06083, worst: 0.9254, n: 3}
    epe_px[0.3-1m]: {max: 0.9732070037030163, mean: 0.8477, std: 0.04182, worst: 0.8728, n: 3}
    epe_px[1-2m]: {max: 0.7237607369094041, mean: 0.615, std: 0.03627, worst: 0.6486, n: 3}
    epe_px[2-3m]: {max: 5.424094145520704, mean: 2.247, std: 1.059, worst: 3.388, n: 3}
    epe_px[3-4.5m]: {max: 3.3459930804314597, mean: 2.792, std: 0.1847, worst: 3.001, n: 3}
    occ_iou: {min: 0.06253982139242797, mean: 0.2194, std: 0.05228, worst: 0.1867, n: 3}
    occ_precision: {min: 0.12283188645175264, mean: 0.4523, std: 0.1098, worst: 0.3836, n: 3}
    occ_recall: {min: 0.8513730156379132, mean: 0.8806, std: 0.009753, worst: 0.875, n: 3}
  low-light-v0/v2/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 3.605634918610404, mean: 3.606, std: 0.0, worst: 3.606, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 3.4744259576919205, mean: 3.427, std: 0.01565, worst: 3.446, n: 3}
  low-light-v0/v2/stereo:
    bad0.5_pct: {max: 57.04965750400251, mean: 54.2, std: 0.9512, worst: 54.95, n: 3}
    bad1_pct: {max: 41.336215610195275, mean: 39.3, std: 0.6771, worst: 40.02, n: 3}
    bad2_pct: {max: 28.89895654975847, mean: 28.0, std: 0.2995, worst: 28.31, n: 3}
    bad2_pct[0.3-1m]: {max: 27.78673457636276, mean: 26.88, std: 0.3009, worst: 27.16, n: 3}
    bad2_pct[1-2m]: {max: 21.47289179982426, mean: 19.0, std: 0.8238, worst: 19.64, n: 3}
    bad2_pct[2-3m]: {max: 60.333751358821786, mean: 36.1, std: 8.078, worst: 45.41, n: 3}
    bad2_pct[3-4.5m]: {max: 80.53274041418283, mean: 76.13, std: 1.468, worst: 77.21, n: 3}
    bad3_pct: {max: 24.43198200692184, mean: 24.18, std: 0.08553, worst: 24.27, n: 3}
    confidence_auc: {min: 0.8558294041207716, mean: 0.8696, std: 0.004606, worst: 0.8656, n: 3}
    d1_pct: {max: 24.43198200692184, mean: 24.18, std: 0.08553, worst: 24.27, n: 3}
    density_pct: {min: 79.69215355527632, mean: 79.7, std: 0.001656, worst: 79.7, n: 3}
    density_pct[0.3-1m]: {min: 80.0, mean: 80.0, std: 0.0, worst: 80.0, n: 3}
    density_pct[1-2m]: {min: 83.34856957719171, mean: 85.68, std: 0.7784, worst: 85.18, n: 3}
    density_pct[2-3m]: {min: 76.84075511937819, mean: 86.06, std: 3.073, worst: 82.52, n: 3}
    density_pct[3-4.5m]: {min: 58.01770477306924, mean: 59.1, std: 0.3602, worst: 58.81, n: 3}
    depth_abs_bias_pct: {max: 0.5858312102988991, mean: 0.4237, std: 0.05405, worst: 0.4649, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 1.0744834949667712, mean: 0.7326, std: 0.114, worst: 0.8036, n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.5626943335372983, mean: 0.3592, std: 0.06783, worst: 0.4045, n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.8296196637927874, mean: 0.329, std: 0.1669, worst: 0.5151, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 39.17038321798053, mean: 20.67, std: 6.167, worst: 25.06, n: 3}
    depth_absrel: {max: 0.07640269311957244, mean: 0.06522, std: 0.003729, worst: 0.06925, n: 3}
    depth_absrel[0.3-1m]: {max: 0.02055418878768207, mean: 0.01878, std: 0.0005928, worst: 0.01918, n: 3}
    depth_absrel[1-2m]: {max: 0.03490234357227684, mean: 0.02959, std: 0.00177, worst: 0.03139, n: 3}
    depth_absrel[2-3m]: {max: 0.25840251582496704, mean: 0.1802, std: 0.02606, worst: 0.1996, n: 3}
    depth_absrel[3-4.5m]: {max: 0.5649056933286427, mean: 0.4065, std: 0.05279, worst: 0.4545, n: 3}
    depth_delta1.25_pct: {min: 75.37010062061061, mean: 75.67, std: 0.1008, worst: 75.58, n: 3}
    depth_rmse_m: {max: 2.6870304076426565, mean: 1.092, std: 0.5316, worst: 1.667, n: 3}
    epe_px: {max: 0.881558427070841, mean: 0.8196, std: 0.02066, worst: 0.8422, n: 3}
    epe_px[0.3-1m]: {max: 0.909396428717252, mean: 0.8406, std: 0.02295, worst: 0.8576, n: 3}
    epe_px[1-2m]: {max: 0.6754327230463375, mean: 0.6226, std: 0.01762, worst: 0.6381, n: 3}
    epe_px[2-3m]: {max: 2.310133870928685, mean: 1.466, std: 0.2813, worst: 1.791, n: 3}
    epe_px[3-4.5m]: {max: 3.5033501457859986, mean: 2.826, std: 0.2259, worst: 2.986, n: 3}
    occ_iou: {min: 0.09472161879850119, mean: 0.2177, std: 0.04099, worst: 0.1895, n: 3}
    occ_precision: {min: 0.25361582473924377, mean: 0.4373, std: 0.06124, worst: 0.3951, n: 3}
    occ_recall: {min: 0.8581155953142402, mean: 0.8902, std: 0.0107, worst: 0.8788, n: 3}
  textureless-wall-v0/v0/episode-oracle:
    collision_moving_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_static_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    distance_to_goal_m: {max: 0.24864993815771272, mean: 0.2486, std: 3.399e-17, worst: 0.2486, n: 3}
    failure_calibration_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_perception_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_planning_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    left_world_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    min_clearance_m: {min: 0.13466143026131025, mean: 0.1347, std: 0.0, worst: 0.1347, n: 3}
    path_length_m: {max: 3.8921937105368034, mean: 3.892, std: 0.0, worst: 3.892, n: 3}
    recoveries: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    reward_total: {min: 12.441350061842288, mean: 12.44, std: 0.0, worst: 12.44, n: 3}
    safety_stops: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    spl: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    stopped_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    success_rate: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    time_to_goal_s: {max: 8.099999999999552, mean: 8.1, std: 0.0, worst: 8.1, n: 3}
    timeout_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
  textureless-wall-v0/v0/episode-stereo:
    bad2_pct_mean: {max: 39.201618027266555, mean: 39.07, std: 0.04481, worst: 39.12, n: 3}
    collision_moving_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_static_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    density_pct_mean: {min: 60.873229821129186, mean: 60.99, std: 0.0387, worst: 60.94, n: 3}
    distance_to_goal_m: {max: 0.26462259490886053, mean: 0.2366, std: 0.009333, worst: 0.2474, n: 3}
    epe_px_mean: {max: 0.15652441295746888, mean: 0.1286, std: 0.009301, worst: 0.139, n: 3}
    failure_calibration_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_perception_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_planning_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    left_world_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    min_clearance_m: {min: 0.16611302634724978, mean: 0.1752, std: 0.003038, worst: 0.1735, n: 3}
    occ_iou_mean: {min: 0.35228891660255646, mean: 0.3657, std: 0.004456, worst: 0.3608, n: 3}
    occ_precision_final: {min: 0.9238928543148806, mean: 0.9712, std: 0.01575, worst: 0.9618, n: 3}
    occ_precision_mean: {min: 0.9552767580527826, mean: 0.9611, std: 0.001929, worst: 0.9598, n: 3}
    occ_recall_final: {min: 0.9768803024152404, mean: 0.9963, std: 0.006463, worst: 0.9888, n: 3}
    occ_recall_mean: {min: 0.6914586109315243, mean: 0.7478, std: 0.01877, worst: 0.7361, n: 3}
    path_length_m: {max: 4.431561797677617, mean: 4.38, std: 0.01717, worst: 4.4, n: 3}
    recoveries: {max: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    reward_total: {min: 10.799475153372942, mean: 10.91, std: 0.03686, worst: 10.89, n: 3}
    safety_stops: {max: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    spl: {min: 0.8801884247367887, mean: 0.8906, std: 0.003484, worst: 0.8866, n: 3}
    spl_vs_oracle: {min: 0.8801884247367887, mean: 0.8906, std: 0.003484, worst: 0.8866, n: 3}
    stopped_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    success_rate: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    time_to_goal_s: {max: 24.918973979390092, mean: 23.53, std: 0.4619, worst: 23.8, n: 3}
    timeout_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
  textureless-wall-v0/v0/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 4.112741699796952, mean: 4.113, std: 0.0, worst: 4.113, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 3.8337120820892276, mean: 3.834, std: 5.439e-16, worst: 3.834, n: 3}
  textureless-wall-v0/v0/stereo:
    bad0.5_pct: {max: 22.883286696342687, mean: 22.1, std: 0.2626, worst: 22.35, n: 3}
    bad1_pct: {max: 21.0828887680549, mean: 20.31, std: 0.2577, worst: 20.57, n: 3}
    bad2_pct: {max: 17.932902353547703, mean: 17.5, std: 0.1441, worst: 17.63, n: 3}
    bad2_pct[0.3-1m]: {max: 24.94145368052387, mean: 23.32, std: 0.5395, worst: 23.75, n: 3}
    bad2_pct[1-2m]: {max: 7.945442346536954, mean: 7.945, std: 0.0002405, worst: 7.945, n: 3}
    bad2_pct[2-3m]: {max: 59.56417966963976, mean: 56.63, std: 0.9796, worst: 57.57, n: 3}
    bad2_pct[3-4.5m]: {max: 63.803140500091665, mean: 62.25, std: 0.5173, worst: 62.84, n: 3}
    bad3_pct: {max: 16.932988497172833, mean: 16.72, std: 0.07008, worst: 16.78, n: 3}
    confidence_auc: {min: 0.563660845586708, mean: 0.6144, std: 0.01692, worst: 0.6044, n: 3}
    d1_pct: {max: 16.932988497172833, mean: 16.72, std: 0.07008, worst: 16.78, n: 3}
    density_pct: {min: 83.42726461780451, mean: 83.43, std: 0.0, worst: 83.43, n: 3}
    density_pct[0.3-1m]: {min: 80.0, mean: 80.0, std: 0.0, worst: 80.0, n: 3}
    density_pct[1-2m]: {min: 92.05541807961384, mean: 92.06, std: 0.0, worst: 92.06, n: 3}
    density_pct[2-3m]: {min: 44.47325769854131, mean: 44.47, std: 8.702e-15, worst: 44.47, n: 3}
    density_pct[3-4.5m]: {min: 38.26439701254881, mean: 38.26, std: 0.0, worst: 38.26, n: 3}
    depth_abs_bias_pct: {max: 0.028299066913470113, mean: 0.02129, std: 0.002336, worst: 0.02315, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.04029882024374785, mean: 0.03268, std: 0.002541, worst: 0.03446,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.02446751308182556, mean: 0.01846, std: 0.002003, worst: 0.02071,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 16.048348375980556, mean: 5.43, std: 3.539, worst: 8.515, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 1.6871168590434444, mean: 0.619, std: 0.356, worst: 1.009, n: 3}
    depth_absrel: {max: 0.01119380980538314, mean: 0.01026, std: 0.0003098, worst: 0.01058, n: 3}
    depth_absrel[0.3-1m]: {max: 0.009387348492496207, mean: 0.008014, std: 0.0004576, worst: 0.008364,
      n: 3}
    depth_absrel[1-2m]: {max: 0.010851423813404617, mean: 0.008556, std: 0.0007652, worst: 0.009439, n: 3}
    depth_absrel[2-3m]: {max: 0.11960374110506031, mean: 0.06343, std: 0.01873, worst: 0.08145, n: 3}
    depth_absrel[3-4.5m]: {max: 0.06660161299519368, mean: 0.04644, std: 0.006719, worst: 0.05362, n: 3}
    depth_delta1.25_pct: {min: 83.21708774838962, mean: 83.27, std: 0.01861, worst: 83.26, n: 3}
    depth_rmse_m: {max: 0.1569922741392118, mean: 0.1107, std: 0.01544, worst: 0.1262, n: 3}
    epe_px: {max: 0.2621465082245602, mean: 0.2502, std: 0.003992, worst: 0.2546, n: 3}
    epe_px[0.3-1m]: {max: 0.47587364963732576, mean: 0.4043, std: 0.02387, worst: 0.4214, n: 3}
    epe_px[1-2m]: {max: 0.24020193455902256, mean: 0.1894, std: 0.01695, worst: 0.2089, n: 3}
    epe_px[2-3m]: {max: 1.410366460757863, mean: 0.7701, std: 0.2134, worst: 0.98, n: 3}
    epe_px[3-4.5m]: {max: 0.637384978112613, mean: 0.4245, std: 0.07097, worst: 0.5027, n: 3}
    occ_iou: {min: 0.18083033226279827, mean: 0.3409, std: 0.05334, worst: 0.2796, n: 3}
    occ_precision: {min: 0.20775940511352953, mean: 0.6933, std: 0.1619, worst: 0.5077, n: 3}
    occ_recall: {min: 0.9259259259259259, mean: 0.9259, std: 0.0, worst: 0.9259, n: 3}
  textureless-wall-v0/v1/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 4.302382392861048, mean: 4.044, std: 0.08623, worst: 4.113, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 4.016808067601546, mean: 3.765, std: 0.08399, worst: 3.834, n: 3}
  textureless-wall-v0/v1/stereo:
    bad0.5_pct: {max: 66.70810550863382, mean: 33.93, std: 10.92, worst: 46.55, n: 3}
    bad1_pct: {max: 28.59972182639612, mean: 23.32, std: 1.761, worst: 25.32, n: 3}
    bad2_pct: {max: 25.184340150097313, mean: 20.38, std: 1.601, worst: 22.22, n: 3}
    bad2_pct[0.3-1m]: {max: 25.283665528161393, mean: 23.26, std: 0.674, worst: 24.04, n: 3}
    bad2_pct[1-2m]: {max: 34.90116802342369, mean: 17.63, std: 5.759, worst: 24.27, n: 3}
    bad2_pct[2-3m]: {max: 77.44731864727201, mean: 27.53, std: 16.64, worst: 37.66, n: 3}
    bad2_pct[3-4.5m]: {max: 75.65075097470553, mean: 47.91, std: 9.246, worst: 53.41, n: 3}
    bad3_pct: {max: 24.387716583104595, mean: 19.57, std: 1.605, worst: 21.42, n: 3}
    confidence_auc: {min: 0.489382612824504, mean: 0.5805, std: 0.03038, worst: 0.5474, n: 3}
    d1_pct: {max: 24.387716583104595, mean: 19.57, std: 1.605, worst: 21.42, n: 3}
    density_pct: {min: 75.60060317780396, mean: 80.51, std: 1.637, worst: 78.62, n: 3}
    density_pct[0.3-1m]: {min: 80.0, mean: 80.0, std: 0.0, worst: 80.0, n: 3}
    density_pct[1-2m]: {min: 65.0988319765763, mean: 82.37, std: 5.759, worst: 75.73, n: 3}
    density_pct[2-3m]: {min: 22.126500080765517, mean: 73.0, std: 16.96, worst: 62.86, n: 3}
    density_pct[3-4.5m]: {min: 24.192876851415633, mean: 52.13, std: 9.312, worst: 46.6, n: 3}
    depth_abs_bias_pct: {max: 0.02894882084579889, mean: 0.01355, std: 0.005133, worst: 0.01721, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.03827125845143516, mean: 0.03001, std: 0.002755, worst: 0.03192,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.19747357548507868, mean: 0.03642, std: 0.05368, worst: 0.0984, n: 3}
    depth_abs_bias_pct[2-3m]: {max: 4.719865837948603, mean: 1.679, std: 1.013, worst: 2.795, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.8231548221963249, mean: 0.1937, std: 0.2098, worst: 0.4359, n: 3}
    depth_absrel: {max: 0.020040372206955266, mean: 0.01277, std: 0.002424, worst: 0.01552, n: 3}
    depth_absrel[0.3-1m]: {max: 0.009424369304652236, mean: 0.007809, std: 0.0005383, worst: 0.008408,
      n: 3}
    depth_absrel[1-2m]: {max: 0.023772484120182208, mean: 0.0116, std: 0.004056, worst: 0.01602, n: 3}
    depth_absrel[2-3m]: {max: 0.05843237776331344, mean: 0.04777, std: 0.003554, worst: 0.05112, n: 3}
    depth_absrel[3-4.5m]: {max: 0.04692071326569235, mean: 0.03954, std: 0.002461, worst: 0.04237, n: 3}
    depth_delta1.25_pct: {min: 75.3018111180192, mean: 80.34, std: 1.679, worst: 78.4, n: 3}
    depth_rmse_m: {max: 0.11756214581467088, mean: 0.09064, std: 0.008975, worst: 0.1009, n: 3}
    epe_px: {max: 0.47724917577348774, mean: 0.2894, std: 0.06262, worst: 0.3589, n: 3}
    epe_px[0.3-1m]: {max: 0.4767449234262618, mean: 0.3943, std: 0.02748, worst: 0.4252, n: 3}
    epe_px[1-2m]: {max: 0.5209148181423937, mean: 0.2561, std: 0.08827, worst: 0.3518, n: 3}
    epe_px[2-3m]: {max: 0.7127198660550578, mean: 0.5816, std: 0.0437, worst: 0.6277, n: 3}
    epe_px[3-4.5m]: {max: 0.4317718661992247, mean: 0.3522, std: 0.02652, worst: 0.3827, n: 3}
    occ_iou: {min: -0.16542698585959745, mean: 0.2134, std: 0.1263, worst: 0.06849, n: 3}
    occ_precision: {min: 0.08347978181936144, mean: 0.6097, std: 0.1754, worst: 0.4545, n: 3}
    occ_recall: {min: -0.3531422087249665, mean: 0.619, std: 0.3241, worst: 0.25, n: 3}
  textureless-wall-v0/v2/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 4.170678474572611, mean: 4.099, std: 0.02391, worst: 4.113, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 3.895541273155353, mean: 3.819, std: 0.02552, worst: 3.834, n: 3}
  textureless-wall-v0/v2/stereo:
    bad0.5_pct: {max: 71.5221125733232, mean: 36.93, std: 11.53, worst: 45.56, n: 3}
    bad1_pct: {max: 24.471428673029855, mean: 21.3, std: 1.056, worst: 22.05, n: 3}
    bad2_pct: {max: 21.825504315358103, mean: 18.64, std: 1.061, worst: 19.29, n: 3}
    bad2_pct[0.3-1m]: {max: 26.27865433447496, mean: 23.15, std: 1.043, worst: 24.29, n: 3}
    bad2_pct[1-2m]: {max: 24.436376427490856, mean: 11.87, std: 4.189, worst: 14.6, n: 3}
    bad2_pct[2-3m]: {max: 80.99297685557599, mean: 44.66, std: 12.11, worst: 58.53, n: 3}
    bad2_pct[3-4.5m]: {max: 73.14445556518112, mean: 56.61, std: 5.512, worst: 62.94, n: 3}
    bad3_pct: {max: 21.476695976562326, mean: 17.91, std: 1.189, worst: 18.67, n: 3}
    confidence_auc: {min: 0.5603472915834327, mean: 0.6125, std: 0.01737, worst: 0.5956, n: 3}
    d1_pct: {max: 21.476695976562326, mean: 17.91, std: 1.189, worst: 18.67, n: 3}
    density_pct: {min: 78.3025123846139, mean: 82.21, std: 1.302, worst: 81.36, n: 3}
    density_pct[0.3-1m]: {min: 80.0, mean: 80.0, std: 0.0, worst: 80.0, n: 3}
    density_pct[1-2m]: {min: 75.56362357250914, mean: 88.13, std: 4.189, worst: 85.4, n: 3}
    density_pct[2-3m]: {min: 19.05257998812467, mean: 56.03, std: 12.32, worst: 41.84, n: 3}
    density_pct[3-4.5m]: {min: 26.75189314693336, mean: 43.5, std: 5.581, worst: 37.07, n: 3}
    depth_abs_bias_pct: {max: 1.1246615780706204, mean: 0.1923, std: 0.3108, worst: 0.551, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.05450201679002921, mean: 0.03354, std: 0.006988, worst: 0.0396,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 1.8056426039283375, mean: 0.2978, std: 0.5026, worst: 0.8782, n: 3}
    depth_abs_bias_pct[2-3m]: {max: 11.154789068597461, mean: 3.262, std: 2.631, worst: 6.014, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.7570020292924221, mean: 0.4263, std: 0.1102, worst: 0.5436, n: 3}
    depth_absrel: {max: 0.019605754932282345, mean: 0.01292, std: 0.00223, worst: 0.01446, n: 3}
    depth_absrel[0.3-1m]: {max: 0.010467720926469623, mean: 0.007571, std: 0.0009657, worst: 0.008591,
      n: 3}
    depth_absrel[1-2m]: {max: 0.023698843431527325, mean: 0.01239, std: 0.003768, worst: 0.01543, n: 3}
    depth_absrel[2-3m]: {max: 0.09489528001871339, mean: 0.05153, std: 0.01445, worst: 0.06505, n: 3}
    depth_absrel[3-4.5m]: {max: 0.05842594017935312, mean: 0.0393, std: 0.006376, worst: 0.04428, n: 3}
    depth_delta1.25_pct: {min: 78.14348909823197, mean: 82.06, std: 1.307, worst: 81.25, n: 3}
    depth_rmse_m: {max: 0.18809593238303596, mean: 0.09984, std: 0.02942, worst: 0.1333, n: 3}
    epe_px: {max: 0.47760624410551894, mean: 0.3022, std: 0.05848, worst: 0.3449, n: 3}
    epe_px[0.3-1m]: {max: 0.5306859138443629, mean: 0.3816, std: 0.04971, worst: 0.4346, n: 3}
    epe_px[1-2m]: {max: 0.5264204091950189, mean: 0.2759, std: 0.08351, worst: 0.338, n: 3}
    epe_px[2-3m]: {max: 1.0732630925769204, mean: 0.6142, std: 0.153, worst: 0.7564, n: 3}
    epe_px[3-4.5m]: {max: 0.5420996694444262, mean: 0.3522, std: 0.06329, worst: 0.4028, n: 3}
    occ_iou: {min: -0.23823762507648938, mean: 0.2012, std: 0.1465, worst: 0.03261, n: 3}
    occ_precision: {min: 0.14209440325418188, mean: 0.6741, std: 0.1774, worst: 0.4769, n: 3}
    occ_recall: {min: 0.13504742914117718, mean: 0.756, std: 0.207, worst: 0.5179, n: 3}
