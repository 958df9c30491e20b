# gen-moving-v2's rooms, movers, tracker and sweep check, seen through a wide-angle pair.
# Why: a mover of speed u on a collision course with a robot driving at v keeps a constant
# bearing, at most asin(u/v) off the heading (the relative velocity's direction). At v = 0.5 m/s
# and the family's u = 0.2-0.4 m/s that is up to 53°; the 60° rig sees ±30°, so a person
# crossing at 0.25 m/s or faster can walk into the robot without ever entering the view
# (v2's collisions: bearings 36-72° until contact). A 102° rig sees ±51°.
# The rig: Raspberry Pi Camera Module 3 Wide (IMX708; 102° horizontal, 67° vertical field of
# view, 16:9), 640 x 360 px, as an ideal pinhole: focal 320 / tan(51°) = 259.1 px (the real
# lens's distortion is not modelled); the DE-CV robot's 6 cm baseline.
# Textures repeat every 12 m (v2: 4 m): at the wide lens's shorter focal length a 4 m tile's
# repeat would lie within the 128-disparity search beyond 4 m at 320 px wide (f·tile/Z < 128,
# a second exact match; base.yaml); 2048 texels keep a 6 mm grain, which this lens sees as the
# 60° rig sees base.yaml's 4 mm at 1024.
# Members: gen-moving-v3:INDEX (the same rooms as v0's to v2's).
extends: gen_moving_v2.yaml
description: generated room with moving people and carts, seen through a 102° wide-angle pair (Pi Camera Module 3 Wide)
rig:
  resolution: [640, 360]
  focal: 259.1
generate:
  texture_tile: 12.0
render:
  texture_size: 2048
agent:
  navigator:
    # a tracked mover that would reach the robot within 1.5 s were it to stand still makes it
    # drive out of the way first (a robot stopped or spinning for a recovery is walked into)
    movers: {evade: 1.5}
