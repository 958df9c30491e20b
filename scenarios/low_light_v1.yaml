# low-light-v1: low-light-v0 with the stack mapping floor boundaries (planning/floor_boundary.py):
# where the seen floor ends below a region without depth as tall as a 0.15 m face, an obstacle
# stands, so a textureless face is mapped.
extends: low_light.yaml
description: >-
  the box at 2 m in a dim room; analogue gain 4 brings up the image and its noise; mapped with floor boundaries
agent: {navigator: {occupancy: {floor_boundary_height: 0.15}}}
