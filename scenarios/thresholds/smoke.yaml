# Derived by `stereonav run smoke --seeds 5 --derive-thresholds` on 2026-12-17: per job (its key without the seed)
# and metric, a bound 3 std beyond the mean over the seeds in the worse direction (rates: the worst seen).
# See sim/harness/thresholds.py.
format: 1
suite: smoke
k: 3.0
seeds: 5
jobs:
  box-1m-v2/v0/episode-oracle:
    collision_moving_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    collision_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    collision_static_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    distance_to_goal_m: {max: 0.22826335550526622, mean: 0.2283, std: 0.0, worst: 0.2283, n: 5}
    evasions: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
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
  box-1m-v2/v0/episode-stereo:
    bad2_pct_mean: {max: 5.94108250451996, mean: 5.793, std: 0.04923, worst: 5.848, n: 5}
    collision_moving_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    collision_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    collision_static_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    density_pct_mean: {min: 94.62365059187161, mean: 94.76, std: 0.04644, worst: 94.7, n: 5}
    distance_to_goal_m: {max: 0.21332570355633354, mean: 0.2133, std: 3.103e-17, worst: 0.2133, n: 5}
    epe_px_mean: {max: 0.1992651949594247, mean: 0.1905, std: 0.002924, worst: 0.1942, n: 5}
    evasions: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    failure_calibration_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    failure_perception_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    failure_planning_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    left_world_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    min_clearance_m: {min: 0.11765632285405443, mean: 0.1177, std: 0.0, worst: 0.1177, n: 5}
    occ_iou_mean: {min: 0.4438997524707781, mean: 0.4477, std: 0.001261, worst: 0.4462, n: 5}
    occ_precision_final: {min: 0.9795255903020792, mean: 0.9857, std: 0.002064, worst: 0.983, n: 5}
    occ_precision_mean: {min: 0.9856537647926268, mean: 0.9918, std: 0.002056, worst: 0.9893, n: 5}
    occ_recall_final: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 5}
    occ_recall_mean: {min: 0.9609231897601255, mean: 0.9665, std: 0.001866, worst: 0.9633, n: 5}
    path_length_m: {max: 2.476740787191885, mean: 2.477, std: 0.0, worst: 2.477, n: 5}
    provisional_steps: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    recoveries: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    reward_total: {min: 11.236674296443665, mean: 11.24, std: 0.0, worst: 11.24, n: 5}
    safety_stops: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    spl: {min: 0.9065944209437775, mean: 0.9066, std: 0.0, worst: 0.9066, n: 5}
    spl_vs_oracle: {min: 1.012902256052052, mean: 1.013, std: 0.0, worst: 1.013, n: 5}
    stopped_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    success_rate: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 5}
    time_to_goal_s: {max: 7.299999999999639, mean: 7.3, std: 0.0, worst: 7.3, n: 5}
    timeout_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
  box-1m-v2/v0/stereo:
    bad0.5_pct: {max: 7.574534472368098, mean: 7.273, std: 0.1005, worst: 7.431, n: 5}
    bad1_pct: {max: 6.857975998095263, mean: 6.56, std: 0.09926, worst: 6.726, n: 5}
    bad2_pct: {max: 6.703180069559314, mean: 6.392, std: 0.1038, worst: 6.566, n: 5}
    bad2_pct[0.3-1m]: {max: 2.9055728359487367, mean: 2.829, std: 0.02546, worst: 2.87, n: 5}
    bad2_pct[1-2m]: {max: 14.115888182751231, mean: 13.51, std: 0.2017, worst: 13.75, n: 5}
    bad2_pct[2-3m]: {max: 17.931998145309194, mean: 16.42, std: 0.5047, worst: 17.06, n: 5}
    bad2_pct[3-4.5m]: {max: 38.042894036242934, mean: 33.75, std: 1.431, worst: 35.93, n: 5}
    bad3_pct: {max: 6.668976065050685, mean: 6.359, std: 0.1034, worst: 6.533, n: 5}
    d1_pct: {max: 6.668976065050685, mean: 6.359, std: 0.1034, worst: 6.533, n: 5}
    density_pct: {min: 94.33653945403051, mean: 94.6, std: 0.08771, worst: 94.48, n: 5}
    density_pct[0.3-1m]: {min: 97.26684872051449, mean: 97.36, std: 0.0304, worst: 97.3, n: 5}
    density_pct[1-2m]: {min: 89.05499203244784, mean: 89.49, std: 0.1454, worst: 89.35, n: 5}
    density_pct[2-3m]: {min: 86.50661040045833, mean: 88.17, std: 0.5533, worst: 87.46, n: 5}
    density_pct[3-4.5m]: {min: 69.44734837018107, mean: 73.86, std: 1.471, worst: 72.62, n: 5}
    depth_abs_bias_pct: {max: 0.02045057219077876, mean: 0.01717, std: 0.001095, worst: 0.01812, n: 5}
    depth_abs_bias_pct[0.3-1m]: {max: 0.01836950988146355, mean: 0.01608, std: 0.0007648, worst: 0.0169,
      n: 5}
    depth_abs_bias_pct[1-2m]: {max: 0.028005238912203377, mean: 0.009612, std: 0.006131, worst: 0.01507,
      n: 5}
    depth_abs_bias_pct[2-3m]: {max: 0.2655051400238681, mean: 0.1011, std: 0.05479, worst: 0.1816, n: 5}
    depth_abs_bias_pct[3-4.5m]: {max: 0.2602106248045668, mean: 0.08468, std: 0.05851, worst: 0.139, n: 5}
    depth_absrel: {max: 0.07085241793289032, mean: 0.03831, std: 0.01085, worst: 0.04591, n: 5}
    depth_absrel[0.3-1m]: {max: 0.05591586694275133, mean: 0.02068, std: 0.01174, worst: 0.03257, n: 5}
    depth_absrel[1-2m]: {max: 0.19663679865025438, mean: 0.1063, std: 0.0301, worst: 0.1418, n: 5}
    depth_absrel[2-3m]: {max: 0.2404088370855748, mean: 0.0858, std: 0.05154, worst: 0.1719, n: 5}
    depth_absrel[3-4.5m]: {max: 0.8170890940213206, mean: 0.3479, std: 0.1564, worst: 0.5996, n: 5}
    depth_delta1.25_pct: {min: 93.35470347374836, mean: 93.66, std: 0.1003, worst: 93.48, n: 5}
    depth_rmse_m: {max: 14.208280175135883, mean: 5.585, std: 2.874, worst: 10.67, n: 5}
    epe_px: {max: 0.3225843214140861, mean: 0.274, std: 0.01619, worst: 0.2997, n: 5}
    epe_px[0.3-1m]: {max: 0.13508406005285223, mean: 0.1184, std: 0.005564, worst: 0.1256, n: 5}
    epe_px[1-2m]: {max: 0.7391335281046965, mean: 0.6217, std: 0.03914, worst: 0.6774, n: 5}
    epe_px[2-3m]: {max: 1.2877373471191098, mean: 0.973, std: 0.1049, worst: 1.135, n: 5}
    epe_px[3-4.5m]: {max: 2.147851978862625, mean: 1.361, std: 0.2622, worst: 1.767, n: 5}
    occ_iou: {min: 0.30700936199185747, mean: 0.3662, std: 0.01973, worst: 0.3333, n: 5}
    occ_precision: {min: 0.8607848045907391, mean: 0.9036, std: 0.01427, worst: 0.8929, n: 5}
    occ_recall: {min: 0.9486119737833376, mean: 0.9933, std: 0.01491, worst: 0.9667, n: 5}
  box-1m-v2/v1/stereo:
    bad0.5_pct: {max: 8.219643534406497, mean: 7.354, std: 0.2886, worst: 7.675, n: 5}
    bad1_pct: {max: 7.37015373687701, mean: 6.727, std: 0.2144, worst: 6.98, n: 5}
    bad2_pct: {max: 7.237958955710165, mean: 6.581, std: 0.2191, worst: 6.847, n: 5}
    bad2_pct[0.3-1m]: {max: 4.978117691313532, mean: 3.876, std: 0.3672, worst: 4.228, n: 5}
    bad2_pct[1-2m]: {max: 7.1553079798526875, mean: 4.606, std: 0.8497, worst: 5.966, n: 5}
    bad2_pct[2-3m]: {max: 21.256854418556667, mean: 17.48, std: 1.259, worst: 19.02, n: 5}
    bad2_pct[3-4.5m]: {max: 42.5432641823279, mean: 35.06, std: 2.496, worst: 36.44, n: 5}
    bad3_pct: {max: 7.209829168589012, mean: 6.557, std: 0.2176, worst: 6.821, n: 5}
    d1_pct: {max: 7.209829168589012, mean: 6.557, std: 0.2176, worst: 6.821, n: 5}
    density_pct: {min: 93.81632426793072, mean: 94.48, std: 0.2222, worst: 94.2, n: 5}
    density_pct[0.3-1m]: {min: 95.36690954612472, mean: 96.4, std: 0.3442, worst: 96.09, n: 5}
    density_pct[1-2m]: {min: 94.45074159820757, mean: 96.43, std: 0.6601, worst: 95.34, n: 5}
    density_pct[2-3m]: {min: 83.79805185512126, mean: 87.29, std: 1.164, worst: 85.97, n: 5}
    density_pct[3-4.5m]: {min: 67.70602944232482, mean: 73.32, std: 1.871, worst: 71.64, n: 5}
    depth_abs_bias_pct: {max: 0.023081585443072275, mean: 0.006634, std: 0.005482, worst: 0.01474, n: 5}
    depth_abs_bias_pct[0.3-1m]: {max: 0.024615458116193405, mean: 0.005636, std: 0.006327, worst: 0.01569,
      n: 5}
    depth_abs_bias_pct[1-2m]: {max: 0.0192376401810652, mean: 0.006555, std: 0.004228, worst: 0.01172,
      n: 5}
    depth_abs_bias_pct[2-3m]: {max: 0.22893494707670753, mean: 0.06789, std: 0.05368, worst: 0.1451, n: 5}
    depth_abs_bias_pct[3-4.5m]: {max: 0.30667695822162855, mean: 0.1482, std: 0.05284, worst: 0.23, n: 5}
    depth_absrel: {max: 0.3887358162491172, mean: 0.104, std: 0.09492, worst: 0.2653, n: 5}
    depth_absrel[0.3-1m]: {max: 0.5873355303529473, mean: 0.1232, std: 0.1547, worst: 0.3862, n: 5}
    depth_absrel[1-2m]: {max: 0.2401158209946559, mean: 0.05367, std: 0.06215, worst: 0.1621, n: 5}
    depth_absrel[2-3m]: {max: 0.33894494951142595, mean: 0.1115, std: 0.07582, worst: 0.2276, n: 5}
    depth_absrel[3-4.5m]: {max: 2.2025671044425508, mean: 0.6642, std: 0.5128, worst: 1.463, n: 5}
    depth_delta1.25_pct: {min: 92.80782104584182, mean: 93.47, std: 0.2191, worst: 93.2, n: 5}
    depth_rmse_m: {max: 151.5704226280725, mean: 29.76, std: 40.6, worst: 101.4, n: 5}
    epe_px: {max: 0.34205645120904693, mean: 0.2905, std: 0.01718, worst: 0.3114, n: 5}
    epe_px[0.3-1m]: {max: 0.19823599201584327, mean: 0.1648, std: 0.01114, worst: 0.1773, n: 5}
    epe_px[1-2m]: {max: 0.3241973401451198, mean: 0.2154, std: 0.03628, worst: 0.2644, n: 5}
    epe_px[2-3m]: {max: 1.3785497489382044, mean: 1.044, std: 0.1114, worst: 1.191, n: 5}
    epe_px[3-4.5m]: {max: 1.8374057086084594, mean: 1.446, std: 0.1304, worst: 1.645, n: 5}
    occ_iou: {min: 0.3508115441116434, mean: 0.4433, std: 0.03084, worst: 0.4091, n: 5}
    occ_precision: {min: 0.8861102539994399, mean: 0.9791, std: 0.03098, worst: 0.931, n: 5}
    occ_recall: {min: 0.8999903331323363, mean: 0.9816, std: 0.02721, worst: 0.9394, n: 5}
  box-2m-v2/v0/episode-calibrated:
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
    distance_to_goal_m: {max: 0.23967494580446017, mean: 0.2334, std: 0.002084, worst: 0.2365, n: 5}
    evasions: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    failure_calibration_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    failure_perception_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    failure_planning_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    left_world_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    min_clearance_m: {min: 0.09438229233398972, mean: 0.1156, std: 0.007073, worst: 0.1108, n: 5}
    occ_iou_mean: {min: 0.45079231175448387, mean: 0.4706, std: 0.006607, worst: 0.4601, n: 5}
    occ_precision_final: {min: 0.9613887667183126, mean: 0.9881, std: 0.008915, worst: 0.9748, n: 5}
    occ_precision_mean: {min: 0.9691736299766348, mean: 0.9826, std: 0.004479, worst: 0.9752, n: 5}
    occ_recall_final: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 5}
    occ_recall_mean: {min: 0.9735437860338937, mean: 0.9832, std: 0.003233, worst: 0.9812, n: 5}
    path_length_m: {max: 3.475135036807646, mean: 3.342, std: 0.04431, worst: 3.421, n: 5}
    provisional_steps: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    recoveries: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    reward_total: {min: 12.079645591372552, mean: 12.14, std: 0.01964, worst: 12.1, n: 5}
    safety_stops: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    spl: {min: 0.9160787259193557, mean: 0.9533, std: 0.01242, worst: 0.9311, n: 5}
    spl_vs_oracle: {min: 0.9641667760244031, mean: 1.003, std: 0.01307, worst: 0.98, n: 5}
    stopped_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
    success_rate: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 5}
    time_to_goal_s: {max: 8.616656314599446, mean: 8.08, std: 0.1789, worst: 8.4, n: 5}
    timeout_rate: {max: 0.0, mean: 0.0, std: 0.0, worst: 0.0, n: 5}
  box-2m-v2/v0/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 5}
    astar_length_m: {max: 3.5642135623730944, mean: 3.564, std: 0.0, worst: 3.564, n: 5}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 5}
    smoothed_length_m: {max: 3.4048562501747566, mean: 3.405, std: 4.965e-16, worst: 3.405, n: 5}
  box-2m-v2/v0/stereo:
    bad0.5_pct: {max: 7.698087393796391, mean: 7.175, std: 0.1743, worst: 7.444, n: 5}
    bad1_pct: {max: 6.913978329183174, mean: 6.493, std: 0.1404, worst: 6.714, n: 5}
    bad2_pct: {max: 6.75397951234332, mean: 6.322, std: 0.1441, worst: 6.543, n: 5}
    bad2_pct[0.3-1m]: {max: 7.924954386480419, mean: 7.691, std: 0.07813, worst: 7.819, n: 5}
    bad2_pct[1-2m]: {max: 3.6609812325858346, mean: 3.527, std: 0.04474, worst: 3.576, n: 5}
    bad2_pct[2-3m]: {max: 3.5451704181625683, mean: 3.051, std: 0.1647, worst: 3.28, n: 5}
    bad2_pct[3-4.5m]: {max: 31.849137509247324, mean: 29.06, std: 0.93, worst: 30.6, n: 5}
    bad3_pct: {max: 6.717876297563097, mean: 6.281, std: 0.1458, worst: 6.507, n: 5}
    d1_pct: {max: 6.717876297563097, mean: 6.281, std: 0.1458, worst: 6.507, n: 5}
    density_pct: {min: 94.37057786112679, mean: 94.63, std: 0.08485, worst: 94.48, n: 5}
    density_pct[0.3-1m]: {min: 92.53977159563745, mean: 92.82, std: 0.09235, worst: 92.65, n: 5}
    density_pct[1-2m]: {min: 96.86529506000043, mean: 97.0, std: 0.04429, worst: 96.95, n: 5}
    density_pct[2-3m]: {min: 97.52172509610065, mean: 98.01, std: 0.1614, worst: 97.77, n: 5}
    density_pct[3-4.5m]: {min: 75.25145607128809, mean: 76.59, std: 0.4447, worst: 76.02, n: 5}
    depth_abs_bias_pct: {max: 0.030372449012383694, mean: 0.01795, std: 0.00414, worst: 0.02338, n: 5}
    depth_abs_bias_pct[0.3-1m]: {max: 0.009918661104039227, mean: 0.004905, std: 0.001671, worst: 0.006561,
      n: 5}
    depth_abs_bias_pct[1-2m]: {max: 0.05035610604908333, mean: 0.02995, std: 0.006802, worst: 0.03713,
      n: 5}
    depth_abs_bias_pct[2-3m]: {max: 0.11822202262941085, mean: 0.09018, std: 0.009348, worst: 0.1057,
      n: 5}
    depth_abs_bias_pct[3-4.5m]: {max: 0.12261251414061773, mean: 0.03997, std: 0.02755, worst: 0.08255,
      n: 5}
    depth_absrel: {max: 0.08179021329764932, mean: 0.04391, std: 0.01263, worst: 0.05224, n: 5}
    depth_absrel[0.3-1m]: {max: 0.15779515660683419, mean: 0.05725, std: 0.03352, worst: 0.09115, n: 5}
    depth_absrel[1-2m]: {max: 0.06534472854852619, mean: 0.03499, std: 0.01012, worst: 0.04701, n: 5}
    depth_absrel[2-3m]: {max: 0.061478945377487174, mean: 0.02169, std: 0.01326, worst: 0.0439, n: 5}
    depth_absrel[3-4.5m]: {max: 0.5822217608244812, mean: 0.246, std: 0.1121, worst: 0.4289, n: 5}
    depth_delta1.25_pct: {min: 93.27401933058562, mean: 93.71, std: 0.1444, worst: 93.48, n: 5}
    depth_rmse_m: {max: 15.297586751549193, mean: 6.004, std: 3.098, worst: 11.48, n: 5}
    epe_px: {max: 0.2623530349812294, mean: 0.228, std: 0.01145, worst: 0.2379, n: 5}
    epe_px[0.3-1m]: {max: 0.32451134561064127, mean: 0.2779, std: 0.01554, worst: 0.2976, n: 5}
    epe_px[1-2m]: {max: 0.2187412626551617, mean: 0.1775, std: 0.01375, worst: 0.1976, n: 5}
    epe_px[2-3m]: {max: 0.2354612110652321, mean: 0.1771, std: 0.01946, worst: 0.1994, n: 5}
    epe_px[3-4.5m]: {max: 0.9978072500551329, mean: 0.6726, std: 0.1084, worst: 0.8247, n: 5}
    occ_iou: {min: 0.31067138007334866, mean: 0.3666, std: 0.01865, worst: 0.3404, n: 5}
    occ_precision: {min: 0.8574687645008321, mean: 0.8865, std: 0.009673, worst: 0.8788, n: 5}
    occ_recall: {min: 0.9486119737833376, mean: 0.9933, std: 0.01491, worst: 0.9667, n: 5}
  box-2m-v2/v0/stereo@baseline_error=0:
    bad0.5_pct: {max: 7.6025223783402085, mean: 7.131, std: 0.1572, worst: 7.385, n: 5}
    bad1_pct: {max: 6.765974035270383, mean: 6.4, std: 0.1219, worst: 6.581, n: 5}
    bad2_pct: {max: 6.6230583774810485, mean: 6.217, std: 0.1355, worst: 6.407, n: 5}
    bad2_pct[0.3-1m]: {max: 7.859943683247042, mean: 7.681, std: 0.05975, worst: 7.778, n: 5}
    bad2_pct[1-2m]: {max: 4.811183707234452, mean: 4.633, std: 0.05923, worst: 4.705, n: 5}
    bad2_pct[2-3m]: {max: 2.0065395079747694, mean: 1.804, std: 0.06767, worst: 1.922, n: 5}
    bad2_pct[3-4.5m]: {max: 29.009491883310766, mean: 27.38, std: 0.5445, worst: 28.17, n: 5}
    bad3_pct: {max: 6.58656023643398, mean: 6.175, std: 0.1371, worst: 6.37, n: 5}
    d1_pct: {max: 6.58656023643398, mean: 6.175, std: 0.1371, worst: 6.37, n: 5}
    density_pct: {min: 94.42267073507254, mean: 94.73, std: 0.102, worst: 94.56, n: 5}
    density_pct[0.3-1m]: {min: 92.41263845727379, mean: 92.81, std: 0.1333, worst: 92.58, n: 5}
    density_pct[1-2m]: {min: 95.78602183863428, mean: 96.1, std: 0.1035, worst: 95.97, n: 5}
    density_pct[2-3m]: {min: 98.62923610838467, mean: 98.82, std: 0.0622, worst: 98.74, n: 5}
    density_pct[3-4.5m]: {min: 75.75577634305239, mean: 78.3, std: 0.8484, worst: 76.98, n: 5}
    depth_abs_bias_pct: {max: 0.03056484055039416, mean: 0.01727, std: 0.004433, worst: 0.02377, n: 5}
    depth_abs_bias_pct[0.3-1m]: {max: 0.01512859943718911, mean: 0.005746, std: 0.003127, worst: 0.009861,
      n: 5}
    depth_abs_bias_pct[1-2m]: {max: 0.0161988926375555, mean: 0.004505, std: 0.003898, worst: 0.009633,
      n: 5}
    depth_abs_bias_pct[2-3m]: {max: 0.13601497324671996, mean: 0.1021, std: 0.01129, worst: 0.1211, n: 5}
    depth_abs_bias_pct[3-4.5m]: {max: 0.11127481408312605, mean: 0.03401, std: 0.02575, worst: 0.07593,
      n: 5}
    depth_absrel: {max: 0.09843818362588877, mean: 0.04452, std: 0.01797, worst: 0.06737, n: 5}
    depth_absrel[0.3-1m]: {max: 0.21379127999592495, mean: 0.05534, std: 0.05282, worst: 0.1186, n: 5}
    depth_absrel[1-2m]: {max: 0.14537072186313893, mean: 0.04665, std: 0.03291, worst: 0.08314, n: 5}
    depth_absrel[2-3m]: {max: 0.0370277195918079, mean: 0.01225, std: 0.008258, worst: 0.02558, n: 5}
    depth_absrel[3-4.5m]: {max: 0.9970601321160695, mean: 0.2763, std: 0.2403, worst: 0.6927, n: 5}
    depth_delta1.25_pct: {min: 93.3867806812034, mean: 93.81, std: 0.1419, worst: 93.61, n: 5}
    depth_rmse_m: {max: 20.763569989174755, mean: 5.829, std: 4.978, worst: 14.4, n: 5}
    epe_px: {max: 0.2607355880010779, mean: 0.2256, std: 0.01172, worst: 0.2414, n: 5}
    epe_px[0.3-1m]: {max: 0.3490855058453214, mean: 0.2695, std: 0.02653, worst: 0.2999, n: 5}
    epe_px[1-2m]: {max: 0.3211059514319764, mean: 0.2282, std: 0.03098, worst: 0.2786, n: 5}
    epe_px[2-3m]: {max: 0.1473807257828019, mean: 0.1274, std: 0.006652, worst: 0.1369, n: 5}
    epe_px[3-4.5m]: {max: 0.9651738321167702, mean: 0.6549, std: 0.1034, worst: 0.7915, n: 5}
    occ_iou: {min: 0.32982508693410595, mean: 0.3519, std: 0.007352, worst: 0.3415, n: 5}
    occ_precision: {min: 0.8777299707636499, mean: 0.9416, std: 0.02129, worst: 0.9167, n: 5}
    occ_recall: {min: 0.8, mean: 0.8, std: 0.0, worst: 0.8, n: 5}
  box-2m-v2/v0/stereo@baseline_error=0.02:
    bad0.5_pct: {max: 7.6025223783402085, mean: 7.131, std: 0.1572, worst: 7.385, n: 5}
    bad1_pct: {max: 6.765974035270383, mean: 6.4, std: 0.1219, worst: 6.581, n: 5}
    bad2_pct: {max: 6.6230583774810485, mean: 6.217, std: 0.1355, worst: 6.407, n: 5}
    bad2_pct[0.3-1m]: {max: 7.859943683247042, mean: 7.681, std: 0.05975, worst: 7.778, n: 5}
    bad2_pct[1-2m]: {max: 4.811183707234452, mean: 4.633, std: 0.05923, worst: 4.705, n: 5}
    bad2_pct[2-3m]: {max: 2.0065395079747694, mean: 1.804, std: 0.06767, worst: 1.922, n: 5}
    bad2_pct[3-4.5m]: {max: 29.009491883310766, mean: 27.38, std: 0.5445, worst: 28.17, n: 5}
    bad3_pct: {max: 6.58656023643398, mean: 6.175, std: 0.1371, worst: 6.37, n: 5}
    d1_pct: {max: 6.58656023643398, mean: 6.175, std: 0.1371, worst: 6.37, n: 5}
    density_pct: {min: 94.42267073507254, mean: 94.73, std: 0.102, worst: 94.56, n: 5}
    density_pct[0.3-1m]: {min: 92.41263845727379, mean: 92.81, std: 0.1333, worst: 92.58, n: 5}
    density_pct[1-2m]: {min: 95.78602183863428, mean: 96.1, std: 0.1035, worst: 95.97, n: 5}
    density_pct[2-3m]: {min: 98.62923610838467, mean: 98.82, std: 0.0622, worst: 98.74, n: 5}
    density_pct[3-4.5m]: {min: 75.75577634305239, mean: 78.3, std: 0.8484, worst: 76.98, n: 5}
    depth_abs_bias_pct: {max: 2.0311728103729463, mean: 2.018, std: 0.004521, worst: 2.024, n: 5}
    depth_abs_bias_pct[0.3-1m]: {max: 2.0154256169580886, mean: 2.006, std: 0.003188, worst: 2.01, n: 5}
    depth_abs_bias_pct[1-2m]: {max: 2.0116090503445547, mean: 1.996, std: 0.005078, worst: 2.002, n: 5}
    depth_abs_bias_pct[2-3m]: {max: 2.138735167644208, mean: 2.104, std: 0.01152, worst: 2.124, n: 5}
    depth_abs_bias_pct[3-4.5m]: {max: 2.136453837286884, mean: 1.996, std: 0.04667, worst: 2.041, n: 5}
    depth_absrel: {max: 0.11587507290999469, mean: 0.06103, std: 0.01828, worst: 0.08433, n: 5}
    depth_absrel[0.3-1m]: {max: 0.23729260066249047, mean: 0.0756, std: 0.0539, worst: 0.1402, n: 5}
    depth_absrel[1-2m]: {max: 0.16619184078330101, mean: 0.0655, std: 0.03356, worst: 0.1026, n: 5}
    depth_absrel[2-3m]: {max: 0.05408694643043016, mean: 0.02928, std: 0.008268, worst: 0.04275, n: 5}
    depth_absrel[3-4.5m]: {max: 1.0247373604353687, mean: 0.2907, std: 0.2447, worst: 0.7148, n: 5}
    depth_delta1.25_pct: {min: 93.38504336093472, mean: 93.81, std: 0.143, worst: 93.61, n: 5}
    depth_rmse_m: {max: 21.17941964264242, mean: 5.947, std: 5.077, worst: 14.68, n: 5}
    epe_px: {max: 0.2607355880010779, mean: 0.2256, std: 0.01172, worst: 0.2414, n: 5}
    epe_px[0.3-1m]: {max: 0.3490855058453214, mean: 0.2695, std: 0.02653, worst: 0.2999, n: 5}
    epe_px[1-2m]: {max: 0.3211059514319764, mean: 0.2282, std: 0.03098, worst: 0.2786, n: 5}
    epe_px[2-3m]: {max: 0.1473807257828019, mean: 0.1274, std: 0.006652, worst: 0.1369, n: 5}
    epe_px[3-4.5m]: {max: 0.9651738321167702, mean: 0.6549, std: 0.1034, worst: 0.7915, n: 5}
    occ_iou: {min: 0.3095953042852149, mean: 0.3654, std: 0.0186, worst: 0.3333, n: 5}
    occ_precision: {min: 0.8598508375909205, mean: 0.9818, std: 0.04066, worst: 0.9091, n: 5}
    occ_recall: {min: 0.8, mean: 0.8, std: 0.0, worst: 0.8, n: 5}
  box-2m-v2/v0/stereo@baseline_error=0.05:
    bad0.5_pct: {max: 7.6025223783402085, mean: 7.131, std: 0.1572, worst: 7.385, n: 5}
    bad1_pct: {max: 6.765974035270383, mean: 6.4, std: 0.1219, worst: 6.581, n: 5}
    bad2_pct: {max: 6.6230583774810485, mean: 6.217, std: 0.1355, worst: 6.407, n: 5}
    bad2_pct[0.3-1m]: {max: 7.859943683247042, mean: 7.681, std: 0.05975, worst: 7.778, n: 5}
    bad2_pct[1-2m]: {max: 4.811183707234452, mean: 4.633, std: 0.05923, worst: 4.705, n: 5}
    bad2_pct[2-3m]: {max: 2.0065395079747694, mean: 1.804, std: 0.06767, worst: 1.922, n: 5}
    bad2_pct[3-4.5m]: {max: 29.009491883310766, mean: 27.38, std: 0.5445, worst: 28.17, n: 5}
    bad3_pct: {max: 6.58656023643398, mean: 6.175, std: 0.1371, worst: 6.37, n: 5}
    d1_pct: {max: 6.58656023643398, mean: 6.175, std: 0.1371, worst: 6.37, n: 5}
    density_pct: {min: 94.42267073507254, mean: 94.73, std: 0.102, worst: 94.56, n: 5}
    density_pct[0.3-1m]: {min: 92.41263845727379, mean: 92.81, std: 0.1333, worst: 92.58, n: 5}
    density_pct[1-2m]: {min: 95.78602183863428, mean: 96.1, std: 0.1035, worst: 95.97, n: 5}
    density_pct[2-3m]: {min: 98.62923610838467, mean: 98.82, std: 0.0622, worst: 98.74, n: 5}
    density_pct[3-4.5m]: {min: 75.75577634305239, mean: 78.3, std: 0.8484, worst: 76.98, n: 5}
    depth_abs_bias_pct: {max: 5.032091497638708, mean: 5.018, std: 0.004654, worst: 5.025, n: 5}
    depth_abs_bias_pct[0.3-1m]: {max: 5.015885174567804, mean: 5.006, std: 0.003284, worst: 5.01, n: 5}
    depth_abs_bias_pct[1-2m]: {max: 5.011946923269558, mean: 4.996, std: 0.005226, worst: 5.002, n: 5}
    depth_abs_bias_pct[2-3m]: {max: 5.142816363270239, mean: 5.107, std: 0.01185, worst: 5.127, n: 5}
    depth_abs_bias_pct[3-4.5m]: {max: 5.140469987172692, mean: 4.996, std: 0.04805, worst: 5.043, n: 5}
    depth_absrel: {max: 0.14734018145339, mean: 0.09083, std: 0.01884, worst: 0.1148, n: 5}
    depth_absrel[0.3-1m]: {max: 0.27368250446816056, mean: 0.1072, std: 0.05548, worst: 0.1737, n: 5}
    depth_absrel[1-2m]: {max: 0.20049078150874142, mean: 0.09683, std: 0.03455, worst: 0.1351, n: 5}
    depth_absrel[2-3m]: {max: 0.08455299294760463, mean: 0.05908, std: 0.008491, worst: 0.07289, n: 5}
    depth_absrel[3-4.5m]: {max: 1.080483885580108, mean: 0.325, std: 0.2518, worst: 0.7616, n: 5}
    depth_delta1.25_pct: {min: 93.38506244621435, mean: 93.81, std: 0.1429, worst: 93.61, n: 5}
    depth_rmse_m: {max: 21.802104960196726, mean: 6.125, std: 5.226, worst: 15.12, n: 5}
    epe_px: {max: 0.2607355880010779, mean: 0.2256, std: 0.01172, worst: 0.2414, n: 5}
    epe_px[0.3-1m]: {max: 0.3490855058453214, mean: 0.2695, std: 0.02653, worst: 0.2999, n: 5}
    epe_px[1-2m]: {max: 0.3211059514319764, mean: 0.2282, std: 0.03098, worst: 0.2786, n: 5}
    epe_px[2-3m]: {max: 0.1473807257828019, mean: 0.1274, std: 0.006652, worst: 0.1369, n: 5}
    epe_px[3-4.5m]: {max: 0.9651738321167702, mean: 0.6549, std: 0.1034, worst: 0.7915, n: 5}
    occ_iou: {min: 0.048038063350546736, mean: 0.05565, std: 0.002538, worst: 0.05128, n: 5}
    occ_precision: {min: 0.5134735477434752, mean: 0.8166, std: 0.101, worst: 0.6364, n: 5}
    occ_recall: {min: 0.4666666666666667, mean: 0.4667, std: 0.0, worst: 0.4667, n: 5}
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
  corridor-gap-v2/v0/planning:
    agrees: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 5}
    astar_length_m: {max: 5.45, mean: 5.45, std: 0.0, worst: 5.45, n: 5}
    collision_free: {min: 1.0, mean: 1.0, std: 0.0, worst: 1.0, n: 5}
    smoothed_length_m: {max: 5.45, mean: 5.45, std: 0.0, worst: 5.45, n: 5}
  textureless-wall-v2/v0/stereo:
    bad0.5_pct: {max: 56.015329806841244, mean: 55.74, std: 0.09327, worst: 55.89, n: 5}
    bad1_pct: {max: 55.472301905644656, mean: 55.27, std: 0.06802, worst: 55.37, n: 5}
    bad2_pct: {max: 55.32772265743347, mean: 55.12, std: 0.06912, worst: 55.22, n: 5}
    bad2_pct[0.3-1m]: {max: 7.880673023499909, mean: 7.673, std: 0.06906, worst: 7.783, n: 5}
    bad2_pct[1-2m]: {max: 80.12318512713388, mean: 80.03, std: 0.02967, worst: 80.07, n: 5}
    bad2_pct[2-3m]: {max: 21.11864374181776, mean: 19.43, std: 0.5623, worst: 20.29, n: 5}
    bad2_pct[3-4.5m]: {max: 42.23112531670276, mean: 36.7, std: 1.843, worst: 39.11, n: 5}
    bad3_pct: {max: 55.293876683708056, mean: 55.08, std: 0.07196, worst: 55.18, n: 5}
    d1_pct: {max: 55.293876683708056, mean: 55.08, std: 0.07196, worst: 55.18, n: 5}
    density_pct: {min: 45.460526860964656, mean: 45.66, std: 0.06786, worst: 45.57, n: 5}
    density_pct[0.3-1m]: {min: 92.58697930717926, mean: 92.83, std: 0.08246, worst: 92.69, n: 5}
    density_pct[1-2m]: {min: 20.120824511556375, mean: 20.2, std: 0.02779, worst: 20.18, n: 5}
    density_pct[2-3m]: {min: 86.01441917039548, mean: 88.07, std: 0.6842, worst: 87.43, n: 5}
    density_pct[3-4.5m]: {min: 66.66521781152468, mean: 72.16, std: 1.83, worst: 69.97, n: 5}
    depth_abs_bias_pct: {max: 0.013985806606201263, mean: 0.007441, std: 0.002181, worst: 0.01027, n: 5}
    depth_abs_bias_pct[0.3-1m]: {max: 0.009948354308440316, mean: 0.004918, std: 0.001677, worst: 0.006562,
      n: 5}
    depth_abs_bias_pct[1-2m]: {max: 0.04739018278152505, mean: 0.02339, std: 0.007999, worst: 0.03484,
      n: 5}
    depth_abs_bias_pct[2-3m]: {max: 0.28155374114402076, mean: 0.1227, std: 0.05294, worst: 0.2012, n: 5}
    depth_abs_bias_pct[3-4.5m]: {max: 0.35799526039334806, mean: 0.08716, std: 0.09028, worst: 0.1855,
      n: 5}
    depth_absrel: {max: 0.12774693274861876, mean: 0.06761, std: 0.02004, worst: 0.08076, n: 5}
    depth_absrel[0.3-1m]: {max: 0.15776875799512888, mean: 0.05724, std: 0.03351, worst: 0.09114, n: 5}
    depth_absrel[1-2m]: {max: 0.10573114661884266, mean: 0.05608, std: 0.01655, worst: 0.07484, n: 5}
    depth_absrel[2-3m]: {max: 0.3492427493486385, mean: 0.121, std: 0.07608, worst: 0.2494, n: 5}
    depth_absrel[3-4.5m]: {max: 1.0388590624209437, mean: 0.4322, std: 0.2022, worst: 0.7575, n: 5}
    depth_delta1.25_pct: {min: 44.710334853613595, mean: 44.91, std: 0.0675, worst: 44.8, n: 5}
    depth_rmse_m: {max: 19.382950704767378, mean: 7.615, std: 3.923, worst: 14.55, n: 5}
    epe_px: {max: 0.4268805898266149, mean: 0.3613, std: 0.02186, worst: 0.3832, n: 5}
    epe_px[0.3-1m]: {max: 0.32452574318462096, mean: 0.2779, std: 0.01555, worst: 0.2976, n: 5}
    epe_px[1-2m]: {max: 0.36474950825094454, mean: 0.2855, std: 0.02641, worst: 0.3273, n: 5}
    epe_px[2-3m]: {max: 1.316692359001126, mean: 1.006, std: 0.1035, worst: 1.142, n: 5}
    epe_px[3-4.5m]: {max: 1.7235323258179875, mean: 1.202, std: 0.174, worst: 1.472, n: 5}
    occ_iou: {min: 0.3087432886496216, mean: 0.36, std: 0.0171, worst: 0.3415, n: 5}
    occ_precision: {min: 0.7025596136148238, mean: 0.8457, std: 0.0477, worst: 0.7679, n: 5}
    occ_recall: {min: 0.9714510965462986, mean: 0.9963, std: 0.008282, worst: 0.9815, n: 5}
