# A scenario family (sim.scenario.generator): long narrow rooms split by partitions with one door
# each, sparse clutter. Members: gen-corridor-v0:INDEX.
extends: base.yaml
description: generated corridor with doors
generate:
  length: [7.0, 9.0]
  width: [1.8, 2.6]
  density: [0.03, 0.08]
  mix: {box: 1.0, pillar: 1.0}
  partitions: [1, 2]
  door_width: [0.8, 1.0]
  on_route: 0.3
episode:
  time_limit: 60.0   # the oracle needs at most ~20 s in the nav suite's members
