# empty-room-v1: empty-room-v0 with the stack mapping floor boundaries (planning/floor_boundary.py):
# where the seen floor ends below a region without depth as tall as a 0.15 m face, an obstacle
# stands, so a textureless face is mapped.
extends: empty_room.yaml
description: >-
  empty room; drive 4 m straight ahead; mapped with floor boundaries
agent: {navigator: {occupancy: {floor_boundary_height: 0.15}}}
