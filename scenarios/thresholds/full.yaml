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
    bad0.5_pct: {max: 10.45858197998605, mean: 10.46, std: 0.0001702, worst: 10.46, n: 3}
    bad1_pct: {max: 10.457717234208134, mean: 10.46, std: 0.0, worst: 10.46, n: 3}
    bad2_pct: {max: 10.457717234208134, mean: 10.46, std: 0.0, worst: 10.46, n: 3}
    bad2_pct[0.3-1m]: {max: 9.566681940333627, mean: 9.567, std: 0.0, worst: 9.567, n: 3}
    bad2_pct[1-2m]: {max: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    bad2_pct[2-3m]: {max: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    bad2_pct[3-4.5m]: {max: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    bad3_pct: {max: 10.457717234208134, mean: 10.46, std: 0.0, worst: 10.46, n: 3}
    d1_pct: {max: 10.457717234208134, mean: 10.46, std: 0.0, worst: 10.46, n: 3}
    density_pct: {min: 89.54228276579187, mean: 89.54, std: 0.0, worst: 89.54, n: 3}
    density_pct[0.3-1m]: {min: 90.43331805966638, mean: 90.43, std: 0.0, worst: 90.43, n: 3}
    density_pct[1-2m]: {min: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    density_pct[2-3m]: {min: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    density_pct[3-4.5m]: {min: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    depth_abs_bias_pct: {max: 0.0010675985162087935, mean: 0.0002984, std: 0.0002564, worst: 0.0005423,
      n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.0010675985162087935, mean: 0.0002984, std: 0.0002564, worst: 0.0005423,
      n: 3}
    depth_absrel: {max: 0.000408676546764155, mean: 0.0003837, std: 8.337e-06, worst: 0.0003928, n: 3}
    depth_absrel[0.3-1m]: {max: 0.000408676546764155, mean: 0.0003837, std: 8.337e-06, worst: 0.0003928,
      n: 3}
    depth_delta1.25_pct: {min: 89.54228276579187, mean: 89.54, std: 0.0, worst: 89.54, n: 3}
    depth_rmse_m: {max: 0.00026556118268983135, mean: 0.0002511, std: 4.829e-06, worst: 0.0002564, n: 3}
    epe_px: {max: 0.028122642122224366, mean: 0.0264, std: 0.0005756, worst: 0.02703, n: 3}
    epe_px[0.3-1m]: {max: 0.028122642122224366, mean: 0.0264, std: 0.0005756, worst: 0.02703, n: 3}
    occ_iou: {min: 0.4074074074074074, mean: 0.4074, std: 0.0, worst: 0.4074, n: 3}
    occ_precision: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    occ_recall: {min: 0.8518518518518513, mean: 0.8519, std: 1.36e-16, worst: 0.8519, n: 3}
  box-0.5m-v0/v1/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 2.3357987624268186, mean: 2.08, std: 0.08537, worst: 2.135, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 2.2937944951879348, mean: 2.033, std: 0.08704, worst: 2.084, n: 3}
  box-0.5m-v0/v1/stereo:
    bad0.5_pct: {max: 20.06899207642955, mean: 13.77, std: 2.099, worst: 15.29, n: 3}
    bad1_pct: {max: 16.091660830828626, mean: 12.48, std: 1.203, worst: 13.38, n: 3}
    bad2_pct: {max: 13.484563473020332, mean: 11.68, std: 0.6019, worst: 12.06, n: 3}
    bad2_pct[0.3-1m]: {max: 15.743767780945182, mean: 12.18, std: 1.187, worst: 13.38, n: 3}
    bad2_pct[1-2m]: {max: 7.920111606680654, mean: 1.8, std: 2.04, worst: 4.02, n: 3}
    bad2_pct[2-3m]: {max: 118.09159656060378, mean: 33.19, std: 28.3, worst: 55.06, n: 3}
    bad2_pct[3-4.5m]: {max: 31.07945862637753, mean: 8.354, std: 7.575, worst: 16.46, n: 3}
    bad3_pct: {max: 13.050781198780115, mean: 11.49, std: 0.5214, worst: 11.94, n: 3}
    confidence_auc: {min: 0.7174115874044796, mean: 0.8976, std: 0.06005, worst: 0.8287, n: 3}
    d1_pct: {max: 13.050781198780115, mean: 11.49, std: 0.5214, worst: 11.94, n: 3}
    density_pct: {min: 86.92560174343137, mean: 88.6, std: 0.5565, worst: 88.14, n: 3}
    density_pct[0.3-1m]: {min: 84.7198813084469, mean: 87.95, std: 1.077, worst: 86.89, n: 3}
    density_pct[1-2m]: {min: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    density_pct[2-3m]: {min: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    density_pct[3-4.5m]: {min: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    depth_abs_bias_pct: {max: 0.003974184818796581, mean: 0.001275, std: 0.0008997, worst: 0.002048, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.004047500744689996, mean: 0.001294, std: 0.0009178, worst: 0.002086,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.32458231388032943, mean: 0.1094, std: 0.07174, worst: 0.1542, n: 3}
    depth_abs_bias_pct[2-3m]: {max: 34.545062135488045, mean: 9.613, std: 8.311, worst: 18.86, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.8154215484884432, mean: 0.2005, std: 0.205, worst: 0.4366, n: 3}
    depth_absrel: {max: 0.006871197260804424, mean: 0.002753, std: 0.001373, worst: 0.004327, n: 3}
    depth_absrel[0.3-1m]: {max: 0.0016532613291082995, mean: 0.0008569, std: 0.0002654, worst: 0.001037,
      n: 3}
    depth_absrel[1-2m]: {max: 0.06757057322572264, mean: 0.02258, std: 0.015, worst: 0.03648, n: 3}
    depth_absrel[2-3m]: {max: 0.5246294998491665, mean: 0.1816, std: 0.1143, worst: 0.2769, n: 3}
    depth_absrel[3-4.5m]: {max: 0.21809246953525274, mean: 0.08064, std: 0.04582, worst: 0.1335, n: 3}
    depth_delta1.25_pct: {min: 86.8237435610593, mean: 88.44, std: 0.5388, worst: 88.04, n: 3}
    depth_rmse_m: {max: 0.1407431374952462, mean: 0.08004, std: 0.02023, worst: 0.0946, n: 3}
    epe_px: {max: 0.10010546435517115, mean: 0.0823, std: 0.005935, worst: 0.08653, n: 3}
    epe_px[0.3-1m]: {max: 0.09991380425842833, mean: 0.0546, std: 0.0151, worst: 0.06618, n: 3}
    epe_px[1-2m]: {max: 4.254667889156164, mean: 0.8994, std: 1.118, worst: 2.184, n: 3}
    epe_px[2-3m]: {max: 7.464850066324864, mean: 2.399, std: 1.689, worst: 4.029, n: 3}
    epe_px[3-4.5m]: {max: 13.415230868574316, mean: 2.543, std: 3.624, worst: 6.728, n: 3}
    occ_iou: {min: 0.1333333333333333, mean: 0.4333, std: 0.1, worst: 0.3333, n: 3}
    occ_precision: {min: 0.28987488058569266, mean: 0.8422, std: 0.1841, worst: 0.6296, n: 3}
    occ_recall: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
  box-0.5m-v0/v2/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 2.224707263284605, mean: 2.174, std: 0.01691, worst: 2.194, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 2.171709052235409, mean: 2.118, std: 0.01777, worst: 2.138, n: 3}
  box-0.5m-v0/v2/stereo:
    bad0.5_pct: {max: 26.070419903458863, mean: 14.0, std: 4.023, worst: 18.26, n: 3}
    bad1_pct: {max: 19.57678910385527, mean: 12.26, std: 2.439, worst: 14.98, n: 3}
    bad2_pct: {max: 10.337010501259002, mean: 10.25, std: 0.02966, worst: 10.27, n: 3}
    bad2_pct[0.3-1m]: {max: 14.185909316290555, mean: 9.935, std: 1.417, worst: 10.77, n: 3}
    bad2_pct[1-2m]: {max: 206.53841409022107, mean: 33.33, std: 57.74, worst: 100.0, n: 3}
    bad2_pct[2-3m]: {max: 205.14037863597196, mean: 34.24, std: 56.97, worst: 100.0, n: 3}
    bad2_pct[3-4.5m]: {max: 205.20265164480253, mean: 34.2, std: 57.0, worst: 100.0, n: 3}
    bad3_pct: {max: 10.692413812716625, mean: 10.12, std: 0.1918, worst: 10.27, n: 3}
    d1_pct: {max: 10.692413812716625, mean: 10.12, std: 0.1918, worst: 10.27, n: 3}
    density_pct: {min: 89.30362531438129, mean: 89.88, std: 0.1934, worst: 89.73, n: 3}
    density_pct[0.3-1m]: {min: 86.18088542147099, mean: 90.17, std: 1.33, worst: 89.29, n: 3}
    density_pct[1-2m]: {min: -106.53841409022108, mean: 66.67, std: 57.74, worst: 0.0, n: 3}
    density_pct[2-3m]: {min: -106.53841409022108, mean: 66.67, std: 57.74, worst: 0.0, n: 3}
    density_pct[3-4.5m]: {min: -106.53841409022108, mean: 66.67, std: 57.74, worst: 0.0, n: 3}
    depth_abs_bias_pct: {max: 0.020924448550802208, mean: 0.005732, std: 0.005064, worst: 0.01095, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.021062412099303467, mean: 0.005804, std: 0.005086, worst: 0.011,
      n: 3}
    depth_absrel: {max: 0.006362571706748784, mean: 0.001866, std: 0.001499, worst: 0.003381, n: 3}
    depth_absrel[0.3-1m]: {max: 0.0033478276072776013, mean: 0.001064, std: 0.0007612, worst: 0.001887,
      n: 3}
    depth_delta1.25_pct: {min: 89.39418554169184, mean: 89.85, std: 0.1519, worst: 89.73, n: 3}
    depth_rmse_m: {max: 0.11202269151442124, mean: 0.02983, std: 0.0274, worst: 0.05435, n: 3}
    epe_px: {max: 0.26798479752322746, mean: 0.08252, std: 0.06182, worst: 0.1488, n: 3}
    epe_px[0.3-1m]: {max: 0.2528166158717868, mean: 0.07796, std: 0.05828, worst: 0.1412, n: 3}
    occ_iou: {min: 0.2893986690690677, mean: 0.4059, std: 0.03884, worst: 0.3704, n: 3}
    occ_precision: {min: 0.44540344051418246, mean: 0.8472, std: 0.1339, worst: 0.75, n: 3}
    occ_recall: {min: 0.735362616948578, mean: 0.9002, std: 0.05496, worst: 0.8519, n: 3}
  box-1m-v0/v0/episode-oracle:
    collision_moving_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_static_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    distance_to_goal_m: {max: 0.22826335550526622, mean: 0.2283, std: 0.0, worst: 0.2283, n: 3}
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
  box-1m-v0/v0/episode-stereo:
    bad2_pct_mean: {max: 6.4177620166409355, mean: 5.885, std: 0.1776, worst: 6.078, n: 3}
    collision_moving_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_static_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    density_pct_mean: {min: 94.21350524871144, mean: 94.68, std: 0.1554, worst: 94.51, n: 3}
    distance_to_goal_m: {max: 0.21767384106406185, mean: 0.214, std: 0.001215, worst: 0.2154, n: 3}
    epe_px_mean: {max: 0.21420448402635797, mean: 0.1927, std: 0.007155, worst: 0.2009, n: 3}
    failure_calibration_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_perception_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_planning_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    left_world_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    min_clearance_m: {min: 0.09344564838816179, mean: 0.1137, std: 0.006768, worst: 0.1059, n: 3}
    occ_iou_mean: {min: 0.4415547247863085, mean: 0.4536, std: 0.00401, worst: 0.4499, n: 3}
    occ_precision_final: {min: 0.9634333569215965, mean: 0.9731, std: 0.003228, worst: 0.9703, n: 3}
    occ_precision_mean: {min: 0.9643967572987301, mean: 0.9788, std: 0.004801, worst: 0.9733, n: 3}
    occ_recall_final: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    occ_recall_mean: {min: 0.9537040206393189, mean: 0.9734, std: 0.006556, worst: 0.969, n: 3}
    path_length_m: {max: 2.6017794995851555, mean: 2.447, std: 0.05161, worst: 2.477, n: 3}
    provisional_steps: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    recoveries: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    reward_total: {min: 11.129056951890828, mean: 11.22, std: 0.03008, worst: 11.18, n: 3}
    safety_stops: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    spl: {min: 0.8591109721632993, mean: 0.9179, std: 0.0196, worst: 0.9066, n: 3}
    spl_vs_oracle: {min: 0.9598508680401892, mean: 1.026, std: 0.0219, worst: 1.013, n: 3}
    stopped_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    success_rate: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    time_to_goal_s: {max: 8.33269207045063, mean: 7.467, std: 0.2887, worst: 7.8, n: 3}
    timeout_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
  box-1m-v0/v0/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 2.564213562373095, mean: 2.564, std: 0.0, worst: 2.564, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 2.46684896504512, mean: 2.467, std: 0.0, worst: 2.467, n: 3}
  box-1m-v0/v0/stereo:
    bad0.5_pct: {max: 12.731007704273805, mean: 12.4, std: 0.1107, worst: 12.48, n: 3}
    bad1_pct: {max: 9.55289084846153, mean: 9.122, std: 0.1435, worst: 9.232, n: 3}
    bad2_pct: {max: 4.9364934760394865, mean: 4.621, std: 0.1053, worst: 4.729, n: 3}
    bad2_pct[0.3-1m]: {max: 4.461332017578985, mean: 3.982, std: 0.1596, worst: 4.119, n: 3}
    bad2_pct[1-2m]: {max: 8.388769478950593, mean: 8.351, std: 0.0126, worst: 8.362, n: 3}
    bad2_pct[2-3m]: {max: 7.052856167769475, mean: 5.611, std: 0.4805, worst: 5.976, n: 3}
    bad2_pct[3-4.5m]: {max: 19.285486380456657, mean: 17.08, std: 0.7344, worst: 17.93, n: 3}
    bad3_pct: {max: 3.6284361955479225, mean: 3.392, std: 0.0789, worst: 3.474, n: 3}
    confidence_auc: {min: 0.6599962678330304, mean: 0.6805, std: 0.006835, worst: 0.6751, n: 3}
    d1_pct: {max: 3.6284361955479225, mean: 3.392, std: 0.0789, worst: 3.474, n: 3}
    density_pct: {min: 96.754500330644, mean: 96.78, std: 0.007726, worst: 96.77, n: 3}
    density_pct[0.3-1m]: {min: 97.39736530986704, mean: 97.4, std: 0.001357, worst: 97.4, n: 3}
    density_pct[1-2m]: {min: 91.60653101087844, mean: 91.65, std: 0.01496, worst: 91.64, n: 3}
    density_pct[2-3m]: {min: 95.27951961896024, mean: 95.55, std: 0.08853, worst: 95.44, n: 3}
    density_pct[3-4.5m]: {min: 82.6158117196866, mean: 83.36, std: 0.2496, worst: 83.09, n: 3}
    depth_abs_bias_pct: {max: 0.01352256996041547, mean: 0.009668, std: 0.001285, worst: 0.01103, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.011004037265518114, mean: 0.007308, std: 0.001232, worst: 0.008708,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.021287022950974867, mean: 0.01171, std: 0.003193, worst: 0.01492,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 9.327869736183525, mean: 3.423, std: 1.968, worst: 4.645, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 1.0894921639068356, mean: 0.4046, std: 0.2283, worst: 0.6472, n: 3}
    depth_absrel: {max: 0.009961910101162581, mean: 0.009802, std: 5.325e-05, worst: 0.009843, n: 3}
    depth_absrel[0.3-1m]: {max: 0.003455372310720244, mean: 0.00331, std: 4.832e-05, worst: 0.003339,
      n: 3}
    depth_absrel[1-2m]: {max: 0.00802653659472582, mean: 0.005711, std: 0.000772, worst: 0.006582, n: 3}
    depth_absrel[2-3m]: {max: 0.07526837849830814, mean: 0.05233, std: 0.007647, worst: 0.05809, n: 3}
    depth_absrel[3-4.5m]: {max: 0.05039042425155113, mean: 0.04412, std: 0.00209, worst: 0.04627, n: 3}
    depth_delta1.25_pct: {min: 96.25510573114049, mean: 96.29, std: 0.01009, worst: 96.28, n: 3}
    depth_rmse_m: {max: 0.20446504563840126, mean: 0.145, std: 0.01982, worst: 0.1678, n: 3}
    epe_px: {max: 0.1975311807474675, mean: 0.1845, std: 0.004335, worst: 0.189, n: 3}
    epe_px[0.3-1m]: {max: 0.16631142730080584, mean: 0.1576, std: 0.002888, worst: 0.1595, n: 3}
    epe_px[1-2m]: {max: 0.16100672953445272, mean: 0.1201, std: 0.01362, worst: 0.1356, n: 3}
    epe_px[2-3m]: {max: 0.8974598127247895, mean: 0.6318, std: 0.08855, worst: 0.69, n: 3}
    epe_px[3-4.5m]: {max: 0.4668142291699641, mean: 0.4013, std: 0.02182, worst: 0.4208, n: 3}
    occ_iou: {min: 0.16876013862564526, mean: 0.25, std: 0.02707, worst: 0.2297, n: 3}
    occ_precision: {min: 0.29540936948527136, mean: 0.502, std: 0.06886, worst: 0.459, n: 3}
    occ_recall: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
  box-1m-v0/v1/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 2.740222943972527, mean: 2.55, std: 0.06327, worst: 2.606, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 2.624294115941024, mean: 2.434, std: 0.06344, worst: 2.474, n: 3}
  box-1m-v0/v1/stereo:
    bad0.5_pct: {max: 20.700997929336786, mean: 13.24, std: 2.488, worst: 15.32, n: 3}
    bad1_pct: {max: 14.980384954836625, mean: 9.568, std: 1.804, worst: 10.92, n: 3}
    bad2_pct: {max: 7.218786345904933, mean: 4.936, std: 0.761, worst: 5.394, n: 3}
    bad2_pct[0.3-1m]: {max: 9.263482383536909, mean: 5.209, std: 1.351, worst: 6.603, n: 3}
    bad2_pct[1-2m]: {max: 7.535343047665894, mean: 4.061, std: 1.158, worst: 5.024, n: 3}
    bad2_pct[2-3m]: {max: 17.468463276152885, mean: 6.923, std: 3.515, worst: 10.98, n: 3}
    bad2_pct[3-4.5m]: {max: 19.892764944116355, mean: 16.84, std: 1.017, worst: 17.88, n: 3}
    bad3_pct: {max: 4.208790140285381, mean: 3.53, std: 0.2261, worst: 3.688, n: 3}
    confidence_auc: {min: 0.6080073212904373, mean: 0.6778, std: 0.02326, worst: 0.6517, n: 3}
    d1_pct: {max: 4.208790140285381, mean: 3.53, std: 0.2261, worst: 3.688, n: 3}
    density_pct: {min: 96.73548062802195, mean: 96.78, std: 0.01616, worst: 96.77, n: 3}
    density_pct[0.3-1m]: {min: 95.85940307074077, mean: 96.93, std: 0.3572, worst: 96.52, n: 3}
    density_pct[1-2m]: {min: 92.460838981698, mean: 95.94, std: 1.16, worst: 94.98, n: 3}
    density_pct[2-3m]: {min: 95.12954940479946, mean: 95.63, std: 0.1662, worst: 95.44, n: 3}
    density_pct[3-4.5m]: {min: 81.04671136124857, mean: 83.81, std: 0.9201, worst: 83.21, n: 3}
    depth_abs_bias_pct: {max: 0.0059505177148457475, mean: 0.004413, std: 0.0005126, worst: 0.004988,
      n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.006692276236784861, mean: 0.002009, std: 0.001561, worst: 0.003224,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.01809189415590154, mean: 0.009099, std: 0.002998, worst: 0.01213,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 9.271388845148131, mean: 3.042, std: 2.076, worst: 4.627, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.5683955762375024, mean: 0.2205, std: 0.1159, worst: 0.2983, n: 3}
    depth_absrel: {max: 0.016391567290184473, mean: 0.01033, std: 0.002021, worst: 0.01191, n: 3}
    depth_absrel[0.3-1m]: {max: 0.0072721024342024335, mean: 0.004124, std: 0.001049, worst: 0.005058,
      n: 3}
    depth_absrel[1-2m]: {max: 0.0065307870427166615, mean: 0.003534, std: 0.0009989, worst: 0.004635,
      n: 3}
    depth_absrel[2-3m]: {max: 0.10411863815171862, mean: 0.05174, std: 0.01746, worst: 0.06859, n: 3}
    depth_absrel[3-4.5m]: {max: 0.07352513151834561, mean: 0.04433, std: 0.009733, worst: 0.05299, n: 3}
    depth_delta1.25_pct: {min: 95.76800074643147, mean: 96.27, std: 0.168, worst: 96.14, n: 3}
    depth_rmse_m: {max: 0.19759299511587483, mean: 0.1382, std: 0.01978, worst: 0.1546, n: 3}
    epe_px: {max: 0.32179252879688997, mean: 0.1956, std: 0.04206, worst: 0.2234, n: 3}
    epe_px[0.3-1m]: {max: 0.3587635626355856, mean: 0.1995, std: 0.05308, worst: 0.2479, n: 3}
    epe_px[1-2m]: {max: 0.13869297571224853, mean: 0.07992, std: 0.01959, worst: 0.1011, n: 3}
    epe_px[2-3m]: {max: 1.184855072102843, mean: 0.6195, std: 0.1884, worst: 0.7881, n: 3}
    epe_px[3-4.5m]: {max: 0.672593743770538, mean: 0.3999, std: 0.0909, worst: 0.4782, n: 3}
    occ_iou: {min: 0.17549168244054225, mean: 0.2597, std: 0.02805, worst: 0.2353, n: 3}
    occ_precision: {min: 0.28283232284821536, mean: 0.4869, std: 0.06803, worst: 0.4306, n: 3}
    occ_recall: {min: 0.8748252035816843, mean: 0.9798, std: 0.03499, worst: 0.9394, n: 3}
  box-1m-v0/v2/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 2.6056349186104053, mean: 2.606, std: 4.441e-16, worst: 2.606, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 2.5448079216043307, mean: 2.494, std: 0.01702, worst: 2.513, n: 3}
  box-1m-v0/v2/stereo:
    bad0.5_pct: {max: 19.651934677309804, mean: 13.63, std: 2.006, worst: 15.66, n: 3}
    bad1_pct: {max: 15.014884347721907, mean: 10.09, std: 1.643, worst: 11.8, n: 3}
    bad2_pct: {max: 7.596028687987896, mean: 5.415, std: 0.7269, worst: 6.217, n: 3}
    bad2_pct[0.3-1m]: {max: 8.567959728162378, mean: 5.937, std: 0.8769, worst: 6.924, n: 3}
    bad2_pct[1-2m]: {max: 6.766859846186575, mean: 4.671, std: 0.6986, worst: 5.283, n: 3}
    bad2_pct[2-3m]: {max: 7.277088917021516, mean: 5.322, std: 0.6517, worst: 5.802, n: 3}
    bad2_pct[3-4.5m]: {max: 18.366312746654657, mean: 16.26, std: 0.7031, worst: 16.85, n: 3}
    bad3_pct: {max: 4.361360253192508, mean: 3.865, std: 0.1653, worst: 3.977, n: 3}
    confidence_auc: {min: 0.5382584016264333, mean: 0.752, std: 0.07126, worst: 0.6849, n: 3}
    d1_pct: {max: 4.361360253192508, mean: 3.865, std: 0.1653, worst: 3.977, n: 3}
    density_pct: {min: 96.69781082620324, mean: 96.79, std: 0.03023, worst: 96.76, n: 3}
    density_pct[0.3-1m]: {min: 95.61027189294666, mean: 96.61, std: 0.3316, worst: 96.39, n: 3}
    density_pct[1-2m]: {min: 94.66693405103298, mean: 96.98, std: 0.7701, worst: 96.09, n: 3}
    density_pct[2-3m]: {min: 95.48422903838132, mean: 95.63, std: 0.04718, worst: 95.57, n: 3}
    density_pct[3-4.5m]: {min: 82.35557069705227, mean: 84.19, std: 0.6127, worst: 83.56, n: 3}
    depth_abs_bias_pct: {max: 0.009339728975243725, mean: 0.003852, std: 0.001829, worst: 0.005838, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.027604268482792387, mean: 0.006945, std: 0.006886, worst: 0.01484,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.00653901976322756, mean: 0.004122, std: 0.0008057, worst: 0.005014,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 11.760897880965157, mean: 3.226, std: 2.845, worst: 6.017, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 1.1627080939664094, mean: 0.3512, std: 0.2705, worst: 0.5519, n: 3}
    depth_absrel: {max: 0.01524022753824608, mean: 0.01076, std: 0.001493, worst: 0.01235, n: 3}
    depth_absrel[0.3-1m]: {max: 0.007622206723642997, mean: 0.004869, std: 0.0009176, worst: 0.005925,
      n: 3}
    depth_absrel[1-2m]: {max: 0.00985172185132388, mean: 0.00515, std: 0.001567, worst: 0.006524, n: 3}
    depth_absrel[2-3m]: {max: 0.09930590440027179, mean: 0.04769, std: 0.0172, worst: 0.06074, n: 3}
    depth_absrel[3-4.5m]: {max: 0.06528038225959386, mean: 0.04324, std: 0.007347, worst: 0.04844, n: 3}
    depth_delta1.25_pct: {min: 95.91350557698443, mean: 96.33, std: 0.1405, worst: 96.21, n: 3}
    depth_rmse_m: {max: 0.17767054308582775, mean: 0.1325, std: 0.01507, worst: 0.1446, n: 3}
    epe_px: {max: 0.32217109803145505, mean: 0.2159, std: 0.03541, worst: 0.2548, n: 3}
    epe_px[0.3-1m]: {max: 0.3474379477672571, mean: 0.2236, std: 0.0413, worst: 0.2686, n: 3}
    epe_px[1-2m]: {max: 0.30556653043971405, mean: 0.14, std: 0.05518, worst: 0.1832, n: 3}
    epe_px[2-3m]: {max: 1.205989144845785, mean: 0.5833, std: 0.2076, worst: 0.7453, n: 3}
    epe_px[3-4.5m]: {max: 0.6119688026040968, mean: 0.3909, std: 0.07369, worst: 0.4454, n: 3}
    occ_iou: {min: 0.1876514495706445, mean: 0.2728, std: 0.02838, worst: 0.2444, n: 3}
    occ_precision: {min: 0.41083705089131595, mean: 0.517, std: 0.03539, worst: 0.4933, n: 3}
    occ_recall: {min: 0.9360105096137105, mean: 0.9822, std: 0.0154, worst: 0.973, n: 3}
  box-2m-v0/v0/episode-oracle:
    collision_moving_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_static_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    distance_to_goal_m: {max: 0.23308309657022264, mean: 0.2331, std: 0.0, worst: 0.2331, n: 3}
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
  box-2m-v0/v0/episode-stereo:
    bad2_pct_mean: {max: 6.107667464730903, mean: 5.98, std: 0.04264, worst: 6.025, n: 3}
    collision_moving_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_static_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    density_pct_mean: {min: 94.5200360334881, mean: 94.68, std: 0.05233, worst: 94.62, n: 3}
    distance_to_goal_m: {max: 0.26273735526920616, mean: 0.2405, std: 0.007405, worst: 0.2448, n: 3}
    epe_px_mean: {max: 0.20721017000260605, mean: 0.1976, std: 0.003201, worst: 0.2004, n: 3}
    failure_calibration_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_perception_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_planning_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    left_world_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    min_clearance_m: {min: 0.09015530042128311, mean: 0.1273, std: 0.01239, worst: 0.113, n: 3}
    occ_iou_mean: {min: 0.4698384083613799, mean: 0.4729, std: 0.00102, worst: 0.4722, n: 3}
    occ_precision_final: {min: 0.9705762705153599, mean: 0.9848, std: 0.004754, worst: 0.9799, n: 3}
    occ_precision_mean: {min: 0.9759845005198413, mean: 0.9823, std: 0.002119, worst: 0.9807, n: 3}
    occ_recall_final: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    occ_recall_mean: {min: 0.9826620864573757, mean: 0.9834, std: 0.0002319, worst: 0.9831, n: 3}
    path_length_m: {max: 3.322384428451678, mean: 3.322, std: 1.122e-06, worst: 3.322, n: 3}
    provisional_steps: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    recoveries: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    reward_total: {min: 12.117262644730792, mean: 12.14, std: 0.007405, worst: 12.14, n: 3}
    safety_stops: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    spl: {min: 0.9588880955393869, mean: 0.9589, std: 3.239e-07, worst: 0.9589, n: 3}
    spl_vs_oracle: {min: 1.0092233532839168, mean: 1.009, std: 3.409e-07, worst: 1.009, n: 3}
    stopped_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    success_rate: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    time_to_goal_s: {max: 7.999999999999562, mean: 8.0, std: 0.0, worst: 8.0, n: 3}
    timeout_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
  box-2m-v0/v0/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 3.5642135623730944, mean: 3.564, std: 0.0, worst: 3.564, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 3.4048562501747557, mean: 3.405, std: 0.0, worst: 3.405, n: 3}
  box-2m-v0/v0/stereo:
    bad0.5_pct: {max: 16.931084468032488, mean: 16.09, std: 0.2812, worst: 16.39, n: 3}
    bad1_pct: {max: 12.432077554320339, mean: 11.75, std: 0.2286, worst: 11.95, n: 3}
    bad2_pct: {max: 5.907109727662423, mean: 5.655, std: 0.08399, worst: 5.752, n: 3}
    bad2_pct[0.3-1m]: {max: 12.260510429943995, mean: 10.94, std: 0.4387, worst: 11.32, n: 3}
    bad2_pct[1-2m]: {max: 2.684969820598391, mean: 2.67, std: 0.00495, worst: 2.675, n: 3}
    bad2_pct[2-3m]: {max: 2.3046376268884, mean: 2.183, std: 0.04046, worst: 2.213, n: 3}
    bad2_pct[3-4.5m]: {max: 14.640294951241287, mean: 13.0, std: 0.5473, worst: 13.63, n: 3}
    bad3_pct: {max: 4.10188276121146, mean: 3.951, std: 0.0502, worst: 4.004, n: 3}
    confidence_auc: {min: 0.47097520622238886, mean: 0.4837, std: 0.004234, worst: 0.4795, n: 3}
    d1_pct: {max: 4.10188276121146, mean: 3.951, std: 0.0502, worst: 4.004, n: 3}
    density_pct: {min: 96.22580596462011, mean: 96.25, std: 0.008594, worst: 96.24, n: 3}
    density_pct[0.3-1m]: {min: 92.84751064525669, mean: 92.86, std: 0.003729, worst: 92.86, n: 3}
    density_pct[1-2m]: {min: 97.31503017940162, mean: 97.33, std: 0.00495, worst: 97.32, n: 3}
    density_pct[2-3m]: {min: 98.14323410455471, mean: 98.26, std: 0.03818, worst: 98.21, n: 3}
    density_pct[3-4.5m]: {min: 86.78440899820612, mean: 87.35, std: 0.1897, worst: 87.15, n: 3}
    depth_abs_bias_pct: {max: 0.03499221319885363, mean: 0.02813, std: 0.002288, worst: 0.02947, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.04463112991544194, mean: 0.0336, std: 0.003678, worst: 0.03784,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.029572306096343173, mean: 0.02372, std: 0.001951, worst: 0.02596,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.329409778137711, mean: 0.2284, std: 0.03368, worst: 0.2661, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.630361439889247, mean: 0.3941, std: 0.07876, worst: 0.4452, n: 3}
    depth_absrel: {max: 0.016182475086727783, mean: 0.01489, std: 0.0004324, worst: 0.01532, n: 3}
    depth_absrel[0.3-1m]: {max: 0.008357877665162758, mean: 0.007907, std: 0.0001504, worst: 0.008003,
      n: 3}
    depth_absrel[1-2m]: {max: 0.004161343143299287, mean: 0.003491, std: 0.0002234, worst: 0.003733, n: 3}
    depth_absrel[2-3m]: {max: 0.03824350265622872, mean: 0.02968, std: 0.002853, worst: 0.03286, n: 3}
    depth_absrel[3-4.5m]: {max: 0.050958380380907435, mean: 0.04499, std: 0.001989, worst: 0.0469, n: 3}
    depth_delta1.25_pct: {min: 95.1052093595812, mean: 95.31, std: 0.06691, worst: 95.24, n: 3}
    depth_rmse_m: {max: 0.19631218669014217, mean: 0.1802, std: 0.005366, worst: 0.1863, n: 3}
    epe_px: {max: 0.24836341607183476, mean: 0.2377, std: 0.003565, worst: 0.24, n: 3}
    epe_px[0.3-1m]: {max: 0.4249084355886909, mean: 0.3989, std: 0.008671, worst: 0.4042, n: 3}
    epe_px[1-2m]: {max: 0.08146922375043238, mean: 0.07092, std: 0.003516, worst: 0.07478, n: 3}
    epe_px[2-3m]: {max: 0.46696410808068706, mean: 0.3634, std: 0.03453, worst: 0.4001, n: 3}
    epe_px[3-4.5m]: {max: 0.47186263569796844, mean: 0.4104, std: 0.02048, worst: 0.4289, n: 3}
    occ_iou: {min: 0.12370942798830664, mean: 0.28, std: 0.0521, worst: 0.2432, n: 3}
    occ_precision: {min: 0.2194856960381138, mean: 0.608, std: 0.1295, worst: 0.5161, n: 3}
    occ_recall: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
  box-2m-v0/v0/stereo@camera_yaw=0:
    bad0.5_pct: {max: 16.41180396030482, mean: 16.03, std: 0.1271, worst: 16.12, n: 3}
    bad1_pct: {max: 12.313278379000018, mean: 11.71, std: 0.2007, worst: 11.9, n: 3}
    bad2_pct: {max: 5.972096441927674, mean: 5.624, std: 0.116, worst: 5.758, n: 3}
    bad2_pct[0.3-1m]: {max: 12.413322495882328, mean: 10.85, std: 0.5201, worst: 11.34, n: 3}
    bad2_pct[1-2m]: {max: 3.0250877548808193, mean: 2.996, std: 0.009543, worst: 3.007, n: 3}
    bad2_pct[2-3m]: {max: 2.022157304365814, mean: 1.644, std: 0.126, worst: 1.789, n: 3}
    bad2_pct[3-4.5m]: {max: 14.637199174813016, mean: 13.07, std: 0.5235, worst: 13.67, n: 3}
    bad3_pct: {max: 4.119242009158113, mean: 3.942, std: 0.05921, worst: 4.007, n: 3}
    confidence_auc: {min: 0.45344006820976046, mean: 0.4722, std: 0.006255, worst: 0.4655, n: 3}
    d1_pct: {max: 4.119242009158113, mean: 3.942, std: 0.05921, worst: 4.007, n: 3}
    density_pct: {min: 96.23408572717469, mean: 96.25, std: 0.005939, worst: 96.25, n: 3}
    density_pct[0.3-1m]: {min: 92.8561215203937, mean: 92.86, std: 0.002222, worst: 92.86, n: 3}
    density_pct[1-2m]: {min: 96.97491224511917, mean: 97.0, std: 0.009543, worst: 96.99, n: 3}
    density_pct[2-3m]: {min: 98.64784617068862, mean: 98.73, std: 0.02733, worst: 98.7, n: 3}
    density_pct[3-4.5m]: {min: 86.80647328069483, mean: 87.35, std: 0.1828, worst: 87.16, n: 3}
    depth_abs_bias_pct: {max: 0.060041286219049, mean: 0.04295, std: 0.005698, worst: 0.04911, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.04560142472537323, mean: 0.03535, std: 0.003417, worst: 0.0382,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.0569553512536867, mean: 0.04057, std: 0.005461, worst: 0.04579,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.214442788734949, mean: 0.1737, std: 0.01357, worst: 0.1866, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.7549271193100534, mean: 0.5332, std: 0.0739, worst: 0.6104, n: 3}
    depth_absrel: {max: 0.01619135640919637, mean: 0.01506, std: 0.0003778, worst: 0.0154, n: 3}
    depth_absrel[0.3-1m]: {max: 0.00879298641290457, mean: 0.007815, std: 0.0003258, worst: 0.008054,
      n: 3}
    depth_absrel[1-2m]: {max: 0.004469981374289644, mean: 0.003771, std: 0.0002329, worst: 0.004035, n: 3}
    depth_absrel[2-3m]: {max: 0.02906150493031632, mean: 0.02281, std: 0.002083, worst: 0.0252, n: 3}
    depth_absrel[3-4.5m]: {max: 0.05257763572865342, mean: 0.04396, std: 0.002872, worst: 0.04584, n: 3}
    depth_delta1.25_pct: {min: 95.105115113442, mean: 95.3, std: 0.06568, worst: 95.23, n: 3}
    depth_rmse_m: {max: 0.19616013419008368, mean: 0.1809, std: 0.005082, worst: 0.1867, n: 3}
    epe_px: {max: 0.24895411749468233, mean: 0.2382, std: 0.003586, worst: 0.2422, n: 3}
    epe_px[0.3-1m]: {max: 0.4473645931661482, mean: 0.3937, std: 0.01788, worst: 0.4064, n: 3}
    epe_px[1-2m]: {max: 0.08786839040241724, mean: 0.07699, std: 0.003627, worst: 0.08113, n: 3}
    epe_px[2-3m]: {max: 0.3568833062088713, mean: 0.2841, std: 0.02427, worst: 0.3113, n: 3}
    epe_px[3-4.5m]: {max: 0.48882969309775215, mean: 0.4011, std: 0.02923, worst: 0.4203, n: 3}
    occ_iou: {min: 0.23427728875358197, mean: 0.3357, std: 0.03382, worst: 0.2969, n: 3}
    occ_precision: {min: 0.411280308987566, mean: 0.6892, std: 0.09266, worst: 0.5849, n: 3}
    occ_recall: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
  box-2m-v0/v0/stereo@camera_yaw=0.002:
    bad0.5_pct: {max: 95.80510809094002, mean: 94.94, std: 0.2889, worst: 95.16, n: 3}
    bad1_pct: {max: 88.6853967785122, mean: 87.01, std: 0.5586, worst: 87.59, n: 3}
    bad2_pct: {max: 7.792945895260326, mean: 7.437, std: 0.1186, worst: 7.56, n: 3}
    bad2_pct[0.3-1m]: {max: 15.277834085812188, mean: 13.23, std: 0.6815, worst: 13.73, n: 3}
    bad2_pct[1-2m]: {max: 3.12132011931851, mean: 3.081, std: 0.01338, worst: 3.09, n: 3}
    bad2_pct[2-3m]: {max: 1.3864001741652257, mean: 1.294, std: 0.0307, worst: 1.329, n: 3}
    bad2_pct[3-4.5m]: {max: 30.85235969225144, mean: 22.86, std: 2.665, worst: 25.01, n: 3}
    bad3_pct: {max: 4.889102064499433, mean: 4.625, std: 0.08802, worst: 4.716, n: 3}
    confidence_auc: {min: 0.5779714962645423, mean: 0.6019, std: 0.007991, worst: 0.5933, n: 3}
    d1_pct: {max: 4.889102064499433, mean: 4.625, std: 0.08802, worst: 4.716, n: 3}
    density_pct: {min: 96.23612135663818, mean: 96.24, std: 0.0004047, worst: 96.24, n: 3}
    density_pct[0.3-1m]: {min: 92.81682355047921, mean: 92.84, std: 0.007786, worst: 92.83, n: 3}
    density_pct[1-2m]: {min: 96.9612817443502, mean: 96.97, std: 0.003463, worst: 96.97, n: 3}
    density_pct[2-3m]: {min: 98.66450067389277, mean: 98.73, std: 0.02343, worst: 98.71, n: 3}
    density_pct[3-4.5m]: {min: 86.95795315586493, mean: 87.07, std: 0.03763, worst: 87.03, n: 3}
    depth_abs_bias_pct: {max: 5.858748166300461, mean: 5.824, std: 0.01174, worst: 5.836, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 2.738555535397039, mean: 2.704, std: 0.0116, worst: 2.714, n: 3}
    depth_abs_bias_pct[1-2m]: {max: 5.106565563930538, mean: 5.021, std: 0.02848, worst: 5.047, n: 3}
    depth_abs_bias_pct[2-3m]: {max: 6.205498838300489, mean: 6.165, std: 0.01351, worst: 6.18, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 14.171084196605745, mean: 12.54, std: 0.5425, worst: 13.02, n: 3}
    depth_absrel: {max: 0.08464392061099912, mean: 0.08456, std: 2.807e-05, worst: 0.08458, n: 3}
    depth_absrel[0.3-1m]: {max: 0.02772612243535149, mean: 0.02643, std: 0.0004331, worst: 0.02683, n: 3}
    depth_absrel[1-2m]: {max: 0.05122765617873272, mean: 0.05072, std: 0.0001692, worst: 0.05082, n: 3}
    depth_absrel[2-3m]: {max: 0.06131986967508996, mean: 0.05744, std: 0.001293, worst: 0.05864, n: 3}
    depth_absrel[3-4.5m]: {max: 0.14371648479129417, mean: 0.1284, std: 0.005107, worst: 0.1325, n: 3}
    depth_delta1.25_pct: {min: 92.22964028354774, mean: 92.54, std: 0.1044, worst: 92.47, n: 3}
    depth_rmse_m: {max: 0.5766103555263351, mean: 0.5708, std: 0.001937, worst: 0.573, n: 3}
    epe_px: {max: 1.226597644873932, mean: 1.211, std: 0.005169, worst: 1.216, n: 3}
    epe_px[0.3-1m]: {max: 1.2560067535218495, mean: 1.187, std: 0.02303, worst: 1.209, n: 3}
    epe_px[1-2m]: {max: 1.1793274242655996, mean: 1.171, std: 0.002809, worst: 1.173, n: 3}
    epe_px[2-3m]: {max: 1.0149753799691028, mean: 0.9531, std: 0.02061, worst: 0.9736, n: 3}
    epe_px[3-4.5m]: {max: 1.4648947107367971, mean: 1.279, std: 0.06193, worst: 1.326, n: 3}
    occ_iou: {min: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    occ_precision: {min: 0.0051373518465321795, mean: 0.008722, std: 0.001195, worst: 0.008, n: 3}
    occ_recall: {min: 0.13333333333333333, mean: 0.1333, std: 0.0, worst: 0.1333, n: 3}
  box-2m-v0/v0/stereo@camera_yaw=0.005:
    bad0.5_pct: {max: 99.94540324954885, mean: 99.63, std: 0.1047, worst: 99.75, n: 3}
    bad1_pct: {max: 99.42481185185059, mean: 99.01, std: 0.138, worst: 99.14, n: 3}
    bad2_pct: {max: 95.75441917667307, mean: 95.5, std: 0.0834, worst: 95.59, n: 3}
    bad2_pct[0.3-1m]: {max: 89.8725898963962, mean: 88.78, std: 0.3659, worst: 89.08, n: 3}
    bad2_pct[1-2m]: {max: 99.84213083962044, mean: 99.56, std: 0.09365, worst: 99.62, n: 3}
    bad2_pct[2-3m]: {max: 96.81153212752079, mean: 92.45, std: 1.455, worst: 93.3, n: 3}
    bad2_pct[3-4.5m]: {max: 98.75300621795628, mean: 98.05, std: 0.2327, worst: 98.23, n: 3}
    bad3_pct: {max: 44.57894690324907, mean: 42.94, std: 0.5449, worst: 43.35, n: 3}
    confidence_auc: {min: 0.28419184878167913, mean: 0.3248, std: 0.01352, worst: 0.3109, n: 3}
    d1_pct: {max: 44.57894690324907, mean: 42.94, std: 0.5449, worst: 43.35, n: 3}
    density_pct: {min: 96.39282015595931, mean: 96.4, std: 0.003056, worst: 96.4, n: 3}
    density_pct[0.3-1m]: {min: 92.98800359441543, mean: 93.02, std: 0.01129, worst: 93.01, n: 3}
    density_pct[1-2m]: {min: 97.10130922858067, mean: 97.11, std: 0.003024, worst: 97.11, n: 3}
    density_pct[2-3m]: {min: 98.72930670550593, mean: 98.79, std: 0.02123, worst: 98.77, n: 3}
    density_pct[3-4.5m]: {min: 88.19292354114957, mean: 88.31, std: 0.03894, worst: 88.27, n: 3}
    depth_abs_bias_pct: {max: 14.216208948105047, mean: 14.15, std: 0.02363, worst: 14.17, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 6.289476846430544, mean: 6.153, std: 0.04533, worst: 6.185, n: 3}
    depth_abs_bias_pct[1-2m]: {max: 11.409924628336482, mean: 11.29, std: 0.03904, worst: 11.33, n: 3}
    depth_abs_bias_pct[2-3m]: {max: 14.640499114567003, mean: 14.59, std: 0.01592, worst: 14.61, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 29.078093019377533, mean: 27.84, std: 0.4143, worst: 28.23, n: 3}
    depth_absrel: {max: 0.17609175315079464, mean: 0.1759, std: 7.948e-05, worst: 0.1759, n: 3}
    depth_absrel[0.3-1m]: {max: 0.059560680177678224, mean: 0.05878, std: 0.0002595, worst: 0.05908, n: 3}
    depth_absrel[1-2m]: {max: 0.11711160369546764, mean: 0.1168, std: 0.0001151, worst: 0.1169, n: 3}
    depth_absrel[2-3m]: {max: 0.15664091554809761, mean: 0.152, std: 0.001562, worst: 0.1531, n: 3}
    depth_absrel[3-4.5m]: {max: 0.28663127277149725, mean: 0.278, std: 0.002888, worst: 0.2805, n: 3}
    depth_delta1.25_pct: {min: 65.24458053964777, mean: 65.63, std: 0.1274, worst: 65.52, n: 3}
    depth_rmse_m: {max: 1.086756635133313, mean: 1.084, std: 0.001034, worst: 1.085, n: 3}
    epe_px: {max: 2.96705218110772, mean: 2.955, std: 0.003896, worst: 2.96, n: 3}
    epe_px[0.3-1m]: {max: 2.7776671378615894, mean: 2.734, std: 0.01441, worst: 2.751, n: 3}
    epe_px[1-2m]: {max: 2.8816115469050474, mean: 2.876, std: 0.002035, worst: 2.878, n: 3}
    epe_px[2-3m]: {max: 2.8377352846292427, mean: 2.751, std: 0.02906, worst: 2.774, n: 3}
    epe_px[3-4.5m]: {max: 3.5218533712629068, mean: 3.369, std: 0.05108, worst: 3.411, n: 3}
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
    bad3_pct: {max: 100.05595204442712, mean: 99.9, std: 0.05139, worst: 99.96, n: 3}
    d1_pct: {max: 100.05595204442712, mean: 99.9, std: 0.05139, worst: 99.96, n: 3}
    density_pct: {min: 96.35265515534621, mean: 96.38, std: 0.007464, worst: 96.37, n: 3}
    density_pct[0.3-1m]: {min: 93.01625977195386, mean: 93.04, std: 0.007376, worst: 93.03, n: 3}
    density_pct[1-2m]: {min: 97.04024314887474, mean: 97.08, std: 0.01314, worst: 97.07, n: 3}
    density_pct[2-3m]: {min: 98.75388136749594, mean: 98.78, std: 0.0103, worst: 98.77, n: 3}
    density_pct[3-4.5m]: {min: 86.03058835970677, mean: 86.7, std: 0.2246, worst: 86.5, n: 3}
    depth_abs_bias_pct: {max: 24.996445216980877, mean: 24.93, std: 0.02224, worst: 24.96, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 11.640059042068843, mean: 11.51, std: 0.04385, worst: 11.54, n: 3}
    depth_abs_bias_pct[1-2m]: {max: 21.047411077398326, mean: 21.0, std: 0.01465, worst: 21.02, n: 3}
    depth_abs_bias_pct[2-3m]: {max: 25.40145846396882, mean: 25.35, std: 0.01828, worst: 25.37, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 44.32646427376951, mean: 43.0, std: 0.4409, worst: 43.27, n: 3}
    depth_absrel: {max: 0.2828722552010195, mean: 0.2825, std: 0.0001208, worst: 0.2826, n: 3}
    depth_absrel[0.3-1m]: {max: 0.11320672468168148, mean: 0.1122, std: 0.0003257, worst: 0.1126, n: 3}
    depth_absrel[1-2m]: {max: 0.2102157932014023, mean: 0.2097, std: 0.0001788, worst: 0.2098, n: 3}
    depth_absrel[2-3m]: {max: 0.2707988868049237, mean: 0.2673, std: 0.001167, worst: 0.2683, n: 3}
    depth_absrel[3-4.5m]: {max: 0.4359537701147754, mean: 0.4276, std: 0.002798, worst: 0.4294, n: 3}
    depth_delta1.25_pct: {min: 39.23378037954003, mean: 39.29, std: 0.01779, worst: 39.27, n: 3}
    depth_rmse_m: {max: 1.6011755623956703, mean: 1.599, std: 0.0006473, worst: 1.6, n: 3}
    epe_px: {max: 5.929665706604356, mean: 5.91, std: 0.006678, worst: 5.917, n: 3}
    epe_px[0.3-1m]: {max: 5.612086712977847, mean: 5.549, std: 0.02108, worst: 5.573, n: 3}
    epe_px[1-2m]: {max: 5.804048767209642, mean: 5.788, std: 0.005398, worst: 5.792, n: 3}
    epe_px[2-3m]: {max: 5.672960105571772, mean: 5.581, std: 0.03076, worst: 5.609, n: 3}
    epe_px[3-4.5m]: {max: 6.811934991905601, mean: 6.573, std: 0.07962, worst: 6.624, n: 3}
    occ_iou: {min: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    occ_precision: {min: 0.007628777636360745, mean: 0.01098, std: 0.001118, worst: 0.009901, n: 3}
    occ_recall: {min: 0.0625, mean: 0.1562, std: 0.03125, worst: 0.125, n: 3}
  box-2m-v0/v1/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 3.7402229439725265, mean: 3.55, std: 0.06327, worst: 3.606, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 3.5313478423097324, mean: 3.378, std: 0.05119, worst: 3.41, n: 3}
  box-2m-v0/v1/stereo:
    bad0.5_pct: {max: 25.224318120123364, mean: 16.73, std: 2.831, worst: 18.57, n: 3}
    bad1_pct: {max: 18.92135976768321, mean: 12.21, std: 2.237, worst: 13.7, n: 3}
    bad2_pct: {max: 8.819964895599806, mean: 6.036, std: 0.928, worst: 6.603, n: 3}
    bad2_pct[0.3-1m]: {max: 18.49247703428221, mean: 12.04, std: 2.15, worst: 13.57, n: 3}
    bad2_pct[1-2m]: {max: 3.1856494898539283, mean: 2.655, std: 0.1769, worst: 2.857, n: 3}
    bad2_pct[2-3m]: {max: 6.004966362096836, mean: 2.613, std: 1.131, worst: 3.91, n: 3}
    bad2_pct[3-4.5m]: {max: 13.622853107159312, mean: 12.69, std: 0.3116, worst: 12.95, n: 3}
    bad3_pct: {max: 4.844809800077411, mean: 4.108, std: 0.2456, worst: 4.265, n: 3}
    confidence_auc: {min: 0.3891598251578445, mean: 0.4934, std: 0.03476, worst: 0.4534, n: 3}
    d1_pct: {max: 4.844809800077411, mean: 4.108, std: 0.2456, worst: 4.265, n: 3}
    density_pct: {min: 96.17603450331902, mean: 96.28, std: 0.03604, worst: 96.24, n: 3}
    density_pct[0.3-1m]: {min: 92.83761972707096, mean: 92.86, std: 0.006343, worst: 92.85, n: 3}
    density_pct[1-2m]: {min: 96.81936520106898, mean: 97.35, std: 0.1758, worst: 97.15, n: 3}
    density_pct[2-3m]: {min: 96.87163421942634, mean: 98.15, std: 0.4267, worst: 97.85, n: 3}
    density_pct[3-4.5m]: {min: 85.98305747173178, mean: 87.97, std: 0.662, worst: 87.22, n: 3}
    depth_abs_bias_pct: {max: 0.059121142954606354, mean: 0.01819, std: 0.01364, worst: 0.03133, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.043807407620056305, mean: 0.03035, std: 0.004486, worst: 0.03508,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.06780035292739067, mean: 0.01776, std: 0.01668, worst: 0.03345,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.7752552920345658, mean: 0.2276, std: 0.1825, worst: 0.431, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 1.3911523512632444, mean: 0.4344, std: 0.3189, worst: 0.7244, n: 3}
    depth_absrel: {max: 0.02285989850061764, mean: 0.01542, std: 0.002478, worst: 0.01733, n: 3}
    depth_absrel[0.3-1m]: {max: 0.014920139959470283, mean: 0.00869, std: 0.002077, worst: 0.009975, n: 3}
    depth_absrel[1-2m]: {max: 0.0068898557370414715, mean: 0.004103, std: 0.0009289, worst: 0.005, n: 3}
    depth_absrel[2-3m]: {max: 0.0634965276846817, mean: 0.03012, std: 0.01113, worst: 0.04269, n: 3}
    depth_absrel[3-4.5m]: {max: 0.07575048084659769, mean: 0.04539, std: 0.01012, worst: 0.05526, n: 3}
    depth_delta1.25_pct: {min: 94.66616028719766, mean: 95.3, std: 0.21, worst: 95.1, n: 3}
    depth_rmse_m: {max: 0.2360483400608203, mean: 0.1857, std: 0.01679, worst: 0.2022, n: 3}
    epe_px: {max: 0.4100583405831165, mean: 0.2544, std: 0.05188, worst: 0.2878, n: 3}
    epe_px[0.3-1m]: {max: 0.746249154247518, mean: 0.4382, std: 0.1027, worst: 0.5005, n: 3}
    epe_px[1-2m]: {max: 0.13804940924534623, mean: 0.08263, std: 0.01847, worst: 0.1004, n: 3}
    epe_px[2-3m]: {max: 0.7468775343703867, mean: 0.3731, std: 0.1246, worst: 0.5109, n: 3}
    epe_px[3-4.5m]: {max: 0.7117889848701892, mean: 0.4148, std: 0.09899, worst: 0.5106, n: 3}
    occ_iou: {min: 0.24046512678148996, mean: 0.3061, std: 0.02189, worst: 0.2841, n: 3}
    occ_precision: {min: 0.36734693877551017, mean: 0.5816, std: 0.07143, worst: 0.5, n: 3}
    occ_recall: {min: 0.888357614005286, mean: 0.982, std: 0.03121, worst: 0.9459, n: 3}
  box-2m-v0/v2/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 3.605634918610404, mean: 3.606, std: 0.0, worst: 3.606, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 3.4744259576919205, mean: 3.427, std: 0.01565, worst: 3.446, n: 3}
  box-2m-v0/v2/stereo:
    bad0.5_pct: {max: 23.84988246822641, mean: 15.95, std: 2.632, worst: 17.53, n: 3}
    bad1_pct: {max: 17.593725922637883, mean: 11.36, std: 2.077, worst: 12.76, n: 3}
    bad2_pct: {max: 8.868235648377816, mean: 5.659, std: 1.07, worst: 6.483, n: 3}
    bad2_pct[0.3-1m]: {max: 18.3268991339512, mean: 11.31, std: 2.34, worst: 13.38, n: 3}
    bad2_pct[1-2m]: {max: 3.263577593001384, mean: 2.812, std: 0.1507, worst: 2.916, n: 3}
    bad2_pct[2-3m]: {max: 3.1312551984382146, mean: 1.744, std: 0.4623, worst: 2.266, n: 3}
    bad2_pct[3-4.5m]: {max: 14.415763277145361, mean: 12.71, std: 0.5702, worst: 13.16, n: 3}
    bad3_pct: {max: 4.926584551212112, mean: 4.06, std: 0.2889, worst: 4.34, n: 3}
    confidence_auc: {min: 0.36481103531594344, mean: 0.4837, std: 0.03964, worst: 0.4393, n: 3}
    d1_pct: {max: 4.926584551212112, mean: 4.06, std: 0.2889, worst: 4.34, n: 3}
    density_pct: {min: 96.1937002197854, mean: 96.28, std: 0.02755, worst: 96.25, n: 3}
    density_pct[0.3-1m]: {min: 92.84118376697167, mean: 92.86, std: 0.00524, worst: 92.85, n: 3}
    density_pct[1-2m]: {min: 96.75692265733691, mean: 97.19, std: 0.1455, worst: 97.1, n: 3}
    density_pct[2-3m]: {min: 97.55917067962774, mean: 98.53, std: 0.3248, worst: 98.16, n: 3}
    density_pct[3-4.5m]: {min: 85.84431052576191, mean: 87.73, std: 0.6276, worst: 87.12, n: 3}
    depth_abs_bias_pct: {max: 0.03949971881810384, mean: 0.00902, std: 0.01016, worst: 0.02072, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.06619131724357175, mean: 0.03366, std: 0.01084, worst: 0.04108,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.019481822745803595, mean: 0.006615, std: 0.004289, worst: 0.011,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.5146727454107013, mean: 0.1119, std: 0.1343, worst: 0.2622, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 1.4020249450973574, mean: 0.4008, std: 0.3337, worst: 0.5994, n: 3}
    depth_absrel: {max: 0.022130834385090163, mean: 0.01464, std: 0.002497, worst: 0.01614, n: 3}
    depth_absrel[0.3-1m]: {max: 0.014206195151832648, mean: 0.007863, std: 0.002114, worst: 0.009691,
      n: 3}
    depth_absrel[1-2m]: {max: 0.00594235503106965, mean: 0.004139, std: 0.000601, worst: 0.004808, n: 3}
    depth_absrel[2-3m]: {max: 0.050810997524342774, mean: 0.02445, std: 0.008787, worst: 0.032, n: 3}
    depth_absrel[3-4.5m]: {max: 0.05941855173341269, mean: 0.04102, std: 0.006133, worst: 0.04476, n: 3}
    depth_delta1.25_pct: {min: 94.49835653044155, mean: 95.4, std: 0.299, worst: 95.22, n: 3}
    depth_rmse_m: {max: 0.2573312774830451, mean: 0.1752, std: 0.02738, worst: 0.1942, n: 3}
    epe_px: {max: 0.3914944227014838, mean: 0.2377, std: 0.05127, worst: 0.2732, n: 3}
    epe_px[0.3-1m]: {max: 0.7144536555547386, mean: 0.3963, std: 0.1061, worst: 0.4884, n: 3}
    epe_px[1-2m]: {max: 0.11675283122201453, mean: 0.08291, std: 0.01128, worst: 0.09508, n: 3}
    epe_px[2-3m]: {max: 0.6248352987362531, mean: 0.317, std: 0.1026, worst: 0.3997, n: 3}
    epe_px[3-4.5m]: {max: 0.5573517950727876, mean: 0.3706, std: 0.06226, worst: 0.4105, n: 3}
    occ_iou: {min: 0.11729222276467854, mean: 0.3145, std: 0.06575, worst: 0.2386, n: 3}
    occ_precision: {min: 0.22769888155529583, mean: 0.5629, std: 0.1118, worst: 0.4342, n: 3}
    occ_recall: {min: 0.9645288988285603, mean: 0.9726, std: 0.002676, worst: 0.9697, n: 3}
  box-4m-v0/v0/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 5.564213562373094, mean: 5.564, std: 0.0, worst: 5.564, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 5.373678722978602, mean: 5.374, std: 0.0, worst: 5.374, n: 3}
  box-4m-v0/v0/stereo:
    bad0.5_pct: {max: 19.169904364304134, mean: 18.1, std: 0.3556, worst: 18.5, n: 3}
    bad1_pct: {max: 13.911765116906148, mean: 13.0, std: 0.3053, worst: 13.31, n: 3}
    bad2_pct: {max: 6.214602515580119, mean: 5.879, std: 0.1117, worst: 6.003, n: 3}
    bad2_pct[0.3-1m]: {max: 12.260510429943995, mean: 10.94, std: 0.4387, worst: 11.32, n: 3}
    bad2_pct[1-2m]: {max: 3.9528319138293506, mean: 3.932, std: 0.007002, worst: 3.939, n: 3}
    bad2_pct[2-3m]: {max: 3.088381703720465, mean: 2.729, std: 0.1198, worst: 2.861, n: 3}
    bad2_pct[3-4.5m]: {max: 7.84242660177453, mean: 7.013, std: 0.2765, worst: 7.332, n: 3}
    bad3_pct: {max: 4.202496165682706, mean: 3.99, std: 0.07069, worst: 4.065, n: 3}
    confidence_auc: {min: 0.42193401039148276, mean: 0.4512, std: 0.009756, worst: 0.44, n: 3}
    d1_pct: {max: 4.202496165682706, mean: 3.99, std: 0.07069, worst: 4.065, n: 3}
    density_pct: {min: 96.19948715388692, mean: 96.23, std: 0.008978, worst: 96.22, n: 3}
    density_pct[0.3-1m]: {min: 92.84751064525669, mean: 92.86, std: 0.003729, worst: 92.86, n: 3}
    density_pct[1-2m]: {min: 96.04687213863208, mean: 96.07, std: 0.007288, worst: 96.06, n: 3}
    density_pct[2-3m]: {min: 97.78403513719657, mean: 97.91, std: 0.04365, worst: 97.86, n: 3}
    density_pct[3-4.5m]: {min: 92.87758697845155, mean: 93.18, std: 0.1023, worst: 93.07, n: 3}
    depth_abs_bias_pct: {max: 0.014637413198738751, mean: 0.01176, std: 0.00096, worst: 0.01253, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.04463112991544194, mean: 0.0336, std: 0.003678, worst: 0.03784,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.005470402474064169, mean: 0.002073, std: 0.001132, worst: 0.00319,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 4.234136046269286, mean: 1.571, std: 0.8877, worst: 2.589, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.4814739109034864, mean: 0.3495, std: 0.04399, worst: 0.3819, n: 3}
    depth_absrel: {max: 0.019494378475504066, mean: 0.01802, std: 0.0004907, worst: 0.01853, n: 3}
    depth_absrel[0.3-1m]: {max: 0.008357877665162758, mean: 0.007907, std: 0.0001504, worst: 0.008003,
      n: 3}
    depth_absrel[1-2m]: {max: 0.005510262306713506, mean: 0.004293, std: 0.0004058, worst: 0.004703, n: 3}
    depth_absrel[2-3m]: {max: 0.06097526012200763, mean: 0.04656, std: 0.004806, worst: 0.05205, n: 3}
    depth_absrel[3-4.5m]: {max: 0.035676925858655444, mean: 0.03265, std: 0.001008, worst: 0.03382, n: 3}
    depth_delta1.25_pct: {min: 94.88534772206859, mean: 95.02, std: 0.04544, worst: 94.99, n: 3}
    depth_rmse_m: {max: 0.2132449078016714, mean: 0.2053, std: 0.00266, worst: 0.2082, n: 3}
    epe_px: {max: 0.2770274659287797, mean: 0.2647, std: 0.004122, worst: 0.2682, n: 3}
    epe_px[0.3-1m]: {max: 0.4249084355886909, mean: 0.3989, std: 0.008671, worst: 0.4042, n: 3}
    epe_px[1-2m]: {max: 0.1095491160346374, mean: 0.09011, std: 0.006479, worst: 0.09674, n: 3}
    epe_px[2-3m]: {max: 0.7422832471743849, mean: 0.5663, std: 0.05865, worst: 0.6322, n: 3}
    epe_px[3-4.5m]: {max: 0.32913981996650066, mean: 0.2974, std: 0.01058, worst: 0.3095, n: 3}
    occ_iou: {min: 0.11009456006395812, mean: 0.2189, std: 0.03626, worst: 0.178, n: 3}
    occ_precision: {min: 0.3013029052390123, mean: 0.5776, std: 0.09208, worst: 0.4771, n: 3}
    occ_recall: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
  box-4m-v0/v1/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 5.740222943972527, mean: 5.55, std: 0.06327, worst: 5.606, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 5.479021524941387, mean: 5.349, std: 0.04326, worst: 5.375, n: 3}
  box-4m-v0/v1/stereo:
    bad0.5_pct: {max: 28.166159322394684, mean: 18.61, std: 3.185, worst: 20.9, n: 3}
    bad1_pct: {max: 20.940417073183802, mean: 13.38, std: 2.521, worst: 15.24, n: 3}
    bad2_pct: {max: 9.199732603126613, mean: 6.231, std: 0.9895, worst: 6.921, n: 3}
    bad2_pct[0.3-1m]: {max: 18.49247703428221, mean: 12.04, std: 2.15, worst: 13.57, n: 3}
    bad2_pct[1-2m]: {max: 3.933180580490215, mean: 3.922, std: 0.003812, worst: 3.925, n: 3}
    bad2_pct[2-3m]: {max: 6.637435101057502, mean: 3.171, std: 1.156, worst: 4.467, n: 3}
    bad2_pct[3-4.5m]: {max: 7.506175430502166, mean: 6.717, std: 0.2631, worst: 6.887, n: 3}
    bad3_pct: {max: 4.957411137576474, mean: 4.141, std: 0.2722, worst: 4.314, n: 3}
    confidence_auc: {min: 0.34086146527352457, mean: 0.4602, std: 0.03977, worst: 0.4144, n: 3}
    d1_pct: {max: 4.957411137576474, mean: 4.141, std: 0.2722, worst: 4.314, n: 3}
    density_pct: {min: 96.14920877630931, mean: 96.26, std: 0.03691, worst: 96.22, n: 3}
    density_pct[0.3-1m]: {min: 92.83761972707096, mean: 92.86, std: 0.006343, worst: 92.85, n: 3}
    density_pct[1-2m]: {min: 96.0643779823615, mean: 96.08, std: 0.005684, worst: 96.08, n: 3}
    density_pct[2-3m]: {min: 97.76393433863025, mean: 97.9, std: 0.04512, worst: 97.85, n: 3}
    density_pct[3-4.5m]: {min: 92.36352466858098, mean: 93.58, std: 0.4063, worst: 93.11, n: 3}
    depth_abs_bias_pct: {max: 0.03513757626159543, mean: 0.01281, std: 0.007442, worst: 0.01957, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.043807407620056305, mean: 0.03035, std: 0.004486, worst: 0.03508,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.02625284719295905, mean: 0.01097, std: 0.005095, worst: 0.01684,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 5.989173850973833, mean: 1.634, std: 1.452, worst: 3.238, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.6479828137045025, mean: 0.3552, std: 0.0976, worst: 0.4504, n: 3}
    depth_absrel: {max: 0.0274314599442797, mean: 0.01843, std: 0.002999, worst: 0.02085, n: 3}
    depth_absrel[0.3-1m]: {max: 0.014920139959470283, mean: 0.00869, std: 0.002077, worst: 0.009975, n: 3}
    depth_absrel[1-2m]: {max: 0.009247720138935944, mean: 0.005161, std: 0.001362, worst: 0.00631, n: 3}
    depth_absrel[2-3m]: {max: 0.08638005433448456, mean: 0.04409, std: 0.0141, worst: 0.0571, n: 3}
    depth_absrel[3-4.5m]: {max: 0.053075124549666404, mean: 0.0332, std: 0.006624, worst: 0.03901, n: 3}
    depth_delta1.25_pct: {min: 94.33328362000516, mean: 95.03, std: 0.2339, worst: 94.8, n: 3}
    depth_rmse_m: {max: 0.26874978448023923, mean: 0.2072, std: 0.02053, worst: 0.2265, n: 3}
    epe_px: {max: 0.4529265806348927, mean: 0.279, std: 0.05799, worst: 0.3199, n: 3}
    epe_px[0.3-1m]: {max: 0.746249154247518, mean: 0.4382, std: 0.1027, worst: 0.5005, n: 3}
    epe_px[1-2m]: {max: 0.18572465006914018, mean: 0.1068, std: 0.0263, worst: 0.1284, n: 3}
    epe_px[2-3m]: {max: 1.0318656917902678, mean: 0.5349, std: 0.1657, worst: 0.6817, n: 3}
    epe_px[3-4.5m]: {max: 0.49819131755564394, mean: 0.3022, std: 0.06534, worst: 0.3601, n: 3}
    occ_iou: {min: 0.20532364772334663, mean: 0.2545, std: 0.01638, worst: 0.2371, n: 3}
    occ_precision: {min: 0.5123199363562446, mean: 0.5538, std: 0.01384, worst: 0.5402, n: 3}
    occ_recall: {min: 0.8940828645691175, mean: 0.9829, std: 0.02961, worst: 0.9487, n: 3}
  box-4m-v0/v2/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 5.605634918610407, mean: 5.606, std: 6.28e-16, worst: 5.606, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 5.438716781443896, mean: 5.395, std: 0.01465, worst: 5.412, n: 3}
  box-4m-v0/v2/stereo:
    bad0.5_pct: {max: 26.153733350590194, mean: 17.34, std: 2.938, worst: 19.37, n: 3}
    bad1_pct: {max: 19.146380133201777, mean: 12.32, std: 2.274, worst: 13.91, n: 3}
    bad2_pct: {max: 9.047298444149325, mean: 5.824, std: 1.074, worst: 6.65, n: 3}
    bad2_pct[0.3-1m]: {max: 18.3268991339512, mean: 11.31, std: 2.34, worst: 13.38, n: 3}
    bad2_pct[1-2m]: {max: 3.9812039197948903, mean: 3.933, std: 0.01596, worst: 3.949, n: 3}
    bad2_pct[2-3m]: {max: 3.7317227959180665, mean: 2.669, std: 0.3542, worst: 2.969, n: 3}
    bad2_pct[3-4.5m]: {max: 6.855640665867852, mean: 6.615, std: 0.08027, worst: 6.664, n: 3}
    bad3_pct: {max: 4.915303903009304, mean: 4.074, std: 0.2803, worst: 4.35, n: 3}
    confidence_auc: {min: 0.3654795066732375, mean: 0.4586, std: 0.03106, worst: 0.4233, n: 3}
    d1_pct: {max: 4.915303903009304, mean: 4.074, std: 0.2803, worst: 4.35, n: 3}
    density_pct: {min: 96.1690889621763, mean: 96.25, std: 0.02771, worst: 96.22, n: 3}
    density_pct[0.3-1m]: {min: 92.84118376697167, mean: 92.86, std: 0.00524, worst: 92.85, n: 3}
    density_pct[1-2m]: {min: 96.04819023737274, mean: 96.08, std: 0.01027, worst: 96.07, n: 3}
    density_pct[2-3m]: {min: 97.8546186957611, mean: 97.9, std: 0.0162, worst: 97.89, n: 3}
    density_pct[3-4.5m]: {min: 92.93240099184175, mean: 93.6, std: 0.2225, worst: 93.34, n: 3}
    depth_abs_bias_pct: {max: 0.03904457568980266, mean: 0.01174, std: 0.009103, worst: 0.0211, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.06619131724357175, mean: 0.03366, std: 0.01084, worst: 0.04108,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.007754854442393355, mean: 0.002069, std: 0.001895, worst: 0.003992,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 4.469600033379585, mean: 1.314, std: 1.052, worst: 2.414, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.7273886771248308, mean: 0.2962, std: 0.1437, worst: 0.3906, n: 3}
    depth_absrel: {max: 0.025336915899304768, mean: 0.01731, std: 0.002675, worst: 0.01896, n: 3}
    depth_absrel[0.3-1m]: {max: 0.014206195151832648, mean: 0.007863, std: 0.002114, worst: 0.009691,
      n: 3}
    depth_absrel[1-2m]: {max: 0.007257818395460018, mean: 0.004576, std: 0.000894, worst: 0.005197, n: 3}
    depth_absrel[2-3m]: {max: 0.07886340114926275, mean: 0.04029, std: 0.01286, worst: 0.05021, n: 3}
    depth_absrel[3-4.5m]: {max: 0.039752057984620365, mean: 0.03064, std: 0.003038, worst: 0.03243, n: 3}
    depth_delta1.25_pct: {min: 94.3243576200223, mean: 95.15, std: 0.2758, worst: 94.99, n: 3}
    depth_rmse_m: {max: 0.2614058369277793, mean: 0.1976, std: 0.02125, worst: 0.2111, n: 3}
    epe_px: {max: 0.4208266828018886, mean: 0.2567, std: 0.0547, worst: 0.2965, n: 3}
    epe_px[0.3-1m]: {max: 0.7144536555547386, mean: 0.3963, std: 0.1061, worst: 0.4884, n: 3}
    epe_px[1-2m]: {max: 0.1480692699904334, mean: 0.09529, std: 0.01759, worst: 0.1083, n: 3}
    epe_px[2-3m]: {max: 0.984045440514204, mean: 0.5012, std: 0.161, worst: 0.6275, n: 3}
    epe_px[3-4.5m]: {max: 0.3675453946565931, mean: 0.2739, std: 0.03122, worst: 0.2922, n: 3}
    occ_iou: {min: 0.16916447123599848, mean: 0.2673, std: 0.03271, worst: 0.2336, n: 3}
    occ_precision: {min: 0.30887132073882184, mean: 0.5364, std: 0.07586, worst: 0.449, n: 3}
    occ_recall: {min: 0.9483653964774448, mean: 0.9917, std: 0.01443, worst: 0.975, n: 3}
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
    distance_to_goal_m: {max: 0.22090343815350977, mean: 0.2209, std: 0.0, worst: 0.2209, n: 3}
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
  cluttered-room-v0/v0/episode-stereo:
    bad2_pct_mean: {max: 9.055604340411458, mean: 8.437, std: 0.2063, worst: 8.619, n: 3}
    collision_moving_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_static_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    density_pct_mean: {min: 91.85084805190662, mean: 92.49, std: 0.2119, worst: 92.32, n: 3}
    distance_to_goal_m: {max: 0.26637153709604405, mean: 0.2387, std: 0.009214, worst: 0.248, n: 3}
    epe_px_mean: {max: 0.320586511881248, mean: 0.294, std: 0.008869, worst: 0.302, n: 3}
    failure_calibration_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_perception_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_planning_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    left_world_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    min_clearance_m: {min: 0.13984653799002217, mean: 0.1412, std: 0.0004508, worst: 0.1408, n: 3}
    occ_iou_mean: {min: 0.48018323370238714, mean: 0.4959, std: 0.005232, worst: 0.4907, n: 3}
    occ_precision_final: {min: 0.9661784135575247, mean: 0.9882, std: 0.007345, worst: 0.9822, n: 3}
    occ_precision_mean: {min: 0.9141162308643913, mean: 0.9335, std: 0.006465, worst: 0.9268, n: 3}
    occ_recall_final: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    occ_recall_mean: {min: 0.9865880584178432, mean: 0.9879, std: 0.0004307, worst: 0.9876, n: 3}
    path_length_m: {max: 5.734385946515678, mean: 5.607, std: 0.0424, worst: 5.641, n: 3}
    provisional_steps: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    recoveries: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    reward_total: {min: 13.323628478290324, mean: 13.38, std: 0.01921, worst: 13.36, n: 3}
    safety_stops: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    spl: {min: 0.8477673231034957, mean: 0.8675, std: 0.006582, worst: 0.8623, n: 3}
    spl_vs_oracle: {min: 0.9408976716706006, mean: 0.9628, std: 0.007306, worst: 0.957, n: 3}
    stopped_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    success_rate: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    time_to_goal_s: {max: 14.099999999998891, mean: 13.8, std: 0.1, worst: 13.9, n: 3}
    timeout_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
  cluttered-room-v0/v0/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 5.405634918610406, mean: 5.406, std: 0.0, worst: 5.406, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 5.174097117868951, mean: 5.174, std: 0.0, worst: 5.174, n: 3}
  cluttered-room-v0/v0/stereo:
    bad0.5_pct: {max: 15.890193081316086, mean: 15.51, std: 0.1266, worst: 15.61, n: 3}
    bad1_pct: {max: 12.402282637183248, mean: 11.83, std: 0.1893, worst: 12.02, n: 3}
    bad2_pct: {max: 7.968091443946695, mean: 7.402, std: 0.1887, worst: 7.606, n: 3}
    bad2_pct[0.3-1m]: {max: 12.259889063850231, mean: 10.94, std: 0.4386, worst: 11.32, n: 3}
    bad2_pct[1-2m]: {max: 2.327689369374262, mean: 2.314, std: 0.004662, worst: 2.317, n: 3}
    bad2_pct[2-3m]: {max: 3.6202231394393176, mean: 2.975, std: 0.2152, worst: 3.186, n: 3}
    bad2_pct[3-4.5m]: {max: 37.283988370958745, mean: 34.0, std: 1.096, worst: 35.21, n: 3}
    bad3_pct: {max: 6.299974157999382, mean: 6.153, std: 0.04906, worst: 6.197, n: 3}
    confidence_auc: {min: 0.6184063281683929, mean: 0.7501, std: 0.04389, worst: 0.7209, n: 3}
    d1_pct: {max: 6.299974157999382, mean: 6.153, std: 0.04906, worst: 6.197, n: 3}
    density_pct: {min: 93.44255135844078, mean: 95.02, std: 0.5243, worst: 94.7, n: 3}
    density_pct[0.3-1m]: {min: 92.8481234440023, mean: 92.86, std: 0.003567, worst: 92.86, n: 3}
    density_pct[1-2m]: {min: 97.79073260201831, mean: 97.81, std: 0.00548, worst: 97.8, n: 3}
    density_pct[2-3m]: {min: 97.07892019771525, mean: 97.59, std: 0.1688, worst: 97.48, n: 3}
    density_pct[3-4.5m]: {min: 60.928649966800535, mean: 78.66, std: 5.911, worst: 75.23, n: 3}
    depth_abs_bias_pct: {max: 0.004791529195101894, mean: 0.00118, std: 0.001204, worst: 0.002439, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.044664208456056835, mean: 0.03361, std: 0.003686, worst: 0.03786,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.005002146128632123, mean: 0.002099, std: 0.0009678, worst: 0.003207,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.05345037795424322, mean: 0.03733, std: 0.005374, worst: 0.04318,
      n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 1.2553268293192001, mean: 0.6583, std: 0.199, worst: 0.8817, n: 3}
    depth_absrel: {max: 0.12863942199126774, mean: 0.0324, std: 0.03208, worst: 0.06944, n: 3}
    depth_absrel[0.3-1m]: {max: 0.008358453258347123, mean: 0.007907, std: 0.0001505, worst: 0.008004,
      n: 3}
    depth_absrel[1-2m]: {max: 0.0029737044913057975, mean: 0.002897, std: 2.566e-05, worst: 0.002912,
      n: 3}
    depth_absrel[2-3m]: {max: 0.02178077732425316, mean: 0.01535, std: 0.002144, worst: 0.0177, n: 3}
    depth_absrel[3-4.5m]: {max: 1.035798643250944, mean: 0.2446, std: 0.2637, worst: 0.5491, n: 3}
    depth_delta1.25_pct: {min: 93.37103978535522, mean: 93.61, std: 0.07838, worst: 93.52, n: 3}
    depth_rmse_m: {max: 95.98869441287171, mean: 15.7, std: 26.76, worst: 46.6, n: 3}
    epe_px: {max: 0.3558980901578552, mean: 0.3026, std: 0.01775, worst: 0.323, n: 3}
    epe_px[0.3-1m]: {max: 0.42492885744698317, mean: 0.3989, std: 0.008676, worst: 0.4043, n: 3}
    epe_px[1-2m]: {max: 0.07302426357259023, mean: 0.06984, std: 0.001063, worst: 0.0708, n: 3}
    epe_px[2-3m]: {max: 0.22877958040900587, mean: 0.2038, std: 0.008333, worst: 0.2134, n: 3}
    epe_px[3-4.5m]: {max: 2.433984735154883, mean: 1.645, std: 0.2631, worst: 1.949, n: 3}
    occ_iou: {min: 0.28215122588531183, mean: 0.3857, std: 0.03452, worst: 0.3462, n: 3}
    occ_precision: {min: 0.46043125065364304, mean: 0.7176, std: 0.08573, worst: 0.6188, n: 3}
    occ_recall: {min: 0.83767723590034, mean: 0.8784, std: 0.01358, worst: 0.8706, n: 3}
  cluttered-room-v0/v0/stereo@camera_yaw=0:
    bad0.5_pct: {max: 16.626971109021135, mean: 15.64, std: 0.3306, worst: 15.9, n: 3}
    bad1_pct: {max: 13.141861504992715, mean: 12.01, std: 0.3787, worst: 12.35, n: 3}
    bad2_pct: {max: 8.254906398427222, mean: 7.599, std: 0.2186, worst: 7.837, n: 3}
    bad2_pct[0.3-1m]: {max: 12.413322495882328, mean: 10.85, std: 0.5201, worst: 11.34, n: 3}
    bad2_pct[1-2m]: {max: 2.2469625341733237, mean: 2.235, std: 0.003967, worst: 2.238, n: 3}
    bad2_pct[2-3m]: {max: 4.123618444415716, mean: 3.25, std: 0.2911, worst: 3.502, n: 3}
    bad2_pct[3-4.5m]: {max: 37.28559829301188, mean: 34.23, std: 1.02, worst: 35.39, n: 3}
    bad3_pct: {max: 6.5354160915913875, mean: 6.355, std: 0.06011, worst: 6.39, n: 3}
    confidence_auc: {min: 0.6019887560661029, mean: 0.7771, std: 0.05838, worst: 0.7408, n: 3}
    d1_pct: {max: 6.5354160915913875, mean: 6.355, std: 0.06011, worst: 6.39, n: 3}
    density_pct: {min: 92.18417320127237, mean: 95.33, std: 1.049, worst: 94.71, n: 3}
    density_pct[0.3-1m]: {min: 92.8561215203937, mean: 92.86, std: 0.002222, worst: 92.86, n: 3}
    density_pct[1-2m]: {min: 97.9769714544667, mean: 98.0, std: 0.00672, worst: 97.99, n: 3}
    density_pct[2-3m]: {min: 96.5596581201901, mean: 97.57, std: 0.338, worst: 97.36, n: 3}
    density_pct[3-4.5m]: {min: 46.63461206444228, mean: 82.0, std: 11.79, worst: 75.16, n: 3}
    depth_abs_bias_pct: {max: 0.013703578415141918, mean: 0.003221, std: 0.003494, worst: 0.006991, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.04560142472537323, mean: 0.03535, std: 0.003417, worst: 0.0382,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.00943540737894226, mean: 0.00421, std: 0.001742, worst: 0.00582,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.1791641536172541, mean: 0.1496, std: 0.009848, worst: 0.161, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 1.7137087461679106, mean: 0.7511, std: 0.3209, worst: 1.118, n: 3}
    depth_absrel: {max: 0.2468579643305279, mean: 0.05272, std: 0.06471, worst: 0.1274, n: 3}
    depth_absrel[0.3-1m]: {max: 0.008793650546669403, mean: 0.007816, std: 0.000326, worst: 0.008054,
      n: 3}
    depth_absrel[1-2m]: {max: 0.003354232455176218, mean: 0.003173, std: 6.025e-05, worst: 0.003229, n: 3}
    depth_absrel[2-3m]: {max: 0.032205186948859335, mean: 0.01798, std: 0.004741, worst: 0.02339, n: 3}
    depth_absrel[3-4.5m]: {max: 1.9628050940230386, mean: 0.3944, std: 0.5228, worst: 0.9981, n: 3}
    depth_delta1.25_pct: {min: 93.17347280572159, mean: 93.4, std: 0.07462, worst: 93.31, n: 3}
    depth_rmse_m: {max: 136.02197746128326, mean: 22.19, std: 37.94, worst: 66.0, n: 3}
    epe_px: {max: 0.4842600659808193, mean: 0.3574, std: 0.04228, worst: 0.4061, n: 3}
    epe_px[0.3-1m]: {max: 0.44738949898462754, mean: 0.3937, std: 0.01789, worst: 0.4064, n: 3}
    epe_px[1-2m]: {max: 0.08329973526800247, mean: 0.07774, std: 0.001855, worst: 0.07961, n: 3}
    epe_px[2-3m]: {max: 0.26012985280541323, mean: 0.2397, std: 0.006823, worst: 0.2471, n: 3}
    epe_px[3-4.5m]: {max: 3.71589628369018, mean: 1.856, std: 0.62, worst: 2.572, n: 3}
    occ_iou: {min: 0.2645270494119323, mean: 0.3792, std: 0.03823, worst: 0.3571, n: 3}
    occ_precision: {min: 0.5310125235230085, mean: 0.7042, std: 0.05774, worst: 0.6552, n: 3}
    occ_recall: {min: 0.8169138262324501, mean: 0.8795, std: 0.02087, worst: 0.8675, n: 3}
  cluttered-room-v0/v0/stereo@camera_yaw=0.002:
    bad0.5_pct: {max: 97.29578882279345, mean: 96.93, std: 0.1233, worst: 97.05, n: 3}
    bad1_pct: {max: 90.92863468743873, mean: 89.11, std: 0.6057, worst: 89.81, n: 3}
    bad2_pct: {max: 9.717705661779156, mean: 8.962, std: 0.2518, worst: 9.118, n: 3}
    bad2_pct[0.3-1m]: {max: 15.277834085812188, mean: 13.23, std: 0.6815, worst: 13.73, n: 3}
    bad2_pct[1-2m]: {max: 2.4608828975682187, mean: 2.402, std: 0.01963, worst: 2.425, n: 3}
    bad2_pct[2-3m]: {max: 3.461646330904205, mean: 3.196, std: 0.08851, worst: 3.277, n: 3}
    bad2_pct[3-4.5m]: {max: 46.62283870320213, mean: 39.21, std: 2.47, worst: 42.05, n: 3}
    bad3_pct: {max: 6.771402615099837, mean: 6.567, std: 0.06828, worst: 6.645, n: 3}
    confidence_auc: {min: 0.7311742830341548, mean: 0.8003, std: 0.02304, worst: 0.7848, n: 3}
    d1_pct: {max: 6.771402615099837, mean: 6.567, std: 0.06828, worst: 6.645, n: 3}
    density_pct: {min: 93.17171079298036, mean: 95.09, std: 0.6382, worst: 94.69, n: 3}
    density_pct[0.3-1m]: {min: 92.81682355047921, mean: 92.84, std: 0.007786, worst: 92.83, n: 3}
    density_pct[1-2m]: {min: 97.89047463830276, mean: 97.98, std: 0.03044, worst: 97.95, n: 3}
    density_pct[2-3m]: {min: 95.60484319045501, mean: 97.82, std: 0.74, worst: 97.4, n: 3}
    density_pct[3-4.5m]: {min: 62.35279973827682, mean: 80.84, std: 6.161, worst: 77.28, n: 3}
    depth_abs_bias_pct: {max: 4.629967410002326, mean: 4.597, std: 0.011, worst: 4.609, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 2.7385697709457637, mean: 2.704, std: 0.0116, worst: 2.714, n: 3}
    depth_abs_bias_pct[1-2m]: {max: 4.641655505379447, mean: 4.622, std: 0.006436, worst: 4.63, n: 3}
    depth_abs_bias_pct[2-3m]: {max: 7.332645448683973, mean: 7.313, std: 0.006564, worst: 7.32, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 14.420995045279486, mean: 12.93, std: 0.4983, worst: 13.5, n: 3}
    depth_absrel: {max: 0.5078981344425643, mean: 0.137, std: 0.1236, worst: 0.2798, n: 3}
    depth_absrel[0.3-1m]: {max: 0.027726267484937478, mean: 0.02643, std: 0.0004331, worst: 0.02683, n: 3}
    depth_absrel[1-2m]: {max: 0.05128727312806817, mean: 0.04871, std: 0.0008601, worst: 0.0497, n: 3}
    depth_absrel[2-3m]: {max: 2.869758436439041, mean: 0.524, std: 0.7819, worst: 1.427, n: 3}
    depth_absrel[3-4.5m]: {max: 1.3674373670603508, mean: 0.3672, std: 0.3334, worst: 0.7522, n: 3}
    depth_delta1.25_pct: {min: 92.01842095088791, mean: 92.23, std: 0.07012, worst: 92.15, n: 3}
    depth_rmse_m: {max: 49.1246907571004, mean: 8.288, std: 13.61, worst: 24.01, n: 3}
    epe_px: {max: 1.4704962128411412, mean: 1.36, std: 0.03695, worst: 1.402, n: 3}
    epe_px[0.3-1m]: {max: 1.256011768944132, mean: 1.187, std: 0.02303, worst: 1.209, n: 3}
    epe_px[1-2m]: {max: 1.2629118353737232, mean: 1.259, std: 0.001406, worst: 1.26, n: 3}
    epe_px[2-3m]: {max: 1.417341494440063, mean: 1.157, std: 0.08691, worst: 1.257, n: 3}
    epe_px[3-4.5m]: {max: 3.9947605161949165, mean: 2.596, std: 0.4661, worst: 3.118, n: 3}
    occ_iou: {min: 0.006931418821307874, mean: 0.02443, std: 0.005833, worst: 0.01875, n: 3}
    occ_precision: {min: 0.14289454270554025, mean: 0.1981, std: 0.01842, worst: 0.177, n: 3}
    occ_recall: {min: 0.46987951807228906, mean: 0.5422, std: 0.0241, worst: 0.5181, n: 3}
  cluttered-room-v0/v0/stereo@camera_yaw=0.005:
    bad0.5_pct: {max: 99.95043838221467, mean: 99.65, std: 0.09878, worst: 99.76, n: 3}
    bad1_pct: {max: 99.50092105326961, mean: 99.08, std: 0.1397, worst: 99.22, n: 3}
    bad2_pct: {max: 96.73401060957076, mean: 96.43, std: 0.1022, worst: 96.54, n: 3}
    bad2_pct[0.3-1m]: {max: 89.8725898963962, mean: 88.78, std: 0.3659, worst: 89.08, n: 3}
    bad2_pct[1-2m]: {max: 99.86395161025786, mean: 99.82, std: 0.0151, worst: 99.84, n: 3}
    bad2_pct[2-3m]: {max: 98.30894946547764, mean: 97.59, std: 0.2386, worst: 97.75, n: 3}
    bad2_pct[3-4.5m]: {max: 100.28730417690376, mean: 99.61, std: 0.2255, worst: 99.79, n: 3}
    bad3_pct: {max: 52.020869556953215, mean: 50.5, std: 0.5086, worst: 51.04, n: 3}
    confidence_auc: {min: 0.25674739103705835, mean: 0.2975, std: 0.01358, worst: 0.2836, n: 3}
    d1_pct: {max: 52.020869556953215, mean: 50.5, std: 0.5086, worst: 51.04, n: 3}
    density_pct: {min: 94.83329068787326, mean: 94.85, std: 0.004529, worst: 94.84, n: 3}
    density_pct[0.3-1m]: {min: 92.98800359441543, mean: 93.02, std: 0.01129, worst: 93.01, n: 3}
    density_pct[1-2m]: {min: 98.03055668723835, mean: 98.07, std: 0.0134, worst: 98.06, n: 3}
    density_pct[2-3m]: {min: 97.44277330846062, mean: 97.44, std: 0.0, worst: 97.44, n: 3}
    density_pct[3-4.5m]: {min: 79.5282802839478, mean: 79.53, std: 0.0, worst: 79.53, n: 3}
    depth_abs_bias_pct: {max: 10.706144548907, mean: 10.68, std: 0.008589, worst: 10.69, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 6.289476846430544, mean: 6.153, std: 0.04533, worst: 6.185, n: 3}
    depth_abs_bias_pct[1-2m]: {max: 10.787943752334762, mean: 10.76, std: 0.01074, worst: 10.77, n: 3}
    depth_abs_bias_pct[2-3m]: {max: 16.81747996955351, mean: 16.78, std: 0.0111, worst: 16.8, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 27.961049656787463, mean: 26.86, std: 0.3682, worst: 27.26, n: 3}
    depth_absrel: {max: 0.13731117216631894, mean: 0.1358, std: 0.0005038, worst: 0.1364, n: 3}
    depth_absrel[0.3-1m]: {max: 0.05956037403760201, mean: 0.05878, std: 0.0002594, worst: 0.05908, n: 3}
    depth_absrel[1-2m]: {max: 0.11136004354674363, mean: 0.1111, std: 8.992e-05, worst: 0.1112, n: 3}
    depth_absrel[2-3m]: {max: 0.17125597335962828, mean: 0.1704, std: 0.0002806, worst: 0.1707, n: 3}
    depth_absrel[3-4.5m]: {max: 0.324037187206628, mean: 0.3082, std: 0.005276, worst: 0.3133, n: 3}
    depth_delta1.25_pct: {min: 80.95825281710803, mean: 81.03, std: 0.02485, worst: 81.01, n: 3}
    depth_rmse_m: {max: 0.7243493508782488, mean: 0.7037, std: 0.006875, worst: 0.7117, n: 3}
    epe_px: {max: 3.1087337135148645, mean: 3.062, std: 0.01544, worst: 3.08, n: 3}
    epe_px[0.3-1m]: {max: 2.7776550589176643, mean: 2.734, std: 0.0144, worst: 2.751, n: 3}
    epe_px[1-2m]: {max: 3.104914773306761, mean: 3.096, std: 0.003132, worst: 3.099, n: 3}
    epe_px[2-3m]: {max: 2.851400872704094, mean: 2.835, std: 0.005609, worst: 2.84, n: 3}
    epe_px[3-4.5m]: {max: 4.727827114862966, mean: 4.265, std: 0.1542, worst: 4.379, n: 3}
    occ_iou: {min: -0.002681522137595073, mean: 0.009339, std: 0.004007, worst: 0.006849, n: 3}
    occ_precision: {min: 0.06718278411192422, mean: 0.0813, std: 0.004706, worst: 0.07738, n: 3}
    occ_recall: {min: 0.14485930885025783, mean: 0.254, std: 0.03637, worst: 0.2143, n: 3}
  cluttered-room-v0/v0/stereo@camera_yaw=0.01:
    bad0.5_pct: {max: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    bad1_pct: {max: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    bad2_pct: {max: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    bad2_pct[0.3-1m]: {max: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    bad2_pct[1-2m]: {max: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    bad2_pct[2-3m]: {max: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    bad2_pct[3-4.5m]: {max: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    bad3_pct: {max: 100.05255659408377, mean: 99.91, std: 0.04828, worst: 99.96, n: 3}
    d1_pct: {max: 100.05255659408377, mean: 99.91, std: 0.04828, worst: 99.96, n: 3}
    density_pct: {min: 94.69991420392724, mean: 94.78, std: 0.02521, worst: 94.75, n: 3}
    density_pct[0.3-1m]: {min: 93.01625977195386, mean: 93.04, std: 0.007376, worst: 93.03, n: 3}
    density_pct[1-2m]: {min: 97.56062171071794, mean: 97.72, std: 0.05272, worst: 97.68, n: 3}
    density_pct[2-3m]: {min: 97.51174354841879, mean: 97.51, std: 0.0, worst: 97.51, n: 3}
    density_pct[3-4.5m]: {min: 82.92635564833245, mean: 82.93, std: 0.0, worst: 82.93, n: 3}
    depth_abs_bias_pct: {max: 19.49356904755175, mean: 19.43, std: 0.02124, worst: 19.45, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 11.640059042068843, mean: 11.51, std: 0.04385, worst: 11.54, n: 3}
    depth_abs_bias_pct[1-2m]: {max: 19.623313836316974, mean: 19.54, std: 0.02814, worst: 19.57, n: 3}
    depth_abs_bias_pct[2-3m]: {max: 28.737542051742004, mean: 28.72, std: 0.007505, worst: 28.72, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 42.683531991550524, mean: 41.78, std: 0.2998, worst: 42.12, n: 3}
    depth_absrel: {max: 0.22838318626510315, mean: 0.227, std: 0.0004757, worst: 0.2275, n: 3}
    depth_absrel[0.3-1m]: {max: 0.11320646981995827, mean: 0.1122, std: 0.0003257, worst: 0.1126, n: 3}
    depth_absrel[1-2m]: {max: 0.20041942002333846, mean: 0.1999, std: 0.0001835, worst: 0.2, n: 3}
    depth_absrel[2-3m]: {max: 0.29032145008606663, mean: 0.2898, std: 0.0001619, worst: 0.29, n: 3}
    depth_absrel[3-4.5m]: {max: 0.4589679662815937, mean: 0.4475, std: 0.003809, worst: 0.4508, n: 3}
    depth_delta1.25_pct: {min: 51.4412061367581, mean: 52.36, std: 0.3054, worst: 52.05, n: 3}
    depth_rmse_m: {max: 1.0294616287886507, mean: 1.014, std: 0.005079, worst: 1.02, n: 3}
    epe_px: {max: 6.062604940341621, mean: 6.001, std: 0.02049, worst: 6.023, n: 3}
    epe_px[0.3-1m]: {max: 5.612075466148275, mean: 5.549, std: 0.02108, worst: 5.573, n: 3}
    epe_px[1-2m]: {max: 6.209587278252721, mean: 6.188, std: 0.007073, worst: 6.193, n: 3}
    epe_px[2-3m]: {max: 5.602758111061921, mean: 5.589, std: 0.004604, worst: 5.594, n: 3}
    epe_px[3-4.5m]: {max: 7.767598017653345, mean: 7.285, std: 0.1609, worst: 7.396, n: 3}
    occ_iou: {min: 0.007332130299144909, mean: 0.01048, std: 0.001049, worst: 0.009772, n: 3}
    occ_precision: {min: 0.06168499409789585, mean: 0.07673, std: 0.005014, worst: 0.07103, n: 3}
    occ_recall: {min: 0.2117647058823529, mean: 0.2471, std: 0.01176, worst: 0.2353, n: 3}
  cluttered-room-v0/v1/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 5.281370849898478, mean: 5.281, std: 6.28e-16, worst: 5.281, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 5.107484662254864, mean: 5.057, std: 0.01683, worst: 5.07, n: 3}
  cluttered-room-v0/v1/stereo:
    bad0.5_pct: {max: 17.566693403728518, mean: 15.6, std: 0.6544, worst: 16.36, n: 3}
    bad1_pct: {max: 13.099526547928285, mean: 11.6, std: 0.4982, worst: 12.17, n: 3}
    bad2_pct: {max: 7.760238941727559, mean: 7.226, std: 0.1782, worst: 7.341, n: 3}
    bad2_pct[0.3-1m]: {max: 12.686346835106892, mean: 10.93, std: 0.5841, worst: 11.61, n: 3}
    bad2_pct[1-2m]: {max: 9.809811095324731, mean: 8.025, std: 0.5949, worst: 8.689, n: 3}
    bad2_pct[2-3m]: {max: 0.7797250393903227, mean: 0.1433, std: 0.2122, worst: 0.3881, n: 3}
    bad2_pct[3-4.5m]: {max: 17.185583759267615, mean: 9.848, std: 2.446, worst: 12.66, n: 3}
    bad3_pct: {max: 6.012511299635334, mean: 5.829, std: 0.06107, worst: 5.886, n: 3}
    confidence_auc: {min: 0.5697193536908282, mean: 0.661, std: 0.03042, worst: 0.6268, n: 3}
    d1_pct: {max: 6.012511299635334, mean: 5.829, std: 0.06107, worst: 5.886, n: 3}
    density_pct: {min: 94.54503666011473, mean: 94.74, std: 0.06471, worst: 94.68, n: 3}
    density_pct[0.3-1m]: {min: 92.8322752637198, mean: 92.86, std: 0.00821, worst: 92.85, n: 3}
    density_pct[1-2m]: {min: 91.48630770188295, mean: 92.2, std: 0.2384, worst: 91.99, n: 3}
    density_pct[2-3m]: {min: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    density_pct[3-4.5m]: {min: 98.99087390094041, mean: 99.56, std: 0.1906, worst: 99.36, n: 3}
    depth_abs_bias_pct: {max: 0.014173080787473426, mean: 0.00912, std: 0.001684, worst: 0.01012, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.04000447814548461, mean: 0.02961, std: 0.003464, worst: 0.03207,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.013242672864864562, mean: 0.007067, std: 0.002058, worst: 0.008987,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.14281093428074282, mean: 0.04606, std: 0.03225, worst: 0.08236,
      n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.8902212588851482, mean: 0.5269, std: 0.1211, worst: 0.6369, n: 3}
    depth_absrel: {max: 0.015133872299506447, mean: 0.01233, std: 0.000934, worst: 0.01339, n: 3}
    depth_absrel[0.3-1m]: {max: 0.008878659132822228, mean: 0.007748, std: 0.0003767, worst: 0.008071,
      n: 3}
    depth_absrel[1-2m]: {max: 0.0061640080058567165, mean: 0.003511, std: 0.0008842, worst: 0.00453, n: 3}
    depth_absrel[2-3m]: {max: 0.014608271438838397, mean: 0.01164, std: 0.0009903, worst: 0.01251, n: 3}
    depth_absrel[3-4.5m]: {max: 0.09129929565712681, mean: 0.06181, std: 0.009831, worst: 0.07188, n: 3}
    depth_delta1.25_pct: {min: 93.76533316342211, mean: 93.92, std: 0.05126, worst: 93.88, n: 3}
    depth_rmse_m: {max: 0.21096513752549434, mean: 0.1753, std: 0.01188, worst: 0.1856, n: 3}
    epe_px: {max: 0.2805620918865249, mean: 0.2304, std: 0.01672, worst: 0.2497, n: 3}
    epe_px[0.3-1m]: {max: 0.44745578466755553, mean: 0.3916, std: 0.01861, worst: 0.4085, n: 3}
    epe_px[1-2m]: {max: 0.1420009265717386, mean: 0.07893, std: 0.02102, worst: 0.1032, n: 3}
    epe_px[2-3m]: {max: 0.1918599326590988, mean: 0.1515, std: 0.01345, worst: 0.1602, n: 3}
    epe_px[3-4.5m]: {max: 1.3527419140021515, mean: 0.775, std: 0.1926, worst: 0.9707, n: 3}
    occ_iou: {min: 0.22931155699213177, mean: 0.3406, std: 0.0371, worst: 0.3155, n: 3}
    occ_precision: {min: 0.3439534731955582, mean: 0.5976, std: 0.08455, worst: 0.5258, n: 3}
    occ_recall: {min: 0.8445108972380477, mean: 0.9287, std: 0.02805, worst: 0.9114, n: 3}
  cluttered-room-v0/v2/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 5.538023886700076, mean: 5.323, std: 0.07174, worst: 5.406, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 5.523909169000638, mean: 5.137, std: 0.1291, worst: 5.286, n: 3}
  cluttered-room-v0/v2/stereo:
    bad0.5_pct: {max: 16.36548187765873, mean: 14.87, std: 0.4992, worst: 15.4, n: 3}
    bad1_pct: {max: 12.593794165116853, mean: 10.97, std: 0.5411, worst: 11.58, n: 3}
    bad2_pct: {max: 8.421858488841117, mean: 7.011, std: 0.4702, worst: 7.552, n: 3}
    bad2_pct[0.3-1m]: {max: 14.056483171609605, mean: 10.97, std: 1.029, worst: 11.99, n: 3}
    bad2_pct[1-2m]: {max: 9.94300764361841, mean: 6.405, std: 1.179, worst: 7.16, n: 3}
    bad2_pct[2-3m]: {max: 2.6655741477017916, mean: 0.7936, std: 0.624, worst: 1.256, n: 3}
    bad2_pct[3-4.5m]: {max: 77.92537438602844, mean: 13.37, std: 21.52, worst: 38.22, n: 3}
    bad3_pct: {max: 6.815833741401624, mean: 5.76, std: 0.3519, worst: 6.129, n: 3}
    confidence_auc: {min: 0.5969983236569685, mean: 0.6739, std: 0.02563, worst: 0.6459, n: 3}
    d1_pct: {max: 6.815833741401624, mean: 5.76, std: 0.3519, worst: 6.129, n: 3}
    density_pct: {min: 94.5435170365493, mean: 94.76, std: 0.07325, worst: 94.68, n: 3}
    density_pct[0.3-1m]: {min: 92.83884128036722, mean: 92.86, std: 0.00632, worst: 92.85, n: 3}
    density_pct[1-2m]: {min: 90.0569109316421, mean: 93.6, std: 1.18, worst: 92.84, n: 3}
    density_pct[2-3m]: {min: 97.89280875955009, mean: 99.66, std: 0.589, worst: 98.98, n: 3}
    density_pct[3-4.5m]: {min: 49.57177276001471, mean: 91.61, std: 14.01, worst: 75.43, n: 3}
    depth_abs_bias_pct: {max: 0.02028508491128983, mean: 0.005466, std: 0.00494, worst: 0.01046, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.048188343345472714, mean: 0.03174, std: 0.005483, worst: 0.03632,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.007493852934181455, mean: 0.00522, std: 0.0007579, worst: 0.005966,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.1102757322033856, mean: 0.03759, std: 0.02423, worst: 0.05729, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 2.9391309352951867, mean: 0.6262, std: 0.771, worst: 1.515, n: 3}
    depth_absrel: {max: 0.013546940755355136, mean: 0.01138, std: 0.0007236, worst: 0.01189, n: 3}
    depth_absrel[0.3-1m]: {max: 0.009817092477449598, mean: 0.007541, std: 0.0007587, worst: 0.008281,
      n: 3}
    depth_absrel[1-2m]: {max: 0.00309532806463515, mean: 0.002764, std: 0.0001104, worst: 0.002841, n: 3}
    depth_absrel[2-3m]: {max: 0.017926704560309044, mean: 0.01199, std: 0.001978, worst: 0.01419, n: 3}
    depth_absrel[3-4.5m]: {max: 0.15875988507770325, mean: 0.05021, std: 0.03618, worst: 0.09196, n: 3}
    depth_delta1.25_pct: {min: 93.34328491273995, mean: 94.02, std: 0.2252, worst: 93.81, n: 3}
    depth_rmse_m: {max: 0.3411341669117567, mean: 0.187, std: 0.05137, worst: 0.2422, n: 3}
    epe_px: {max: 0.2539749537696233, mean: 0.2116, std: 0.01414, worst: 0.227, n: 3}
    epe_px[0.3-1m]: {max: 0.4976938231554266, mean: 0.3806, std: 0.03904, worst: 0.419, n: 3}
    epe_px[1-2m]: {max: 0.07514379511655701, mean: 0.06412, std: 0.003675, worst: 0.06646, n: 3}
    epe_px[2-3m]: {max: 0.21893192479688417, mean: 0.1545, std: 0.02149, worst: 0.1781, n: 3}
    epe_px[3-4.5m]: {max: 1.9132544844944044, mean: 0.5349, std: 0.4594, worst: 1.065, n: 3}
    occ_iou: {min: 0.29597908281862484, mean: 0.4049, std: 0.03629, worst: 0.372, n: 3}
    occ_precision: {min: 0.5784216075288064, mean: 0.7052, std: 0.04225, worst: 0.6691, n: 3}
    occ_recall: {min: 0.819564847419366, mean: 0.9428, std: 0.04107, worst: 0.8953, n: 3}
  corridor-gap-v0/v0/episode-oracle:
    collision_moving_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_static_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    distance_to_goal_m: {max: 0.20243010849283072, mean: 0.2024, std: 0.0, worst: 0.2024, n: 3}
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
  corridor-gap-v0/v0/episode-stereo:
    bad2_pct_mean: {max: 8.955854122537142, mean: 7.505, std: 0.4837, worst: 8.063, n: 3}
    collision_moving_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_static_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    density_pct_mean: {min: 91.68396258587401, mean: 93.12, std: 0.4776, worst: 92.57, n: 3}
    distance_to_goal_m: {max: 0.2529530633220738, mean: 0.2262, std: 0.008915, worst: 0.2362, n: 3}
    epe_px_mean: {max: 0.41227062144518967, mean: 0.2844, std: 0.04263, worst: 0.3335, n: 3}
    failure_calibration_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_perception_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_planning_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    left_world_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    min_clearance_m: {min: 0.06694025838017556, mean: 0.09041, std: 0.007823, worst: 0.08583, n: 3}
    occ_iou_mean: {min: 0.33783150327998634, mean: 0.3797, std: 0.01396, worst: 0.3707, n: 3}
    occ_precision_final: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    occ_precision_mean: {min: 0.9406074115302192, mean: 0.9514, std: 0.003604, worst: 0.9474, n: 3}
    occ_recall_final: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    occ_recall_mean: {min: 0.9733840141403922, mean: 0.9888, std: 0.005151, worst: 0.9845, n: 3}
    path_length_m: {max: 5.9638570207064046, mean: 5.432, std: 0.1774, worst: 5.636, n: 3}
    provisional_steps: {max: 29.04896671653443, mean: 6.333, std: 7.572, worst: 15.0, n: 3}
    recoveries: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    reward_total: {min: 13.906314697939406, mean: 14.04, std: 0.04583, worst: 13.99, n: 3}
    safety_stops: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    spl: {min: 0.8741997663376506, mean: 0.9672, std: 0.03101, worst: 0.9315, n: 3}
    spl_vs_oracle: {min: 0.8824665855592146, mean: 0.9764, std: 0.03131, worst: 0.9403, n: 3}
    stopped_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    success_rate: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    time_to_goal_s: {max: 13.887450786637668, mean: 12.3, std: 0.5292, worst: 12.9, n: 3}
    timeout_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
  corridor-gap-v0/v0/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 5.45, mean: 5.45, std: 0.0, worst: 5.45, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 5.45, mean: 5.45, std: 0.0, worst: 5.45, n: 3}
  corridor-gap-v0/v0/stereo:
    bad0.5_pct: {max: 16.175395759613306, mean: 14.99, std: 0.394, worst: 15.24, n: 3}
    bad1_pct: {max: 10.142949327360089, mean: 9.902, std: 0.08039, worst: 9.992, n: 3}
    bad2_pct: {max: 6.146103442811191, mean: 6.061, std: 0.02844, worst: 6.086, n: 3}
    bad2_pct[0.3-1m]: {max: 10.963791376263934, mean: 10.62, std: 0.1154, worst: 10.72, n: 3}
    bad2_pct[1-2m]: {max: 8.49002066711626, mean: 8.367, std: 0.04115, worst: 8.408, n: 3}
    bad2_pct[2-3m]: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    bad2_pct[3-4.5m]: {max: 27.94144531946394, mean: 22.96, std: 1.661, worst: 24.52, n: 3}
    bad3_pct: {max: 5.204156008081375, mean: 5.199, std: 0.001672, worst: 5.201, n: 3}
    confidence_auc: {min: 0.5568029148099973, mean: 0.6628, std: 0.03532, worst: 0.6222, n: 3}
    d1_pct: {max: 5.204156008081375, mean: 5.199, std: 0.001672, worst: 5.201, n: 3}
    density_pct: {min: 95.09198605755414, mean: 95.15, std: 0.01772, worst: 95.13, n: 3}
    density_pct[0.3-1m]: {min: 92.82949584061555, mean: 92.86, std: 0.009435, worst: 92.85, n: 3}
    density_pct[1-2m]: {min: 91.50997933288373, mean: 91.63, std: 0.04115, worst: 91.59, n: 3}
    density_pct[2-3m]: {min: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    density_pct[3-4.5m]: {min: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    depth_abs_bias_pct: {max: 0.0286389234834337, mean: 0.02221, std: 0.002142, worst: 0.02362, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.0420882405932956, mean: 0.03103, std: 0.003686, worst: 0.0341,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.02054263570815988, mean: 0.01447, std: 0.002023, worst: 0.01678,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.08100697323735448, mean: 0.04972, std: 0.01043, worst: 0.05928,
      n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 13.297638842794779, mean: 7.195, std: 2.034, worst: 9.182, n: 3}
    depth_absrel: {max: 0.010484497974702859, mean: 0.009902, std: 0.0001942, worst: 0.01001, n: 3}
    depth_absrel[0.3-1m]: {max: 0.007678151529038751, mean: 0.007626, std: 1.727e-05, worst: 0.007643,
      n: 3}
    depth_absrel[1-2m]: {max: 0.005761278141100216, mean: 0.004918, std: 0.0002812, worst: 0.005242, n: 3}
    depth_absrel[2-3m]: {max: 0.01224678308595209, mean: 0.01037, std: 0.0006273, worst: 0.01103, n: 3}
    depth_absrel[3-4.5m]: {max: 0.11769078504365824, mean: 0.105, std: 0.004229, worst: 0.1077, n: 3}
    depth_delta1.25_pct: {min: 94.72579533664879, mean: 94.74, std: 0.004248, worst: 94.74, n: 3}
    depth_rmse_m: {max: 0.15775472555900527, mean: 0.1528, std: 0.00164, worst: 0.1547, n: 3}
    epe_px: {max: 0.20670440193703923, mean: 0.1966, std: 0.003367, worst: 0.1994, n: 3}
    epe_px[0.3-1m]: {max: 0.38688529140841144, mean: 0.3842, std: 0.0009015, worst: 0.3848, n: 3}
    epe_px[1-2m]: {max: 0.12137336556676229, mean: 0.1032, std: 0.006046, worst: 0.1102, n: 3}
    epe_px[2-3m]: {max: 0.15890051335870406, mean: 0.1328, std: 0.008693, worst: 0.142, n: 3}
    epe_px[3-4.5m]: {max: 1.258316592117044, mean: 1.129, std: 0.04296, worst: 1.166, n: 3}
    occ_iou: {min: 0.3097249492881, mean: 0.3708, std: 0.02037, worst: 0.3506, n: 3}
    occ_precision: {min: 0.7417985095110974, mean: 0.8479, std: 0.03537, worst: 0.8176, n: 3}
    occ_recall: {min: 0.9846153846153847, mean: 0.9846, std: 0.0, worst: 0.9846, n: 3}
  corridor-gap-v0/v1/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 5.45, mean: 5.45, std: 0.0, worst: 5.45, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 5.45, mean: 5.45, std: 0.0, worst: 5.45, n: 3}
  corridor-gap-v0/v1/stereo:
    bad0.5_pct: {max: 16.24316955003732, mean: 15.22, std: 0.3409, worst: 15.61, n: 3}
    bad1_pct: {max: 10.985999834863712, mean: 10.16, std: 0.2744, worst: 10.46, n: 3}
    bad2_pct: {max: 6.826135636566781, mean: 6.252, std: 0.1915, worst: 6.395, n: 3}
    bad2_pct[0.3-1m]: {max: 12.769919174399389, mean: 10.8, std: 0.655, worst: 11.32, n: 3}
    bad2_pct[1-2m]: {max: 8.460489909063801, mean: 8.344, std: 0.03879, worst: 8.378, n: 3}
    bad2_pct[2-3m]: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    bad2_pct[3-4.5m]: {max: 65.43763684657537, mean: 30.93, std: 11.5, worst: 41.96, n: 3}
    bad3_pct: {max: 5.606894675503016, mean: 5.32, std: 0.09574, worst: 5.393, n: 3}
    confidence_auc: {min: 0.6746857877042071, mean: 0.734, std: 0.01976, worst: 0.7158, n: 3}
    d1_pct: {max: 5.606894675503016, mean: 5.32, std: 0.09574, worst: 5.393, n: 3}
    density_pct: {min: 95.10958389664403, mean: 95.15, std: 0.012, worst: 95.13, n: 3}
    density_pct[0.3-1m]: {min: 92.82013695789232, mean: 92.86, std: 0.01187, worst: 92.84, n: 3}
    density_pct[1-2m]: {min: 91.53951009093619, mean: 91.66, std: 0.03879, worst: 91.62, n: 3}
    density_pct[2-3m]: {min: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    density_pct[3-4.5m]: {min: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    depth_abs_bias_pct: {max: 0.029108660525502664, mean: 0.01592, std: 0.004396, worst: 0.02086, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.039499124367419314, mean: 0.02899, std: 0.003504, worst: 0.03255,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.020645421095704254, mean: 0.01447, std: 0.002059, worst: 0.01587,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.09752207057822376, mean: 0.03257, std: 0.02165, worst: 0.05737,
      n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 21.913209716952274, mean: 13.1, std: 2.939, worst: 16.12, n: 3}
    depth_absrel: {max: 0.011061483926657133, mean: 0.01042, std: 0.0002148, worst: 0.0106, n: 3}
    depth_absrel[0.3-1m]: {max: 0.008761636641097607, mean: 0.007775, std: 0.000329, worst: 0.008129,
      n: 3}
    depth_absrel[1-2m]: {max: 0.005523294000860699, mean: 0.004945, std: 0.0001928, worst: 0.00513, n: 3}
    depth_absrel[2-3m]: {max: 0.012287730000691903, mean: 0.0103, std: 0.0006642, worst: 0.01102, n: 3}
    depth_absrel[3-4.5m]: {max: 0.21756585727347638, mean: 0.1353, std: 0.02741, worst: 0.1592, n: 3}
    depth_delta1.25_pct: {min: 94.43869336084106, mean: 94.62, std: 0.06135, worst: 94.55, n: 3}
    depth_rmse_m: {max: 0.19781326072088404, mean: 0.171, std: 0.00893, worst: 0.1812, n: 3}
    epe_px: {max: 0.22153156346925146, mean: 0.2043, std: 0.005751, worst: 0.2099, n: 3}
    epe_px[0.3-1m]: {max: 0.44476353078872616, mean: 0.3921, std: 0.01756, worst: 0.4109, n: 3}
    epe_px[1-2m]: {max: 0.11624432703994786, mean: 0.1046, std: 0.00388, worst: 0.1085, n: 3}
    epe_px[2-3m]: {max: 0.15892645203141248, mean: 0.1322, std: 0.008904, worst: 0.1419, n: 3}
    epe_px[3-4.5m]: {max: 2.468641820152243, mean: 1.449, std: 0.3398, worst: 1.743, n: 3}
    occ_iou: {min: 0.235170632684694, mean: 0.321, std: 0.02861, worst: 0.289, n: 3}
    occ_precision: {min: 0.5257189203739521, mean: 0.7176, std: 0.06396, worst: 0.6465, n: 3}
    occ_recall: {min: 0.9687063008954211, mean: 0.9949, std: 0.008748, worst: 0.9848, n: 3}
  corridor-gap-v0/v2/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 5.45, mean: 5.45, std: 0.0, worst: 5.45, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 5.45, mean: 5.45, std: 0.0, worst: 5.45, n: 3}
  corridor-gap-v0/v2/stereo:
    bad0.5_pct: {max: 15.729488015141483, mean: 14.92, std: 0.27, worst: 15.23, n: 3}
    bad1_pct: {max: 10.238987795030008, mean: 10.04, std: 0.06572, worst: 10.1, n: 3}
    bad2_pct: {max: 6.733785300066463, mean: 6.228, std: 0.1686, worst: 6.348, n: 3}
    bad2_pct[0.3-1m]: {max: 12.510032099249537, mean: 10.78, std: 0.5756, worst: 11.29, n: 3}
    bad2_pct[1-2m]: {max: 8.613809719823912, mean: 8.406, std: 0.06929, worst: 8.456, n: 3}
    bad2_pct[2-3m]: {max: 0.003957217700349226, mean: 0.001069, std: 0.0009629, worst: 0.001869, n: 3}
    bad2_pct[3-4.5m]: {max: 42.883962892702584, mean: 23.09, std: 6.6, worst: 30.07, n: 3}
    bad3_pct: {max: 5.550765111891403, mean: 5.279, std: 0.09053, worst: 5.341, n: 3}
    confidence_auc: {min: 0.5717555746048482, mean: 0.6879, std: 0.03872, worst: 0.6503, n: 3}
    d1_pct: {max: 5.550765111891403, mean: 5.279, std: 0.09053, worst: 5.341, n: 3}
    density_pct: {min: 95.0489757814165, mean: 95.12, std: 0.02333, worst: 95.1, n: 3}
    density_pct[0.3-1m]: {min: 92.84844045606192, mean: 92.86, std: 0.002907, worst: 92.86, n: 3}
    density_pct[1-2m]: {min: 91.38619989090071, mean: 91.59, std: 0.06934, worst: 91.54, n: 3}
    density_pct[2-3m]: {min: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    density_pct[3-4.5m]: {min: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 3}
    depth_abs_bias_pct: {max: 0.01741028859575478, mean: 0.01186, std: 0.00185, worst: 0.01327, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.04571401010683526, mean: 0.02599, std: 0.006574, worst: 0.03345,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.019485741531808126, mean: 0.004844, std: 0.00488, worst: 0.009794,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.07471904048977562, mean: 0.03542, std: 0.0131, worst: 0.04849, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 14.200990274584214, mean: 11.21, std: 0.9956, worst: 12.33, n: 3}
    depth_absrel: {max: 0.010962302441023159, mean: 0.01023, std: 0.0002451, worst: 0.01041, n: 3}
    depth_absrel[0.3-1m]: {max: 0.009083931128920248, mean: 0.007613, std: 0.0004902, worst: 0.00804,
      n: 3}
    depth_absrel[1-2m]: {max: 0.005967816840430451, mean: 0.004749, std: 0.0004062, worst: 0.005218, n: 3}
    depth_absrel[2-3m]: {max: 0.012569966863342379, mean: 0.01043, std: 0.000713, worst: 0.01111, n: 3}
    depth_absrel[3-4.5m]: {max: 0.15327257105386244, mean: 0.1214, std: 0.01062, worst: 0.1299, n: 3}
    depth_delta1.25_pct: {min: 94.51336766050302, mean: 94.63, std: 0.03899, worst: 94.59, n: 3}
    depth_rmse_m: {max: 0.18362101078425683, mean: 0.1649, std: 0.006256, worst: 0.1714, n: 3}
    epe_px: {max: 0.20313065254675658, mean: 0.1991, std: 0.001335, worst: 0.2006, n: 3}
    epe_px[0.3-1m]: {max: 0.45989538071513936, mean: 0.3843, std: 0.02521, worst: 0.4058, n: 3}
    epe_px[1-2m]: {max: 0.12543548501921487, mean: 0.09949, std: 0.00865, worst: 0.1094, n: 3}
    epe_px[2-3m]: {max: 0.16185180125780196, mean: 0.1337, std: 0.009372, worst: 0.1429, n: 3}
    epe_px[3-4.5m]: {max: 1.6349173939308521, mean: 1.279, std: 0.1187, worst: 1.384, n: 3}
    occ_iou: {min: 0.17998344438028258, mean: 0.3353, std: 0.05179, worst: 0.2896, n: 3}
    occ_precision: {min: 0.4129387473775876, mean: 0.7413, std: 0.1095, worst: 0.6455, n: 3}
    occ_recall: {min: 0.9687063008954211, mean: 0.9949, std: 0.008748, worst: 0.9848, n: 3}
  empty-room-v0/v0/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 3.9500000000000024, mean: 3.95, std: 5.439e-16, worst: 3.95, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 3.9500000000000024, mean: 3.95, std: 5.439e-16, worst: 3.95, n: 3}
  empty-room-v0/v0/stereo:
    bad0.5_pct: {max: 19.084378152948837, mean: 18.22, std: 0.2884, worst: 18.54, n: 3}
    bad1_pct: {max: 14.063489966262859, mean: 13.35, std: 0.2384, worst: 13.6, n: 3}
    bad2_pct: {max: 6.272412421747833, mean: 6.0, std: 0.09065, worst: 6.102, n: 3}
    bad2_pct[0.3-1m]: {max: 12.260510429943995, mean: 10.94, std: 0.4387, worst: 11.32, n: 3}
    bad2_pct[1-2m]: {max: 3.9528319138293506, mean: 3.932, std: 0.007002, worst: 3.939, n: 3}
    bad2_pct[2-3m]: {max: 3.6175017391920714, mean: 2.946, std: 0.2239, worst: 3.194, n: 3}
    bad2_pct[3-4.5m]: {max: 11.818431973698985, mean: 10.52, std: 0.4344, worst: 11.02, n: 3}
    bad3_pct: {max: 4.173628183945134, mean: 3.98, std: 0.06461, worst: 4.049, n: 3}
    confidence_auc: {min: 0.4187729609603721, mean: 0.4377, std: 0.006306, worst: 0.4305, n: 3}
    d1_pct: {max: 4.173628183945134, mean: 3.98, std: 0.06461, worst: 4.049, n: 3}
    density_pct: {min: 96.19948715388692, mean: 96.23, std: 0.008978, worst: 96.22, n: 3}
    density_pct[0.3-1m]: {min: 92.84751064525669, mean: 92.86, std: 0.003729, worst: 92.86, n: 3}
    density_pct[1-2m]: {min: 96.04687213863208, mean: 96.07, std: 0.007288, worst: 96.06, n: 3}
    density_pct[2-3m]: {min: 97.78403513719657, mean: 97.91, std: 0.04365, worst: 97.86, n: 3}
    density_pct[3-4.5m]: {min: 89.29811510506363, mean: 89.76, std: 0.1537, worst: 89.59, n: 3}
    depth_abs_bias_pct: {max: 0.03570640523337341, mean: 0.02661, std: 0.003032, worst: 0.02913, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.04463112991544194, mean: 0.0336, std: 0.003678, worst: 0.03784,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.005616891915083888, mean: 0.002093, std: 0.001175, worst: 0.003254,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 8.914514430731284, mean: 2.549, std: 2.122, worst: 4.993, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.667155226406956, mean: 0.4113, std: 0.08529, worst: 0.4877, n: 3}
    depth_absrel: {max: 0.019645839204002008, mean: 0.01837, std: 0.0004268, worst: 0.01881, n: 3}
    depth_absrel[0.3-1m]: {max: 0.008357877665162758, mean: 0.007907, std: 0.0001504, worst: 0.008003,
      n: 3}
    depth_absrel[1-2m]: {max: 0.005519591760848515, mean: 0.004309, std: 0.0004035, worst: 0.004713, n: 3}
    depth_absrel[2-3m]: {max: 0.06510024888079195, mean: 0.05036, std: 0.004913, worst: 0.056, n: 3}
    depth_absrel[3-4.5m]: {max: 0.04722569646576976, mean: 0.04582, std: 0.0004695, worst: 0.0461, n: 3}
    depth_delta1.25_pct: {min: 94.75204820845065, mean: 94.89, std: 0.04519, worst: 94.84, n: 3}
    depth_rmse_m: {max: 0.2191268222321321, mean: 0.2094, std: 0.003233, worst: 0.2131, n: 3}
    epe_px: {max: 0.27857117848810115, mean: 0.2682, std: 0.003451, worst: 0.2711, n: 3}
    epe_px[0.3-1m]: {max: 0.4249084355886909, mean: 0.3989, std: 0.008671, worst: 0.4042, n: 3}
    epe_px[1-2m]: {max: 0.10969862934074147, mean: 0.09038, std: 0.006439, worst: 0.0969, n: 3}
    epe_px[2-3m]: {max: 0.7884182725561738, mean: 0.6079, std: 0.06018, worst: 0.676, n: 3}
    epe_px[3-4.5m]: {max: 0.42964767793183567, mean: 0.4172, std: 0.004158, worst: 0.4213, n: 3}
    occ_iou: {min: -0.025211140170881635, mean: 0.127, std: 0.05075, worst: 0.08163, n: 3}
    occ_precision: {min: -0.08850473824686589, mean: 0.3863, std: 0.1583, worst: 0.234, n: 3}
    occ_recall: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
  empty-room-v0/v1/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 3.9500000000000024, mean: 3.95, std: 5.439e-16, worst: 3.95, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 3.9500000000000024, mean: 3.95, std: 5.439e-16, worst: 3.95, n: 3}
  empty-room-v0/v1/stereo:
    bad0.5_pct: {max: 19.57716551145114, mean: 16.27, std: 1.104, worst: 17.2, n: 3}
    bad1_pct: {max: 14.110808169561665, mean: 11.7, std: 0.8024, worst: 12.24, n: 3}
    bad2_pct: {max: 6.6233061155581145, mean: 5.511, std: 0.3707, worst: 5.785, n: 3}
    bad2_pct[0.3-1m]: {max: 11.04470275227312, mean: 10.22, std: 0.276, worst: 10.53, n: 3}
    bad2_pct[1-2m]: {max: 3.954413082437276, mean: 3.926, std: 0.009521, worst: 3.935, n: 3}
    bad2_pct[2-3m]: {max: 4.852570460268945, mean: 2.685, std: 0.7224, worst: 3.515, n: 3}
    bad2_pct[3-4.5m]: {max: 10.544195749545286, mean: 7.511, std: 1.011, worst: 8.132, n: 3}
    bad3_pct: {max: 4.423741403774455, mean: 4.068, std: 0.1186, worst: 4.203, n: 3}
    confidence_auc: {min: 0.3617690804296617, mean: 0.4327, std: 0.02363, worst: 0.4137, n: 3}
    d1_pct: {max: 4.423741403774455, mean: 4.068, std: 0.1186, worst: 4.203, n: 3}
    density_pct: {min: 95.66342672558268, mean: 96.01, std: 0.1171, worst: 95.88, n: 3}
    density_pct[0.3-1m]: {min: 92.84622220364552, mean: 92.86, std: 0.003689, worst: 92.85, n: 3}
    density_pct[1-2m]: {min: 96.04862649860621, mean: 96.07, std: 0.008694, worst: 96.07, n: 3}
    density_pct[2-3m]: {min: 97.01266112884605, mean: 97.74, std: 0.2419, worst: 97.46, n: 3}
    density_pct[3-4.5m]: {min: 89.48093852516783, mean: 92.5, std: 1.005, worst: 91.87, n: 3}
    depth_abs_bias_pct: {max: 0.034185813881151425, mean: 0.01876, std: 0.005141, worst: 0.02401, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.04175956429042524, mean: 0.0312, std: 0.003521, worst: 0.03387,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.016700502531005496, mean: 0.005101, std: 0.003867, worst: 0.009526,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 1.577517230271567, mean: 0.7505, std: 0.2757, worst: 0.9322, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.11619899748496182, mean: 0.05646, std: 0.01991, worst: 0.06885,
      n: 3}
    depth_absrel: {max: 0.018991986359155895, mean: 0.01502, std: 0.001325, worst: 0.01642, n: 3}
    depth_absrel[0.3-1m]: {max: 0.008258186814255655, mean: 0.007227, std: 0.0003437, worst: 0.007566,
      n: 3}
    depth_absrel[1-2m]: {max: 0.005646329930084346, mean: 0.003893, std: 0.0005846, worst: 0.004557, n: 3}
    depth_absrel[2-3m]: {max: 0.057910016965328506, mean: 0.03751, std: 0.006799, worst: 0.04245, n: 3}
    depth_absrel[3-4.5m]: {max: 0.036199755579570135, mean: 0.02159, std: 0.00487, worst: 0.02595, n: 3}
    depth_delta1.25_pct: {min: 94.36086460102814, mean: 95.1, std: 0.245, worst: 94.93, n: 3}
    depth_rmse_m: {max: 0.231939074520794, mean: 0.1831, std: 0.01627, worst: 0.1979, n: 3}
    epe_px: {max: 0.27596338696763745, mean: 0.2258, std: 0.01671, worst: 0.2409, n: 3}
    epe_px[0.3-1m]: {max: 0.4135187517360077, mean: 0.3647, std: 0.01627, worst: 0.3805, n: 3}
    epe_px[1-2m]: {max: 0.11401099408083855, mean: 0.0819, std: 0.01071, worst: 0.09393, n: 3}
    epe_px[2-3m]: {max: 0.6887862526064229, mean: 0.4525, std: 0.07878, worst: 0.5052, n: 3}
    epe_px[3-4.5m]: {max: 0.32309873359867947, mean: 0.1956, std: 0.04251, worst: 0.2338, n: 3}
    occ_iou: {min: 0.07446468906366308, mean: 0.186, std: 0.03718, worst: 0.1441, n: 3}
    occ_precision: {min: 0.15513978247129612, mean: 0.3851, std: 0.07666, worst: 0.3, n: 3}
    occ_recall: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
  empty-room-v0/v2/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 3.9500000000000024, mean: 3.95, std: 5.439e-16, worst: 3.95, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 3.9500000000000024, mean: 3.95, std: 5.439e-16, worst: 3.95, n: 3}
  empty-room-v0/v2/stereo:
    bad0.5_pct: {max: 25.46310643088083, mean: 18.66, std: 2.269, worst: 21.2, n: 3}
    bad1_pct: {max: 19.45230540079138, mean: 13.59, std: 1.953, worst: 15.78, n: 3}
    bad2_pct: {max: 9.012932610793719, mean: 6.432, std: 0.8604, worst: 7.371, n: 3}
    bad2_pct[0.3-1m]: {max: 15.39995849244173, mean: 12.15, std: 1.083, worst: 13.39, n: 3}
    bad2_pct[1-2m]: {max: 3.9746978985926984, mean: 3.935, std: 0.01323, worst: 3.95, n: 3}
    bad2_pct[2-3m]: {max: 6.070282228155568, mean: 3.044, std: 1.009, worst: 4.194, n: 3}
    bad2_pct[3-4.5m]: {max: 10.772132401396986, mean: 8.85, std: 0.6406, worst: 9.379, n: 3}
    bad3_pct: {max: 5.28837643162546, mean: 4.267, std: 0.3406, worst: 4.619, n: 3}
    confidence_auc: {min: 0.37735231718389206, mean: 0.4651, std: 0.02924, worst: 0.4466, n: 3}
    d1_pct: {max: 5.28837643162546, mean: 4.267, std: 0.3406, worst: 4.619, n: 3}
    density_pct: {min: 95.79295271346754, mean: 96.16, std: 0.1215, worst: 96.08, n: 3}
    density_pct[0.3-1m]: {min: 92.84835420713354, mean: 92.86, std: 0.004045, worst: 92.86, n: 3}
    density_pct[1-2m]: {min: 96.0552522031934, mean: 96.08, std: 0.00941, worst: 96.08, n: 3}
    density_pct[2-3m]: {min: 97.80672303242632, mean: 97.87, std: 0.02134, worst: 97.85, n: 3}
    density_pct[3-4.5m]: {min: 89.92286143109425, mean: 91.58, std: 0.5536, worst: 90.97, n: 3}
    depth_abs_bias_pct: {max: 0.04575651811349317, mean: 0.02646, std: 0.006431, worst: 0.03327, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.05602645797369536, mean: 0.03873, std: 0.005766, worst: 0.04512,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.034982938751359924, mean: 0.01215, std: 0.007612, worst: 0.01992,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 12.691780460795403, mean: 2.739, std: 3.318, worst: 6.569, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.41459244294042397, mean: 0.1967, std: 0.07262, worst: 0.2612,
      n: 3}
    depth_absrel: {max: 0.02481600582604273, mean: 0.01806, std: 0.002254, worst: 0.02061, n: 3}
    depth_absrel[0.3-1m]: {max: 0.01197750139698988, mean: 0.008673, std: 0.001102, worst: 0.009945, n: 3}
    depth_absrel[1-2m]: {max: 0.009569553125788055, mean: 0.005366, std: 0.001401, worst: 0.006351, n: 3}
    depth_absrel[2-3m]: {max: 0.08759302894958566, mean: 0.04632, std: 0.01376, worst: 0.06216, n: 3}
    depth_absrel[3-4.5m]: {max: 0.05045879632514476, mean: 0.03236, std: 0.006034, worst: 0.03807, n: 3}
    depth_delta1.25_pct: {min: 93.53148750915861, mean: 94.85, std: 0.4402, worst: 94.46, n: 3}
    depth_rmse_m: {max: 0.2718323804834432, mean: 0.2081, std: 0.02124, worst: 0.2302, n: 3}
    epe_px: {max: 0.3973754390603739, mean: 0.2771, std: 0.04009, worst: 0.3225, n: 3}
    epe_px[0.3-1m]: {max: 0.6016281568554804, mean: 0.4374, std: 0.05475, worst: 0.5006, n: 3}
    epe_px[1-2m]: {max: 0.1844922590439583, mean: 0.1095, std: 0.025, worst: 0.1267, n: 3}
    epe_px[2-3m]: {max: 1.102265437102329, mean: 0.5749, std: 0.1758, worst: 0.7771, n: 3}
    epe_px[3-4.5m]: {max: 0.4550296411161367, mean: 0.296, std: 0.053, worst: 0.3409, n: 3}
    occ_iou: {min: 0.007219759572507686, mean: 0.1002, std: 0.03099, worst: 0.06579, n: 3}
    occ_precision: {min: 0.0920158454708623, mean: 0.221, std: 0.04298, worst: 0.1757, n: 3}
    occ_recall: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
  low-light-v0/v0/episode-oracle:
    collision_moving_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_static_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    distance_to_goal_m: {max: 0.23308309657022264, mean: 0.2331, std: 0.0, worst: 0.2331, n: 3}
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
  low-light-v0/v0/episode-stereo:
    bad2_pct_mean: {max: 17.433547289144784, mean: 15.78, std: 0.5495, worst: 16.4, n: 3}
    collision_moving_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_static_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    density_pct_mean: {min: 89.76594652874763, mean: 90.77, std: 0.3332, worst: 90.38, n: 3}
    distance_to_goal_m: {max: 0.23141513815360634, mean: 0.2205, std: 0.003653, worst: 0.224, n: 3}
    epe_px_mean: {max: 0.980740508598471, mean: 0.918, std: 0.02092, worst: 0.9421, n: 3}
    failure_calibration_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_perception_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_planning_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    left_world_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    min_clearance_m: {min: -0.10951880340324682, mean: 0.1934, std: 0.101, worst: 0.1127, n: 3}
    occ_iou_mean: {min: 0.3799682081690345, mean: 0.4094, std: 0.009811, worst: 0.4011, n: 3}
    occ_precision_final: {min: 0.7600754969626448, mean: 0.7795, std: 0.00647, worst: 0.772, n: 3}
    occ_precision_mean: {min: 0.7707893750683197, mean: 0.8112, std: 0.01348, worst: 0.8032, n: 3}
    occ_recall_final: {min: 0.9639653846068369, mean: 0.992, std: 0.009333, worst: 0.9812, n: 3}
    occ_recall_mean: {min: 0.9428485828364354, mean: 0.9717, std: 0.009626, worst: 0.9606, n: 3}
    path_length_m: {max: 3.9057490082880157, mean: 3.542, std: 0.1213, worst: 3.66, n: 3}
    provisional_steps: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    recoveries: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    reward_total: {min: 11.2621709705139, mean: 11.86, std: 0.1991, worst: 11.68, n: 3}
    safety_stops: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    spl: {min: 0.807421864513016, mean: 0.9002, std: 0.03093, worst: 0.8704, n: 3}
    spl_vs_oracle: {min: 0.84980615090461, mean: 0.9475, std: 0.03255, worst: 0.9161, n: 3}
    stopped_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    success_rate: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    time_to_goal_s: {max: 16.901694671870384, mean: 11.0, std: 1.967, worst: 12.8, n: 3}
    timeout_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
  low-light-v0/v0/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 3.5642135623730944, mean: 3.564, std: 0.0, worst: 3.564, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 3.4048562501747557, mean: 3.405, std: 0.0, worst: 3.405, n: 3}
  low-light-v0/v0/stereo:
    bad0.5_pct: {max: 45.46031642305565, mean: 44.68, std: 0.2615, worst: 44.98, n: 3}
    bad1_pct: {max: 27.209468948538643, mean: 26.79, std: 0.141, worst: 26.93, n: 3}
    bad2_pct: {max: 13.509087579391972, mean: 13.4, std: 0.03756, worst: 13.43, n: 3}
    bad2_pct[0.3-1m]: {max: 19.39828017021896, mean: 15.02, std: 1.458, worst: 16.5, n: 3}
    bad2_pct[1-2m]: {max: 10.068180193511756, mean: 8.411, std: 0.5525, worst: 9.046, n: 3}
    bad2_pct[2-3m]: {max: 48.78516959214686, mean: 37.64, std: 3.716, worst: 40.11, n: 3}
    bad2_pct[3-4.5m]: {max: 59.945415431808115, mean: 56.23, std: 1.238, worst: 57.62, n: 3}
    bad3_pct: {max: 9.042399726469275, mean: 8.557, std: 0.1617, worst: 8.731, n: 3}
    confidence_auc: {min: 0.8514797544935437, mean: 0.8729, std: 0.007144, worst: 0.8653, n: 3}
    d1_pct: {max: 9.042399726469275, mean: 8.557, std: 0.1617, worst: 8.731, n: 3}
    density_pct: {min: 96.41162432176887, mean: 96.54, std: 0.0434, worst: 96.51, n: 3}
    density_pct[0.3-1m]: {min: 92.86824879212534, mean: 93.08, std: 0.07189, worst: 93.01, n: 3}
    density_pct[1-2m]: {min: 97.48036237102977, mean: 97.66, std: 0.06032, worst: 97.62, n: 3}
    density_pct[2-3m]: {min: 97.95429466698164, mean: 99.22, std: 0.4211, worst: 98.74, n: 3}
    density_pct[3-4.5m]: {min: 87.9153268770381, mean: 88.18, std: 0.08933, worst: 88.12, n: 3}
    depth_abs_bias_pct: {max: 0.6201697487418067, mean: 0.4933, std: 0.0423, worst: 0.5335, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.9707554901419171, mean: 0.7907, std: 0.06003, worst: 0.8531, n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.5099171362800561, mean: 0.3283, std: 0.06053, worst: 0.3891, n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.28587384742493444, mean: 0.1026, std: 0.06108, worst: 0.1672, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 29.71779485841921, mean: 18.07, std: 3.884, worst: 22.4, n: 3}
    depth_absrel: {max: 0.21660393069452943, mean: 0.1299, std: 0.02889, worst: 0.1576, n: 3}
    depth_absrel[0.3-1m]: {max: 0.022118531561948963, mean: 0.01886, std: 0.001087, worst: 0.01993, n: 3}
    depth_absrel[1-2m]: {max: 0.2909223528658874, mean: 0.1424, std: 0.04951, worst: 0.1935, n: 3}
    depth_absrel[2-3m]: {max: 1.2332387557943914, mean: 0.4868, std: 0.2488, worst: 0.6748, n: 3}
    depth_absrel[3-4.5m]: {max: 1.0288841783562916, mean: 0.4894, std: 0.1798, worst: 0.6969, n: 3}
    depth_delta1.25_pct: {min: 89.87237318280292, mean: 91.08, std: 0.4042, worst: 90.79, n: 3}
    depth_rmse_m: {max: 28.32285528499846, mean: 15.2, std: 4.373, worst: 20.22, n: 3}
    epe_px: {max: 0.8860075872372406, mean: 0.8533, std: 0.0109, worst: 0.8639, n: 3}
    epe_px[0.3-1m]: {max: 0.994355822895216, mean: 0.838, std: 0.05211, worst: 0.8914, n: 3}
    epe_px[1-2m]: {max: 0.7227453834051276, mean: 0.6919, std: 0.0103, worst: 0.7035, n: 3}
    epe_px[2-3m]: {max: 2.7195510703842825, mean: 2.015, std: 0.2347, worst: 2.177, n: 3}
    epe_px[3-4.5m]: {max: 2.6022252537660937, mean: 2.409, std: 0.06454, worst: 2.448, n: 3}
    occ_iou: {min: 0.1383240271133428, mean: 0.2057, std: 0.02247, worst: 0.1806, n: 3}
    occ_precision: {min: 0.2586691911509521, mean: 0.4118, std: 0.05106, worst: 0.3529, n: 3}
    occ_recall: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
  low-light-v0/v1/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 3.7402229439725265, mean: 3.55, std: 0.06327, worst: 3.606, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 3.5313478423097324, mean: 3.378, std: 0.05119, worst: 3.41, n: 3}
  low-light-v0/v1/stereo:
    bad0.5_pct: {max: 49.29261591721391, mean: 45.63, std: 1.22, worst: 46.7, n: 3}
    bad1_pct: {max: 29.199242667206214, mean: 27.5, std: 0.5654, worst: 27.98, n: 3}
    bad2_pct: {max: 14.19694035313888, mean: 13.68, std: 0.1713, worst: 13.88, n: 3}
    bad2_pct[0.3-1m]: {max: 18.05619615577821, mean: 15.51, std: 0.8482, worst: 16.08, n: 3}
    bad2_pct[1-2m]: {max: 10.03884800647656, mean: 9.085, std: 0.318, worst: 9.376, n: 3}
    bad2_pct[2-3m]: {max: 69.05202666737682, mean: 39.16, std: 9.964, worst: 45.97, n: 3}
    bad2_pct[3-4.5m]: {max: 62.61539207064673, mean: 56.4, std: 2.071, worst: 58.42, n: 3}
    bad3_pct: {max: 9.211698432022612, mean: 8.742, std: 0.1566, worst: 8.85, n: 3}
    confidence_auc: {min: 0.8438080535626877, mean: 0.8678, std: 0.008009, worst: 0.8629, n: 3}
    d1_pct: {max: 9.211698432022612, mean: 8.742, std: 0.1566, worst: 8.85, n: 3}
    density_pct: {min: 96.4141926046049, mean: 96.65, std: 0.07763, worst: 96.59, n: 3}
    density_pct[0.3-1m]: {min: 92.35226731716556, mean: 93.23, std: 0.2938, worst: 93.02, n: 3}
    density_pct[1-2m]: {min: 97.20170777815123, mean: 97.85, std: 0.2149, worst: 97.6, n: 3}
    density_pct[2-3m]: {min: 98.52102903883943, mean: 99.18, std: 0.2199, worst: 98.93, n: 3}
    density_pct[3-4.5m]: {min: 87.44086317793524, mean: 88.27, std: 0.2752, worst: 88.03, n: 3}
    depth_abs_bias_pct: {max: 0.7718484087406604, mean: 0.5264, std: 0.08181, worst: 0.6008, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 1.2110202758692135, mean: 0.8545, std: 0.1188, worst: 0.9363, n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.5978099060992046, mean: 0.342, std: 0.08526, worst: 0.4275, n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.939935034754367, mean: 0.2331, std: 0.2356, worst: 0.4832, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 20.373759194296774, mean: 17.34, std: 1.01, worst: 17.96, n: 3}
    depth_absrel: {max: 0.6045701456153616, mean: 0.2656, std: 0.113, worst: 0.3954, n: 3}
    depth_absrel[0.3-1m]: {max: 1.538050699382314, mean: 0.2641, std: 0.4246, worst: 0.7545, n: 3}
    depth_absrel[1-2m]: {max: 0.4545941924699347, mean: 0.2285, std: 0.07535, worst: 0.3113, n: 3}
    depth_absrel[2-3m]: {max: 2.506915066954048, mean: 1.033, std: 0.4915, worst: 1.379, n: 3}
    depth_absrel[3-4.5m]: {max: 0.7723477909677889, mean: 0.4753, std: 0.09902, worst: 0.5885, n: 3}
    depth_delta1.25_pct: {min: 90.54011908521116, mean: 91.04, std: 0.1658, worst: 90.91, n: 3}
    depth_rmse_m: {max: 48.084088012077515, mean: 37.82, std: 3.423, worst: 39.91, n: 3}
    epe_px: {max: 1.1337488751054965, mean: 0.9513, std: 0.06083, worst: 0.9903, n: 3}
    epe_px[0.3-1m]: {max: 1.530225305533039, mean: 0.955, std: 0.1917, worst: 1.172, n: 3}
    epe_px[1-2m]: {max: 0.8904517416970782, mean: 0.7675, std: 0.04097, worst: 0.8083, n: 3}
    epe_px[2-3m]: {max: 5.594208237903729, mean: 2.586, std: 1.003, worst: 3.612, n: 3}
    epe_px[3-4.5m]: {max: 3.2071333274170675, mean: 2.516, std: 0.2303, worst: 2.774, n: 3}
    occ_iou: {min: 0.08603460072113236, mean: 0.2071, std: 0.04034, worst: 0.1824, n: 3}
    occ_precision: {min: 0.1985634098725529, mean: 0.4269, std: 0.0761, worst: 0.3812, n: 3}
    occ_recall: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
  low-light-v0/v2/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 3.605634918610404, mean: 3.606, std: 0.0, worst: 3.606, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 3.4744259576919205, mean: 3.427, std: 0.01565, worst: 3.446, n: 3}
  low-light-v0/v2/stereo:
    bad0.5_pct: {max: 49.482327746810284, mean: 45.5, std: 1.327, worst: 46.64, n: 3}
    bad1_pct: {max: 30.45916566806453, mean: 27.46, std: 0.9988, worst: 28.54, n: 3}
    bad2_pct: {max: 15.711289394502982, mean: 13.85, std: 0.6213, worst: 14.54, n: 3}
    bad2_pct[0.3-1m]: {max: 17.31748887327463, mean: 15.36, std: 0.6541, worst: 16.07, n: 3}
    bad2_pct[1-2m]: {max: 9.66233829223129, mean: 9.424, std: 0.07943, worst: 9.514, n: 3}
    bad2_pct[2-3m]: {max: 59.02517475550102, mean: 32.99, std: 8.678, worst: 42.95, n: 3}
    bad2_pct[3-4.5m]: {max: 61.7183781348662, mean: 58.39, std: 1.11, worst: 59.46, n: 3}
    bad3_pct: {max: 10.300211118258726, mean: 9.041, std: 0.4196, worst: 9.524, n: 3}
    confidence_auc: {min: 0.8636486392568998, mean: 0.8745, std: 0.003602, worst: 0.8707, n: 3}
    d1_pct: {max: 10.300211118258726, mean: 9.041, std: 0.4196, worst: 9.524, n: 3}
    density_pct: {min: 96.29792469907656, mean: 96.56, std: 0.08816, worst: 96.49, n: 3}
    density_pct[0.3-1m]: {min: 92.99774503000201, mean: 93.1, std: 0.03419, worst: 93.07, n: 3}
    density_pct[1-2m]: {min: 96.4930800273309, mean: 97.54, std: 0.3477, worst: 97.27, n: 3}
    density_pct[2-3m]: {min: 99.0275987463409, mean: 99.43, std: 0.133, worst: 99.29, n: 3}
    density_pct[3-4.5m]: {min: 87.03814500176283, mean: 88.18, std: 0.3814, worst: 87.82, n: 3}
    depth_abs_bias_pct: {max: 0.6598096485881864, mean: 0.4772, std: 0.06088, worst: 0.5169, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 1.1354637094754192, mean: 0.7779, std: 0.1192, worst: 0.8563, n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.5042449576757195, mean: 0.3745, std: 0.04325, worst: 0.3999, n: 3}
    depth_abs_bias_pct[2-3m]: {max: 0.5558030301087726, mean: 0.1772, std: 0.1262, worst: 0.3045, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 34.34401891813389, mean: 18.63, std: 5.238, worst: 21.75, n: 3}
    depth_absrel: {max: 0.583061505862077, mean: 0.2196, std: 0.1212, worst: 0.3569, n: 3}
    depth_absrel[0.3-1m]: {max: 0.02187162559035129, mean: 0.0192, std: 0.0008891, worst: 0.02003, n: 3}
    depth_absrel[1-2m]: {max: 0.8185045960777885, mean: 0.2181, std: 0.2001, worst: 0.4492, n: 3}
    depth_absrel[2-3m]: {max: 2.944572686251908, mean: 1.02, std: 0.6415, worst: 1.733, n: 3}
    depth_absrel[3-4.5m]: {max: 1.867528872401682, mean: 0.7346, std: 0.3777, worst: 1.161, n: 3}
    depth_delta1.25_pct: {min: 90.04569510775903, mean: 90.83, std: 0.2622, worst: 90.58, n: 3}
    depth_rmse_m: {max: 162.1173401759013, mean: 39.43, std: 40.9, worst: 86.44, n: 3}
    epe_px: {max: 1.0970200465131714, mean: 0.8988, std: 0.06609, worst: 0.9737, n: 3}
    epe_px[0.3-1m]: {max: 0.9702912714046141, mean: 0.8572, std: 0.03769, worst: 0.8949, n: 3}
    epe_px[1-2m]: {max: 0.9077468505396624, mean: 0.7542, std: 0.05119, worst: 0.8109, n: 3}
    epe_px[2-3m]: {max: 3.534077164129881, mean: 1.973, std: 0.5205, worst: 2.574, n: 3}
    epe_px[3-4.5m]: {max: 3.133995934776861, mean: 2.543, std: 0.1969, worst: 2.732, n: 3}
    occ_iou: {min: 0.11379701098698271, mean: 0.2096, std: 0.03194, worst: 0.1754, n: 3}
    occ_precision: {min: 0.3128064979918753, mean: 0.4233, std: 0.03682, worst: 0.3869, n: 3}
    occ_recall: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
  textureless-wall-v0/v0/episode-oracle:
    collision_moving_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_static_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    distance_to_goal_m: {max: 0.22704827648022077, mean: 0.227, std: 0.0, worst: 0.227, n: 3}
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
  textureless-wall-v0/v0/episode-stereo:
    bad2_pct_mean: {max: 33.78797650913829, mean: 29.22, std: 1.522, worst: 30.1, n: 3}
    collision_moving_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    collision_static_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    density_pct_mean: {min: 66.62296205669179, mean: 71.2, std: 1.526, worst: 70.32, n: 3}
    distance_to_goal_m: {max: 0.23070551768358846, mean: 0.2219, std: 0.002931, worst: 0.2253, n: 3}
    epe_px_mean: {max: 0.3906176236070545, mean: 0.3091, std: 0.02717, worst: 0.3258, n: 3}
    failure_calibration_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_perception_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    failure_planning_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    left_world_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    min_clearance_m: {min: 0.08665811258161535, mean: 0.1458, std: 0.01972, worst: 0.1344, n: 3}
    occ_iou_mean: {min: 0.38888206277128456, mean: 0.3906, std: 0.0005572, worst: 0.3901, n: 3}
    occ_precision_final: {min: 0.9608980211721702, mean: 0.984, std: 0.007715, worst: 0.9769, n: 3}
    occ_precision_mean: {min: 0.9542715819154073, mean: 0.969, std: 0.004911, worst: 0.9642, n: 3}
    occ_recall_final: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    occ_recall_mean: {min: 0.815214642979685, mean: 0.8215, std: 0.002086, worst: 0.8202, n: 3}
    path_length_m: {max: 4.2308288580963, mean: 4.213, std: 0.006101, worst: 4.216, n: 3}
    provisional_steps: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    recoveries: {max: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    reward_total: {min: 11.165047102255835, mean: 11.38, std: 0.07212, worst: 11.34, n: 3}
    safety_stops: {max: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    spl: {min: 0.8594710034070256, mean: 0.8632, std: 0.001251, worst: 0.8625, n: 3}
    spl_vs_oracle: {min: 0.8997793542146045, mean: 0.9037, std: 0.00131, worst: 0.903, n: 3}
    stopped_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
    success_rate: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    time_to_goal_s: {max: 21.218332716506634, mean: 18.97, std: 0.7506, worst: 19.4, n: 3}
    timeout_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 3}
  textureless-wall-v0/v0/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 4.112741699796952, mean: 4.113, std: 0.0, worst: 4.113, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 3.8337120820892276, mean: 3.834, std: 5.439e-16, worst: 3.834, n: 3}
  textureless-wall-v0/v0/stereo:
    bad0.5_pct: {max: 10.825540557915248, mean: 10.33, std: 0.164, worst: 10.5, n: 3}
    bad1_pct: {max: 8.272537708093527, mean: 7.802, std: 0.1567, worst: 7.961, n: 3}
    bad2_pct: {max: 4.523685490772557, mean: 4.201, std: 0.1075, worst: 4.312, n: 3}
    bad2_pct[0.3-1m]: {max: 12.260510429943995, mean: 10.94, std: 0.4387, worst: 11.32, n: 3}
    bad2_pct[1-2m]: {max: 0.9815807035332086, mean: 0.9759, std: 0.001896, worst: 0.9772, n: 3}
    bad2_pct[2-3m]: {max: 10.611088529548867, mean: 8.017, std: 0.8646, worst: 8.73, n: 3}
    bad2_pct[3-4.5m]: {max: 24.04636446905291, mean: 21.16, std: 0.9609, worst: 22.27, n: 3}
    bad3_pct: {max: 3.4375613840072425, mean: 3.232, std: 0.06836, worst: 3.308, n: 3}
    confidence_auc: {min: 0.5852643163299923, mean: 0.68, std: 0.03158, worst: 0.6455, n: 3}
    d1_pct: {max: 3.4375613840072425, mean: 3.232, std: 0.06836, worst: 3.308, n: 3}
    density_pct: {min: 97.090315511402, mean: 97.11, std: 0.006921, worst: 97.11, n: 3}
    density_pct[0.3-1m]: {min: 92.84751064525669, mean: 92.86, std: 0.003729, worst: 92.86, n: 3}
    density_pct[1-2m]: {min: 99.0188077905023, mean: 99.02, std: 0.001812, worst: 99.02, n: 3}
    density_pct[2-3m]: {min: 92.84516942127239, mean: 93.25, std: 0.1357, worst: 93.1, n: 3}
    density_pct[3-4.5m]: {min: 78.56255479418608, mean: 79.49, std: 0.3078, worst: 79.15, n: 3}
    depth_abs_bias_pct: {max: 0.022748543835163434, mean: 0.01132, std: 0.003809, worst: 0.01488, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.04463112991544194, mean: 0.0336, std: 0.003678, worst: 0.03784,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 0.02775626838244199, mean: 0.01416, std: 0.004532, worst: 0.01731,
      n: 3}
    depth_abs_bias_pct[2-3m]: {max: 12.700148299080645, mean: 4.398, std: 2.767, worst: 6.065, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.9971468367417298, mean: 0.4583, std: 0.1796, worst: 0.6642, n: 3}
    depth_absrel: {max: 0.012894203084713183, mean: 0.01255, std: 0.0001164, worst: 0.01264, n: 3}
    depth_absrel[0.3-1m]: {max: 0.008357877665162758, mean: 0.007907, std: 0.0001504, worst: 0.008003,
      n: 3}
    depth_absrel[1-2m]: {max: 0.008597087529900866, mean: 0.008176, std: 0.0001403, worst: 0.008273, n: 3}
    depth_absrel[2-3m]: {max: 0.09191113806010343, mean: 0.05522, std: 0.01223, worst: 0.06262, n: 3}
    depth_absrel[3-4.5m]: {max: 0.05187483874313234, mean: 0.04226, std: 0.003205, worst: 0.04505, n: 3}
    depth_delta1.25_pct: {min: 96.6158524023685, mean: 96.65, std: 0.009861, worst: 96.63, n: 3}
    depth_rmse_m: {max: 0.2793324784207602, mean: 0.2178, std: 0.02051, worst: 0.2402, n: 3}
    epe_px: {max: 0.29456647307542944, mean: 0.2731, std: 0.007167, worst: 0.2809, n: 3}
    epe_px[0.3-1m]: {max: 0.4249084355886909, mean: 0.3989, std: 0.008671, worst: 0.4042, n: 3}
    epe_px[1-2m]: {max: 0.19082413197223358, mean: 0.1806, std: 0.003392, worst: 0.1829, n: 3}
    epe_px[2-3m]: {max: 1.1044596660172792, mean: 0.6733, std: 0.1437, worst: 0.7679, n: 3}
    epe_px[3-4.5m]: {max: 0.49397701682528944, mean: 0.3859, std: 0.03603, worst: 0.4189, n: 3}
    occ_iou: {min: 0.16442384442742214, mean: 0.318, std: 0.05119, worst: 0.2589, n: 3}
    occ_precision: {min: 0.19418080397398635, mean: 0.6626, std: 0.1561, worst: 0.4828, n: 3}
    occ_recall: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
  textureless-wall-v0/v1/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 4.302382392861048, mean: 4.044, std: 0.08623, worst: 4.113, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 4.016808067601546, mean: 3.765, std: 0.08399, worst: 3.834, n: 3}
  textureless-wall-v0/v1/stereo:
    bad0.5_pct: {max: 105.27691339108996, mean: 28.49, std: 25.6, worst: 57.76, n: 3}
    bad1_pct: {max: 93.07429770430468, mean: 21.15, std: 23.98, worst: 48.83, n: 3}
    bad2_pct: {max: 85.59350161026188, mean: 17.14, std: 22.82, worst: 43.49, n: 3}
    bad2_pct[0.3-1m]: {max: 12.686346835106892, mean: 10.93, std: 0.5841, worst: 11.61, n: 3}
    bad2_pct[1-2m]: {max: 126.19522749254989, mean: 21.19, std: 35.0, worst: 61.6, n: 3}
    bad2_pct[2-3m]: {max: 9.343949641807814, mean: 7.69, std: 0.5513, worst: 8.325, n: 3}
    bad2_pct[3-4.5m]: {max: 54.83541058914622, mean: 26.22, std: 9.537, worst: 37.24, n: 3}
    bad3_pct: {max: 74.07770655054208, mean: 14.48, std: 19.87, worst: 37.42, n: 3}
    confidence_auc: {min: 0.432425876187994, mean: 0.729, std: 0.09886, worst: 0.6614, n: 3}
    d1_pct: {max: 74.07770655054208, mean: 14.48, std: 19.87, worst: 37.42, n: 3}
    density_pct: {min: 95.69847860291976, mean: 96.88, std: 0.3928, worst: 96.42, n: 3}
    density_pct[0.3-1m]: {min: 92.8322752637198, mean: 92.86, std: 0.00821, worst: 92.85, n: 3}
    density_pct[1-2m]: {min: 98.15757160619629, mean: 98.88, std: 0.2421, worst: 98.6, n: 3}
    density_pct[2-3m]: {min: 91.96433822059412, mean: 92.96, std: 0.3313, worst: 92.58, n: 3}
    density_pct[3-4.5m]: {min: 45.40238542930954, mean: 73.82, std: 9.471, worst: 62.88, n: 3}
    depth_abs_bias_pct: {max: 5.409544971170842, mean: 0.9945, std: 1.472, worst: 2.693, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.03999766258382764, mean: 0.02961, std: 0.003462, worst: 0.03207,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 34.136450756803285, mean: 5.778, std: 9.453, worst: 16.69, n: 3}
    depth_abs_bias_pct[2-3m]: {max: 2.5274363845266414, mean: 1.405, std: 0.3742, worst: 1.774, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.856523763080827, mean: 0.188, std: 0.2229, worst: 0.4381, n: 3}
    depth_absrel: {max: 0.3398415744321988, mean: 0.06448, std: 0.09179, worst: 0.1705, n: 3}
    depth_absrel[0.3-1m]: {max: 0.008878687494108976, mean: 0.007748, std: 0.0003767, worst: 0.008071,
      n: 3}
    depth_absrel[1-2m]: {max: 0.5071568126055874, mean: 0.08907, std: 0.1394, worst: 0.25, n: 3}
    depth_absrel[2-3m]: {max: 0.05074553137834507, mean: 0.04655, std: 0.001398, worst: 0.04816, n: 3}
    depth_absrel[3-4.5m]: {max: 0.05248053946157226, mean: 0.03777, std: 0.004904, worst: 0.04242, n: 3}
    depth_delta1.25_pct: {min: 54.969311001027435, mean: 90.14, std: 11.72, worst: 76.6, n: 3}
    depth_rmse_m: {max: 0.9154414431630417, mean: 0.2337, std: 0.2272, worst: 0.4961, n: 3}
    epe_px: {max: 4.856210597498878, mean: 0.9909, std: 1.288, worst: 2.479, n: 3}
    epe_px[0.3-1m]: {max: 0.4474566635887512, mean: 0.3916, std: 0.01861, worst: 0.4085, n: 3}
    epe_px[1-2m]: {max: 7.1694014083024395, mean: 1.318, std: 1.951, worst: 3.57, n: 3}
    epe_px[2-3m]: {max: 0.6052871924182737, mean: 0.5619, std: 0.01445, worst: 0.5766, n: 3}
    epe_px[3-4.5m]: {max: 0.47919547818165664, mean: 0.3366, std: 0.04753, worst: 0.3831, n: 3}
    occ_iou: {min: -0.3718485492075307, mean: 0.2813, std: 0.2177, worst: 0.0303, n: 3}
    occ_precision: {min: 0.13948832826797075, mean: 0.7256, std: 0.1954, worst: 0.5, n: 3}
    occ_recall: {min: -0.9916204215842747, mean: 0.6786, std: 0.5567, worst: 0.03571, n: 3}
  textureless-wall-v0/v2/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    astar_length_m: {max: 4.170678474572611, mean: 4.099, std: 0.02391, worst: 4.113, n: 3}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 3}
    smoothed_length_m: {max: 3.895541273155353, mean: 3.819, std: 0.02552, worst: 3.834, n: 3}
  textureless-wall-v0/v2/stereo:
    bad0.5_pct: {max: 52.16815319244334, mean: 21.5, std: 10.22, worst: 30.72, n: 3}
    bad1_pct: {max: 8.402214968803504, mean: 7.257, std: 0.3817, worst: 7.547, n: 3}
    bad2_pct: {max: 4.83752617154272, mean: 3.965, std: 0.2908, worst: 4.235, n: 3}
    bad2_pct[0.3-1m]: {max: 14.056765027627634, mean: 10.97, std: 1.029, worst: 11.99, n: 3}
    bad2_pct[1-2m]: {max: 0.9795346815480479, mean: 0.9747, std: 0.00161, worst: 0.9765, n: 3}
    bad2_pct[2-3m]: {max: 9.164404646589551, mean: 7.662, std: 0.5007, worst: 8.233, n: 3}
    bad2_pct[3-4.5m]: {max: 22.75741229451291, mean: 20.76, std: 0.6661, worst: 21.35, n: 3}
    bad3_pct: {max: 3.387870135172547, mean: 3.051, std: 0.1124, worst: 3.175, n: 3}
    confidence_auc: {min: 0.5693251650818646, mean: 0.6593, std: 0.03, worst: 0.6265, n: 3}
    d1_pct: {max: 3.387870135172547, mean: 3.051, std: 0.1124, worst: 3.175, n: 3}
    density_pct: {min: 97.08107274209868, mean: 97.11, std: 0.009945, worst: 97.1, n: 3}
    density_pct[0.3-1m]: {min: 92.83924997047896, mean: 92.86, std: 0.006098, worst: 92.85, n: 3}
    density_pct[1-2m]: {min: 99.02042238915313, mean: 99.03, std: 0.001639, worst: 99.02, n: 3}
    density_pct[2-3m]: {min: 93.06797213082321, mean: 93.23, std: 0.05492, worst: 93.19, n: 3}
    density_pct[3-4.5m]: {min: 78.21669075508157, mean: 79.48, std: 0.4214, worst: 79.23, n: 3}
    depth_abs_bias_pct: {max: 0.3088489078449739, mean: 0.2796, std: 0.009755, worst: 0.2901, n: 3}
    depth_abs_bias_pct[0.3-1m]: {max: 0.04824452374488315, mean: 0.03175, std: 0.005497, worst: 0.03635,
      n: 3}
    depth_abs_bias_pct[1-2m]: {max: 1.282147102181137, mean: 0.626, std: 0.2187, worst: 0.8782, n: 3}
    depth_abs_bias_pct[2-3m]: {max: 9.710399342619228, mean: 2.584, std: 2.376, worst: 5.269, n: 3}
    depth_abs_bias_pct[3-4.5m]: {max: 0.719196190880335, mean: 0.3407, std: 0.1262, worst: 0.4747, n: 3}
    depth_absrel: {max: 0.020126474439835198, mean: 0.01401, std: 0.002038, worst: 0.01612, n: 3}
    depth_absrel[0.3-1m]: {max: 0.009817011920058927, mean: 0.007541, std: 0.0007587, worst: 0.008281,
      n: 3}
    depth_absrel[1-2m]: {max: 0.023428504468127172, mean: 0.01231, std: 0.003705, worst: 0.01627, n: 3}
    depth_absrel[2-3m]: {max: 0.07956996457567554, mean: 0.04887, std: 0.01023, worst: 0.05997, n: 3}
    depth_absrel[3-4.5m]: {max: 0.04584294667841113, mean: 0.03758, std: 0.002753, worst: 0.04029, n: 3}
    depth_delta1.25_pct: {min: 96.75748591438978, mean: 96.87, std: 0.03914, worst: 96.84, n: 3}
    depth_rmse_m: {max: 0.20141333257453684, mean: 0.12, std: 0.02713, worst: 0.151, n: 3}
    epe_px: {max: 0.4352260333972125, mean: 0.3014, std: 0.04461, worst: 0.3413, n: 3}
    epe_px[0.3-1m]: {max: 0.497691118972416, mean: 0.3806, std: 0.03904, worst: 0.419, n: 3}
    epe_px[1-2m]: {max: 0.5090016074021702, mean: 0.2724, std: 0.07888, worst: 0.3547, n: 3}
    epe_px[2-3m]: {max: 0.9418282705075426, mean: 0.59, std: 0.1173, worst: 0.715, n: 3}
    epe_px[3-4.5m]: {max: 0.4242979933989077, mean: 0.338, std: 0.02875, worst: 0.3679, n: 3}
    occ_iou: {min: -0.2572185553192299, mean: 0.1469, std: 0.1347, worst: 0.06364, n: 3}
    occ_precision: {min: 0.5676918209335796, mean: 0.6766, std: 0.0363, worst: 0.6393, n: 3}
    occ_recall: {min: 0.1433151877730201, mean: 0.7619, std: 0.2062, worst: 0.6429, n: 3}
