# Every starter scenario with randomised variants, every check; tens of minutes on 2 cores.
name: full
description: >-
  All starter scenarios: stereo accuracy over 4 frames of the robot driving (range sweep from
  0.5 to 4 m, clutter, the corridor gap, the textureless wall, low light), two randomised
  variants each, the calibration session, planning on every true map (A* against OMPL),
  episodes of the oracle and the stereo agent, and a sweep of the yaw between the cameras.
timeout_s: 900
tolerance: {rel: 0.05, abs: 1.0e-6}
# Per-job bounds from the spread over seeds (stereonav run full --seeds 3 --derive-thresholds,
# about 15 min on 2 cores), on top of the scenarios' thresholds and the checks' defaults
# (episodes: success, no collision, spl_vs_oracle):
thresholds: ../thresholds/full.yaml
# Floors where 5 % of a small number is noise (first matching pattern wins):
tolerances:
  "depth_*bias_pct*": {rel: 0.05, abs: 1.0}    # percentage points
  "*_pct*": {rel: 0.05, abs: 1.0}
  "epe_px*": {rel: 0.05, abs: 0.05}
  "occ_*": {rel: 0.05, abs: 0.05}
  confidence_auc: {rel: 0.0, abs: 0.05}
  min_clearance_m: {rel: 0.05, abs: 0.02}
  time_to_goal_s: {rel: 0.05, abs: 1.0}
checks:
  - {kind: stereo, frames: 4, drive: [0.2, 0.0]}
  - {kind: planning}
scenarios:
  - {scenario: empty-room-v2, n_variants: 2}
  - {scenario: box-0.5m-v2, n_variants: 2}
  - {scenario: box-1m-v2, n_variants: 2}
  - {scenario: box-2m-v2, n_variants: 2}
  - {scenario: box-4m-v2, n_variants: 2}
  - {scenario: cluttered-room-v2, n_variants: 2}
  - {scenario: corridor-gap-v2, n_variants: 2}
  - {scenario: textureless-wall-v2, n_variants: 2}
  - {scenario: low-light-v2, n_variants: 2}
  - scenario: calib-session-v0
    checks: [{kind: calibration}]
  # closed loop on the scenarios as written: the oracle bounds what the stereo agent can do
  - {scenario: box-1m-v2, checks: &episodes [{kind: episode, agent: oracle, name: episode-oracle},
                                            {kind: episode, agent: stereo, name: episode-stereo}]}
  - {scenario: box-2m-v2, checks: *episodes}
  - {scenario: cluttered-room-v2, checks: *episodes}
  - {scenario: corridor-gap-v2, checks: *episodes}
  - {scenario: textureless-wall-v2, checks: *episodes}
  - {scenario: low-light-v2, checks: *episodes}
sweep:
  axis: camera_yaw
  values: [0.0, 0.002, 0.005, 0.01]
  scenarios: [{scenario: box-2m-v2}, {scenario: cluttered-room-v2}]
  checks: [{kind: stereo, frames: 2, drive: [0.2, 0.0]}]
