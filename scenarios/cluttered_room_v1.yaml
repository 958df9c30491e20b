# cluttered-room-v1: cluttered-room-v0 with the stack mapping floor boundaries (planning/floor_boundary.py):
# where the seen floor ends below a region without depth as tall as a 0.15 m face, an obstacle
# stands, so a textureless face is mapped.
extends: cluttered_room.yaml
description: >-
  boxes and cylinders scattered between the robot and its goal; mapped with floor boundaries
agent: {navigator: {occupancy: {floor_boundary_height: 0.15}}}
