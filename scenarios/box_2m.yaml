extends: base.yaml
description: a single textured box whose front face is 2 m ahead of the cameras
obstacles:
  - type: box
    pose: {x: 2.28, y: 0.0}
    size: [0.4, 0.6, 0.6]
    texture: {kind: noise, scale: 0.01}
goal: {x: 3.18, y: 0.0}
variants:
  obstacles.0.pose.y: [-0.2, 0.2]
  obstacles.0.pose.yaw: [-0.4, 0.4]
  lighting.ambient: [0.25, 0.45]
# mean + 3 std of full's and smoke's stereo checks over seeds and variants (14 jobs: epe
# 0.24 +- 0.03, worst 0.28 px; bad2 21.9 +- 0.5, worst 22.7 %), rounded up
thresholds:
  epe_px: 0.35
  bad2_pct: 24.0
