# A scenario family (sim.scenario.generator): rooms with people and carts walking back and forth
# across the robot's route on scripted paths, and light clutter. Members: gen-moving-v0:INDEX.
extends: base.yaml
description: generated room with moving people and carts
generate:
  length: [6.0, 8.0]
  width: [4.0, 6.0]
  density: [0.04, 0.1]
  mix: {box: 1.0, pillar: 1.0}
  moving: [1, 2]
  moving_speed: [0.2, 0.4]
episode:
  time_limit: 60.0   # the oracle needs at most ~20 s in the nav suite's members
