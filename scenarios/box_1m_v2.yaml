# box-1m-v2: box-1m-v1 with the starter v2s' map settings (starter_v2_map.yaml).
extends: [box_1m_v1.yaml, starter_v2_map.yaml]
description: >-
  a single textured box whose front face is 1 m ahead of the cameras; mapped with floor boundaries from cells of 8 points or more, near memory and the map's sweep check
