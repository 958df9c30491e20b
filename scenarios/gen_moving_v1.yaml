# gen-moving-v0's rooms and movers, driven by a stack that tracks moving obstacles
# (planning.movers, NavigatorConfig.movers): it keeps clear of where each person or cart it has
# seen moving goes over the next second, and remembers it for 6 s after it leaves the 60° view.
# The tracker is off by default: on walls and door frames it reads static structure as slow
# movers (README, "Moving obstacles"). Members: gen-moving-v1:INDEX (the same rooms as v0's).
extends: gen_moving.yaml
description: generated room with moving people and carts; the stack tracks movers
agent:
  navigator:
    movers: {enabled: true}
