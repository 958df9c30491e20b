# box-1m-v2: box-1m-v1 with a map that needs 8 obstacle points in a cell to hit it (was 2), and
# the static generated families' near memory and map sweep.
# - occupancy.min_points 8: stray mismatches put a few points in a cell (about half of the false
#   cells hold fewer than 8); a box face puts a median of 50 per cell at 4 m and over 1000 at 2 m.
# - occupancy.opaque_points 2: a cell with 2-7 points is not hit but not seen through either (a
#   box's corner at a grazing angle; cleared, cluttered-room's seed 3 drove into one).
# - occupancy.near_memory 0.5 and sweep_horizon 0.5 (as gen-room-v1): on v1, cluttered-room's
#   seeds 10 and 15 forgot a box's corner nearer than the matcher measures, then struck it.
# Over full's 81 stereo checks (seeds 0-2) occupancy precision 0.852 -> 0.886, recall 0.956 ->
# 0.952; cluttered-room's episode at seeds 0-20: 21/21 reach the goal (v1: 19/21), mean SPL 0.88.
extends: box_1m_v1.yaml
description: >-
  a single textured box whose front face is 1 m ahead of the cameras; mapped with floor boundaries from cells of 8 points or more, near memory and the map's sweep check
agent:
  navigator:
    occupancy: {min_points: 8, opaque_points: 2, near_memory: 0.5}
    sweep_horizon: 0.5
