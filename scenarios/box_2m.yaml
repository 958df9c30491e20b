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
# mean + 3 std of full's and smoke's stereo checks (the agent's matcher) over seeds and variants
# (14 jobs: epe 0.23 +- 0.01, worst 0.26 px; bad2 6.4 +- 0.2, worst 6.8 %), rounded up
thresholds:
  epe_px: 0.3
  bad2_pct: 7.5
