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
    distance_to_goal_m: {max: 0.2037628748343128, mean: 0.2038, std: 3.103e-17, worst: 0.2038, n: 5}
    failure_calibration_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    failure_perception_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    failure_planning_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    left_world_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    min_clearance_m: {min: 0.12369820731731526, mean: 0.1237, std: 0.0, worst: 0.1237, n: 5}
    path_length_m: {max: 2.612761438696621, mean: 2.613, std: 0.0, worst: 2.613, n: 5}
    recoveries: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    reward_total: {min: 11.426237125165688, mean: 11.43, std: 0.0, worst: 11.43, n: 5}
    safety_stops: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    spl: {min: 0.9650064437073457, mean: 0.965, std: 1.241e-16, worst: 0.965, n: 5}
    stopped_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    success_rate: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 5}
    time_to_goal_s: {max: 5.4999999999998375, mean: 5.5, std: 0.0, worst: 5.5, n: 5}
    timeout_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
  box-1m-v0/v0/episode-stereo:
    bad2_pct_mean: {max: 20.11794028604478, mean: 20.01, std: 0.03583, worst: 20.04, n: 5}
    collision_moving_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    collision_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    collision_static_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    density_pct_mean: {min: 79.93216022239962, mean: 80.04, std: 0.03583, worst: 80.01, n: 5}
    distance_to_goal_m: {max: 0.2699071702970648, mean: 0.2368, std: 0.01104, worst: 0.2434, n: 5}
    epe_px_mean: {max: 0.06746829769110375, mean: 0.06366, std: 0.001269, worst: 0.06537, n: 5}
    failure_calibration_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    failure_perception_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    failure_planning_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    left_world_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    min_clearance_m: {min: 0.017828289927798793, mean: 0.06257, std: 0.01491, worst: 0.05168, n: 5}
    occ_iou_mean: {min: 0.4141009902637183, mean: 0.4244, std: 0.003438, worst: 0.419, n: 5}
    occ_precision_final: {min: 0.9443878238886629, mean: 0.964, std: 0.006552, worst: 0.9551, n: 5}
    occ_precision_mean: {min: 0.9623607339958655, mean: 0.9665, std: 0.001383, worst: 0.9645, n: 5}
    occ_recall_final: {min: 0.851836248109614, mean: 0.8802, std: 0.009448, worst: 0.868, n: 5}
    occ_recall_mean: {min: 0.8597565382049462, mean: 0.8762, std: 0.005492, worst: 0.8665, n: 5}
    path_length_m: {max: 2.689134954998213, mean: 2.656, std: 0.01112, worst: 2.676, n: 5}
    recoveries: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    reward_total: {min: 10.89155338708516, mean: 10.93, std: 0.01322, worst: 10.92, n: 5}
    safety_stops: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    spl: {min: 0.937531299286004, mean: 0.9494, std: 0.003952, worst: 0.9423, n: 5}
    spl_vs_oracle: {min: 0.971528537865728, mean: 0.9838, std: 0.004095, worst: 0.9765, n: 5}
    stopped_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    success_rate: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 5}
    time_to_goal_s: {max: 10.254164078649303, mean: 10.12, std: 0.04472, worst: 10.2, n: 5}
    timeout_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
  box-1m-v0/v0/stereo:
    bad0.5_pct: {max: 25.947250365568653, mean: 24.66, std: 0.4285, worst: 25.27, n: 5}
    bad1_pct: {max: 23.478683026016718, mean: 22.15, std: 0.443, worst: 22.85, n: 5}
    bad2_pct: {max: 19.324773733514004, mean: 18.63, std: 0.2309, worst: 19.01, n: 5}
    bad2_pct[0.3-1m]: {max: 9.082342026880532, mean: 8.52, std: 0.1875, worst: 8.737, n: 5}
    bad2_pct[1-2m]: {max: 41.7685740342996, mean: 41.76, std: 0.002099, worst: 41.77, n: 5}
    bad2_pct[2-3m]: {max: 45.801656621738545, mean: 42.87, std: 0.9782, worst: 44.6, n: 5}
    bad2_pct[3-4.5m]: {max: 59.33441123461308, mean: 54.01, std: 1.774, worst: 57.16, n: 5}
    bad3_pct: {max: 17.956522119600624, mean: 17.68, std: 0.09065, worst: 17.79, n: 5}
    confidence_auc: {min: 0.581913527961457, mean: 0.6811, std: 0.03306, worst: 0.6524, n: 5}
    d1_pct: {max: 17.956522119600624, mean: 17.68, std: 0.09065, worst: 17.79, n: 5}
    density_pct: {min: 82.45009493766263, mean: 82.45, std: 0.0, worst: 82.45, n: 5}
    density_pct[0.3-1m]: {min: 92.62607945467497, mean: 92.63, std: 0.0, worst: 92.63, n: 5}
    density_pct[1-2m]: {min: 58.238663036334614, mean: 58.24, std: 0.0, worst: 58.24, n: 5}
    density_pct[2-3m]: {min: 58.23672335994446, mean: 58.24, std: 0.0, worst: 58.24, n: 5}
    density_pct[3-4.5m]: {min: 47.19176413255361, mean: 47.19, std: 0.0, worst: 47.19, n: 5}
    depth_abs_bias_pct: {max: 0.03178945110747082, mean: 0.02789, std: 0.001299, worst: 0.02936, n: 5}
    depth_abs_bias_pct[0.3-1m]: {max: 0.029148472206878925, mean: 0.0256, std: 0.001183, worst: 0.02738,
      n: 5}
    depth_abs_bias_pct[1-2m]: {max: 0.03956642489942602, mean: 0.01215, std: 0.009139, worst: 0.02602,
      n: 5}
    depth_abs_bias_pct[2-3m]: {max: 4.326491332585235, mean: 1.699, std: 0.8759, worst: 2.741, n: 5}
    depth_abs_bias_pct[3-4.5m]: {max: 2.680750612988988, mean: 0.7039, std: 0.659, worst: 1.768, n: 5}
    depth_absrel: {max: 0.010195560214463242, mean: 0.008258, std: 0.0006459, worst: 0.009247, n: 5}
    depth_absrel[0.3-1m]: {max: 0.0035544276890844438, mean: 0.003106, std: 0.0001495, worst: 0.0033,
      n: 5}
    depth_absrel[1-2m]: {max: 0.00567404706706068, mean: 0.005446, std: 7.591e-05, worst: 0.005507, n: 5}
    depth_absrel[2-3m]: {max: 0.07847984050141933, mean: 0.05368, std: 0.008267, worst: 0.06607, n: 5}
    depth_absrel[3-4.5m]: {max: 0.08852466210189784, mean: 0.05239, std: 0.01204, worst: 0.07338, n: 5}
    depth_delta1.25_pct: {min: 81.83186378669677, mean: 82.14, std: 0.1036, worst: 82.0, n: 5}
    depth_rmse_m: {max: 0.18213147776592847, mean: 0.1231, std: 0.01967, worst: 0.1528, n: 5}
    epe_px: {max: 0.20644537704135008, mean: 0.1701, std: 0.01212, worst: 0.1867, n: 5}
    epe_px[0.3-1m]: {max: 0.16922325733968155, mean: 0.1456, std: 0.00786, worst: 0.1556, n: 5}
    epe_px[1-2m]: {max: 0.11915356586034598, mean: 0.117, std: 0.0007121, worst: 0.1178, n: 5}
    epe_px[2-3m]: {max: 0.9899844415579339, mean: 0.6707, std: 0.1064, worst: 0.8275, n: 5}
    epe_px[3-4.5m]: {max: 0.9165913110809734, mean: 0.4867, std: 0.1433, worst: 0.74, n: 5}
    occ_iou: {min: 0.024770818251250437, mean: 0.2619, std: 0.07903, worst: 0.1515, n: 5}
    occ_precision: {min: -0.08177256807878597, mean: 0.5555, std: 0.2124, worst: 0.2738, n: 5}
    occ_recall: {min: 0.8666666666666665, mean: 0.8667, std: 1.241e-16, worst: 0.8667, n: 5}
  box-1m-v0/v1/stereo:
    bad0.5_pct: {max: 32.53621227029383, mean: 26.54, std: 2.0, worst: 28.63, n: 5}
    bad1_pct: {max: 29.127810925588257, mean: 23.91, std: 1.74, worst: 25.78, n: 5}
    bad2_pct: {max: 23.794365459266036, mean: 20.02, std: 1.259, worst: 21.58, n: 5}
    bad2_pct[0.3-1m]: {max: 20.795670079874302, mean: 13.56, std: 2.412, worst: 17.2, n: 5}
    bad2_pct[1-2m]: {max: 37.27408632084712, mean: 16.71, std: 6.855, worst: 28.75, n: 5}
    bad2_pct[2-3m]: {max: 67.1919098184793, mean: 40.14, std: 9.018, worst: 48.47, n: 5}
    bad2_pct[3-4.5m]: {max: 66.3734446062835, mean: 51.87, std: 4.835, worst: 56.24, n: 5}
    bad3_pct: {max: 21.95884120513542, mean: 18.75, std: 1.071, worst: 20.2, n: 5}
    confidence_auc: {min: 0.5297631919080055, mean: 0.7372, std: 0.06914, worst: 0.6522, n: 5}
    d1_pct: {max: 21.95884120513542, mean: 18.75, std: 1.071, worst: 20.2, n: 5}
    density_pct: {min: 78.9053251046285, mean: 81.92, std: 1.006, worst: 80.13, n: 5}
    density_pct[0.3-1m]: {min: 82.17480412003016, mean: 88.85, std: 2.226, worst: 84.96, n: 5}
    density_pct[1-2m]: {min: 62.674066247154514, mean: 83.42, std: 6.915, worst: 71.25, n: 5}
    density_pct[2-3m]: {min: 39.21954289109513, mean: 62.49, std: 7.757, worst: 57.75, n: 5}
    density_pct[3-4.5m]: {min: 36.62004870245901, mean: 49.63, std: 4.335, worst: 46.85, n: 5}
    depth_abs_bias_pct: {max: 0.035709104548810516, mean: 0.009875, std: 0.008611, worst: 0.02279, n: 5}
    depth_abs_bias_pct[0.3-1m]: {max: 0.04144395059228238, mean: 0.00962, std: 0.01061, worst: 0.02625,
      n: 5}
    depth_abs_bias_pct[1-2m]: {max: 0.026408550022573682, mean: 0.009789, std: 0.00554, worst: 0.01734,
      n: 5}
    depth_abs_bias_pct[2-3m]: {max: 10.976711162429906, mean: 2.953, std: 2.675, worst: 7.268, n: 5}
    depth_abs_bias_pct[3-4.5m]: {max: 1.409332902822552, mean: 0.6007, std: 0.2696, worst: 0.909, n: 5}
    depth_absrel: {max: 0.02751989091122028, mean: 0.0116, std: 0.005306, worst: 0.02103, n: 5}
    depth_absrel[0.3-1m]: {max: 0.007507428716806018, mean: 0.004739, std: 0.0009229, worst: 0.005538,
      n: 5}
    depth_absrel[1-2m]: {max: 0.004257440282638128, mean: 0.002552, std: 0.0005686, worst: 0.003154, n: 5}
    depth_absrel[2-3m]: {max: 0.11548644788691073, mean: 0.06154, std: 0.01798, worst: 0.08772, n: 5}
    depth_absrel[3-4.5m]: {max: 0.11031386090099297, mean: 0.05826, std: 0.01735, worst: 0.08835, n: 5}
    depth_delta1.25_pct: {min: 78.0088647824558, mean: 81.23, std: 1.073, worst: 79.65, n: 5}
    depth_rmse_m: {max: 0.7958394560812951, mean: 0.2499, std: 0.182, worst: 0.5649, n: 5}
    epe_px: {max: 0.7484516320719715, mean: 0.2803, std: 0.1561, worst: 0.5593, n: 5}
    epe_px[0.3-1m]: {max: 0.3704160666998409, mean: 0.2298, std: 0.04687, worst: 0.2713, n: 5}
    epe_px[1-2m]: {max: 0.10369919194539753, mean: 0.06357, std: 0.01338, worst: 0.077, n: 5}
    epe_px[2-3m]: {max: 1.8730395389898138, mean: 0.8639, std: 0.3364, worst: 1.43, n: 5}
    epe_px[3-4.5m]: {max: 1.8413360914042312, mean: 0.6918, std: 0.3832, worst: 1.366, n: 5}
    occ_iou: {min: 0.010430718866265842, mean: 0.2282, std: 0.07258, worst: 0.1538, n: 5}
    occ_precision: {min: -0.007708789626384993, mean: 0.4248, std: 0.1442, worst: 0.2877, n: 5}
    occ_recall: {min: 0.7786512520200823, mean: 0.8616, std: 0.02766, worst: 0.8125, n: 5}
  box-2m-v0/v0/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 5}
    astar_length_m: {max: 3.5642135623730944, mean: 3.564, std: 0.0, worst: 3.564, n: 5}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 5}
    smoothed_length_m: {max: 3.4048562501747566, mean: 3.405, std: 4.965e-16, worst: 3.405, n: 5}
  box-2m-v0/v0/stereo:
    bad0.5_pct: {max: 31.288217717027358, mean: 30.11, std: 0.3944, worst: 30.52, n: 5}
    bad1_pct: {max: 27.843119398119914, mean: 26.68, std: 0.3882, worst: 27.17, n: 5}
    bad2_pct: {max: 22.347211518756257, mean: 21.83, std: 0.1725, worst: 22.04, n: 5}
    bad2_pct[0.3-1m]: {max: 24.633685625046812, mean: 23.11, std: 0.5086, worst: 23.7, n: 5}
    bad2_pct[1-2m]: {max: 15.226488887367458, mean: 15.23, std: 0.0, worst: 15.23, n: 5}
    bad2_pct[2-3m]: {max: 12.61433030767068, mean: 12.35, std: 0.08713, worst: 12.48, n: 5}
    bad2_pct[3-4.5m]: {max: 41.548687470547016, mean: 40.73, std: 0.2729, worst: 41.17, n: 5}
    bad3_pct: {max: 20.67640637864809, mean: 20.47, std: 0.07016, worst: 20.56, n: 5}
    confidence_auc: {min: 0.38996585259575367, mean: 0.4603, std: 0.02345, worst: 0.4309, n: 5}
    d1_pct: {max: 20.67640637864809, mean: 20.47, std: 0.07016, worst: 20.56, n: 5}
    density_pct: {min: 79.68616999009252, mean: 79.69, std: 0.0, worst: 79.69, n: 5}
    density_pct[0.3-1m]: {min: 80.0, mean: 80.0, std: 0.0, worst: 80.0, n: 5}
    density_pct[1-2m]: {min: 84.77351111263255, mean: 84.77, std: 0.0, worst: 84.77, n: 5}
    density_pct[2-3m]: {min: 87.92210399518169, mean: 87.92, std: 0.0, worst: 87.92, n: 5}
    density_pct[3-4.5m]: {min: 59.53981144403995, mean: 59.54, std: 0.0, worst: 59.54, n: 5}
    depth_abs_bias_pct: {max: 0.06631171710058553, mean: 0.04312, std: 0.007731, worst: 0.05507, n: 5}
    depth_abs_bias_pct[0.3-1m]: {max: 0.04547698257184531, mean: 0.03017, std: 0.005103, worst: 0.03497,
      n: 5}
    depth_abs_bias_pct[1-2m]: {max: 0.05708642704772875, mean: 0.04377, std: 0.004437, worst: 0.04868,
      n: 5}
    depth_abs_bias_pct[2-3m]: {max: 0.18507938689671952, mean: 0.1545, std: 0.0102, worst: 0.1675, n: 5}
    depth_abs_bias_pct[3-4.5m]: {max: 0.9464839748375987, mean: 0.5608, std: 0.1286, worst: 0.7129, n: 5}
    depth_absrel: {max: 0.015571482093653818, mean: 0.01414, std: 0.0004775, worst: 0.01455, n: 5}
    depth_absrel[0.3-1m]: {max: 0.009219789551923504, mean: 0.007766, std: 0.0004845, worst: 0.008393,
      n: 5}
    depth_absrel[1-2m]: {max: 0.0037649220730315747, mean: 0.003545, std: 7.347e-05, worst: 0.003642,
      n: 5}
    depth_absrel[2-3m]: {max: 0.023342634899073955, mean: 0.01879, std: 0.001519, worst: 0.02108, n: 5}
    depth_absrel[3-4.5m]: {max: 0.05765891428725886, mean: 0.04494, std: 0.004241, worst: 0.05058, n: 5}
    depth_delta1.25_pct: {min: 78.74461603881979, mean: 78.96, std: 0.07057, worst: 78.87, n: 5}
    depth_rmse_m: {max: 0.19361170587188062, mean: 0.1754, std: 0.006078, worst: 0.1828, n: 5}
    epe_px: {max: 0.2594610124079513, mean: 0.2326, std: 0.008954, worst: 0.244, n: 5}
    epe_px[0.3-1m]: {max: 0.4666086081314575, mean: 0.391, std: 0.02519, worst: 0.4229, n: 5}
    epe_px[1-2m]: {max: 0.07633648396255431, mean: 0.07193, std: 0.001467, worst: 0.07391, n: 5}
    epe_px[2-3m]: {max: 0.291048102047729, mean: 0.2377, std: 0.01778, worst: 0.2635, n: 5}
    epe_px[3-4.5m]: {max: 0.5343761854517074, mean: 0.4093, std: 0.0417, worst: 0.4643, n: 5}
    occ_iou: {min: 0.06353053386198285, mean: 0.1884, std: 0.04162, worst: 0.1553, n: 5}
    occ_precision: {min: 0.060588503790132864, mean: 0.3416, std: 0.09369, worst: 0.2697, n: 5}
    occ_recall: {min: 0.8666666666666665, mean: 0.8667, std: 1.241e-16, worst: 0.8667, n: 5}
  box-2m-v0/v0/stereo@baseline_error=0:
    bad0.5_pct: {max: 31.113189758237688, mean: 29.65, std: 0.4862, worst: 30.24, n: 5}
    bad1_pct: {max: 27.844893791958572, mean: 26.32, std: 0.5088, worst: 27.04, n: 5}
    bad2_pct: {max: 22.207818778014374, mean: 21.66, std: 0.1824, worst: 21.9, n: 5}
    bad2_pct[0.3-1m]: {max: 24.53932807092015, mean: 23.05, std: 0.4979, worst: 23.55, n: 5}
    bad2_pct[1-2m]: {max: 20.0, mean: 20.0, std: 0.0, worst: 20.0, n: 5}
    bad2_pct[2-3m]: {max: 7.886512517886651, mean: 7.721, std: 0.05529, worst: 7.793, n: 5}
    bad2_pct[3-4.5m]: {max: 41.47704342249153, mean: 40.58, std: 0.3003, worst: 41.11, n: 5}
    bad3_pct: {max: 20.618903718199324, mean: 20.42, std: 0.06501, worst: 20.5, n: 5}
    confidence_auc: {min: 0.36141760146707347, mean: 0.4333, std: 0.02396, worst: 0.4136, n: 5}
    d1_pct: {max: 20.618903718199324, mean: 20.42, std: 0.06501, worst: 20.5, n: 5}
    density_pct: {min: 79.68102994536333, mean: 79.68, std: 0.0, worst: 79.68, n: 5}
    density_pct[0.3-1m]: {min: 80.0, mean: 80.0, std: 0.0, worst: 80.0, n: 5}
    density_pct[1-2m]: {min: 80.0, mean: 80.0, std: 0.0, worst: 80.0, n: 5}
    density_pct[2-3m]: {min: 92.3448957304072, mean: 92.34, std: 0.0, worst: 92.34, n: 5}
    density_pct[3-4.5m]: {min: 59.5580007459903, mean: 59.56, std: 0.0, worst: 59.56, n: 5}
    depth_abs_bias_pct: {max: 0.06147855579275717, mean: 0.0416, std: 0.006626, worst: 0.05198, n: 5}
    depth_abs_bias_pct[0.3-1m]: {max: 0.05192460246584292, mean: 0.02944, std: 0.007494, worst: 0.03725,
      n: 5}
    depth_abs_bias_pct[1-2m]: {max: 0.01219992811687505, mean: 0.004707, std: 0.002498, worst: 0.008734,
      n: 5}
    depth_abs_bias_pct[2-3m]: {max: 0.1552813108206497, mean: 0.1338, std: 0.007166, worst: 0.1446, n: 5}
    depth_abs_bias_pct[3-4.5m]: {max: 0.8664327717938289, mean: 0.253, std: 0.2045, worst: 0.5745, n: 5}
    depth_absrel: {max: 0.01523818794226778, mean: 0.01336, std: 0.0006247, worst: 0.01416, n: 5}
    depth_absrel[0.3-1m]: {max: 0.00914255172063526, mean: 0.007703, std: 0.0004797, worst: 0.008312,
      n: 5}
    depth_absrel[1-2m]: {max: 0.003333497462175856, mean: 0.003111, std: 7.407e-05, worst: 0.003223, n: 5}
    depth_absrel[2-3m]: {max: 0.013997664081510607, mean: 0.01108, std: 0.0009729, worst: 0.01237, n: 5}
    depth_absrel[3-4.5m]: {max: 0.06081306874394047, mean: 0.04155, std: 0.006421, worst: 0.05212, n: 5}
    depth_delta1.25_pct: {min: 78.78939313570297, mean: 79.05, std: 0.08826, worst: 78.98, n: 5}
    depth_rmse_m: {max: 0.19017656497008167, mean: 0.1669, std: 0.007762, worst: 0.1734, n: 5}
    epe_px: {max: 0.2543825655962563, mean: 0.2217, std: 0.01088, worst: 0.2369, n: 5}
    epe_px[0.3-1m]: {max: 0.46130097573822404, mean: 0.3871, std: 0.02473, worst: 0.4176, n: 5}
    epe_px[1-2m]: {max: 0.07346705073374077, mean: 0.06889, std: 0.001527, worst: 0.07098, n: 5}
    epe_px[2-3m]: {max: 0.18063143700290415, mean: 0.1481, std: 0.01084, worst: 0.1628, n: 5}
    epe_px[3-4.5m]: {max: 0.5573192303115324, mean: 0.3752, std: 0.06071, worst: 0.4755, n: 5}
    occ_iou: {min: 0.07372892311649824, mean: 0.1074, std: 0.01124, worst: 0.09581, n: 5}
    occ_precision: {min: 0.13988336473453616, mean: 0.2076, std: 0.02257, worst: 0.183, n: 5}
    occ_recall: {min: 0.8666666666666665, mean: 0.8667, std: 1.241e-16, worst: 0.8667, n: 5}
  box-2m-v0/v0/stereo@baseline_error=0.02:
    bad0.5_pct: {max: 31.113189758237688, mean: 29.65, std: 0.4862, worst: 30.24, n: 5}
    bad1_pct: {max: 27.844893791958572, mean: 26.32, std: 0.5088, worst: 27.04, n: 5}
    bad2_pct: {max: 22.207818778014374, mean: 21.66, std: 0.1824, worst: 21.9, n: 5}
    bad2_pct[0.3-1m]: {max: 24.53932807092015, mean: 23.05, std: 0.4979, worst: 23.55, n: 5}
    bad2_pct[1-2m]: {max: 20.0, mean: 20.0, std: 0.0, worst: 20.0, n: 5}
    bad2_pct[2-3m]: {max: 7.886512517886651, mean: 7.721, std: 0.05529, worst: 7.793, n: 5}
    bad2_pct[3-4.5m]: {max: 41.47704342249153, mean: 40.58, std: 0.3003, worst: 41.11, n: 5}
    bad3_pct: {max: 20.618903718199324, mean: 20.42, std: 0.06501, worst: 20.5, n: 5}
    confidence_auc: {min: 0.36141760146707347, mean: 0.4333, std: 0.02396, worst: 0.4136, n: 5}
    d1_pct: {max: 20.618903718199324, mean: 20.42, std: 0.06501, worst: 20.5, n: 5}
    density_pct: {min: 79.68102994536333, mean: 79.68, std: 0.0, worst: 79.68, n: 5}
    density_pct[0.3-1m]: {min: 80.0, mean: 80.0, std: 0.0, worst: 80.0, n: 5}
    density_pct[1-2m]: {min: 80.0, mean: 80.0, std: 0.0, worst: 80.0, n: 5}
    density_pct[2-3m]: {min: 92.3448957304072, mean: 92.34, std: 0.0, worst: 92.34, n: 5}
    density_pct[3-4.5m]: {min: 59.5580007459903, mean: 59.56, std: 0.0, worst: 59.56, n: 5}
    depth_abs_bias_pct: {max: 2.0627069023885922, mean: 2.042, std: 0.006758, worst: 2.053, n: 5}
    depth_abs_bias_pct[0.3-1m]: {max: 2.052964209327929, mean: 2.03, std: 0.007645, worst: 2.038, n: 5}
    depth_abs_bias_pct[1-2m]: {max: 2.012477998169207, mean: 1.997, std: 0.005079, worst: 2.005, n: 5}
    depth_abs_bias_pct[2-3m]: {max: 2.1583867343915486, mean: 2.136, std: 0.00731, worst: 2.147, n: 5}
    depth_abs_bias_pct[3-4.5m]: {max: 2.403343637312084, mean: 1.748, std: 0.2183, worst: 2.016, n: 5}
    depth_absrel: {max: 0.029325473285300094, mean: 0.02736, std: 0.0006554, worst: 0.02819, n: 5}
    depth_absrel[0.3-1m]: {max: 0.02411713172494792, mean: 0.02345, std: 0.0002233, worst: 0.0237, n: 5}
    depth_absrel[1-2m]: {max: 0.020915236725526597, mean: 0.02058, std: 0.0001113, worst: 0.02067, n: 5}
    depth_absrel[2-3m]: {max: 0.03195273356779612, mean: 0.02834, std: 0.001203, worst: 0.03003, n: 5}
    depth_absrel[3-4.5m]: {max: 0.06430409044025825, mean: 0.04633, std: 0.00599, worst: 0.05646, n: 5}
    depth_delta1.25_pct: {min: 78.89375542757199, mean: 79.13, std: 0.07974, worst: 79.07, n: 5}
    depth_rmse_m: {max: 0.1903135137296226, mean: 0.1676, std: 0.007564, worst: 0.174, n: 5}
    epe_px: {max: 0.2543825655962563, mean: 0.2217, std: 0.01088, worst: 0.2369, n: 5}
    epe_px[0.3-1m]: {max: 0.46130097573822404, mean: 0.3871, std: 0.02473, worst: 0.4176, n: 5}
    epe_px[1-2m]: {max: 0.07346705073374077, mean: 0.06889, std: 0.001527, worst: 0.07098, n: 5}
    epe_px[2-3m]: {max: 0.18063143700290415, mean: 0.1481, std: 0.01084, worst: 0.1628, n: 5}
    epe_px[3-4.5m]: {max: 0.5573192303115324, mean: 0.3752, std: 0.06071, worst: 0.4755, n: 5}
    occ_iou: {min: 0.07925065272799248, mean: 0.1139, std: 0.01156, worst: 0.1006, n: 5}
    occ_precision: {min: 0.13390816180624765, mean: 0.2156, std: 0.02722, worst: 0.1862, n: 5}
    occ_recall: {min: 0.8666666666666665, mean: 0.8667, std: 1.241e-16, worst: 0.8667, n: 5}
  box-2m-v0/v0/stereo@baseline_error=0.05:
    bad0.5_pct: {max: 31.113189758237688, mean: 29.65, std: 0.4862, worst: 30.24, n: 5}
    bad1_pct: {max: 27.844893791958572, mean: 26.32, std: 0.5088, worst: 27.04, n: 5}
    bad2_pct: {max: 22.207818778014374, mean: 21.66, std: 0.1824, worst: 21.9, n: 5}
    bad2_pct[0.3-1m]: {max: 24.53932807092015, mean: 23.05, std: 0.4979, worst: 23.55, n: 5}
    bad2_pct[1-2m]: {max: 20.0, mean: 20.0, std: 0.0, worst: 20.0, n: 5}
    bad2_pct[2-3m]: {max: 7.886512517886651, mean: 7.721, std: 0.05529, worst: 7.793, n: 5}
    bad2_pct[3-4.5m]: {max: 41.47704342249153, mean: 40.58, std: 0.3003, worst: 41.11, n: 5}
    bad3_pct: {max: 20.618903718199324, mean: 20.42, std: 0.06501, worst: 20.5, n: 5}
    confidence_auc: {min: 0.36141760146707347, mean: 0.4333, std: 0.02396, worst: 0.4136, n: 5}
    d1_pct: {max: 20.618903718199324, mean: 20.42, std: 0.06501, worst: 20.5, n: 5}
    density_pct: {min: 79.68102994536333, mean: 79.68, std: 0.0, worst: 79.68, n: 5}
    density_pct[0.3-1m]: {min: 80.0, mean: 80.0, std: 0.0, worst: 80.0, n: 5}
    density_pct[1-2m]: {min: 80.0, mean: 80.0, std: 0.0, worst: 80.0, n: 5}
    density_pct[2-3m]: {min: 92.3448957304072, mean: 92.34, std: 0.0, worst: 92.34, n: 5}
    density_pct[3-4.5m]: {min: 59.5580007459903, mean: 59.56, std: 0.0, worst: 59.56, n: 5}
    depth_abs_bias_pct: {max: 5.064553051891819, mean: 5.044, std: 0.006958, worst: 5.055, n: 5}
    depth_abs_bias_pct[0.3-1m]: {max: 5.054524647575999, mean: 5.031, std: 0.00787, worst: 5.039, n: 5}
    depth_abs_bias_pct[1-2m]: {max: 5.012844997991686, mean: 4.997, std: 0.005229, worst: 5.005, n: 5}
    depth_abs_bias_pct[2-3m]: {max: 5.163044549051762, mean: 5.14, std: 0.007525, worst: 5.152, n: 5}
    depth_abs_bias_pct[3-4.5m]: {max: 5.415209683040372, mean: 4.741, std: 0.2247, worst: 5.017, n: 5}
    depth_absrel: {max: 0.05610486481944445, mean: 0.05429, std: 0.0006059, worst: 0.05507, n: 5}
    depth_absrel[0.3-1m]: {max: 0.05322929171941581, mean: 0.05281, std: 0.0001382, worst: 0.05295, n: 5}
    depth_absrel[1-2m]: {max: 0.050893054222550436, mean: 0.05055, std: 0.0001136, worst: 0.05065, n: 5}
    depth_absrel[2-3m]: {max: 0.06219441723799568, mean: 0.05813, std: 0.001355, worst: 0.05999, n: 5}
    depth_absrel[3-4.5m]: {max: 0.08207748382598015, mean: 0.06547, std: 0.005537, worst: 0.07388, n: 5}
    depth_delta1.25_pct: {min: 78.99952851618677, mean: 79.25, std: 0.08209, worst: 79.18, n: 5}
    depth_rmse_m: {max: 0.22538568481738355, mean: 0.2076, std: 0.005913, worst: 0.2135, n: 5}
    epe_px: {max: 0.2543825655962563, mean: 0.2217, std: 0.01088, worst: 0.2369, n: 5}
    epe_px[0.3-1m]: {max: 0.46130097573822404, mean: 0.3871, std: 0.02473, worst: 0.4176, n: 5}
    epe_px[1-2m]: {max: 0.07346705073374077, mean: 0.06889, std: 0.001527, worst: 0.07098, n: 5}
    epe_px[2-3m]: {max: 0.18063143700290415, mean: 0.1481, std: 0.01084, worst: 0.1628, n: 5}
    epe_px[3-4.5m]: {max: 0.5573192303115324, mean: 0.3752, std: 0.06071, worst: 0.4755, n: 5}
    occ_iou: {min: 0.03416569433471114, mean: 0.04729, std: 0.004375, worst: 0.04138, n: 5}
    occ_precision: {min: 0.06146901923216387, mean: 0.1185, std: 0.019, worst: 0.09091, n: 5}
    occ_recall: {min: 0.6, mean: 0.6, std: 0.0, worst: 0.6, n: 5}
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
    bad0.5_pct: {max: 22.77286262400834, mean: 21.86, std: 0.3041, worst: 22.3, n: 5}
    bad1_pct: {max: 20.976009025849166, mean: 20.11, std: 0.2874, worst: 20.57, n: 5}
    bad2_pct: {max: 17.752548253048758, mean: 17.36, std: 0.1322, worst: 17.55, n: 5}
    bad2_pct[0.3-1m]: {max: 24.633685625046812, mean: 23.11, std: 0.5086, worst: 23.7, n: 5}
    bad2_pct[1-2m]: {max: 7.655209205894261, mean: 7.654, std: 0.0003764, worst: 7.655, n: 5}
    bad2_pct[2-3m]: {max: 58.504603498935985, mean: 56.32, std: 0.7266, worst: 57.34, n: 5}
    bad2_pct[3-4.5m]: {max: 63.44424013293829, mean: 62.07, std: 0.4574, worst: 62.82, n: 5}
    bad3_pct: {max: 16.788176039587704, mean: 16.62, std: 0.05594, worst: 16.68, n: 5}
    confidence_auc: {min: 0.527252002152708, mean: 0.5805, std: 0.01776, worst: 0.5527, n: 5}
    d1_pct: {max: 16.788176039587704, mean: 16.62, std: 0.05594, worst: 16.68, n: 5}
    density_pct: {min: 83.47482156661813, mean: 83.47, std: 0.0, worst: 83.47, n: 5}
    density_pct[0.3-1m]: {min: 80.0, mean: 80.0, std: 0.0, worst: 80.0, n: 5}
    density_pct[1-2m]: {min: 92.3460884496894, mean: 92.35, std: 0.0, worst: 92.35, n: 5}
    density_pct[2-3m]: {min: 44.58071278825996, mean: 44.58, std: 0.0, worst: 44.58, n: 5}
    density_pct[3-4.5m]: {min: 38.366764330253176, mean: 38.37, std: 0.0, worst: 38.37, n: 5}
    depth_abs_bias_pct: {max: 1.0845261252245542, mean: 0.6275, std: 0.1523, worst: 0.7945, n: 5}
    depth_abs_bias_pct[0.3-1m]: {max: 0.04547698257184531, mean: 0.03017, std: 0.005103, worst: 0.03497,
      n: 5}
    depth_abs_bias_pct[1-2m]: {max: 1.1124124877405657, mean: 0.6509, std: 0.1538, worst: 0.8194, n: 5}
    depth_abs_bias_pct[2-3m]: {max: 13.296500233999883, mean: 5.872, std: 2.475, worst: 8.735, n: 5}
    depth_abs_bias_pct[3-4.5m]: {max: 1.8171424970039214, mean: 0.687, std: 0.3767, worst: 1.293, n: 5}
    depth_absrel: {max: 0.011325795801015049, mean: 0.008975, std: 0.0007836, worst: 0.009881, n: 5}
    depth_absrel[0.3-1m]: {max: 0.009219789551923504, mean: 0.007766, std: 0.0004845, worst: 0.008393,
      n: 5}
    depth_absrel[1-2m]: {max: 0.010648053476083923, mean: 0.007182, std: 0.001155, worst: 0.008563, n: 5}
    depth_absrel[2-3m]: {max: 0.10308832347110883, mean: 0.06281, std: 0.01343, worst: 0.08218, n: 5}
    depth_absrel[3-4.5m]: {max: 0.06784655117871208, mean: 0.04238, std: 0.008488, worst: 0.05589, n: 5}
    depth_delta1.25_pct: {min: 83.26571638016799, mean: 83.37, std: 0.03313, worst: 83.33, n: 5}
    depth_rmse_m: {max: 0.08748058795939706, mean: 0.06988, std: 0.005866, worst: 0.07604, n: 5}
    epe_px: {max: 0.26391604220462084, mean: 0.2196, std: 0.01476, worst: 0.2371, n: 5}
    epe_px[0.3-1m]: {max: 0.4666086081314575, mean: 0.391, std: 0.02519, worst: 0.4229, n: 5}
    epe_px[1-2m]: {max: 0.23626860910579955, mean: 0.1592, std: 0.0257, worst: 0.1899, n: 5}
    epe_px[2-3m]: {max: 1.243604054435921, mean: 0.7801, std: 0.1545, worst: 0.9906, n: 5}
    epe_px[3-4.5m]: {max: 0.6392460323957256, mean: 0.3833, std: 0.08531, worst: 0.5218, n: 5}
    occ_iou: {min: 0.02308919687559228, mean: 0.0314, std: 0.002772, worst: 0.02655, n: 5}
    occ_precision: {min: 0.3609946284786677, mean: 0.7285, std: 0.1225, worst: 0.5161, n: 5}
    occ_recall: {min: 0.5185185185185185, mean: 0.5185, std: 0.0, worst: 0.5185, n: 5}
