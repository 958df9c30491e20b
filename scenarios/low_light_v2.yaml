# low-light-v2: low-light-v1 with the starter v2s' map settings (starter_v2_map.yaml).
extends: [low_light_v1.yaml, starter_v2_map.yaml]
description: >-
  the box at 2 m in a dim room; analogue gain 4 brings up the image and its noise; mapped with floor boundaries from cells of 8 points or more, near memory and the map's sweep check
