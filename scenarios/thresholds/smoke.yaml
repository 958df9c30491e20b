# Derived by `stereonav run smoke --seeds 5 --derive-thresholds` on 2026-12-16: per job (its key without the seed)
# and metric, a bound 3 std beyond the mean over the seeds in the worse direction (rates: the worst seen).
# See sim/harness/thresholds.py.
format: 1
suite: smoke
k: 3.0
seeds: 5
jobs:
  box-1m-v0/v0/episode-oracle:
    collision_moving_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    collision_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    collision_static_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    distance_to_goal_m: {max: 0.22826335550526622, mean: 0.2283, std: 0.0, worst: 0.2283, n: 5}
    failure_calibration_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    failure_perception_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    failure_planning_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    left_world_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    min_clearance_m: {min: 0.1286299943053119, mean: 0.1286, std: 0.0, worst: 0.1286, n: 5}
    path_length_m: {max: 2.5086963310027954, mean: 2.509, std: 0.0, worst: 2.509, n: 5}
    provisional_steps: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    recoveries: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    reward_total: {min: 11.411736644494734, mean: 11.41, std: 0.0, worst: 11.41, n: 5}
    safety_stops: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    spl: {min: 0.8950463043466541, mean: 0.895, std: 0.0, worst: 0.895, n: 5}
    stopped_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    success_rate: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 5}
    time_to_goal_s: {max: 5.3999999999998485, mean: 5.4, std: 0.0, worst: 5.4, n: 5}
    timeout_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
  box-1m-v0/v0/episode-stereo:
    bad2_pct_mean: {max: 6.2514756028745655, mean: 5.858, std: 0.1313, worst: 6.078, n: 5}
    collision_moving_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    collision_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    collision_static_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    density_pct_mean: {min: 94.35888583785275, mean: 94.71, std: 0.1158, worst: 94.51, n: 5}
    distance_to_goal_m: {max: 0.21657123352554095, mean: 0.2137, std: 0.0009415, worst: 0.2154, n: 5}
    epe_px_mean: {max: 0.20883078903143354, mean: 0.1921, std: 0.005578, worst: 0.2009, n: 5}
    failure_calibration_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    failure_perception_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    failure_planning_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    left_world_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    min_clearance_m: {min: 0.09958502924521175, mean: 0.1153, std: 0.005242, worst: 0.1059, n: 5}
    occ_iou_mean: {min: 0.4439466378894939, mean: 0.4529, std: 0.002987, worst: 0.4499, n: 5}
    occ_precision_final: {min: 0.9661338072057126, mean: 0.9736, std: 0.002478, worst: 0.9703, n: 5}
    occ_precision_mean: {min: 0.9658078379630007, mean: 0.9805, std: 0.004884, worst: 0.9733, n: 5}
    occ_recall_final: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 5}
    occ_recall_mean: {min: 0.9571644847304783, mean: 0.9721, std: 0.00497, worst: 0.969, n: 5}
    path_length_m: {max: 2.5787980622235014, mean: 2.459, std: 0.03998, worst: 2.477, n: 5}
    provisional_steps: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    recoveries: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    reward_total: {min: 11.156346727149465, mean: 11.23, std: 0.0233, worst: 11.18, n: 5}
    safety_stops: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    spl: {min: 0.8678381725876905, mean: 0.9134, std: 0.01518, worst: 0.9066, n: 5}
    spl_vs_oracle: {min: 0.9696014255052151, mean: 1.02, std: 0.01696, worst: 1.013, n: 5}
    stopped_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    success_rate: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 5}
    time_to_goal_s: {max: 8.070820393249491, mean: 7.4, std: 0.2236, worst: 7.8, n: 5}
    timeout_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
  box-1m-v0/v0/stereo:
    bad0.5_pct: {max: 13.418093049013358, mean: 12.18, std: 0.4112, worst: 12.64, n: 5}
    bad1_pct: {max: 10.152988210364708, mean: 8.96, std: 0.3978, worst: 9.401, n: 5}
    bad2_pct: {max: 4.956080008794483, mean: 4.549, std: 0.1358, worst: 4.759, n: 5}
    bad2_pct[0.3-1m]: {max: 4.535771057448453, mean: 3.931, std: 0.2015, worst: 4.182, n: 5}
    bad2_pct[1-2m]: {max: 8.280681917380967, mean: 8.219, std: 0.02042, worst: 8.25, n: 5}
    bad2_pct[2-3m]: {max: 7.494871360119583, mean: 5.756, std: 0.5795, worst: 6.449, n: 5}
    bad2_pct[3-4.5m]: {max: 18.778351278403104, mean: 16.88, std: 0.6312, worst: 17.82, n: 5}
    bad3_pct: {max: 3.5552438906499604, mean: 3.372, std: 0.06115, worst: 3.468, n: 5}
    confidence_auc: {min: 0.5976785768149263, mean: 0.6467, std: 0.01636, worst: 0.6252, n: 5}
    d1_pct: {max: 3.5552438906499604, mean: 3.372, std: 0.06115, worst: 3.468, n: 5}
    density_pct: {min: 96.74173652421614, mean: 96.76, std: 0.007114, worst: 96.76, n: 5}
    density_pct[0.3-1m]: {min: 97.36587719511361, mean: 97.37, std: 0.0008176, worst: 97.37, n: 5}
    density_pct[1-2m]: {min: 91.71685850349303, mean: 91.78, std: 0.02218, worst: 91.75, n: 5}
    density_pct[2-3m]: {min: 95.40288592799841, mean: 95.6, std: 0.06483, worst: 95.49, n: 5}
    density_pct[3-4.5m]: {min: 82.71429801491794, mean: 83.54, std: 0.2758, worst: 83.24, n: 5}
    depth_abs_bias_pct: {max: 0.03103633408677961, mean: 0.02656, std: 0.001492, worst: 0.02874, n: 5}
    depth_abs_bias_pct[0.3-1m]: {max: 0.02875849524665924, mean: 0.02455, std: 0.001402, worst: 0.02658,
      n: 5}
    depth_abs_bias_pct[1-2m]: {max: 0.021169590338460657, mean: 0.00863, std: 0.00418, worst: 0.01354,
      n: 5}
    depth_abs_bias_pct[2-3m]: {max: 10.56695330375465, mean: 3.836, std: 2.244, worst: 6.284, n: 5}
    depth_abs_bias_pct[3-4.5m]: {max: 1.087442340648903, mean: 0.5295, std: 0.186, worst: 0.7911, n: 5}
    depth_absrel: {max: 0.01101158643590023, mean: 0.009779, std: 0.0004108, worst: 0.01015, n: 5}
    depth_absrel[0.3-1m]: {max: 0.0036677059125344606, mean: 0.003273, std: 0.0001317, worst: 0.003429,
      n: 5}
    depth_absrel[1-2m]: {max: 0.007033142753157508, mean: 0.005345, std: 0.0005626, worst: 0.00635, n: 5}
    depth_absrel[2-3m]: {max: 0.07837149301509334, mean: 0.05379, std: 0.008193, worst: 0.06359, n: 5}
    depth_absrel[3-4.5m]: {max: 0.054774773077146996, mean: 0.04077, std: 0.004667, worst: 0.04635, n: 5}
    depth_delta1.25_pct: {min: 96.0327569108091, mean: 96.29, std: 0.0853, worst: 96.22, n: 5}
    depth_rmse_m: {max: 0.1678767726998358, mean: 0.1367, std: 0.01041, worst: 0.151, n: 5}
    epe_px: {max: 0.20135761488128465, mean: 0.1794, std: 0.007321, worst: 0.1881, n: 5}
    epe_px[0.3-1m]: {max: 0.1756556661480852, mean: 0.1546, std: 0.00703, worst: 0.1628, n: 5}
    epe_px[1-2m]: {max: 0.14332598942316244, mean: 0.1136, std: 0.009896, worst: 0.1313, n: 5}
    epe_px[2-3m]: {max: 0.955065319962788, mean: 0.6581, std: 0.09898, worst: 0.7857, n: 5}
    epe_px[3-4.5m]: {max: 0.508270390512211, mean: 0.3695, std: 0.04624, worst: 0.4235, n: 5}
    occ_iou: {min: 0.20701645906743532, mean: 0.315, std: 0.03601, worst: 0.2571, n: 5}
    occ_precision: {min: 0.35824759626217306, mean: 0.6677, std: 0.1032, worst: 0.5172, n: 5}
    occ_recall: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 5}
  box-1m-v0/v1/stereo:
    bad0.5_pct: {max: 19.450134808701783, mean: 13.75, std: 1.9, worst: 15.44, n: 5}
    bad1_pct: {max: 14.327090265227193, mean: 10.09, std: 1.413, worst: 11.06, n: 5}
    bad2_pct: {max: 6.9025649970025995, mean: 5.163, std: 0.5799, worst: 5.505, n: 5}
    bad2_pct[0.3-1m]: {max: 9.52841617916924, mean: 6.233, std: 1.098, worst: 7.384, n: 5}
    bad2_pct[1-2m]: {max: 4.277450667250027, mean: 2.771, std: 0.5022, worst: 3.576, n: 5}
    bad2_pct[2-3m]: {max: 15.597835316094534, mean: 6.686, std: 2.971, worst: 11.82, n: 5}
    bad2_pct[3-4.5m]: {max: 18.6327741807122, mean: 16.55, std: 0.6937, worst: 17.64, n: 5}
    bad3_pct: {max: 4.179810652524053, mean: 3.623, std: 0.1854, worst: 3.75, n: 5}
    confidence_auc: {min: 0.5798961114235452, mean: 0.6762, std: 0.03209, worst: 0.6256, n: 5}
    d1_pct: {max: 4.179810652524053, mean: 3.623, std: 0.1854, worst: 3.75, n: 5}
    density_pct: {min: 96.72145903551784, mean: 96.78, std: 0.01982, worst: 96.76, n: 5}
    density_pct[0.3-1m]: {min: 95.6253667911653, mean: 96.47, std: 0.2823, worst: 96.18, n: 5}
    density_pct[1-2m]: {min: 95.72221457737234, mean: 97.24, std: 0.5043, worst: 96.43, n: 5}
    density_pct[2-3m]: {min: 95.17574501738775, mean: 95.66, std: 0.1599, worst: 95.47, n: 5}
    density_pct[3-4.5m]: {min: 82.05233465840502, mean: 84.2, std: 0.716, worst: 83.37, n: 5}
    depth_abs_bias_pct: {max: 0.03686315450989288, mean: 0.009636, std: 0.009076, worst: 0.02266, n: 5}
    depth_abs_bias_pct[0.3-1m]: {max: 0.03875078477963546, mean: 0.0102, std: 0.009515, worst: 0.02548,
      n: 5}
    depth_abs_bias_pct[1-2m]: {max: 0.021213002451198962, mean: 0.008026, std: 0.004396, worst: 0.01194,
      n: 5}
    depth_abs_bias_pct[2-3m]: {max: 10.837313000479648, mean: 3.58, std: 2.419, worst: 5.965, n: 5}
    depth_abs_bias_pct[3-4.5m]: {max: 1.0146767972822173, mean: 0.4108, std: 0.2013, worst: 0.6947, n: 5}
    depth_absrel: {max: 0.016723146329066164, mean: 0.01113, std: 0.001864, worst: 0.01298, n: 5}
    depth_absrel[0.3-1m]: {max: 0.007585977869851724, mean: 0.004908, std: 0.0008926, worst: 0.005646,
      n: 5}
    depth_absrel[1-2m]: {max: 0.004318293441095896, mean: 0.002754, std: 0.0005213, worst: 0.003362, n: 5}
    depth_absrel[2-3m]: {max: 0.09790644756652334, mean: 0.05379, std: 0.0147, worst: 0.07173, n: 5}
    depth_absrel[3-4.5m]: {max: 0.0669296706238702, mean: 0.0445, std: 0.007475, worst: 0.05282, n: 5}
    depth_delta1.25_pct: {min: 95.61705065084493, mean: 96.19, std: 0.19, worst: 95.95, n: 5}
    depth_rmse_m: {max: 0.3198179149921442, mean: 0.1706, std: 0.04975, worst: 0.2507, n: 5}
    epe_px: {max: 0.3375292953439084, mean: 0.2166, std: 0.04029, worst: 0.2602, n: 5}
    epe_px[0.3-1m]: {max: 0.3745942030811192, mean: 0.2387, std: 0.04528, worst: 0.2776, n: 5}
    epe_px[1-2m]: {max: 0.0962992192495435, mean: 0.06537, std: 0.01031, worst: 0.07659, n: 5}
    epe_px[2-3m]: {max: 1.1417038089723845, mean: 0.6476, std: 0.1647, worst: 0.8266, n: 5}
    epe_px[3-4.5m]: {max: 0.6207892421555017, mean: 0.4059, std: 0.07163, worst: 0.4783, n: 5}
    occ_iou: {min: 0.1147237642846411, mean: 0.2867, std: 0.05731, worst: 0.2222, n: 5}
    occ_precision: {min: 0.23827958343279987, mean: 0.5733, std: 0.1117, worst: 0.4231, n: 5}
    occ_recall: {min: 0.9065672250606138, mean: 0.9879, std: 0.0271, worst: 0.9394, n: 5}
  box-2m-v0/v0/episode-calibrated:
    calib_baseline_err_rel: {max: 0.0004493067743640726, mean: 0.0001369, std: 0.0001041, worst: 0.0002497,
      n: 5}
    calib_distortion_err_px: {max: 0.3058523976786153, mean: 0.09579, std: 0.07002, worst: 0.1884, n: 5}
    calib_epipolar_err_px: {max: 0.008702641834528426, mean: 0.004538, std: 0.001388, worst: 0.006619,
      n: 5}
    calib_focal_err_rel: {max: 0.001584932114870312, mean: 0.0004807, std: 0.0003681, worst: 0.00109,
      n: 5}
    calib_principal_point_err_px: {max: 1.0467440855490706, mean: 0.4327, std: 0.2047, worst: 0.6404,
      n: 5}
    collision_moving_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    collision_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    collision_static_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    distance_to_goal_m: {max: 0.2655709462660137, mean: 0.2294, std: 0.01206, worst: 0.2455, n: 5}
    failure_calibration_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    failure_perception_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    failure_planning_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    left_world_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    min_clearance_m: {min: 0.07363871482116068, mean: 0.1324, std: 0.0196, worst: 0.113, n: 5}
    occ_iou_mean: {min: 0.44170941880452114, mean: 0.4669, std: 0.008395, worst: 0.4547, n: 5}
    occ_precision_final: {min: 0.9529998781428831, mean: 0.9796, std: 0.008872, worst: 0.9688, n: 5}
    occ_precision_mean: {min: 0.9326309075021822, mean: 0.966, std: 0.01112, worst: 0.9525, n: 5}
    occ_recall_final: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 5}
    occ_recall_mean: {min: 0.9719591162458401, mean: 0.9861, std: 0.004699, worst: 0.982, n: 5}
    path_length_m: {max: 3.8039346427397653, mean: 3.427, std: 0.1258, worst: 3.625, n: 5}
    provisional_steps: {max: 4.7115214431215895, mean: 0.8, std: 1.304, worst: 3.0, n: 5}
    recoveries: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    reward_total: {min: 11.75536040326119, mean: 12.03, std: 0.09175, worst: 11.93, n: 5}
    safety_stops: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    spl: {min: 0.8309310491975114, mean: 0.9307, std: 0.03325, worst: 0.8788, n: 5}
    spl_vs_oracle: {min: 0.8745494116778196, mean: 0.9795, std: 0.035, worst: 0.9249, n: 5}
    stopped_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    success_rate: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 5}
    time_to_goal_s: {max: 11.80672207954656, mean: 9.2, std: 0.8689, worst: 10.1, n: 5}
    timeout_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
  box-2m-v0/v0/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 5}
    astar_length_m: {max: 3.5642135623730944, mean: 3.564, std: 0.0, worst: 3.564, n: 5}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 5}
    smoothed_length_m: {max: 3.4048562501747566, mean: 3.405, std: 4.965e-16, worst: 3.405, n: 5}
  box-2m-v0/v0/stereo:
    bad0.5_pct: {max: 17.075396227757146, mean: 15.72, std: 0.4531, worst: 16.12, n: 5}
    bad1_pct: {max: 12.74416887173766, mean: 11.47, std: 0.4244, worst: 11.9, n: 5}
    bad2_pct: {max: 5.972623438670576, mean: 5.538, std: 0.1448, worst: 5.758, n: 5}
    bad2_pct[0.3-1m]: {max: 12.30219672037033, mean: 10.66, std: 0.5464, worst: 11.34, n: 5}
    bad2_pct[1-2m]: {max: 3.0172103036568596, mean: 2.994, std: 0.007582, worst: 3.007, n: 5}
    bad2_pct[2-3m]: {max: 2.162572527251035, mean: 1.69, std: 0.1577, worst: 1.919, n: 5}
    bad2_pct[3-4.5m]: {max: 14.403776606320973, mean: 12.95, std: 0.4844, worst: 13.67, n: 5}
    bad3_pct: {max: 4.0921527256125225, mean: 3.916, std: 0.05879, worst: 4.007, n: 5}
    confidence_auc: {min: 0.40074443577523905, mean: 0.4587, std: 0.01931, worst: 0.434, n: 5}
    d1_pct: {max: 4.0921527256125225, mean: 3.916, std: 0.05879, worst: 4.007, n: 5}
    density_pct: {min: 96.22846353841797, mean: 96.25, std: 0.00851, worst: 96.25, n: 5}
    density_pct[0.3-1m]: {min: 92.85557041550605, mean: 92.86, std: 0.002217, worst: 92.86, n: 5}
    density_pct[1-2m]: {min: 96.98278969634313, mean: 97.01, std: 0.007582, worst: 96.99, n: 5}
    density_pct[2-3m]: {min: 98.67142733562186, mean: 98.73, std: 0.01938, worst: 98.7, n: 5}
    density_pct[3-4.5m]: {min: 86.75618016488814, mean: 87.39, std: 0.2113, worst: 87.16, n: 5}
    depth_abs_bias_pct: {max: 0.06230507307902079, mean: 0.03775, std: 0.008186, worst: 0.04911, n: 5}
    depth_abs_bias_pct[0.3-1m]: {max: 0.050406667419474624, mean: 0.03111, std: 0.006431, worst: 0.0382,
      n: 5}
    depth_abs_bias_pct[1-2m]: {max: 0.054783006645434756, mean: 0.03852, std: 0.00542, worst: 0.04579,
      n: 5}
    depth_abs_bias_pct[2-3m]: {max: 0.20769057802199478, mean: 0.1709, std: 0.01225, worst: 0.1866, n: 5}
    depth_abs_bias_pct[3-4.5m]: {max: 0.7124026357591045, mean: 0.5133, std: 0.06635, worst: 0.6104, n: 5}
    depth_absrel: {max: 0.016188927299368043, mean: 0.01485, std: 0.0004456, worst: 0.0154, n: 5}
    depth_absrel[0.3-1m]: {max: 0.008767191755440324, mean: 0.007595, std: 0.0003908, worst: 0.008054,
      n: 5}
    depth_absrel[1-2m]: {max: 0.0042533343171867865, mean: 0.003734, std: 0.000173, worst: 0.004035, n: 5}
    depth_absrel[2-3m]: {max: 0.029014528027769847, mean: 0.02264, std: 0.002126, worst: 0.0252, n: 5}
    depth_absrel[3-4.5m]: {max: 0.05216729471054515, mean: 0.04199, std: 0.003394, worst: 0.04584, n: 5}
    depth_delta1.25_pct: {min: 95.0728286947734, mean: 95.33, std: 0.08735, worst: 95.23, n: 5}
    depth_rmse_m: {max: 0.19477576556210907, mean: 0.1789, std: 0.005293, worst: 0.1867, n: 5}
    epe_px: {max: 0.25496951585702576, mean: 0.2335, std: 0.007165, worst: 0.2422, n: 5}
    epe_px[0.3-1m]: {max: 0.4440331755392631, mean: 0.3824, std: 0.02054, worst: 0.4064, n: 5}
    epe_px[1-2m]: {max: 0.08469745555227465, mean: 0.07626, std: 0.002814, worst: 0.08113, n: 5}
    epe_px[2-3m]: {max: 0.3606461237854772, mean: 0.2838, std: 0.0256, worst: 0.3113, n: 5}
    epe_px[3-4.5m]: {max: 0.483333072484017, mean: 0.3816, std: 0.0339, worst: 0.4203, n: 5}
    occ_iou: {min: 0.25587355414956364, mean: 0.3491, std: 0.03109, worst: 0.2969, n: 5}
    occ_precision: {min: 0.464171619797777, mean: 0.7253, std: 0.08703, worst: 0.5849, n: 5}
    occ_recall: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 5}
  box-2m-v0/v0/stereo@baseline_error=0:
    bad0.5_pct: {max: 16.66547691610136, mean: 15.16, std: 0.5024, worst: 15.63, n: 5}
    bad1_pct: {max: 12.490421951085075, mean: 11.01, std: 0.4927, worst: 11.61, n: 5}
    bad2_pct: {max: 5.8127406980141645, mean: 5.322, std: 0.1634, worst: 5.578, n: 5}
    bad2_pct[0.3-1m]: {max: 12.235082006094189, mean: 10.59, std: 0.5473, worst: 11.22, n: 5}
    bad2_pct[1-2m]: {max: 3.9661581301858693, mean: 3.93, std: 0.01208, worst: 3.951, n: 5}
    bad2_pct[2-3m]: {max: 1.160293807913143, mean: 0.9153, std: 0.08167, worst: 1.053, n: 5}
    bad2_pct[3-4.5m]: {max: 14.151035013751201, mean: 12.83, std: 0.4394, worst: 13.55, n: 5}
    bad3_pct: {max: 4.047865669990726, mean: 3.859, std: 0.06285, worst: 3.945, n: 5}
    confidence_auc: {min: 0.37713496937021257, mean: 0.4321, std: 0.01831, worst: 0.4175, n: 5}
    d1_pct: {max: 4.047865669990726, mean: 3.859, std: 0.06285, worst: 3.945, n: 5}
    density_pct: {min: 96.22767214078127, mean: 96.26, std: 0.009851, worst: 96.25, n: 5}
    density_pct[0.3-1m]: {min: 92.84831979304998, mean: 92.87, std: 0.008068, worst: 92.86, n: 5}
    density_pct[1-2m]: {min: 96.03384186981411, mean: 96.07, std: 0.01208, worst: 96.05, n: 5}
    density_pct[2-3m]: {min: 99.1519973917116, mean: 99.2, std: 0.01554, worst: 99.18, n: 5}
    density_pct[3-4.5m]: {min: 86.76370785126852, mean: 87.32, std: 0.1867, worst: 87.14, n: 5}
    depth_abs_bias_pct: {max: 0.058139875373057086, mean: 0.03501, std: 0.007711, worst: 0.04498, n: 5}
    depth_abs_bias_pct[0.3-1m]: {max: 0.055828187741021364, mean: 0.03155, std: 0.008094, worst: 0.04174,
      n: 5}
    depth_abs_bias_pct[1-2m]: {max: 0.015080696311674475, mean: 0.004558, std: 0.003507, worst: 0.00747,
      n: 5}
    depth_abs_bias_pct[2-3m]: {max: 0.16400051350000705, mean: 0.1419, std: 0.007362, worst: 0.1514, n: 5}
    depth_abs_bias_pct[3-4.5m]: {max: 0.6615821831591481, mean: 0.31, std: 0.1172, worst: 0.4327, n: 5}
    depth_absrel: {max: 0.015575348034199517, mean: 0.01407, std: 0.0005009, worst: 0.01465, n: 5}
    depth_absrel[0.3-1m]: {max: 0.008740046087825859, mean: 0.00754, std: 0.0004001, worst: 0.007999,
      n: 5}
    depth_absrel[1-2m]: {max: 0.0036028644996451697, mean: 0.003293, std: 0.0001032, worst: 0.003476,
      n: 5}
    depth_absrel[2-3m]: {max: 0.016752258884084638, mean: 0.01371, std: 0.001012, worst: 0.01486, n: 5}
    depth_absrel[3-4.5m]: {max: 0.05233651252889842, mean: 0.03902, std: 0.004437, worst: 0.0456, n: 5}
    depth_delta1.25_pct: {min: 95.15095440806166, mean: 95.47, std: 0.1056, worst: 95.38, n: 5}
    depth_rmse_m: {max: 0.1889198959571063, mean: 0.1705, std: 0.006151, worst: 0.1771, n: 5}
    epe_px: {max: 0.24782998154118138, mean: 0.2227, std: 0.008388, worst: 0.2341, n: 5}
    epe_px[0.3-1m]: {max: 0.44129135768423966, mean: 0.3789, std: 0.02081, worst: 0.4025, n: 5}
    epe_px[1-2m]: {max: 0.07731642570198205, mean: 0.07248, std: 0.001611, worst: 0.0751, n: 5}
    epe_px[2-3m]: {max: 0.21630096708964372, mean: 0.1804, std: 0.01196, worst: 0.1932, n: 5}
    epe_px[3-4.5m]: {max: 0.48145018765282543, mean: 0.352, std: 0.04313, worst: 0.4159, n: 5}
    occ_iou: {min: 0.13264037132077056, mean: 0.2907, std: 0.05268, worst: 0.2373, n: 5}
    occ_precision: {min: 0.16592433673626383, mean: 0.6948, std: 0.1763, worst: 0.5116, n: 5}
    occ_recall: {min: 0.8, mean: 0.8, std: 0.0, worst: 0.8, n: 5}
  box-2m-v0/v0/stereo@baseline_error=0.02:
    bad0.5_pct: {max: 16.66547691610136, mean: 15.16, std: 0.5024, worst: 15.63, n: 5}
    bad1_pct: {max: 12.490421951085075, mean: 11.01, std: 0.4927, worst: 11.61, n: 5}
    bad2_pct: {max: 5.8127406980141645, mean: 5.322, std: 0.1634, worst: 5.578, n: 5}
    bad2_pct[0.3-1m]: {max: 12.235082006094189, mean: 10.59, std: 0.5473, worst: 11.22, n: 5}
    bad2_pct[1-2m]: {max: 3.9661581301858693, mean: 3.93, std: 0.01208, worst: 3.951, n: 5}
    bad2_pct[2-3m]: {max: 1.160293807913143, mean: 0.9153, std: 0.08167, worst: 1.053, n: 5}
    bad2_pct[3-4.5m]: {max: 14.151035013751201, mean: 12.83, std: 0.4394, worst: 13.55, n: 5}
    bad3_pct: {max: 4.047865669990726, mean: 3.859, std: 0.06285, worst: 3.945, n: 5}
    confidence_auc: {min: 0.37713496937021257, mean: 0.4321, std: 0.01831, worst: 0.4175, n: 5}
    d1_pct: {max: 4.047865669990726, mean: 3.859, std: 0.06285, worst: 3.945, n: 5}
    density_pct: {min: 96.22767214078127, mean: 96.26, std: 0.009851, worst: 96.25, n: 5}
    density_pct[0.3-1m]: {min: 92.84831979304998, mean: 92.87, std: 0.008068, worst: 92.86, n: 5}
    density_pct[1-2m]: {min: 96.03384186981411, mean: 96.07, std: 0.01208, worst: 96.05, n: 5}
    density_pct[2-3m]: {min: 99.1519973917116, mean: 99.2, std: 0.01554, worst: 99.18, n: 5}
    density_pct[3-4.5m]: {min: 86.76370785126852, mean: 87.32, std: 0.1867, worst: 87.14, n: 5}
    depth_abs_bias_pct: {max: 2.0593065356989477, mean: 2.036, std: 0.007866, worst: 2.046, n: 5}
    depth_abs_bias_pct[0.3-1m]: {max: 2.0569534174050634, mean: 2.032, std: 0.008258, worst: 2.043, n: 5}
    depth_abs_bias_pct[1-2m]: {max: 2.009129033214991, mean: 1.996, std: 0.004394, worst: 2.001, n: 5}
    depth_abs_bias_pct[2-3m]: {max: 2.167282205225988, mean: 2.145, std: 0.00751, worst: 2.154, n: 5}
    depth_abs_bias_pct[3-4.5m]: {max: 2.0424291046791128, mean: 1.684, std: 0.1195, worst: 1.874, n: 5}
    depth_absrel: {max: 0.02956980223175982, mean: 0.02785, std: 0.0005718, worst: 0.02847, n: 5}
    depth_absrel[0.3-1m]: {max: 0.024034980719339134, mean: 0.0235, std: 0.0001779, worst: 0.02369, n: 5}
    depth_absrel[1-2m]: {max: 0.021316415585106576, mean: 0.0207, std: 0.0002061, worst: 0.02103, n: 5}
    depth_absrel[2-3m]: {max: 0.03462146780377412, mean: 0.03098, std: 0.001215, worst: 0.03251, n: 5}
    depth_absrel[3-4.5m]: {max: 0.055264495379566944, mean: 0.04383, std: 0.003812, worst: 0.05002, n: 5}
    depth_delta1.25_pct: {min: 95.31785764936444, mean: 95.58, std: 0.0879, worst: 95.5, n: 5}
    depth_rmse_m: {max: 0.18976369888827652, mean: 0.1714, std: 0.006127, worst: 0.1775, n: 5}
    epe_px: {max: 0.24782998154118138, mean: 0.2227, std: 0.008388, worst: 0.2341, n: 5}
    epe_px[0.3-1m]: {max: 0.44129135768423966, mean: 0.3789, std: 0.02081, worst: 0.4025, n: 5}
    epe_px[1-2m]: {max: 0.07731642570198205, mean: 0.07248, std: 0.001611, worst: 0.0751, n: 5}
    epe_px[2-3m]: {max: 0.21630096708964372, mean: 0.1804, std: 0.01196, worst: 0.1932, n: 5}
    epe_px[3-4.5m]: {max: 0.48145018765282543, mean: 0.352, std: 0.04313, worst: 0.4159, n: 5}
    occ_iou: {min: 0.23619311057069708, mean: 0.3329, std: 0.03224, worst: 0.28, n: 5}
    occ_precision: {min: 0.4565656874058565, mean: 0.8669, std: 0.1368, worst: 0.6471, n: 5}
    occ_recall: {min: 0.8, mean: 0.8, std: 0.0, worst: 0.8, n: 5}
  box-2m-v0/v0/stereo@baseline_error=0.05:
    bad0.5_pct: {max: 16.66547691610136, mean: 15.16, std: 0.5024, worst: 15.63, n: 5}
    bad1_pct: {max: 12.490421951085075, mean: 11.01, std: 0.4927, worst: 11.61, n: 5}
    bad2_pct: {max: 5.8127406980141645, mean: 5.322, std: 0.1634, worst: 5.578, n: 5}
    bad2_pct[0.3-1m]: {max: 12.235082006094189, mean: 10.59, std: 0.5473, worst: 11.22, n: 5}
    bad2_pct[1-2m]: {max: 3.9661581301858693, mean: 3.93, std: 0.01208, worst: 3.951, n: 5}
    bad2_pct[2-3m]: {max: 1.160293807913143, mean: 0.9153, std: 0.08167, worst: 1.053, n: 5}
    bad2_pct[3-4.5m]: {max: 14.151035013751201, mean: 12.83, std: 0.4394, worst: 13.55, n: 5}
    bad3_pct: {max: 4.047865669990726, mean: 3.859, std: 0.06285, worst: 3.945, n: 5}
    confidence_auc: {min: 0.37713496937021257, mean: 0.4321, std: 0.01831, worst: 0.4175, n: 5}
    d1_pct: {max: 4.047865669990726, mean: 3.859, std: 0.06285, worst: 3.945, n: 5}
    density_pct: {min: 96.22767214078127, mean: 96.26, std: 0.009851, worst: 96.25, n: 5}
    density_pct[0.3-1m]: {min: 92.84831979304998, mean: 92.87, std: 0.008068, worst: 92.86, n: 5}
    density_pct[1-2m]: {min: 96.03384186981411, mean: 96.07, std: 0.01208, worst: 96.05, n: 5}
    density_pct[2-3m]: {min: 99.1519973917116, mean: 99.2, std: 0.01554, worst: 99.18, n: 5}
    density_pct[3-4.5m]: {min: 86.76370785126852, mean: 87.32, std: 0.1867, worst: 87.14, n: 5}
    depth_abs_bias_pct: {max: 5.061041744337389, mean: 5.037, std: 0.008095, worst: 5.047, n: 5}
    depth_abs_bias_pct[0.3-1m]: {max: 5.058630726073896, mean: 5.033, std: 0.008502, worst: 5.044, n: 5}
    depth_abs_bias_pct[1-2m]: {max: 5.009398080926363, mean: 4.996, std: 0.004523, worst: 5.001, n: 5}
    depth_abs_bias_pct[2-3m]: {max: 5.172215610345695, mean: 5.149, std: 0.007735, worst: 5.159, n: 5}
    depth_abs_bias_pct[3-4.5m]: {max: 5.043676756340409, mean: 4.675, std: 0.1231, worst: 4.871, n: 5}
    depth_absrel: {max: 0.056259347759736074, mean: 0.05464, std: 0.0005414, worst: 0.0552, n: 5}
    depth_absrel[0.3-1m]: {max: 0.053221863120324814, mean: 0.05295, std: 9.21e-05, worst: 0.05305, n: 5}
    depth_absrel[1-2m]: {max: 0.05132860266227512, mean: 0.05068, std: 0.0002167, worst: 0.05103, n: 5}
    depth_absrel[2-3m]: {max: 0.06487525880459648, mean: 0.06086, std: 0.001337, worst: 0.06257, n: 5}
    depth_absrel[3-4.5m]: {max: 0.0716326721719634, mean: 0.06326, std: 0.002791, worst: 0.06812, n: 5}
    depth_delta1.25_pct: {min: 95.45254773634365, mean: 95.72, std: 0.0902, worst: 95.66, n: 5}
    depth_rmse_m: {max: 0.22819199545125718, mean: 0.2134, std: 0.004931, worst: 0.2177, n: 5}
    epe_px: {max: 0.24782998154118138, mean: 0.2227, std: 0.008388, worst: 0.2341, n: 5}
    epe_px[0.3-1m]: {max: 0.44129135768423966, mean: 0.3789, std: 0.02081, worst: 0.4025, n: 5}
    epe_px[1-2m]: {max: 0.07731642570198205, mean: 0.07248, std: 0.001611, worst: 0.0751, n: 5}
    epe_px[2-3m]: {max: 0.21630096708964372, mean: 0.1804, std: 0.01196, worst: 0.1932, n: 5}
    epe_px[3-4.5m]: {max: 0.48145018765282543, mean: 0.352, std: 0.04313, worst: 0.4159, n: 5}
    occ_iou: {min: 0.09246903909110472, mean: 0.1102, std: 0.005897, worst: 0.1, n: 5}
    occ_precision: {min: 0.45004420883589213, mean: 0.8886, std: 0.1462, worst: 0.6429, n: 5}
    occ_recall: {min: 0.5333333333333333, mean: 0.5333, std: 0.0, worst: 0.5333, n: 5}
  calib-session-v0/v0/calibration:
    baseline_err_rel: {max: 0.0005693779509555999, mean: 0.0001452, std: 0.0001414, worst: 0.0003502,
      n: 5}
    corner_epipolar_p95_px: {max: 0.17193406462317273, mean: 0.1519, std: 0.006689, worst: 0.1634, n: 5}
    distortion_err_px: {max: 0.37830309519522487, mean: 0.2024, std: 0.05865, worst: 0.2834, n: 5}
    epipolar_err_px: {max: 0.01713956504054049, mean: 0.009649, std: 0.002497, worst: 0.01288, n: 5}
    focal_err_rel: {max: 0.003234782524561894, mean: 0.00159, std: 0.0005484, worst: 0.002048, n: 5}
    principal_point_err_px: {max: 1.2706821824408552, mean: 0.6026, std: 0.2227, worst: 0.919, n: 5}
    rms_stereo_px: {max: 0.11235594421759966, mean: 0.08625, std: 0.008703, worst: 0.1016, n: 5}
    views_used_pct: {min: 100.0, mean: 100.0, std: 0.0, worst: 100.0, n: 5}
  corridor-gap-v0/v0/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 5}
    astar_length_m: {max: 5.45, mean: 5.45, std: 0.0, worst: 5.45, n: 5}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 5}
    smoothed_length_m: {max: 5.45, mean: 5.45, std: 0.0, worst: 5.45, n: 5}
  textureless-wall-v0/v0/stereo:
    bad0.5_pct: {max: 10.976236267974857, mean: 9.962, std: 0.3381, worst: 10.45, n: 5}
    bad1_pct: {max: 8.399075856773045, mean: 7.487, std: 0.3041, worst: 7.953, n: 5}
    bad2_pct: {max: 4.381451514755215, mean: 3.976, std: 0.1352, worst: 4.2, n: 5}
    bad2_pct[0.3-1m]: {max: 12.30219672037033, mean: 10.66, std: 0.5464, worst: 11.34, n: 5}
    bad2_pct[1-2m]: {max: 0.9910070591989811, mean: 0.9829, std: 0.002713, worst: 0.9868, n: 5}
    bad2_pct[2-3m]: {max: 11.839408780713567, mean: 8.369, std: 1.157, worst: 10.07, n: 5}
    bad2_pct[3-4.5m]: {max: 23.34181963186835, mean: 20.9, std: 0.8144, worst: 22.14, n: 5}
    bad3_pct: {max: 3.1856383815867715, mean: 3.045, std: 0.0469, worst: 3.082, n: 5}
    confidence_auc: {min: 0.5793157113492927, mean: 0.6216, std: 0.01409, worst: 0.6058, n: 5}
    d1_pct: {max: 3.1856383815867715, mean: 3.045, std: 0.0469, worst: 3.082, n: 5}
    density_pct: {min: 97.08482067049746, mean: 97.1, std: 0.006191, worst: 97.1, n: 5}
    density_pct[0.3-1m]: {min: 92.85557041550605, mean: 92.86, std: 0.002217, worst: 92.86, n: 5}
    density_pct[1-2m]: {min: 99.00908331631103, mean: 99.02, std: 0.002739, worst: 99.01, n: 5}
    density_pct[2-3m]: {min: 93.04457114210325, mean: 93.35, std: 0.1025, worst: 93.19, n: 5}
    density_pct[3-4.5m]: {min: 78.68213629425985, mean: 79.7, std: 0.3401, worst: 79.33, n: 5}
    depth_abs_bias_pct: {max: 0.5125097015487629, mean: 0.5107, std: 0.0005955, worst: 0.5116, n: 5}
    depth_abs_bias_pct[0.3-1m]: {max: 0.050406667419474624, mean: 0.03111, std: 0.006431, worst: 0.0382,
      n: 5}
    depth_abs_bias_pct[1-2m]: {max: 0.5386776664259432, mean: 0.5373, std: 0.000464, worst: 0.5381, n: 5}
    depth_abs_bias_pct[2-3m]: {max: 11.854073633351593, mean: 4.754, std: 2.367, worst: 6.86, n: 5}
    depth_abs_bias_pct[3-4.5m]: {max: 0.9580647882065414, mean: 0.5821, std: 0.1253, worst: 0.7785, n: 5}
    depth_absrel: {max: 0.01136659096340984, mean: 0.0102, std: 0.0003882, worst: 0.01068, n: 5}
    depth_absrel[0.3-1m]: {max: 0.008767191755440324, mean: 0.007595, std: 0.0003908, worst: 0.008054,
      n: 5}
    depth_absrel[1-2m]: {max: 0.006501941235523314, mean: 0.006365, std: 4.563e-05, worst: 0.006441, n: 5}
    depth_absrel[2-3m]: {max: 0.08919603850663653, mean: 0.05752, std: 0.01056, worst: 0.06765, n: 5}
    depth_absrel[3-4.5m]: {max: 0.0550187023543286, mean: 0.03916, std: 0.005288, worst: 0.04627, n: 5}
    depth_delta1.25_pct: {min: 96.60978836445459, mean: 96.82, std: 0.06912, worst: 96.75, n: 5}
    depth_rmse_m: {max: 0.17650552256966223, mean: 0.1209, std: 0.01852, worst: 0.1385, n: 5}
    epe_px: {max: 0.23369334271325065, mean: 0.2165, std: 0.005734, worst: 0.2254, n: 5}
    epe_px[0.3-1m]: {max: 0.4440331755392631, mean: 0.3824, std: 0.02054, worst: 0.4064, n: 5}
    epe_px[1-2m]: {max: 0.14332248600676012, mean: 0.1409, std: 0.000823, worst: 0.1421, n: 5}
    epe_px[2-3m]: {max: 1.0911020924296158, mean: 0.712, std: 0.1264, worst: 0.8454, n: 5}
    epe_px[3-4.5m]: {max: 0.5161379425696697, mean: 0.3552, std: 0.05365, worst: 0.4283, n: 5}
    occ_iou: {min: 0.03804923430024644, mean: 0.06409, std: 0.00868, worst: 0.05109, n: 5}
    occ_precision: {min: 0.1929582858245294, mean: 0.6864, std: 0.1645, worst: 0.4556, n: 5}
    occ_recall: {min: 0.6296296296296297, mean: 0.6296, std: 0.0, worst: 0.6296, n: 5}
