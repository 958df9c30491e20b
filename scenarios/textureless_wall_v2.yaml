# textureless-wall-v2: textureless-wall-v1 with the starter v2s' map settings (starter_v2_map.yaml).
extends: [textureless_wall_v1.yaml, starter_v2_map.yaml]
description: >-
  a flat, matte, textureless panel 1.5 m ahead (the assignment's laptop screen): stereo's known failure case, where matching finds nothing to hold on to; mapped with floor boundaries from cells of 8 points or more, near memory and the map's sweep check
