# box-4m-v2: box-4m-v1 with hits of 8 points, opaque cells, near memory and the map's sweep
# check (why, and what they changed: README, "Hits and opaque cells" and the held-out figures).
extends: box_4m_v1.yaml
description: >-
  a single textured box whose front face is 4 m ahead of the cameras; mapped with floor boundaries from cells of 8 points or more, near memory and the map's sweep check
agent:
  navigator:
    occupancy: {min_points: 8, opaque_points: 2, near_memory: 0.5}
    sweep_horizon: 0.5
