# textureless-wall-v1: textureless-wall-v0 with the stack mapping floor boundaries (planning/floor_boundary.py):
# where the seen floor ends below a region without depth as tall as a 0.15 m face, an obstacle
# stands, so a textureless face is mapped.
extends: textureless_wall.yaml
description: >-
  a flat, matte, textureless panel 1.5 m ahead (the assignment's laptop screen): stereo's known failure case, where matching finds nothing to hold on to; mapped with floor boundaries
agent: {navigator: {occupancy: {floor_boundary_height: 0.15}}}
