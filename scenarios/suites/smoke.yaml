# The default suite (`make run` = `stereonav run`): every stage once, in a few minutes on 2 cores.
name: smoke
description: >-
  Stereo accuracy on rendered frames (textured boxes at 1 and 2 m, a randomised variant, the
  textureless failure case), a calibration session recovered against the true rig, planning on
  the true maps (A* against OMPL), closed-loop episodes of the oracle and the stereo agent (one
  that calibrates from a session first), and a sweep of the baseline error the stack believes.
timeout_s: 300
tolerance: {rel: 0.05, abs: 1.0e-6}
# Per-job bounds from the spread over seeds (stereonav run smoke --seeds N --derive-thresholds):
thresholds: ../thresholds/smoke.yaml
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
  - {kind: stereo, frames: 2, drive: [0.2, 0.0]}
scenarios:
  - scenario: box-1m-v2
    n_variants: 1
  - scenario: box-1m-v2
    checks:
      - {kind: episode, agent: oracle, name: episode-oracle}
      - {kind: episode, agent: stereo, name: episode-stereo}
  - scenario: box-2m-v2
    checks:
      - {kind: stereo, frames: 2, drive: [0.2, 0.0]}
      - {kind: planning}
      # calibrate, then drive: calib-session-v0's board poses on this rig, then the episode
      - {kind: episode, agent: stereo, name: episode-calibrated, calibrate_with: calib-session-v0}
  - scenario: textureless-wall-v2
  - scenario: corridor-gap-v2
    checks: [{kind: planning}]
  - scenario: calib-session-v0
    checks: [{kind: calibration}]
sweep:
  axis: baseline_error
  values: [0.0, 0.02, 0.05]
  scenarios: [{scenario: box-2m-v2}]
  checks: [{kind: stereo, frames: 1}]
