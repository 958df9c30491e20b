# gen-room-v0's rooms, with the map's check of the robot's sweep and its near memory, as
# gen-moving-v4 and gen-corridor-v1 have them (why: gen_corridor_v1.yaml).
# Members: gen-room-v1:INDEX (the same rooms as v0's).
extends: gen_room.yaml
description: generated room with clutter (boxes, pillars, tables); the stack checks its sweep against the map and remembers obstacles beside it
agent:
  navigator:
    sweep_horizon: 0.5
    occupancy: {near_memory: 0.5}
