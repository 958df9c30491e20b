# A scenario family (sim.scenario.generator): cluttered rooms of a few metres, boxes, thin
# pillars and tables (a top the robot drives under, on thin legs). Members: gen-room-v0:INDEX.
extends: base.yaml
description: generated room with clutter (boxes, pillars, tables)
generate:
  length: [5.0, 8.0]
  width: [4.0, 6.0]
  density: [0.12, 0.24]
  on_route: 0.5
  mix: {box: 1.0, pillar: 1.0, table: 0.7}
episode:
  time_limit: 60.0   # the oracle needs at most ~20 s in the nav suite's members
