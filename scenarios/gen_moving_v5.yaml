# gen-moving-v4's rooms, movers, wide-angle pair, evasion and near memory, with a safety layer
# that sees as near as the matcher measures.
# Why: the map fuses depths from 0.3 m (min_depth), and the safety layer checked only those
# points, yet at 0.5 m/s the footprint the robot sweeps before it can stop lies mostly nearer
# than 0.3 m to the camera: a person or cart that stepped in there (often from the side, too
# fast for the tracker) was seen by nothing. The wide-angle pair measures down to
# f·B/127 = 0.12 m; the safety layer now checks the frame's points from 0.15 m.
# Members: gen-moving-v5:INDEX (the same rooms as v0's to v4's).
extends: gen_moving_v4.yaml
description: generated room with moving people and carts, wide-angle pair, a safety layer that sees to 0.15 m
agent:
  navigator:
    safety: {min_depth: 0.15}
