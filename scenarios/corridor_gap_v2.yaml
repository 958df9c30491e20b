# corridor-gap-v2: corridor-gap-v1 with the starter v2s' map settings (starter_v2_map.yaml).
extends: [corridor_gap_v1.yaml, starter_v2_map.yaml]
description: >-
  a 1.6 m wide corridor closed at x = 3 m but for a 0.5 m gap the robot must find; mapped with floor boundaries from cells of 8 points or more, near memory and the map's sweep check
