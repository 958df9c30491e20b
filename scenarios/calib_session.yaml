extends: base.yaml
description: >-
  calibration session: a 9 x 6 (inner corners) chessboard of 25 mm squares moved through 24
  seeded poses in front of a rig with barrel distortion, principal point offsets, a slightly
  misaligned right camera and sensor noise; the calibration recovered from the renders is scored
  against the truth (stereonav calib-session calib-session-v0 --out DIR --check)
seed: 3
agv:
  # The rig at table height for the session, so that the board reaches the bottom of the view
  # without touching the floor (the calibration does not depend on the mount).
  camera: {height: 0.8}   # the left camera's optical centre, m above the floor
lens:
  left: {k1: -0.18, k2: 0.05, p1: 0.0004, p2: -0.0003, principal_offset_px: [3.0, -2.0]}
  right: {k1: -0.16, k2: 0.04, p1: -0.0002, p2: 0.0003, principal_offset_px: [-2.0, 1.5]}
  misalignment_rad: [0.004, -0.003, 0.002]
  noise: {read_sigma_dn: 1.0, electrons_at_white: 6000}
calibration_session:
  board_cols: 9
  board_rows: 6
  square: 0.025
  views: 24
  distance_m: [0.4, 1.3]
  tilt_rad: 0.75
# What a regression run (the harness's calibration check) holds the recovered calibration to,
# worst of both cameras: mean + 3 std over the 20 seeds 3..22 (tests/benchmarks/
# test_bench_calibration.py), rounded up; `calib-session --check` holds it to the looser
# targets sim.world.calib_session.TOLERANCES.
thresholds:
  focal_err_rel: 0.0035          # median 0.00091, worst 0.0028, mean + 3 std 0.0034
  principal_point_err_px: 1.3    # median 0.56, worst 0.96, mean + 3 std 1.30
  distortion_err_px: 0.5         # median 0.19, worst 0.487 (seed 9), mean + 3 std 0.486
  baseline_err_rel: 0.0008       # median 0.00022, worst 0.00057, mean + 3 std 0.00078
  epipolar_err_px: 0.018         # median 0.0080, worst 0.014, mean + 3 std 0.0178
