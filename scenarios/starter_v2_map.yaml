# The map settings every starter scene's -v2 adds to its -v1 (listed second in their
# `extends`): hits of 8 points, opaque cells, near memory and the map's sweep check (why, and
# what they changed: README, "Hits and opaque cells" and the held-out figures).
agent:
  navigator:
    occupancy: {min_points: 8, opaque_points: 2, near_memory: 0.5}
    sweep_horizon: 0.5
