# textureless-wall-v2: textureless-wall-v1 with hits of 8 points, opaque cells, near memory and the map's sweep
# check (why, and what they changed: README, "Hits and opaque cells" and the held-out figures).
extends: textureless_wall_v1.yaml
description: >-
  a flat, matte, textureless panel 1.5 m ahead (the assignment's laptop screen): stereo's known failure case, where matching finds nothing to hold on to; mapped with floor boundaries from cells of 8 points or more, near memory and the map's sweep check
agent:
  navigator:
    occupancy: {min_points: 8, opaque_points: 2, near_memory: 0.5}
    sweep_horizon: 0.5
