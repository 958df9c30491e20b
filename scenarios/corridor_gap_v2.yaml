# corridor-gap-v2: corridor-gap-v1 with hits of 8 points, opaque cells, near memory and the map's sweep
# check (why, and what they changed: README, "Hits and opaque cells" and the held-out figures).
extends: corridor_gap_v1.yaml
description: >-
  a 1.6 m wide corridor closed at x = 3 m but for a 0.5 m gap the robot must find; mapped with floor boundaries from cells of 8 points or more, near memory and the map's sweep check
agent:
  navigator:
    occupancy: {min_points: 8, opaque_points: 2, near_memory: 0.5}
    sweep_horizon: 0.5
