# gen-moving-v5's rooms, movers, tracker, evasion and safety layer, with evasions that may turn
# in place first and then drive straight on.
# Why: every evasion v5 weighs is a command held as it is for the whole 1.5 s. A robot facing a
# wall or a box, a person walking up behind it, has none that gets out of the way: forward is
# blocked, the floor behind was never seen, and a turn in place ends where it began. It stood
# still and was walked into (gen-moving-v5:25 at seed 1). Turning by up to 90° (in steps of
# 22.5°) and then driving along the wall does; the drive is judged by the map's sweep check
# until the cameras face it, by the safety layer too once they do.
# Members: gen-moving-v6:INDEX (the same rooms as v0's to v5's).
extends: gen_moving_v5.yaml
description: generated room with moving people and carts, wide-angle pair, evasions that turn and then drive
agent:
  navigator:
    movers: {evade_turn: 1.5708}
