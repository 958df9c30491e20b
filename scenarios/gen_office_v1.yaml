# gen-office-v0's offices, with the map's check of the robot's sweep and its near memory, as
# gen-moving-v4 and gen-corridor-v1 have them (why: gen_corridor_v1.yaml).
# Members: gen-office-v1:INDEX (the same offices as v0's).
extends: gen_office.yaml
description: generated office (partition and door, tables, benches, panels); the stack checks its sweep against the map and remembers obstacles beside it
agent:
  navigator:
    sweep_horizon: 0.5
    occupancy: {near_memory: 0.5}
