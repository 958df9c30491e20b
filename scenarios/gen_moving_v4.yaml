# gen-moving-v3's rooms, movers, wide-angle pair and evasion, with the map's near memory.
# Why: nearer than the matcher measures (min_depth 0.3 m) an obstacle gives no depth of its own,
# and the rays to what seems to lie beyond it (mismatches in its blank or out-of-range pixels)
# cleared its cells: on gen-moving-v3:27 a pillar 0.4 m from the robot, mapped from afar, was
# forgotten while the robot turned on the spot beside it, then struck. Cells holding obstacle
# evidence within 0.5 m of the camera (the AGV's turning disc and the range below min_depth)
# are not seen free by rays; the robot's own footprint is still cleared.
# Members: gen-moving-v4:INDEX (the same rooms as v0's to v3's).
extends: gen_moving_v3.yaml
description: generated room with moving people and carts, wide-angle pair, obstacles beside the robot remembered
agent:
  navigator:
    occupancy: {near_memory: 0.5}
