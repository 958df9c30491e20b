# cluttered-room-v2: cluttered-room-v1 with a map cell hit only by at least 8 obstacle points in a frame (was 2).
# Stray mismatches put a few points in a cell (about half of the false cells hold fewer than 8);
# a box face puts a median of 50 per cell at 4 m and over 1000 at 2 m. Over full's 81 stereo
# checks (seeds 0-2), occupancy precision 0.852 -> 0.917 and recall 0.956 -> 0.946.
extends: cluttered_room_v1.yaml
description: >-
  boxes and cylinders scattered between the robot and its goal; mapped with floor boundaries from cells of 8 points or more
agent: {navigator: {occupancy: {min_points: 8}}}
