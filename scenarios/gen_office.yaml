# A scenario family (sim.scenario.generator): an office split by a partition with a door; tables,
# low benches, weakly textured panels and pillars. Members: gen-office-v0:INDEX.
extends: base.yaml
description: generated office (partition and door, tables, benches, panels)
generate:
  length: [6.0, 8.0]
  width: [4.5, 6.0]
  density: [0.08, 0.14]
  mix: {table: 1.0, bench: 0.5, panel: 0.6, pillar: 0.6, box: 0.6}
  partitions: [1, 1]
  door_width: [0.8, 1.0]
episode:
  time_limit: 60.0   # the oracle needs at most ~20 s in the nav suite's members
