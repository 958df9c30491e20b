# cluttered-room-v2: cluttered-room-v1 with the starter v2s' map settings (starter_v2_map.yaml).
extends: [cluttered_room_v1.yaml, starter_v2_map.yaml]
description: >-
  boxes and cylinders scattered between the robot and its goal; mapped with floor boundaries from cells of 8 points or more, near memory and the map's sweep check
