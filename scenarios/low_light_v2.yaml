# low-light-v2: low-light-v1 with hits of 8 points, opaque cells, near memory and the map's sweep
# check (why, and what they changed: README, "Hits and opaque cells" and the held-out figures).
extends: low_light_v1.yaml
description: >-
  the box at 2 m in a dim room; analogue gain 4 brings up the image and its noise; mapped with floor boundaries from cells of 8 points or more, near memory and the map's sweep check
agent:
  navigator:
    occupancy: {min_points: 8, opaque_points: 2, near_memory: 0.5}
    sweep_horizon: 0.5
