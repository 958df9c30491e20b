extends: base.yaml
description: a single textured box whose front face is 1 m ahead of the cameras
obstacles:
  - type: box
    pose: {x: 1.28, y: 0.0}
    size: [0.4, 0.6, 0.6]
    texture: {kind: noise, scale: 0.01}
goal: {x: 2.18, y: 0.0}
variants:
  obstacles.0.pose.y: [-0.2, 0.2]
  obstacles.0.pose.yaw: [-0.4, 0.4]
  lighting.ambient: [0.25, 0.45]
# mean + 3 std of full's and smoke's stereo checks (the agent's matcher) over seeds and variants
# (19 jobs: epe 0.28 +- 0.02, worst 0.31 px; bad2 6.5 +- 0.2, worst 6.9 %), rounded up
thresholds:
  epe_px: 0.35
  bad2_pct: 7.5
