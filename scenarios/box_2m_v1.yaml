# box-2m-v1: box-2m-v0 with the stack mapping floor boundaries (planning/floor_boundary.py):
# where the seen floor ends below a region without depth as tall as a 0.15 m face, an obstacle
# stands, so a textureless face is mapped.
extends: box_2m.yaml
description: >-
  a single textured box whose front face is 2 m ahead of the cameras; mapped with floor boundaries
agent: {navigator: {occupancy: {floor_boundary_height: 0.15}}}
