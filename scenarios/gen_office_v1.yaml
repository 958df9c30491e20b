# gen-office-v0's offices, with the map's check of the robot's sweep and its near memory (as
# gen-moving-v4 has them).
# Why: the cameras see only ahead, so an obstacle beside the robot is in the map alone. Held
# out at seed 0, gen-corridor-v0:1 spun on the spot for a recovery and its corner struck a box
# 0.23 m beside it. With sweep_horizon 0.5 a command whose footprint would, within 0.5 s, enter
# a cell the map holds occupied is stopped (and a recovery's spin that would is dropped); with
# near_memory 0.5 cells holding obstacle evidence within 0.5 m of the camera (the turning disc,
# and the range below the matcher's min_depth) are not seen free by the rays past them.
# Members: gen-office-v1:INDEX (the same offices as v0's).
extends: gen_office.yaml
description: generated office (partition and door, tables, benches, panels); the stack checks its sweep against the map and remembers obstacles beside it
agent:
  navigator:
    sweep_horizon: 0.5
    occupancy: {near_memory: 0.5}
