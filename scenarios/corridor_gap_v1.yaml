# corridor-gap-v1: corridor-gap-v0 with the stack mapping floor boundaries (planning/floor_boundary.py):
# where the seen floor ends below a region without depth as tall as a 0.15 m face, an obstacle
# stands, so a textureless face is mapped.
extends: corridor_gap.yaml
description: >-
  a 1.6 m wide corridor closed at x = 3 m but for a 0.5 m gap the robot must find; mapped with floor boundaries
agent: {navigator: {occupancy: {floor_boundary_height: 0.15}}}
