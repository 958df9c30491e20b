# gen-moving-v5's rooms, movers, wide-angle pair, evasion, near memory and near safety layer,
# with the recoveries in the order a room with people calls for: back up, wait, clear, spin.
# Why: on v5, five of the 20 held-out failures (seeds 0-2 and the suite's) were a person or
# cart walking into the robot within 0.6 s of a spin, the first recovery after a safety stop:
# 2π at 0.8 rad/s stands the robot for 8 s, turning its corners into whoever stopped it.
# Backing up (over floor seen free) retreats from what stopped it; waiting lets it pass.
# Members: gen-moving-v6:INDEX (the same rooms as v0's to v5's).
extends: gen_moving_v5.yaml
description: generated room with moving people and carts, wide-angle pair; recoveries back up, wait, clear, then spin
agent:
  navigator:
    recovery: {behaviours: [back_up, wait, clear, spin]}
