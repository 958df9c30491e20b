# gen-moving-v1's rooms, movers and tracker, with a tracker that remembers more and a check
# of the map beside the robot:
# - a person seen up to 4.5 m away (v1: 3 m) is tracked, and one that has left the 60° view
#   is predicted for 10 s (v1: 6 s), its disc grown by 5 cm for every second since it was
#   last seen (movers.spread);
# - a command whose footprint would, within 0.5 s, enter a cell the map holds occupied is
#   stopped (sweep_horizon: a box beside the robot, out of view, that a turning corner would
#   strike; v1 clipped one so on member 21).
# Members: gen-moving-v2:INDEX (the same rooms as v0's and v1's).
extends: gen_moving.yaml
description: generated room with moving people and carts; the stack tracks movers out to 4.5 m and for 10 s out of view, and checks its sweep against the map
agent:
  navigator:
    movers: {enabled: true, max_range: 4.5, memory: 10.0, spread: 0.05}
    sweep_horizon: 0.5
